//! Tests of the parameter table: its ranges, its keys and its accessors.

use super::*;

#[test]
fn ranges_read_as_intervals_and_test_their_ends() {
    let length = spec(ParamId::LegLength).range;
    assert_eq!(length.to_string(), "(0, 100] m");
    assert!(!length.contains(0.0) && length.contains(100.0) && !length.contains(100.1));
    assert!(!length.contains(f64::NAN) && !length.contains(f64::INFINITY));
    assert_eq!(DURATION.range.to_string(), "[0.001, 10000] s");
    assert_eq!(spec(ParamId::LegMass).range.to_string(), "(0, 1e6] kg");
    assert_eq!(SAMPLES.range.to_string(), "[2, 2e6]");
}

#[test]
fn every_id_finds_its_own_declaration_and_keys_are_unique() {
    for field in &ROBOT_FIELDS {
        assert_eq!(spec(field.spec.id).id, field.spec.id, "{}", field.spec.key);
    }
    let mut url_keys: Vec<&str> = ROBOT_FIELDS.iter().map(|f| f.spec.url_key).collect();
    url_keys.push(DURATION.url_key);
    let count = url_keys.len();
    url_keys.sort_unstable();
    url_keys.dedup();
    assert_eq!(url_keys.len(), count);
}

#[test]
fn accessors_write_what_they_read() {
    let mut params = RobotParams::default();
    for (k, field) in ROBOT_FIELDS.iter().enumerate() {
        let value = 0.25 + k as f64 * 0.01;
        match field.access {
            Access::Scalar { get, set } => {
                set(&mut params, value);
                assert_eq!(get(&params), value, "{}", field.spec.key);
            }
            Access::Vector { get, set } => {
                set(&mut params, [value, -value, 2.0 * value]);
                assert_eq!(get(&params), [value, -value, 2.0 * value]);
            }
        }
    }
}
