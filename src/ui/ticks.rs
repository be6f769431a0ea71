//! Chart ticks on 1-2-5 steps, written with the decimals their step needs.
//!
//! egui_plot's own grid steps by powers of ten, so a short chart whose values span 0.006 N had
//! only its "0.0" labelled (0.001 was too close for a label, 0.01 past the top), and a 1 s
//! time axis only "0" and "1". Steps of 1, 2 and 5 between the powers give such axes three to
//! five labels.

/// The three grid levels (fine, medium, coarse) of an axis whose lines may be `least_step`
/// apart and whose labels need `labelled_step`: the fine lines on the first 1, 2 or 5 × 10^k at
/// least `least_step`, the labelled ones on the first at least `labelled_step`, and the medium
/// ones on the value before that.
pub fn steps(least_step: f64, labelled_step: f64) -> [f64; 3] {
    let fine = at_least(least_step);
    let coarse = at_least(labelled_step).max(fine);
    [fine, before(coarse).max(fine), coarse]
}

/// The 1-2-5 values, one decade.
const MANTISSAS: [f64; 3] = [1.0, 2.0, 5.0];

/// The least of 1, 2, 5 × 10^k not below `value` (1 for a value that is not a positive number).
fn at_least(value: f64) -> f64 {
    if !(value.is_finite() && value > 0.0) {
        return 1.0;
    }
    let power = 10f64.powi(value.log10().floor() as i32);
    // A hair of slack: the power of a power of ten may round a hair under it.
    MANTISSAS
        .iter()
        .map(|m| m * power)
        .find(|step| *step >= value * (1.0 - 1e-12))
        .unwrap_or(10.0 * power)
}

/// The 1-2-5 value just below `step` (itself one): 5 before 10, 2 before 5, 1 before 2.
fn before(step: f64) -> f64 {
    let power = 10f64.powi((step.log10() + 1e-9).floor() as i32);
    match (step / power).round() as i64 {
        5 => 2.0 * power,
        2 => power,
        _ => 0.5 * power,
    }
}

/// How many decimals a tick on a grid of `step` needs: 0.5 needs one, 0.002 three, 2 none
/// (egui_plot rounds -log10(step), which writes 0.5 as "0" and 0.005 as "0.01").
pub fn decimals(step: f64) -> usize {
    if !(step.is_finite() && step > 0.0) {
        return 0;
    }
    // A hair of slack: log10(0.01) may come out a hair above -2.
    (-step.log10() - 1e-9).ceil().max(0.0) as usize
}

/// A tick's label: its value with the decimals of its step, and a true minus.
pub fn label(value: f64, step: f64) -> String {
    let decimals = decimals(step);
    let text = format!("{value:.decimals$}");
    // "-0.000" from a value a rounding error below zero reads as a different tick.
    match text.strip_prefix('-') {
        Some(rest) if rest.chars().all(|c| c == '0' || c == '.') => rest.to_string(),
        Some(rest) => format!("\u{2212}{rest}"),
        None => text,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: [f64; 3], b: [f64; 3]) -> bool {
        a.iter()
            .zip(b)
            .all(|(x, y)| (x - y).abs() <= 1e-12 * y.abs())
    }

    #[test]
    fn steps_run_one_two_five_from_the_least_to_the_labelled() {
        // A chart 130 px tall over 0..0.007 N: lines 8 px apart are 0.00043 N, labels need
        // 30 px, 0.0016 N; so lines every 0.0005, 0.001 and labels every 0.002 N (37 px).
        assert!(close(steps(0.00043, 0.0016), [0.0005, 0.001, 0.002]));
        // A 1 s axis 290 px wide, labels 80 px apart: 0.0276 and 0.276 s.
        assert!(close(steps(0.0276, 0.276), [0.05, 0.2, 0.5]));
        assert!(close(steps(1.0, 1.0), [1.0, 1.0, 1.0]));
        assert!(close(steps(1.5, 6.0), [2.0, 5.0, 10.0]));
        assert!(close(steps(3.0, 30.0), [5.0, 20.0, 50.0]));
        // A power of ten computed a hair under itself still starts there.
        assert!(close(steps(0.1 * (1.0 - 1e-15), 0.1), [0.1, 0.1, 0.1]));
        assert!(close(steps(0.0, f64::NAN), [1.0, 1.0, 1.0]));
    }

    #[test]
    fn a_tick_has_the_decimals_its_step_needs() {
        assert_eq!(decimals(0.5), 1);
        assert_eq!(decimals(0.2), 1);
        assert_eq!(decimals(0.1), 1);
        assert_eq!(decimals(0.01), 2);
        assert_eq!(decimals(0.005), 3);
        assert_eq!(decimals(0.002), 3);
        assert_eq!(decimals(1.0), 0);
        assert_eq!(decimals(5.0), 0);
        assert_eq!(label(0.5, 0.5), "0.5");
        assert_eq!(label(0.004, 0.002), "0.004");
        assert_eq!(label(-10.0, 5.0), "\u{2212}10");
        assert_eq!(label(-1e-17, 0.2), "0.0");
        assert_eq!(label(20.0, 10.0), "20");
    }
}
