//! The app's state as a URL query (`?to=-0.1,0.07,-0.11&duration=1...`) and back.
//!
//! Each key is parsed on its own; a bad value is reported and leaves that part of the state
//! as it was, so a mangled link still opens the app.

use super::settings::{MAX_SPEED, MIN_SPEED, Presented, Settings, Varied, View};
use crate::parse::{parse_number, parse_vector, quote};
use crate::physics::error::shown_number;
use crate::physics::map::Plane;
use crate::physics::param_table::{Access, DURATION, ParamId, ROBOT_FIELDS, RobotField};
use crate::physics::params::check;
use crate::physics::{CaseSpec, RobotParams, Vec3};
use crate::scene::OrbitCamera;
use crate::ui::heatmap::MapQuantity;

/// A number as the link writes it: exactly (Rust's shortest round-trip digits), plainly where
/// that is short ("0.001", "10000") and in a power of ten where the plain form runs long: it
/// wrote 1e-300 as 302 characters, which the link then refused as too long.
fn number(value: f64) -> String {
    /// Longer than any plain number a person types (-0.062499999999999986 is 21).
    const PLAIN_AT_MOST: usize = 24;
    let plain = value.to_string();
    if plain.len() <= PLAIN_AT_MOST {
        plain
    } else {
        format!("{value:e}")
    }
}

fn vector(v: &Vec3) -> String {
    format!("{},{},{}", number(v.x), number(v.y), number(v.z))
}

fn flag(on: bool) -> &'static str {
    if on { "1" } else { "0" }
}

/// The query string, without the leading `?`.
pub fn to_query(settings: &Settings, view: &View) -> String {
    let mut pairs = vec![
        ("from", vector(&settings.from_m)),
        ("to", vector(&settings.to_m)),
        (DURATION.url_key, number(settings.duration_s)),
        ("case1", settings.cases[0].to_string()),
        ("case2", settings.cases[1].to_string()),
    ];
    pairs.extend(ROBOT_FIELDS.iter().map(|field| {
        let value = match field.access {
            Access::Scalar { get, .. } => number(get(&settings.params)),
            Access::Vector { get, .. } => vector(&Vec3::from(get(&settings.params))),
        };
        (field.spec.url_key, value)
    }));
    pairs.extend([
        ("t", format!("{:.4}", view.time_s)),
        ("speed", number(view.speed)),
        ("loop", flag(view.looping).into()),
        ("both", flag(view.show_both).into()),
        ("workspace", flag(view.show_workspace).into()),
        ("present", flag(view.presentation).into()),
        ("az", format!("{:.1}", view.camera.azimuth_deg)),
        ("el", format!("{:.1}", view.camera.elevation_deg)),
        ("dist", format!("{:.3}", view.camera.distance_m)),
    ]);
    // Written only when they differ from the default, so older links read the same.
    if view.show_reachable {
        pairs.push(("reachable", "1".into()));
    }
    if view.tab != super::BottomTab::Charts {
        pairs.push(("tab", view.tab.name().into()));
    }
    if view.presented != Presented::Force {
        pairs.push(("chart", view.presented.name().into()));
    }
    // The map's choices, each only where it is not the default.
    let (map, default_map) = (view.map, super::settings::MapView::default());
    if map.plane != default_map.plane {
        pairs.push(("plane", map.plane.name().into()));
    }
    if map.quantity != default_map.quantity {
        pairs.push(("show", map.quantity.name().into()));
    }
    if map.varied != default_map.varied {
        pairs.push(("vary", map.varied.name().into()));
    }
    if map.planned_payload_kg != default_map.planned_payload_kg {
        pairs.push(("planned_kg", number(map.planned_payload_kg)));
    }
    pairs
        .iter()
        .map(|(key, value)| format!("{key}={}", encode(value)))
        .collect::<Vec<_>>()
        .join("&")
}

/// Percent-encodes what a query value must not contain raw.
fn encode(value: &str) -> String {
    let mut out = String::with_capacity(value.len());
    for byte in value.bytes() {
        match byte {
            b'A'..=b'Z'
            | b'a'..=b'z'
            | b'0'..=b'9'
            | b'-'
            | b'_'
            | b'.'
            | b'~'
            | b','
            | b'/'
            | b':' => out.push(byte as char),
            _ => out.push_str(&format!("%{byte:02X}")),
        }
    }
    out
}

/// Undoes percent-encoding and `+` for space; invalid sequences are kept as typed.
fn decode(value: &str) -> String {
    let bytes = value.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        match bytes[i] {
            b'+' => out.push(b' '),
            b'%' => {
                let hex = bytes
                    .get(i + 1..i + 3)
                    .filter(|h| h.iter().all(u8::is_ascii_hexdigit))
                    .and_then(|h| std::str::from_utf8(h).ok())
                    .and_then(|h| u8::from_str_radix(h, 16).ok());
                match hex {
                    Some(decoded) => {
                        out.push(decoded);
                        i += 2;
                    }
                    None => out.push(b'%'),
                }
            }
            other => out.push(other),
        }
        i += 1;
    }
    String::from_utf8_lossy(&out).into_owned()
}

/// Longer than any valid value; anything past it is refused unread.
const MAX_VALUE_BYTES: usize = 200;

fn boolean(text: &str) -> Result<bool, String> {
    match text {
        "1" | "true" | "yes" | "on" => Ok(true),
        "0" | "false" | "no" | "off" => Ok(false),
        other => Err(format!("{} is not 0 or 1", quote(other))),
    }
}

fn robot_field(url_key: &str) -> Option<&'static RobotField> {
    ROBOT_FIELDS
        .iter()
        .find(|field| field.spec.url_key == url_key)
}

