//! How measured values are written wherever they appear (charts, readouts, the profile table,
//! the 3D view's key, the CLI's captions): four significant digits, in a unit with the SI
//! prefix that keeps small values readable. A 20 s motion's peak force of 0.004835 N reads
//! "4.835 mN" rather than "0.00484 N", and a 1000 s one's "1.934 µN" rather than "0.00000 N".

/// The most decimals `measured` writes: a value near zero (a force component crossing zero)
/// would otherwise run to a dozen digits.
const MOST_DECIMALS: i32 = 5;

/// A measured value as the charts, their readouts and the profile table all write it: four
/// significant digits, so that "1.314" N and "0.03282" N m carry the same precision and a
/// figure reads the same wherever it appears. At most five decimals.
pub fn measured(value: f64) -> String {
    let decimals_at = |magnitude: i32| (3 - magnitude).clamp(0, MOST_DECIMALS) as usize;
    if !(value.is_finite() && value != 0.0) {
        return format!("{value:.3}");
    }
    let magnitude = value.abs().log10().floor() as i32;
    let text = format!("{value:.*}", decimals_at(magnitude));
    // Rounding may carry into the next power of ten (9.9996 to "10.000", five digits): then
    // the value has that power's decimals.
    let rounded: f64 = text.parse().unwrap_or(value);
    if rounded.abs() >= 10f64.powi(magnitude + 1) {
        format!("{value:.*}", decimals_at(magnitude + 1))
    } else {
        text
    }
}

/// A decimal number's text without the zeros its fixed decimals left: "0.3100" as "0.31",
/// "2.000" as "2"; a whole number as it is.
pub fn without_trailing_zeros(text: &str) -> &str {
    if !text.contains('.') {
        return text;
    }
    let text = text.trim_end_matches('0');
    text.strip_suffix('.').unwrap_or(text)
}

/// `value` with `decimals` decimals, without a sign where it rounds to zero: a tiny negative
/// value wrote "-0.000", which reads as a different figure from "0.000". ASCII, for the CLI's
/// files; the screen's words put a true minus in (`ui::wording::signed_number`).
pub fn fixed(value: f64, decimals: usize) -> String {
    let text = format!("{value:.decimals$}");
    match text.strip_prefix('-') {
        Some(rest) if rest.chars().all(|c| c == '0' || c == '.') => rest.to_string(),
        _ => text,
    }
}

/// `value` rounded to `figures` significant figures, as a value a person picks is written: a
/// click's float noise ("1.2374 s") to "1.24", where fixed decimals would have rounded a short
/// motion's 0.4 ms to nothing. Zero, and what is not finite, stay as they are.
pub fn to_significant(value: f64, figures: i32) -> f64 {
    if value == 0.0 || !value.is_finite() {
        return value;
    }
    let decimals = figures - 1 - value.abs().log10().floor() as i32;
    // Through a whole power of ten either way: dividing by 0.1, which no double holds exactly,
    // left 1230.0000000000002.
    if decimals >= 0 {
        let scale = 10f64.powi(decimals);
        (value * scale).round() / scale
    } else {
        let scale = 10f64.powi(-decimals);
        (value / scale).round() * scale
    }
}

/// A value a person picked (a payload, a duration), written to three significant figures
/// without trailing zeros: "0.5", "2.49", "0.0000001", "1000000".
pub fn three_figures(value: f64) -> String {
    format!("{}", to_significant(value, 3))
}

/// Values under this share of their unit read in a smaller one (`for_largest`). A hundredth,
/// not one: the paper's moments (0.03282 N m) keep their newton metres, as the literature writes
/// them, and only values that four significant digits would push past the fifth decimal change
/// unit.
const STEP_DOWN_BELOW: f64 = 0.01;

/// The prefixes a value can take, largest first, with their scales.
const PREFIXES: [(&str, f64); 4] = [("", 1.0), ("m", 1e3), ("\u{b5}", 1e6), ("n", 1e9)];

/// A base unit ("N", "N m", "m/s") and the prefix chosen for a set of values.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DisplayUnit {
    base: &'static str,
    prefix: &'static str,
    scale: f64,
}

impl DisplayUnit {
    /// `base` as written for values whose largest magnitude is `largest` (in `base`): unprefixed
    /// unless `largest` is under a hundredth of it, then milli, micro or nano, whichever first
    /// brings it to one or more (4.835 mN, 103.4 µN m: "0.1034 mN m" was no easier to read
    /// than the base unit). Zero or a value that is not a number keeps the base.
    pub fn for_largest(base: &'static str, largest: f64) -> Self {
        let largest = largest.abs();
        let (prefix, scale) = if largest.is_finite() && largest > 0.0 && largest < STEP_DOWN_BELOW {
            PREFIXES
                .iter()
                .copied()
                .find(|(_, scale)| largest * scale >= 1.0)
                .unwrap_or(PREFIXES[PREFIXES.len() - 1])
        } else {
            PREFIXES[0]
        };
        Self {
            base,
            prefix,
            scale,
        }
    }

    /// `base` as written for `values` (in `base`), by their largest magnitude (`for_largest`).
    pub fn for_values(base: &'static str, values: impl IntoIterator<Item = f64>) -> Self {
        let largest = values.into_iter().map(f64::abs).fold(0.0, f64::max);
        Self::for_largest(base, largest)
    }

    /// The unit itself: `base`, unprefixed.
    pub fn base(base: &'static str) -> Self {
        Self::for_largest(base, 1.0)
    }

    /// The unit's name: "mN m" for milli newton metres.
    pub fn name(self) -> String {
        format!("{}{}", self.prefix, self.base)
    }

    /// How many of this unit one base unit is (1000 for mN).
    pub fn scale(self) -> f64 {
        self.scale
    }

