//! How a reduction reads on screen: lower is worded as lower, higher as worse, in its colour.

use crate::scene::{Colour, palette};

/// Below this a change is shown as none: figures printed to 0.1 % would otherwise read "-0.0 %".
const UNCHANGED_PERCENT: f64 = 0.05;

/// `what` of case 2 against the baseline, from a reduction in %, with the colour to show it in:
/// "peak force −32.1 %", "peak force unchanged", or "peak force +89.1 % (worse than the
/// baseline)" in the refusal colour.
pub fn reduction(what: &str, reduction_percent: f64) -> (String, Colour) {
    if reduction_percent.abs() < UNCHANGED_PERCENT {
        (format!("{what} unchanged"), palette::TEXT)
    } else if reduction_percent > 0.0 {
        (
            format!("{what} \u{2212}{reduction_percent:.1} %"),
            palette::TEXT,
        )
    } else {
        (
            format!(
                "{what} +{:.1} % (worse than the baseline)",
                -reduction_percent
            ),
            palette::REFUSED,
        )
    }
}

/// A signed change in % for tables: "−32.1 %", "+4.0 %", "0.0 %" (never "−0.0 %").
pub fn signed_change(change_percent: f64) -> String {
    if change_percent.abs() < UNCHANGED_PERCENT {
        "0.0 %".to_string()
    } else if change_percent < 0.0 {
        format!("\u{2212}{:.1} %", -change_percent)
    } else {
        format!("+{change_percent:.1} %")
    }
}

/// A number with `decimals` decimals and a true minus sign, as the results write it: "0.050",
/// and for -0.11 with 3 decimals "\u{2212}0.110".
pub fn signed_number(value: f64, decimals: usize) -> String {
    format!("{value:.decimals$}").replace('-', "\u{2212}")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lower_is_lower_higher_is_worse_and_nothing_is_unchanged() {
        assert_eq!(
            reduction("peak force", 32.14).0,
            "peak force \u{2212}32.1 %"
        );
        let (text, colour) = reduction("peak moment", -89.1);
        assert_eq!(text, "peak moment +89.1 % (worse than the baseline)");
        assert_eq!(colour, palette::REFUSED);
        assert_eq!(reduction("peak force", -0.01).0, "peak force unchanged");
        assert_eq!(signed_change(-0.04), "0.0 %");
        assert_eq!(signed_change(-27.46), "\u{2212}27.5 %");
        assert_eq!(signed_change(3.0), "+3.0 %");
        assert_eq!(signed_number(-0.11, 3), "\u{2212}0.110");
        assert_eq!(signed_number(0.05, 3), "0.050");
    }
}
