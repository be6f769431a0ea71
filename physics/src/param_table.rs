//! One declaration per parameter: its keys, label, tooltip, unit, range and accessor.
//!
//! Validation, the URL, the app's panel and every range in a message are driven from here, so a
//! range is written once and worded the same everywhere.

use std::fmt;

use super::params::RobotParams;

/// An interval of allowed values with its unit; each end open or closed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Range {
    /// The lower bound, in `unit`.
    pub low: f64,
    /// The upper bound, in `unit`.
    pub high: f64,
    /// Whether the lower bound itself is allowed.
    pub low_inclusive: bool,
    /// Whether the upper bound itself is allowed.
    pub high_inclusive: bool,
    /// The unit of both bounds, as messages print it; empty for a pure number.
    pub unit: &'static str,
}

impl Range {
    const fn closed(low: f64, high: f64, unit: &'static str) -> Self {
        Self {
            low,
            high,
            low_inclusive: true,
            high_inclusive: true,
            unit,
        }
    }

    /// (low, high]: for quantities that must be strictly positive.
    const fn positive(high: f64, unit: &'static str) -> Self {
        Self {
            low: 0.0,
            high,
            low_inclusive: false,
            high_inclusive: true,
            unit,
        }
    }

    /// True for a finite value inside the interval.
    pub fn contains(&self, value: f64) -> bool {
        let above = if self.low_inclusive {
            value >= self.low
        } else {
            value > self.low
        };
        let below = if self.high_inclusive {
            value <= self.high
        } else {
            value < self.high
        };
        value.is_finite() && above && below
    }
}

/// Short for the bounds of a range: `1e6` rather than `1000000`.
fn compact(value: f64) -> String {
    if value != 0.0 && !(1e-3..1e5).contains(&value.abs()) {
        format!("{value:e}")
    } else {
        value.to_string()
    }
}

impl fmt::Display for Range {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{}{}, {}{}",
            if self.low_inclusive { '[' } else { '(' },
            compact(self.low),
            compact(self.high),
            if self.high_inclusive { ']' } else { ')' },
        )?;
        if !self.unit.is_empty() {
            write!(f, " {}", self.unit)?;
        }
        Ok(())
    }
}

/// Which parameter: what the physics reports, and what each front end words in its own terms.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ParamId {
    /// The leg length L, in metres.
    LegLength,
    /// The offset l of joint A_i from B_i, in metres.
    SliderOffset,
    /// The mass m1 of one leg, in kilograms.
    LegMass,
    /// The mass m2 of one slider, in kilograms.
    SliderMass,
    /// The mass of the platform alone, in kilograms.
    PlatformMass,
    /// The payload carried at P, in kilograms.
    Payload,
    /// lambda: where the leg's mass centre sits between B_i and P.
    LegFraction,
    /// mu: where the slider's mass centre sits between B_i and A_i.
    SliderFraction,
    /// Any component of the gravity vector g, in m/s^2.
    Gravity,
    /// The leg's transverse moment of inertia I, in kg m^2.
    LegInertia,
    /// Any configuration sign s_i of the inverse kinematics, +1 or -1.
    ConfigurationSign,
    /// The motion's duration t_f, in seconds.
    Duration,
    /// The number of samples of a motion, both ends included.
    Samples,
}

/// What is known of a parameter apart from where it is stored.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ParamSpec {
    /// Which parameter this declares.
    pub id: ParamId,
    /// The TOML key (`section.key`) for the robot; the command-line flag's name for the motion.
    pub key: &'static str,
    /// The key in the app's shareable URL; empty where the URL does not carry it.
    pub url_key: &'static str,
    /// The label in the app, with its symbol.
    pub label: &'static str,
    /// The app's hover text: what the parameter means physically.
    pub tooltip: &'static str,
    /// The values accepted (configuration signs must instead be exactly +1 or -1).
    pub range: Range,
}

impl ParamSpec {
    /// The rule a value must satisfy, as every message words it.
    pub fn requirement(&self) -> String {
        match self.id {
            ParamId::ConfigurationSign => "must be +1 or -1".to_string(),
            _ => format!("must lie in {}", self.range),
        }
    }