    /// A value given in the base unit, in this one.
    pub fn of(self, base_value: f64) -> f64 {
        base_value * self.scale
    }

    /// A value given in the base unit, written in this one as measured values are written
    /// (`measured`, four significant digits) with the unit: "4.835 mN".
    pub fn write(self, base_value: f64) -> String {
        format!("{} {}", measured(self.of(base_value)), self.name())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_picked_value_keeps_its_significant_figures_and_no_float_noise() {
        assert_eq!(to_significant(1.2374, 3), 1.24);
        assert_eq!(to_significant(0.25, 3), 0.25);
        assert_eq!(to_significant(0.000_437_2, 3), 0.000_437);
        assert_eq!(to_significant(-12.345, 3), -12.3);
        assert_eq!(to_significant(1234.0, 3), 1230.0);
        assert_eq!(to_significant(0.0, 3), 0.0);
        // Written back, nothing of the arithmetic shows.
        assert_eq!(format!("{}", to_significant(0.622_51, 3)), "0.623");
        assert_eq!(
            format!("{}", to_significant(7.470_000_000_000_001, 3)),
            "7.47"
        );
    }

    #[test]
    fn trailing_zeros_go_but_a_whole_numbers_stay() {
        assert_eq!(without_trailing_zeros("0.3100"), "0.31");
        assert_eq!(without_trailing_zeros("2.000"), "2");
        assert_eq!(without_trailing_zeros("1200"), "1200");
        assert_eq!(without_trailing_zeros("-0.50"), "-0.5");
    }

    #[test]
    fn measured_values_have_four_significant_digits() {
        // The paper's figures as the table lists them: peak force, moment, actuator force and
        // power of com-line/bang-bang.
        assert_eq!(measured(1.313_79), "1.314");
        assert_eq!(measured(0.032_819), "0.03282");
        assert_eq!(measured(21.460_9), "21.46");
        assert_eq!(measured(5.419_9), "5.420");
        assert_eq!(measured(1234.56), "1235");
        assert_eq!(measured(-0.5), "-0.5000");
        // Near zero the decimals stop at five; zero itself reads as the charts' zero.
        assert_eq!(measured(0.000_012_34), "0.00001");
        assert_eq!(measured(0.0), "0.000");
        // A value that rounds up into the next power of ten keeps four digits.
        assert_eq!(measured(9.9996), "10.00");
        assert_eq!(measured(999.99), "1000");
        assert_eq!(measured(-0.099_999), "-0.1000");
    }

    #[test]
    fn values_of_a_hundredth_of_the_unit_and_more_keep_it() {
        // The paper's peaks (1 s motion).
        assert_eq!(DisplayUnit::for_largest("N", 1.934).write(1.314), "1.314 N");
        assert_eq!(
            DisplayUnit::for_largest("N m", 0.041_35).write(0.032_82),
            "0.03282 N m"
        );
        assert_eq!(DisplayUnit::for_largest("N", 0.01).name(), "N");
        assert_eq!(DisplayUnit::for_largest("W", 1234.0).name(), "W");
    }

    #[test]
    fn smaller_values_step_down_a_thousand_at_a_time() {
        // The paper's motion over 20 s: forces scale with 1/T^2, so 1.934 N / 400.
        let unit = DisplayUnit::for_largest("N", 1.934 / 400.0);
        assert_eq!(unit.name(), "mN");
        assert_eq!(unit.write(1.934 / 400.0), "4.835 mN");
        assert_eq!(unit.write(1.314 / 400.0), "3.285 mN");
        assert_eq!(unit.scale(), 1000.0);
        // Just under a hundredth.
        assert_eq!(DisplayUnit::for_largest("N", 0.009_99).name(), "mN");
        // The moment over 20 s is 1.034e-4 N m: milli would leave 0.1034.
        let unit = DisplayUnit::for_largest("N m", 0.041_35 / 400.0);
        assert_eq!(unit.name(), "\u{b5}N m");
        assert_eq!(unit.write(0.041_35 / 400.0), "103.4 \u{b5}N m");
        // Over 1000 s: 1.934e-6 N.
        assert_eq!(
            DisplayUnit::for_largest("N", 1.934e-6).write(1.314e-6),
            "1.314 \u{b5}N"
        );
        assert_eq!(DisplayUnit::for_largest("m/s", 5e-9).name(), "nm/s");
        // Below nano there is nothing smaller to take.
        assert_eq!(DisplayUnit::for_largest("N", 1e-15).name(), "nN");
        // A negative largest value counts by its magnitude.
        assert_eq!(DisplayUnit::for_largest("N", -0.004).name(), "mN");
    }

    #[test]
    fn a_value_that_rounds_to_zero_has_no_sign() {
        assert_eq!(fixed(-0.04, 1), "0.0");
        assert_eq!(fixed(-0.0, 3), "0.000");
        assert_eq!(fixed(-0.06, 1), "-0.1");
        assert_eq!(fixed(7.25, 0), "7");
    }

    #[test]
    fn a_set_of_values_reads_in_the_unit_of_its_largest_magnitude() {
        // A force component swinging between -4.835 mN and +1 mN reads in mN.
        let unit = DisplayUnit::for_values("N", [0.001, -0.004_835, 0.0]);
        assert_eq!(unit.name(), "mN");
        assert_eq!(DisplayUnit::for_values("N", []).name(), "N");
    }

    #[test]
    fn nothing_to_measure_keeps_the_base_unit() {
        for largest in [0.0, f64::NAN, f64::INFINITY] {
            assert_eq!(DisplayUnit::for_largest("N", largest).name(), "N");
        }
        assert_eq!(DisplayUnit::base("N m").write(0.0), "0.000 N m");
    }
}
