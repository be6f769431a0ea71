//! Chart ticks on 1-2-5 steps, written with the decimals their step needs.
//!
//! egui_plot's own grid steps by powers of ten, so a short chart whose values span 0.006 N had
//! only its "0.0" labelled (0.001 was too close for a label, 0.01 past the top), and a 1 s
//! time axis only "0" and "1". Steps of 1, 2 and 5 between the powers give such axes three to
//! five labels.

/// The three grid levels (fine, medium, coarse) of an axis whose labels need `labelled_step`:
/// the coarse lines on the first 1, 2 or 5 × 10^k at least `labelled_step`, and each finer level
/// the next 1-2-5 value that divides the one above it (10, 5, 1; 5, 1, 0.5; 2, 1, 0.5).
/// Each level must divide the next: egui_plot labels every level with room for its labels, and
/// 0.002 steps under 0.005 ones wrote "0.005" between "0.004" and "0.006". Lines closer than
/// egui_plot's least spacing fade out by themselves, so the finest level needs no lower bound.
pub fn steps(labelled_step: f64) -> [f64; 3] {
    let coarse = at_least(labelled_step);
    let medium = divisor(coarse);
    [divisor(medium), medium, coarse]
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

/// The largest 1-2-5 value below `step` that divides it: half of a 1 or a 2, a fifth of a 5.
fn divisor(step: f64) -> f64 {
    let power = 10f64.powi((step.log10() + 1e-9).floor() as i32);
    match (step / power).round() as i64 {
        5 => power,
        _ => 0.5 * step,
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
    // "-0.000" from a value a rounding error below zero would read as a different tick.
    super::wording::signed_number(value, decimals(step))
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
    fn levels_run_one_two_five_and_each_divides_the_next() {
        // A chart 130 px tall over 0..0.007 N, labels 30 px apart: 0.0016 N, so labels every
        // 0.002 N (37 px), lines every 0.001 and 0.0005.
        assert!(close(steps(0.0016), [0.0005, 0.001, 0.002]));
        // A 1 s axis 217 px wide, labels 60 px apart: 0.276 s, so 0.5, 0.1, 0.05.
        assert!(close(steps(0.276), [0.05, 0.1, 0.5]));
        // A 20 s axis 1200 px wide: 1.33 s, so 2, 1, 0.5 (a 5 s level under 2 would write
        // "5" between "4" and "6").
        assert!(close(steps(1.33), [0.5, 1.0, 2.0]));
        assert!(close(steps(6.0), [1.0, 5.0, 10.0]));
        assert!(close(steps(0.004), [0.0005, 0.001, 0.005]));
        // A power of ten computed a hair under itself still counts as itself.
        assert!(close(steps(0.1 * (1.0 - 1e-15)), [0.01, 0.05, 0.1]));
        assert!(close(steps(f64::NAN), [0.1, 0.5, 1.0]));
        // Whatever the input, each level divides the next a whole number of times.
        for k in 0..200 {
            let labelled = 1e-4 * 1.07f64.powi(k);
            let [fine, medium, coarse] = steps(labelled);
            for (small, big) in [(fine, medium), (medium, coarse)] {
                let ratio = big / small;
                assert!(
                    (ratio - ratio.round()).abs() < 1e-9 && ratio > 1.5,
                    "{labelled}"
                );
            }
            assert!(coarse >= labelled * (1.0 - 1e-12) && coarse < 2.5 * labelled + 1e-15);
        }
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