    /// Whether a value meets the requirement; NaN and infinities never do.
    pub fn accepts(&self, value: f64) -> bool {
        match self.id {
            ParamId::ConfigurationSign => value == 1.0 || value == -1.0,
            _ => self.range.contains(value),
        }
    }
}

/// How a robot parameter is read and written.
#[derive(Debug, Clone, Copy)]
pub enum Access {
    /// A single number.
    Scalar {
        /// Reads the value from a parameter set.
        get: fn(&RobotParams) -> f64,
        /// Writes the value into a parameter set.
        set: fn(&mut RobotParams, f64),
    },
    /// Three components checked against the same range (gravity).
    Vector {
        /// Reads the three components from a parameter set.
        get: fn(&RobotParams) -> [f64; 3],
        /// Writes the three components into a parameter set.
        set: fn(&mut RobotParams, [f64; 3]),
    },
}

/// A robot parameter the user can set in the app, the URL and the TOML file.
#[derive(Debug, Clone, Copy)]
pub struct RobotField {
    /// Its keys, label, tooltip and range.
    pub spec: ParamSpec,
    /// How to read and write it in a `RobotParams`.
    pub access: Access,
}

/// Bounds that keep every square and product of the model finite.
const MAX_LENGTH_M: f64 = 100.0;
const MAX_MASS_KG: f64 = 1e6;
/// Ten times the Earth's: beyond it a "gravity" is a typo, not a test bench.
const MAX_GRAVITY_MPS2: f64 = 100.0;

/// The robot's settable parameters, in the order the app lists them.
pub static ROBOT_FIELDS: [RobotField; 9] = [
    RobotField {
        spec: ParamSpec {
            id: ParamId::LegLength,
            key: "geometry.leg_length_m",
            url_key: "leg_length",
            label: "leg length L",
            tooltip: "Length L of each parallelogram leg, from B to the platform point C",
            range: Range::positive(MAX_LENGTH_M, "m"),
        },
        access: Access::Scalar {
            get: |p| p.geometry.leg_length_m,
            set: |p, v| p.geometry.leg_length_m = v,
        },
    },
    RobotField {
        spec: ParamSpec {
            id: ParamId::SliderOffset,
            key: "geometry.slider_offset_m",
            url_key: "slider_offset",
            label: "slider offset l",
            tooltip: "Offset l of the slider's joint A from B: l along the slider's axis and l along one other",
            range: Range::closed(0.0, MAX_LENGTH_M, "m"),
        },
        access: Access::Scalar {
            get: |p| p.geometry.slider_offset_m,
            set: |p, v| p.geometry.slider_offset_m = v,
        },
    },
    RobotField {
        spec: ParamSpec {
            id: ParamId::LegMass,
            key: "masses.leg_kg",
            url_key: "leg_kg",
            label: "leg mass m1",
            tooltip: "Mass of one parallelogram leg",
            range: Range::positive(MAX_MASS_KG, "kg"),
        },
        access: Access::Scalar {
            get: |p| p.masses.leg_kg,
            set: |p, v| p.masses.leg_kg = v,
        },
    },
    RobotField {
        spec: ParamSpec {
            id: ParamId::SliderMass,
            key: "masses.slider_kg",
            url_key: "slider_kg",
            label: "slider mass m2",
            tooltip: "Mass of one slider (the actuated input link)",
            range: Range::positive(MAX_MASS_KG, "kg"),
        },
        access: Access::Scalar {
            get: |p| p.masses.slider_kg,
            set: |p, v| p.masses.slider_kg = v,
        },
    },
    RobotField {
        spec: ParamSpec {
            id: ParamId::PlatformMass,
            key: "masses.platform_kg",
            url_key: "platform_kg",
            label: "platform mass m3",
            tooltip: "Mass of the platform alone, without payload",
            range: Range::positive(MAX_MASS_KG, "kg"),
        },
        access: Access::Scalar {
            get: |p| p.masses.platform_kg,
            set: |p, v| p.masses.platform_kg = v,
        },
    },
    RobotField {
        spec: ParamSpec {
            id: ParamId::Payload,
            key: "masses.payload_kg",
            url_key: "payload_kg",
            label: "payload",
            tooltip: "Mass carried at the tool point, added to the platform",
            range: Range::closed(0.0, MAX_MASS_KG, "kg"),
        },
        access: Access::Scalar {
            get: |p| p.masses.payload_kg,
            set: |p, v| p.masses.payload_kg = v,
        },
    },
    RobotField {
        spec: ParamSpec {
            id: ParamId::LegFraction,
            key: "mass_centres.leg_fraction",
            url_key: "leg_fraction",
            label: "leg fraction lambda",
            tooltip: "Leg mass centre at B + lambda (C - B); 0.5 in the paper",
            range: Range::closed(0.0, 1.0, ""),
        },
        access: Access::Scalar {
            get: |p| p.mass_centres.leg_fraction,
            set: |p, v| p.mass_centres.leg_fraction = v,
        },
    },
    RobotField {
        spec: ParamSpec {
            id: ParamId::SliderFraction,
            key: "mass_centres.slider_fraction",
            url_key: "slider_fraction",
            label: "slider fraction mu",
            tooltip: "Slider mass centre at B + mu (A - B); 0.5 in the paper",
            range: Range::closed(0.0, 1.0, ""),
        },
        access: Access::Scalar {
            get: |p| p.mass_centres.slider_fraction,
            set: |p, v| p.mass_centres.slider_fraction = v,
        },
    },
    RobotField {
        spec: ParamSpec {
            id: ParamId::Gravity,
            key: "environment.gravity_mps2",
            url_key: "gravity",
            label: "gravity g",
            tooltip: "Gravity in the robot frame (z up: 0, 0, -9.81); it loads the actuators, \
                      not the shaking force, which is inertial",
            range: Range::closed(-MAX_GRAVITY_MPS2, MAX_GRAVITY_MPS2, "m/s^2"),
        },
        access: Access::Vector {
            get: |p| p.environment.gravity_mps2,
            set: |p, v| p.environment.gravity_mps2 = v,
        },
    },
];