/// Parses one robot parameter and applies it only if it lies in its declared range.
fn apply_robot_field(
    field: &RobotField,
    text: &str,
    params: &mut RobotParams,
) -> Result<(), String> {
    let refuse = |value: f64| {
        check(&field.spec, value)
            .map_err(|_| format!("{} {}", shown_number(value), field.spec.requirement()))
    };
    match field.access {
        Access::Scalar { set, .. } => {
            let value = parse_number(text)?;
            refuse(value)?;
            set(params, value);
        }
        Access::Vector { set, .. } => {
            let value = parse_vector(text)?;
            value.iter().try_for_each(|&c| refuse(c))?;
            set(params, [value.x, value.y, value.z]);
        }
    }
    Ok(())
}

/// The one of `all` whose `name` is `value`, or a refusal that lists the names: "show 'power'
/// is not force, moment or actuator-power".
fn named<T: Copy>(
    key: &str,
    value: &str,
    all: &[T],
    name: impl Fn(T) -> &'static str,
) -> Result<T, String> {
    all.iter()
        .copied()
        .find(|&item| name(item) == value)
        .ok_or_else(|| {
            let names: Vec<&str> = all.iter().map(|&item| name(item)).collect();
            let (last, rest) = names.split_last().map_or(("", &[][..]), |(l, r)| (*l, r));
            let listed = if rest.is_empty() {
                last.to_string()
            } else {
                format!("{} or {last}", rest.join(", "))
            };
            format!("{key} {} is not {listed}", quote(value))
        })
}

/// The payload a plan may be made for: the payload's own range (a plan for a payload the robot
/// could carry).
fn planned_payload_kg(value: &str) -> Result<f64, String> {
    let kg = parse_number(value)?;
    let spec = crate::physics::param_table::spec(ParamId::Payload);
    check(spec, kg).map_err(|_| format!("{} {}", shown_number(kg), spec.requirement()))?;
    Ok(kg)
}

/// Applies a query (with or without `?`) to the state; returns one message per refused key.
/// The physics it leaves may still be unsolvable: the caller solves and falls back.
pub fn apply_query(query: &str, settings: &mut Settings, view: &mut View) -> Vec<String> {
    let mut warnings = Vec::new();
    let query = query.strip_prefix('?').unwrap_or(query);
    for pair in query.split('&').filter(|p| !p.is_empty()) {
        let (key, raw) = pair.split_once('=').unwrap_or((pair, ""));
        let value = decode(raw);
        let result: Result<(), String> = (|| {
            if value.len() > MAX_VALUE_BYTES {
                return Err(format!("a value of {} bytes is too long", value.len()));
            }
            if let Some(field) = robot_field(key) {
                return apply_robot_field(field, &value, &mut settings.params);
            }
            match key {
                "from" => settings.from_m = parse_vector(&value)?,
                "to" => settings.to_m = parse_vector(&value)?,
                "duration" => {
                    let duration = parse_number(&value)?;
                    check(&DURATION, duration)
                        .map_err(|_| format!("{} {}", quote(&value), DURATION.requirement()))?;
                    settings.duration_s = duration;
                }
                "case1" | "case2" => {
                    let case: CaseSpec = value.parse().map_err(|err| format!("{err}"))?;
                    settings.cases[usize::from(key == "case2")] = case;
                }
                "t" => view.time_s = parse_number(&value)?.max(0.0),
                "speed" => view.speed = parse_number(&value)?.clamp(MIN_SPEED, MAX_SPEED),
                "loop" => view.looping = boolean(&value)?,
                "both" => view.show_both = boolean(&value)?,
                "workspace" => view.show_workspace = boolean(&value)?,
                "reachable" => view.show_reachable = boolean(&value)?,
                "tab" => {
                    use super::BottomTab;
                    let tabs = [BottomTab::Charts, BottomTab::Ranking, BottomTab::Map];
                    view.tab = named(key, &value, &tabs, BottomTab::name)?;
                }
                "present" => view.presentation = boolean(&value)?,
                "chart" => view.presented = named(key, &value, &Presented::ALL, Presented::name)?,
                // The *Map* tab's choices.
                "plane" => view.map.plane = named(key, &value, &Plane::ALL, Plane::name)?,
                "show" => {
                    view.map.quantity = named(key, &value, &MapQuantity::ALL, MapQuantity::name)?;
                }
                "vary" => view.map.varied = named(key, &value, &Varied::ALL, Varied::name)?,
                "planned_kg" => view.map.planned_payload_kg = planned_payload_kg(&value)?,
                // Read, never written: a link copied at a stand opens the app, not the tour.
                "kiosk" => view.kiosk = boolean(&value)?,
                "az" | "el" | "dist" => {
                    let number = parse_number(&value)? as f32;
                    let mut camera = view.camera;
                    match key {
                        "az" => camera.azimuth_deg = number,
                        "el" => camera.elevation_deg = number,
                        _ => camera.distance_m = number,
                    }
                    view.camera = OrbitCamera::validated(camera)?;
                }
                // Read by the web entry point before the app starts.
                "backend" => {}
                _ => return Err("unknown key".to_string()),
            }
            Ok(())
        })();
        if let Err(reason) = result {
            warnings.push(format!("URL: {}: {reason}; ignored", quote(key)));
        }
    }
    // A time past the end shows the end (`t=1e300` was written back as 306 characters).
    view.time_s = view.time_s.min(settings.duration_s);
    // Each value was in range alone; this catches what only the whole set can refuse.
    if let Err(err) = settings.params.validate() {
        warnings.push(format!("URL: {err}; using the prototype's parameters"));
        settings.params = Default::default();
    }
    warnings
}

#[cfg(test)]
mod tests;
