//! A monkey at the app: random clicks, drags, wheel turns, keys and typed text all over the
//! window, at a desktop's size, a phone's and in presentation. Whatever it does, the app never
//! panics, its summary stays a whole state, and the link it writes reads back without a refusal.

use super::*;

/// A small deterministic generator (xorshift64*), so a failure replays from its seed.
struct Dice(u64);

impl Dice {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }

    /// Uniform in [0, 1).
    fn unit(&mut self) -> f32 {
        (self.next() >> 40) as f32 / (1u64 << 24) as f32
    }

    fn pick<'a, T>(&mut self, items: &'a [T]) -> &'a T {
        &items[(self.next() % items.len() as u64) as usize]
    }
}

/// What a hurried or mischievous user types into a focused field.
const TYPED: &[&str] = &[
    "0.2",
    "-0.15",
    "1e400",
    "NaN",
    "abc",
    "",
    "-",
    "0,1",
    "9999999",
    "0.0000001",
    "１",
    "√",
];

const KEYS: &[egui::Key] = &[
    egui::Key::Enter,
    egui::Key::Escape,
    egui::Key::Tab,
    egui::Key::Space,
    egui::Key::Backspace,
    egui::Key::ArrowLeft,
    egui::Key::ArrowRight,
    egui::Key::ArrowUp,
    egui::Key::ArrowDown,
    egui::Key::PageUp,
    egui::Key::PageDown,
    egui::Key::F,
    egui::Key::M,
    egui::Key::A,
];

/// One random act at a random place of a `size` window.
fn act(harness: &mut Harness<'static, OrthoglideApp>, dice: &mut Dice, size: (f32, f32)) {
    let mut at = || egui::pos2(dice.unit() * size.0, dice.unit() * size.1);
    let (from, to) = (at(), at());
    let button = |pos, pressed| egui::Event::PointerButton {
        pos,
        button: egui::PointerButton::Primary,
        pressed,
        modifiers: egui::Modifiers::NONE,
    };
    match dice.next() % 7 {
        // A click.
        0 | 1 => {
            harness.event(egui::Event::PointerMoved(from));
            harness.event(button(from, true));
            harness.step();
            harness.event(button(from, false));
        }
        // A drag in a few moves.
        2 | 3 => {
            harness.event(egui::Event::PointerMoved(from));
            harness.event(button(from, true));
            for k in 1..=4 {
                harness.step();
                harness.event(egui::Event::PointerMoved(from.lerp(to, k as f32 / 4.0)));
            }
            harness.event(button(to, false));
        }
        4 => {
            harness.event(egui::Event::PointerMoved(from));
            harness.event(egui::Event::MouseWheel {
                unit: egui::MouseWheelUnit::Line,
                delta: egui::vec2(0.0, if dice.unit() < 0.5 { -3.0 } else { 3.0 }),
                modifiers: if dice.unit() < 0.3 {
                    egui::Modifiers::CTRL
                } else {
                    egui::Modifiers::NONE
                },
                phase: egui::TouchPhase::Move,
                source: egui::MouseWheelSource::Wheel,
            });
        }
        5 => {
            let modifiers = if dice.unit() < 0.3 {
                egui::Modifiers::SHIFT
            } else {
                egui::Modifiers::NONE
            };
            harness.key_press_modifiers(modifiers, *dice.pick(KEYS));
        }
        _ => {
            harness.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::A);
            harness.event(egui::Event::Text(dice.pick(TYPED).to_string()));
            harness.key_press(egui::Key::Enter);
        }
    }
    harness.step();
}

#[test]
fn a_monkey_at_the_app_never_breaks_it() {
    // A click on *Share*'s downloads saves into the working directory: what the monkey saves
    // goes again at the end.
    let downloads = ["orthoglide.csv", "orthoglide.json"];
    let there_before = downloads.map(|name| std::path::Path::new(name).exists());
    for (seed, query, size) in [
        (1_u64, "", (1280.0, 800.0)),
        (2, "", (390.0, 844.0)),
        (3, "present=1", (1280.0, 720.0)),
        (4, "tab=map", (1280.0, 800.0)),
    ] {
        let sink = SummarySink::default();
        let mut harness = sized_harness(query, size, Some(sink.clone()));
        harness.run_steps(4);
        let mut dice = Dice(0x9e37_79b9_7f4a_7c15 ^ seed);
        for _ in 0..80 {
            act(&mut harness, &mut dice, size);
        }
        harness.run_steps(3);
        let now = summary(&sink);
        // A whole state: a target, both cases, and a link that reads back as it.
        assert_eq!(
            now["cases"].as_array().map(Vec::len),
            Some(2),
            "seed {seed}: {now}"
        );
        let query = now["query"].as_str().expect("the summary has its query");
        let (mut settings, mut view) = (Default::default(), Default::default());
        let refused = orthoglide::app::url::apply_query(query, &mut settings, &mut view);
        assert!(refused.is_empty(), "seed {seed}: {refused:?} for {query}");
        let to: Vec<f64> = now["to"]
            .as_array()
            .expect("the summary has its target")
            .iter()
            .filter_map(serde_json::Value::as_f64)
            .collect();
        assert_eq!(to.len(), 3, "seed {seed}: {to:?}");
        // serde_json reads a float to within an ulp or so; the link itself is exact.
        for (shown, linked) in to
            .iter()
            .zip([settings.to_m.x, settings.to_m.y, settings.to_m.z])
        {
            assert!(
                (shown - linked).abs() < 1e-12,
                "seed {seed}: {to:?} against {query}"
            );
        }
    }
    for (name, before) in downloads.into_iter().zip(there_before) {
        if !before {
            let _ = std::fs::remove_file(name);
        }
    }
}
