//! How a reduction reads on screen: lower is worded as lower, higher as worse, in its colour.

use crate::scene::{Colour, palette};

/// The figures' names in every headline, map and lesson, so that one screen never calls one
/// figure two things ("peak force" above a chart of actuator forces read as theirs).
pub const PEAK_FORCE: &str = "peak shaking force";
/// The moment's, short where the force's "shaking" has been said beside it.
pub const PEAK_MOMENT: &str = "peak moment";
/// What the balance costs the actuators.
pub const PEAK_ACTUATOR_POWER: &str = "peak actuator power";

/// Below this a change is shown as none: figures printed to 0.1 % would otherwise read "-0.0 %".
const UNCHANGED_PERCENT: f64 = 0.05;

/// Which way a change in % goes, with its size: the one rule every wording here tells it by.
pub(crate) enum Way {
    /// Under `UNCHANGED_PERCENT` either way.
    Unchanged,
    /// Up by the size given.
    Up(f64),
    /// Down by the size given.
    Down(f64),
}

impl Way {
    /// The way `percent` goes; NaN counts as unchanged.
    pub(crate) fn of(percent: f64) -> Self {
        if percent.abs() < UNCHANGED_PERCENT {
            Way::Unchanged
        } else if percent > 0.0 {
            Way::Up(percent)
        } else {
            Way::Down(-percent)
        }
    }
}

/// `what` of case 2 against the baseline, from a reduction in %, with the colour to show it in:
/// "peak force 32.1 % lower", "peak force unchanged", or "peak force +89.1 % (worse than the
/// baseline)" in the refusal colour. The word, not a minus sign, says which way: "−32.1 %"
/// left a newcomer asking whether less was the aim.
pub fn reduction(what: &str, reduction_percent: f64) -> (String, Colour) {
    match Way::of(reduction_percent) {
        Way::Unchanged => (format!("{what} unchanged"), palette::TEXT),
        Way::Up(lower) => (format!("{what} {lower:.1} % lower"), palette::TEXT),
        Way::Down(worse) => (
            format!("{what} +{worse:.1} % (worse than the baseline)"),
            palette::REFUSED,
        ),
    }
}

/// A change that is neither good nor bad in itself, as a cost is read: "peak actuator power
/// 7.3 % higher", "2.0 % lower", "unchanged", in the text's colour.
pub fn change(what: &str, reduction_percent: f64) -> String {
    match Way::of(reduction_percent) {
        Way::Unchanged => format!("{what} unchanged"),
        Way::Up(lower) => format!("{what} {lower:.1} % lower"),
        Way::Down(higher) => format!("{what} {higher:.1} % higher"),
    }
}

/// A reduction in whole % as a colour bar's tick writes it, in the headline's words: "36 %
/// lower", "5 % higher", "unchanged". A map's "\u{2212}36 %" beside a headline's "32.1 % lower"
/// read as two different measures.
pub fn reduction_tick(reduction_percent: f64) -> String {
    match Way::of(reduction_percent.round()) {
        Way::Unchanged => "unchanged".to_string(),
        Way::Up(lower) => format!("{lower:.0} % lower"),
        Way::Down(higher) => format!("{higher:.0} % higher"),
    }
}

/// A reduction of `what` as a verb phrase, for a sentence that explains one: "lowers the peak
/// force by 32.1 %", "raises it by 5.0 %", "leaves it unchanged".
pub fn lowers_by(what: &str, reduction_percent: f64) -> String {
    match Way::of(reduction_percent) {
        Way::Unchanged => format!("leaves {what} unchanged"),
        Way::Up(lower) => format!("lowers {what} by {lower:.1} %"),
        Way::Down(higher) => format!("raises {what} by {higher:.1} %"),
    }
}

/// What a step adds to a reduction, in percentage points: "adds 4.6 points", "costs 8.0 points",
/// "adds nothing".
pub fn points_added(points: f64) -> String {
    match Way::of(points) {
        Way::Unchanged => "adds nothing".to_string(),
        Way::Up(added) => format!("adds {added:.1} points"),
        Way::Down(lost) => format!("costs {lost:.1} points"),
    }
}

/// A signed change in % for tables: "−32.1 %", "+4.0 %", "0.0 %" (never "−0.0 %").
pub fn signed_change(change_percent: f64) -> String {
    match Way::of(change_percent) {
        Way::Unchanged => "0.0 %".to_string(),
        Way::Up(up) => format!("+{up:.1} %"),
        Way::Down(down) => format!("\u{2212}{down:.1} %"),
    }
}

/// A number with `decimals` decimals and a true minus sign, as the results write it: "0.050",
/// and for -0.11 with 3 decimals "\u{2212}0.110".
pub fn signed_number(value: f64, decimals: usize) -> String {
    crate::units::fixed(value, decimals).replace('-', "\u{2212}")
}

/// The parameter table's ASCII spellings with the symbols a reader expects on screen: "leg
/// fraction lambda" as "leg fraction λ", "m/s^2" as "m/s²". The table keeps ASCII for the CLI's
/// messages and files; only whole words are replaced ("mu" in "μ", not inside another word).
pub fn with_symbols(text: &str) -> String {
    text.split(' ')
        .map(|word| match word {
            "lambda" => "\u{3bb}".to_string(),
            "mu" => "\u{3bc}".to_string(),
            _ => word.replace("^2", "\u{b2}").replace("^3", "\u{b3}"),
        })
        .collect::<Vec<_>>()
        .join(" ")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ascii_names_get_their_symbols_and_other_words_stay() {
        assert_eq!(with_symbols("leg fraction lambda"), "leg fraction \u{3bb}");
        assert_eq!(
            with_symbols("slider fraction mu"),
            "slider fraction \u{3bc}"
        );
        assert_eq!(with_symbols("gravity g [m/s^2]"), "gravity g [m/s\u{b2}]");
        assert_eq!(
            with_symbols("muscle mass [kg m^3]"),
            "muscle mass [kg m\u{b3}]"
        );
    }

    #[test]
    fn lower_is_lower_higher_is_worse_and_nothing_is_unchanged() {
        assert_eq!(reduction("peak force", 32.14).0, "peak force 32.1 % lower");
        let (text, colour) = reduction("peak moment", -89.1);
        assert_eq!(text, "peak moment +89.1 % (worse than the baseline)");
        assert_eq!(colour, palette::REFUSED);
        assert_eq!(reduction("peak force", -0.01).0, "peak force unchanged");
        // A cost is said as it is, neither worse nor better: a reduction of -7.35 % is a rise.
        assert_eq!(change("peak power", -7.35), "peak power 7.3 % higher");
        assert_eq!(change("peak power", 2.04), "peak power 2.0 % lower");
        assert_eq!(change("peak power", 0.01), "peak power unchanged");
        assert_eq!(reduction_tick(35.6), "36 % lower");
        assert_eq!(reduction_tick(-4.6), "5 % higher");
        assert_eq!(reduction_tick(0.4), "unchanged");
        assert_eq!(reduction_tick(-0.4), "unchanged");
        assert_eq!(signed_change(-0.04), "0.0 %");
        assert_eq!(signed_change(-27.46), "\u{2212}27.5 %");
        assert_eq!(signed_change(3.0), "+3.0 %");
        assert_eq!(signed_number(-0.11, 3), "\u{2212}0.110");
        assert_eq!(signed_number(0.05, 3), "0.050");
        assert_eq!(signed_number(-0.0001, 3), "0.000");
        assert_eq!(signed_number(-0.0, 3), "0.000");
    }
}
