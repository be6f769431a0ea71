//! Every profile: boundary conditions, derivative consistency and its peak coefficients.

mod common;

use common::assert_close;
use orthoglide::physics::Profile;

fn all_profiles() -> Vec<Profile> {
    let mut profiles = Profile::catalogue().to_vec();
    profiles.extend([
        Profile::Trapezoidal {
            accel_fraction: 0.1,
        },
        Profile::Trapezoidal {
            accel_fraction: 0.5,
        },
        Profile::SCurve { jerk_fraction: 1.0 },
        Profile::SCurve {
            jerk_fraction: 0.01,
        },
    ]);
    profiles
}

#[test]
fn rest_to_rest_boundary_conditions() {
    for profile in all_profiles() {
        let start = profile.eval(0.0);
        let end = profile.eval(1.0);
        assert_close(start.s, 0.0, 1e-15, &format!("{profile} s(0)"));
        assert_close(end.s, 1.0, 1e-14, &format!("{profile} s(1)"));
        assert_close(start.ds, 0.0, 1e-14, &format!("{profile} s'(0)"));
        assert_close(end.ds, 0.0, 1e-14, &format!("{profile} s'(1)"));
    }
}

#[test]
fn derivatives_agree_with_finite_differences_and_are_continuous() {
    let h = 1e-6;
    for profile in all_profiles() {
        for k in 1..1000 {
            let tau = k as f64 / 1000.0 + 1.234e-4;
            let (before, here, after) = (
                profile.eval(tau - h),
                profile.eval(tau),
                profile.eval(tau + h),
            );
            assert_close(
                here.ds,
                (after.s - before.s) / (2.0 * h),
                1e-6,
                &format!("{profile} s' at {tau}"),
            );
            // s'' jumps at switching points (bang-bang, trapezoidal): compare one-sided there.
            let dds = (after.ds - before.ds) / (2.0 * h);
            if (before.dds - after.dds).abs() < 1e-3 {
                assert_close(here.dds, dds, 1e-4, &format!("{profile} s'' at {tau}"));
            }
        }
    }
}

#[test]
fn paper_peak_coefficients() {
    // Section 2.1: quintic 10/sqrt(3), bang-bang 4, a reduction of about 31 %.
    assert_close(
        Profile::Quintic.peak_acceleration(),
        10.0 / 3f64.sqrt(),
        1e-15,
        "quintic",
    );
    assert_close(Profile::BangBang.peak_acceleration(), 4.0, 0.0, "bang-bang");
    let reduction = 1.0 - 4.0 / Profile::Quintic.peak_acceleration();
    assert_close(reduction, 0.3072, 1e-4, "31 %");
}

#[test]
fn stated_peaks_match_the_sampled_maxima() {
    for profile in all_profiles() {
        let (mut peak_accel, mut peak_speed) = (0.0f64, 0.0f64);
        for k in 0..=200_000 {
            let point = profile.eval(k as f64 / 200_000.0);
            peak_accel = peak_accel.max(point.dds.abs());
            peak_speed = peak_speed.max(point.ds.abs());
        }
        assert_close(
            peak_accel,
            profile.peak_acceleration(),
            1e-6 * peak_accel,
            &format!("{profile} |s''|"),
        );
        assert_close(
            peak_speed,
            profile.peak_velocity(),
            1e-6,
            &format!("{profile} |s'|"),
        );
    }
}

#[test]
fn closed_form_peaks_of_the_other_profiles() {
    // Cycloidal: s'' = 2 pi sin(2 pi tau). Trapezoidal with a = 1/3: 1/(a(1-a)) = 4.5.
    assert_close(
        Profile::Cycloidal.peak_acceleration(),
        2.0 * std::f64::consts::PI,
        1e-15,
        "cycloidal",
    );
    let trapezoid = Profile::Trapezoidal {
        accel_fraction: 1.0 / 3.0,
    };
    assert_close(trapezoid.peak_acceleration(), 4.5, 1e-12, "trapezoidal");
    // Full jerk makes each half's acceleration a triangle: its area A/4 must reach v(1/2) = 2.
    assert_close(
        Profile::SCurve { jerk_fraction: 1.0 }.peak_acceleration(),
        8.0,
        1e-12,
        "s-curve, full jerk",
    );
}

#[test]
fn s_curve_tends_to_bang_bang() {
    let mut previous_gap = f64::INFINITY;
    for jerk in [0.5, 0.1, 0.01, 0.001] {
        let s_curve = Profile::SCurve {
            jerk_fraction: jerk,
        };
        let gap = (0..=1000)
            .map(|k| k as f64 / 1000.0)
            .map(|tau| (s_curve.eval(tau).s - Profile::BangBang.eval(tau).s).abs())
            .fold(0.0, f64::max);
        assert!(gap < previous_gap, "jerk {jerk}: gap {gap}");
        // The ramps shift the motion by O(jerk fraction).
        assert!(gap < 0.1 * jerk, "jerk {jerk}: gap {gap}");
        previous_gap = gap;
        assert!(s_curve.peak_acceleration() > 4.0);
    }
    assert_close(
        Profile::SCurve {
            jerk_fraction: 1e-9,
        }
        .peak_acceleration(),
        4.0,
        1e-8,
        "limit",
    );
}

#[test]
fn bang_bang_switches_at_half_time() {
    // docs/model.md, "Errata": the second branch holds for t_f/2 <= t <= t_f.
    assert_eq!(Profile::BangBang.eval(0.5).dds, -4.0);
    assert_close(Profile::BangBang.eval(0.5).s, 0.5, 1e-15, "s(1/2)");
}

#[test]
fn names_round_trip_and_garbage_is_refused() {
    for profile in all_profiles() {
        let parsed: Profile = profile.to_string().parse().unwrap();
        assert_eq!(parsed, profile);
    }
    for bad in [
        "",
        "quintic:2",
        "trapezoidal:0.7",
        "trapezoidal:x",
        "s-curve:0",
        "s-curve:nan",
        "linear",
    ] {
        assert!(bad.parse::<Profile>().is_err(), "{bad}");
    }
}

#[test]
fn the_power_that_accelerates_a_point_mass_peaks_a_fifth_higher_under_bang_bang() {
    // The Explain panel's figures: max |s' s''| over the normalised motion, 8 for bang-bang
    // (speed 2 and acceleration 4 just before mid-motion) and 6.694 for the quintic, whose
    // s' s'' = 1800 tau^3 (1 - tau)^3 (1 - 2 tau) was maximised by hand outside this code.
    let peak_power = |profile: Profile| {
        (0..=400_000)
            .map(|k| {
                let point = profile.eval(k as f64 / 400_000.0);
                (point.ds * point.dds).abs()
            })
            .fold(0.0, f64::max)
    };
    assert_close(peak_power(Profile::BangBang), 8.0, 1e-4, "bang-bang");
    assert_close(peak_power(Profile::Quintic), 6.694, 1e-3, "quintic");
    let ratio = peak_power(Profile::BangBang) / peak_power(Profile::Quintic);
    assert!((1.15..1.25).contains(&ratio), "about a fifth: {ratio}");
}
