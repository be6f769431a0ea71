//! Typed number fields: text is parsed when committed (Enter or focus lost), so garbage is
//! refused with a message instead of being half-accepted while typing.

use std::collections::HashMap;

use crate::parse::parse_number;

/// The text being edited in each field, by field id.
#[derive(Default)]
pub struct FieldTexts {
    texts: HashMap<&'static str, String>,
}

fn shown(value: f64) -> String {
    // Enough digits for the paper's figures, none of the float noise.
    let text = format!("{value:.6}");
    let text = text.trim_end_matches('0');
    text.strip_suffix('.').unwrap_or(text).to_string()
}

impl FieldTexts {
    /// A one-line field for `value`; returns the parsed number when the user commits a change,
    /// or the reason it cannot be a number.
    pub fn number(
        &mut self,
        ui: &mut egui::Ui,
        id: &'static str,
        value: f64,
        width: f32,
        tooltip: &str,
    ) -> Option<Result<f64, String>> {
        let text = self.texts.entry(id).or_insert_with(|| shown(value));
        let response = ui
            .add(
                egui::TextEdit::singleline(text)
                    .desired_width(width)
                    .id_salt(id),
            )
            .on_hover_text(tooltip);
        if response.has_focus() {
            return None;
        }
        if response.lost_focus() {
            let committed = text.clone();
            // Show the accepted value again; the caller decides whether the new one sticks.
            *text = shown(value);
            if committed.trim() == shown(value) {
                return None;
            }
            return Some(parse_number(&committed));
        }
        // Not being edited: follow the value (it may change by dragging or from the URL).
        *text = shown(value);
        None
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
    }
}
