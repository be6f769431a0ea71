//! Typed number fields: text is parsed when committed (Enter or focus lost), so garbage is
//! refused with a message instead of being half-accepted while typing.

use std::collections::HashMap;

use crate::parse::parse_number;
use crate::units::without_trailing_zeros;

/// A refused field's background: light enough to read the text on it.
const REFUSED_FILL: egui::Color32 = egui::Color32::from_rgb(0xF6, 0xD5, 0xD5);

/// The text of each field, by field id.
#[derive(Default)]
pub(super) struct FieldTexts {
    texts: HashMap<&'static str, FieldText>,
}

/// A field's text, whether the user has typed in it since its last commit (so that a commit
/// happens once, however many frames report the lost focus), and the text last committed.
#[derive(Default)]
struct FieldText {
    text: String,
    edited: bool,
    committed: Option<String>,
}

/// A number as a field shows it.
pub(super) fn shown(value: f64) -> String {
    if !value.is_finite() {
        return value.to_string();
    }
    // Outside what plain decimals write well (a link may carry 1e-7 kg, which read "0", or
    // 1e300 m, 301 digits), in powers of ten, to seven significant digits.
    if value != 0.0 && !(1e-4..1e6).contains(&value.abs()) {
        let text = format!("{value:.6e}");
        let (mantissa, exponent) = text.split_once('e').unwrap_or((&text, "0"));
        return format!("{}e{exponent}", without_trailing_zeros(mantissa));
    }
    // Six decimals for the paper's figures, none of the float noise, and seven significant
    // digits below 1 (0.00012345 read "0.000123", and a commit of it changed the value).
    let magnitude = if value == 0.0 {
        0
    } else {
        value.abs().log10().floor() as i32
    };
    let decimals = (6 - magnitude).clamp(6, 10) as usize;
    without_trailing_zeros(&format!("{value:.decimals$}")).to_string()
}

impl FieldTexts {
    /// A one-line field for `value`; returns the parsed number when the user commits a change,
    /// or the reason it cannot be a number. While `refused`, it shows the text that was refused,
    /// marked, rather than the value kept: a marked field that read the kept "1" looked as if 1
    /// were the value at fault (the refusal's words under it say what was kept).
    pub(super) fn number(
        &mut self,
        ui: &mut egui::Ui,
        id: &'static str,
        value: f64,
        width: f32,
        tooltip: &str,
        refused: bool,
    ) -> Option<Result<f64, String>> {
        let FieldText {
            text,
            edited,
            committed,
        } = self.texts.entry(id).or_insert_with(|| FieldText {
            text: shown(value),
            ..FieldText::default()
        });
        let response = ui
            .add(
                egui::TextEdit::singleline(text)
                    .desired_width(width)
                    .id_salt(id)
                    // Only the field at fault is marked.
                    .background_color(if refused {
                        REFUSED_FILL
                    } else {
                        ui.visuals().text_edit_bg_color()
                    }),
            )
            .on_hover_text(tooltip);
        if response.changed() {
            *edited = true;
        }
        if response.has_focus() {
            return None;
        }
        let newly_committed = std::mem::take(edited).then(|| text.clone());
        match &newly_committed {
            Some(typed) => *committed = Some(typed.clone()),
            None if !refused => *committed = None,
            None => {}
        }
        // Not being edited: show the value (the caller decides whether a commit sticks, and the
        // value may also change by dragging or from the URL), or the refused text while this
        // field is the one at fault (from the frame after the commit, once the caller has said).
        let refused_text = committed
            .as_ref()
            .filter(|_| refused && newly_committed.is_none());
        *text = refused_text.cloned().unwrap_or_else(|| shown(value));
        newly_committed.map(|typed| parse_number(&typed))
    }
}

#[cfg(test)]
mod tests {
    use super::shown;

    #[test]
    fn values_show_without_float_noise() {
        assert_eq!(shown(-0.1), "-0.1");
        assert_eq!(shown(0.31), "0.31");
        assert_eq!(shown(1.0), "1");
        assert_eq!(shown(0.0), "0");
        assert_eq!(shown(0.0001), "0.0001");
        assert_eq!(shown(0.00012345), "0.00012345");
        assert_eq!(shown(0.1 + 0.2), "0.3");
        assert_eq!(shown(100.0), "100");
        assert_eq!(shown(f64::NAN), "NaN");
    }

    #[test]
    fn very_small_and_very_large_values_show_in_powers_of_ten() {
        assert_eq!(shown(1e-7), "1e-7");
        assert_eq!(shown(-2.5e-5), "-2.5e-5");
        assert_eq!(shown(1e300), "1e300");
        assert_eq!(shown(1234567.0), "1.234567e6");
        // What a field shows reads back as the value, to seven significant digits.
        for value in [3.14159e-9, 6.02214e23, -9.81e-12] {
            let back: f64 = shown(value).parse().expect("a number");
            assert!(
                (back - value).abs() <= 1e-6 * value.abs(),
                "{value}: {back}"
            );
        }
    }
}
