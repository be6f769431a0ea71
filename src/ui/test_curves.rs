//! Force curves for the chart tests: |F| as a function of time, sampled as the physics would.

use crate::physics::{Sample, Vec3};

/// 101 samples over one second whose force is `force_n(t)` along x, so |F| is its magnitude.
pub(super) fn force_curve(force_n: impl Fn(f64) -> f64) -> Vec<Sample> {
    (0..=100)
        .map(|k| {
            let t_s = f64::from(k) / 100.0;
            Sample {
                t_s,
                force_n: Vec3::new(force_n(t_s), 0.0, 0.0),
                ..Sample::default()
            }
        })
        .collect()
}