/// The leg's transverse moment of inertia (TOML only; the default is a slender rod).
pub const LEG_INERTIA: ParamSpec = ParamSpec {
    id: ParamId::LegInertia,
    key: "inertia.leg_transverse_kgm2",
    url_key: "",
    label: "leg inertia",
    tooltip: "Moment of inertia of one leg about its mass centre, across the rod",
    range: Range::closed(0.0, 1e9, "kg m^2"),
};

/// Each of s_x, s_y, s_z of eq. (1)-(3) (TOML only).
pub const CONFIGURATION_SIGN: ParamSpec = ParamSpec {
    id: ParamId::ConfigurationSign,
    key: "geometry.configuration_signs",
    url_key: "",
    label: "configuration sign",
    tooltip: "The sign of each leg's square root in the inverse kinematics",
    range: Range::closed(-1.0, 1.0, ""),
};

/// Below a millisecond the accelerations of a robot this size stop being physical numbers.
pub const DURATION: ParamSpec = ParamSpec {
    id: ParamId::Duration,
    key: "duration",
    url_key: "duration",
    label: "duration",
    tooltip: "Duration of the motion",
    range: Range::closed(1e-3, 1e4, "s"),
};

/// Two cases of the largest count take about 1.3 GB; more is a typo, not a study.
pub const SAMPLES: ParamSpec = ParamSpec {
    id: ParamId::Samples,
    key: "samples",
    url_key: "",
    label: "samples",
    tooltip: "Number of samples, both ends included",
    range: Range::closed(2.0, 2e6, ""),
};

/// The declaration of any parameter.
pub fn spec(id: ParamId) -> &'static ParamSpec {
    let robot = |index: usize| &ROBOT_FIELDS[index].spec;
    // Exhaustive, so a new parameter cannot be worded as another; the test checks the indices.
    match id {
        ParamId::LegLength => robot(0),
        ParamId::SliderOffset => robot(1),
        ParamId::LegMass => robot(2),
        ParamId::SliderMass => robot(3),
        ParamId::PlatformMass => robot(4),
        ParamId::Payload => robot(5),
        ParamId::LegFraction => robot(6),
        ParamId::SliderFraction => robot(7),
        ParamId::Gravity => robot(8),
        ParamId::LegInertia => &LEG_INERTIA,
        ParamId::ConfigurationSign => &CONFIGURATION_SIGN,
        ParamId::Duration => &DURATION,
        ParamId::Samples => &SAMPLES,
    }
}

#[cfg(test)]
mod tests;
