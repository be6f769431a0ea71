//! The query round trip, refusals one by one, and numbers written as a person reads them.

use super::*;
use crate::app::settings::MapView;

#[test]
fn state_round_trips_through_the_query() {
    let mut settings = Settings {
        to_m: Vec3::new(0.05, -0.02, 0.03),
        duration_s: 0.8,
        ..Settings::default()
    };
    settings.cases[1] = "com-line/s-curve:0.4".parse().unwrap();
    settings.params.masses.payload_kg = 0.25;
    settings.params.environment.gravity_mps2 = [0.0, -9.81, 0.0];
    let mut view = View {
        speed: 0.5,
        presentation: true,
        presented: Presented::Moment,
        ..View::default()
    };
    view.camera.azimuth_deg = 120.0;
    view.map = MapView {
        plane: crate::physics::map::Plane::Zx,
        quantity: MapQuantity::ActuatorPower,
        varied: Varied::Duration,
        planned_payload_kg: 0.75,
    };
    let query = to_query(&settings, &view);
    assert!(
        query.ends_with("&plane=zx&show=actuator-power&vary=duration&planned_kg=0.75"),
        "{query}"
    );
    let (mut back, mut back_view) = (Settings::default(), View::default());
    assert!(apply_query(&query, &mut back, &mut back_view).is_empty());
    assert_eq!(back, settings);
    assert_eq!(back_view.speed, 0.5);
    assert!(back_view.presentation);
    assert_eq!(back_view.presented, Presented::Moment);
    assert_eq!(back_view.camera.azimuth_deg, 120.0);
    assert_eq!(back_view.map, view.map);
    // The defaults are not written: older links, and short ones, read the same.
    assert!(!to_query(&settings, &View::default()).contains("show="));
}

#[test]
fn the_maps_choices_are_refused_in_words_naming_each() {
    let (mut settings, mut view) = (Settings::default(), View::default());
    let warnings = apply_query(
        "plane=xz&show=power&vary=speed&planned_kg=-1",
        &mut settings,
        &mut view,
    );
    assert_eq!(warnings.len(), 4, "{warnings:#?}");
    for (warning, key) in warnings.iter().zip(["plane", "show", "vary", "planned_kg"]) {
        assert!(warning.starts_with(&format!("URL: '{key}'")), "{warning}");
    }
    assert!(warnings[3].contains("-1"), "{}", warnings[3]);
    assert!(
        warnings[0].ends_with("plane 'xz' is not xy, yz or zx; ignored"),
        "{}",
        warnings[0]
    );
    assert_eq!(view.map, MapView::default());
    // Numbers that are not a payload, each refused on its own line naming the key.
    for bad in ["NaN", "inf", "1e400", "1e7", "abc"] {
        let warnings = apply_query(&format!("planned_kg={bad}"), &mut settings, &mut view);
        assert_eq!(warnings.len(), 1, "{bad}: {warnings:?}");
        assert!(
            warnings[0].starts_with("URL: 'planned_kg'"),
            "{}",
            warnings[0]
        );
    }
    assert_eq!(view.map.planned_payload_kg, 0.0);
}

#[test]
fn garbage_keys_are_refused_one_by_one() {
    let (mut settings, mut view) = (Settings::default(), View::default());
    let huge = "9".repeat(50_000);
    let query = format!(
        "?to=abc&duration=NaN&from=1e400,0,0&case1={huge}&leg_kg=-1&present=maybe&zzz=1&to2"
    );
    let warnings = apply_query(&query, &mut settings, &mut view);
    assert_eq!(warnings.len(), 8, "{warnings:#?}");
    assert!(warnings.iter().all(|w| w.len() < 200));
    assert_eq!(settings, Settings::default());
    assert!(!view.presentation);
}

#[test]
fn a_time_past_the_end_reads_as_the_end() {
    let (mut settings, mut view) = (Settings::default(), View::default());
    assert!(apply_query("duration=2&t=1e300", &mut settings, &mut view).is_empty());
    assert_eq!(view.time_s, 2.0);
}

#[test]
fn numbers_are_written_exactly_and_plainly_where_short() {
    assert_eq!(number(0.001), "0.001");
    assert_eq!(number(10000.0), "10000");
    assert_eq!(number(-0.062499999999999986), "-0.062499999999999986");
    assert_eq!(number(1e-300), "1e-300");
    assert_eq!(number(1.5e300), "1.5e300");
}

proptest::proptest! {
    #[test]
    fn every_finite_number_reads_back_to_the_bit(value in proptest::num::f64::NORMAL
        | proptest::num::f64::SUBNORMAL | proptest::num::f64::ZERO) {
        let written = number(value);
        let back: f64 = written.parse().expect("a number");
        proptest::prop_assert_eq!(back.to_bits(), value.to_bits(), "{}", written);
        proptest::prop_assert!(written.len() <= 24, "{}", written);
    }
}

#[test]
fn percent_encoding_decodes() {
    assert_eq!(decode("com-line%2Fs-curve%3A0.5"), "com-line/s-curve:0.5");
    assert_eq!(decode("100%"), "100%");
    assert_eq!(decode("%zz"), "%zz");
    assert_eq!(encode("a b&c"), "a%20b%26c");
}
