//! Any link, however mangled, opens the app: the query parser (the app's, and `render --state`'s)
//! refuses each bad key on its own in one line naming it, leaves a state that solves or is
//! refused by the physics in words, and writes back a link that reads as the same state.

use orthoglide::app::settings::{Settings, View};
use orthoglide::app::url::{apply_query, to_query};
use orthoglide::physics::Comparison;
use orthoglide::scene::{self, SceneOptions};
use proptest::prelude::*;

/// Every key the app reads, a near miss and an unknown one.
const KEYS: &[&str] = &[
    "from",
    "to",
    "duration",
    "case1",
    "case2",
    "leg_length",
    "slider_offset",
    "leg_kg",
    "slider_kg",
    "platform_kg",
    "payload_kg",
    "leg_fraction",
    "slider_fraction",
    "gravity",
    "t",
    "speed",
    "loop",
    "both",
    "workspace",
    "reachable",
    "present",
    "chart",
    "kiosk",
    "tab",
    "plane",
    "show",
    "vary",
    "planned_kg",
    "az",
    "el",
    "dist",
    "backend",
    "To",
    "zzz",
    "",
];

/// Values that are valid somewhere, on an edge, or broken in a way a hand-edited link is.
const VALUES: &[&str] = &[
    "0",
    "-0",
    "1",
    "0.31",
    "-0.1,0.07,-0.11",
    "0.2,0.2,0.2",
    "1,2",
    "1,,3",
    "1,2,3,4",
    "1e-300",
    "1e300",
    "-1e300,0,0",
    "NaN",
    "inf",
    "-inf,0,0",
    "",
    "%",
    "%zz",
    "%2F",
    "com-line/bang-bang",
    "platform-line/s-curve:0.4",
    "com-line/trapezoid:2",
    "com-line/",
    "/",
    "moment",
    "force",
    "map",
    "ranking",
    "yz",
    "zx",
    "xy",
    "actuator-power",
    "duration",
    "payload",
    "0.5",
    "-0.5",
    "maybe",
    "0x10",
    " 1",
    "１",
    "√2",
    "0.0000001",
    "10000",
    "10001",
    "1e-7",
];

fn pair() -> impl Strategy<Value = String> {
    (
        prop::sample::select(KEYS),
        prop::sample::select(VALUES),
        any::<bool>(),
    )
        .prop_map(|(key, value, with_equals)| {
            if with_equals {
                format!("{key}={value}")
            } else {
                key.to_string()
            }
        })
}

fn query() -> impl Strategy<Value = String> {
    prop::collection::vec(pair(), 0..10).prop_map(|pairs| pairs.join("&"))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn a_mangled_link_opens_a_state_that_reads_back_the_same(query in query()) {
        let (mut settings, mut view) = (Settings::default(), View::default());
        let warnings = apply_query(&query, &mut settings, &mut view);
        // One line per refused key, naming it.
        let keys: Vec<&str> = query
            .split('&')
            .filter(|pair| !pair.is_empty())
            .map(|pair| pair.split_once('=').map_or(pair, |(key, _)| key))
            .collect();
        prop_assert!(warnings.len() <= keys.len() + 1, "{warnings:?} for {query:?}");
        for warning in &warnings {
            prop_assert!(!warning.contains('\n') && warning.len() < 300, "{warning:?}");
            prop_assert!(warning.starts_with("URL: "), "{warning:?}");
        }
        // The robot that is left is one the physics accepts (the fallback is the prototype).
        prop_assert!(settings.params.validate().is_ok(), "{:?}", settings.params);
        prop_assert!(settings.duration_s > 0.0 && settings.duration_s.is_finite());
        prop_assert!(view.time_s >= 0.0 && view.speed.is_finite());

        // The link the app writes for it reads back as the same state, with nothing refused.
        let written = to_query(&settings, &view);
        let (mut again, mut again_view) = (Settings::default(), View::default());
        let refused = apply_query(&written, &mut again, &mut again_view);
        prop_assert!(refused.is_empty(), "{refused:?} for {written:?}");
        prop_assert_eq!(&again, &settings);
        prop_assert_eq!(again_view.presentation, view.presentation);
        prop_assert_eq!(again_view.presented, view.presented);
        prop_assert_eq!(again_view.tab, view.tab);
        prop_assert_eq!(again_view.map, view.map);

        // It solves, or the physics says why; a solved state draws at its time.
        match Comparison::run(&settings.params, &settings.request(), &settings.cases) {
            Ok(comparison) => {
                let time_s = view.time_s.min(settings.duration_s);
                let options = SceneOptions::for_cases(comparison.cases.len(), time_s);
                let frame = scene::comparison_scene_with(&settings.params, &comparison, &options);
                prop_assert!(!frame.solids.is_empty());
                for case in &comparison.cases {
                    prop_assert!(case.summary.peak_force_n.is_finite());
                }
            }
            Err(err) => {
                let words = err.to_string();
                prop_assert!(!words.is_empty() && !words.contains('\n'), "{words:?}");
            }
        }
    }
}
