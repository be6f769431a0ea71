//! Normalised motion profiles s(tau) on [0, 1], with exact s' and s''.

use std::f64::consts::PI;
use std::fmt;
use std::str::FromStr;

/// s, ds/dtau and d^2s/dtau^2 at one tau.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ProfilePoint {
    /// The normalised position s(tau), from 0 at rest to 1 at the end.
    pub s: f64,
    /// ds/dtau; divided by t_f it is a rate per second.
    pub ds: f64,
    /// d^2s/dtau^2; divided by t_f^2 it is a rate per second squared.
    pub dds: f64,
}

/// A rest-to-rest profile with s(0) = 0, s(1) = 1, s'(0) = s'(1) = 0.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Profile {
    /// 10 tau^3 - 15 tau^4 + 6 tau^5; peak |s''| = 10 / sqrt(3).
    Quintic,
    /// Constant +4 then -4 (eq. 6 with its erratum); peak |s''| = 4, the least possible.
    BangBang,
    /// Trapezoidal velocity: accelerate for `accel_fraction` of the time, cruise, decelerate.
    Trapezoidal {
        /// The share F of the duration spent accelerating (and again decelerating), in (0, 0.5].
        accel_fraction: f64,
    },
    /// tau - sin(2 pi tau) / (2 pi); peak |s''| = 2 pi.
    Cycloidal,
    /// Bang-bang with jerk-limited ramps taking `jerk_fraction` of each half; -> bang-bang as it -> 0.
    SCurve {
        /// The share F of each half spent ramping the acceleration up or down, in (0, 1].
        jerk_fraction: f64,
    },
}

/// Why a profile name could not be parsed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ProfileError {
    /// The name is none of the known profiles; holds the whole text.
    #[error(
        "unknown profile '{0}' (expected quintic, bang-bang, trapezoidal[:F], cycloidal or s-curve[:F])"
    )]
    Unknown(String),
    /// A profile's `:F` is not a number, is out of range, or is given to one that takes none.
    #[error("profile '{name}': parameter '{value}' {requirement}")]
    BadParameter {
        /// The profile's name, e.g. `trapezoidal`.
        name: &'static str,
        /// The parameter as it was written.
        value: String,
        /// The rule it breaks, e.g. "must lie in (0, 0.5]".
        requirement: &'static str,
    },
}

impl Profile {
    /// The trapezoid's default: a third of the time each accelerating, cruising and decelerating.
    pub const DEFAULT_ACCEL_FRACTION: f64 = 1.0 / 3.0;
    /// The S-curve's default share of each half spent ramping the acceleration.
    pub const DEFAULT_JERK_FRACTION: f64 = 0.25;

    /// One of each kind, with default parameters: what the comparison views rank.
    pub fn catalogue() -> [Profile; 5] {
        [
            Profile::Quintic,
            Profile::BangBang,
            Profile::Trapezoidal {
                accel_fraction: Self::DEFAULT_ACCEL_FRACTION,
            },
            Profile::Cycloidal,
            Profile::SCurve {
                jerk_fraction: Self::DEFAULT_JERK_FRACTION,
            },
        ]
    }

    /// Checks the parameter of a parametrised profile.
    pub fn validate(&self) -> Result<(), ProfileError> {
        let bad = |name, value: f64, requirement| {
            Err(ProfileError::BadParameter {
                name,
                value: value.to_string(),
                requirement,
            })
        };
        match *self {
            Profile::Trapezoidal { accel_fraction: f }
                if !(f.is_finite() && f > 0.0 && f <= 0.5) =>
            {
                bad("trapezoidal", f, "must lie in (0, 0.5]")
            }
            Profile::SCurve { jerk_fraction: f } if !(f.is_finite() && f > 0.0 && f <= 1.0) => {
                bad("s-curve", f, "must lie in (0, 1]")
            }
            _ => Ok(()),
        }
    }

    /// The largest |s''| over [0, 1], in closed form.
    pub fn peak_acceleration(&self) -> f64 {
        match *self {
            Profile::Quintic => 10.0 / 3f64.sqrt(),
            Profile::BangBang => 4.0,
            Profile::Trapezoidal { accel_fraction: f } => 1.0 / (f * (1.0 - f)),
            Profile::Cycloidal => 2.0 * PI,
            Profile::SCurve { jerk_fraction: f } => 4.0 / (1.0 - 0.5 * f),
        }
    }

    /// The largest |s'| over [0, 1], in closed form.
    pub fn peak_velocity(&self) -> f64 {
        match *self {
            Profile::Quintic => 1.875,
            // The S-curve's acceleration pulse is symmetric in each half, so s(1/2) = v(1/2) / 4.
            Profile::BangBang | Profile::Cycloidal | Profile::SCurve { .. } => 2.0,
            Profile::Trapezoidal { accel_fraction: f } => 1.0 / (1.0 - f),
        }
    }

    /// s, s', s'' at tau, clamped to [0, 1].
    #[inline]
    pub fn eval(&self, tau: f64) -> ProfilePoint {
        let tau = tau.clamp(0.0, 1.0);
        match *self {
            Profile::Quintic => {
                let t2 = tau * tau;
                let t3 = t2 * tau;
                ProfilePoint {
                    s: t3 * (10.0 + tau * (-15.0 + 6.0 * tau)),
                    ds: t2 * (30.0 + tau * (-60.0 + 30.0 * tau)),
                    dds: tau * (60.0 + tau * (-180.0 + 120.0 * tau)),
                }
            }
            Profile::BangBang => {
                // The second branch starts at tau = 1/2 (docs/model.md, "Errata").
                if tau < 0.5 {
                    ProfilePoint {
                        s: 2.0 * tau * tau,
                        ds: 4.0 * tau,
                        dds: 4.0,
                    }
                } else {
                    ProfilePoint {
                        s: -1.0 + 4.0 * tau - 2.0 * tau * tau,
                        ds: 4.0 - 4.0 * tau,
                        dds: -4.0,
                    }
                }
            }
            Profile::Trapezoidal { accel_fraction } => trapezoidal(accel_fraction, tau),
            Profile::Cycloidal => {
                let w = 2.0 * PI;
                ProfilePoint {
                    s: tau - (w * tau).sin() / w,
                    ds: 1.0 - (w * tau).cos(),
                    dds: w * (w * tau).sin(),
                }
            }
            Profile::SCurve { jerk_fraction } => {
                if tau <= 0.5 {
                    s_curve_first_half(jerk_fraction, tau)
                } else {
                    let mirror = s_curve_first_half(jerk_fraction, 1.0 - tau);
                    ProfilePoint {
                        s: 1.0 - mirror.s,
                        ds: mirror.ds,
                        dds: -mirror.dds,
                    }
                }
            }
        }
    }
}

fn trapezoidal(accel_fraction: f64, tau: f64) -> ProfilePoint {
    let ta = accel_fraction;
    let accel = 1.0 / (ta * (1.0 - ta));
    let v_max = accel * ta;
    if tau < ta {
        ProfilePoint {
            s: 0.5 * accel * tau * tau,
            ds: accel * tau,
            dds: accel,
        }
    } else if tau <= 1.0 - ta {
        ProfilePoint {
            s: 0.5 * accel * ta * ta + v_max * (tau - ta),
            ds: v_max,
            dds: 0.0,
        }
    } else {
        let u = 1.0 - tau;
        ProfilePoint {
            s: 1.0 - 0.5 * accel * u * u,
            ds: accel * u,
            dds: -accel,
        }
    }
}

/// The accelerating half: jerk up over [0, j], constant over [j, 1/2 - j], jerk down to 0 at 1/2.
fn s_curve_first_half(jerk_fraction: f64, tau: f64) -> ProfilePoint {
    let j = 0.25 * jerk_fraction;
    // Area under the acceleration (v at 1/2) is A (1/2 - j); s(1/2) = 1/4 of it must be 1/2.
    let a = 2.0 / (0.5 - j);
    if tau < j {
        ProfilePoint {
            s: a * tau * tau * tau / (6.0 * j),
            ds: a * tau * tau / (2.0 * j),
            dds: a * tau / j,
        }
    } else if tau <= 0.5 - j {
        let (v1, s1, d) = (0.5 * a * j, a * j * j / 6.0, tau - j);
        ProfilePoint {
            s: s1 + v1 * d + 0.5 * a * d * d,
            ds: v1 + a * d,
            dds: a,
        }
    } else {
        let u = 0.5 - tau;
        let v_half = a * (0.5 - j);
        ProfilePoint {
            s: 0.5 - v_half * u + a * u * u * u / (6.0 * j),
            ds: v_half - a * u * u / (2.0 * j),
            dds: a * u / j,
        }
    }
}

impl Profile {
    /// The profile's kind as a screen or a slide writes it, without its parameter: `S-curve`.
    pub fn kind_title(&self) -> &'static str {
        match self {
            Profile::Quintic => "quintic",
            Profile::BangBang => "bang-bang",
            Profile::Cycloidal => "cycloidal",
            Profile::Trapezoidal { .. } => "trapezoidal",
            Profile::SCurve { .. } => "S-curve",
        }
    }

    /// The profile as a screen or a slide writes it: its kind, and its parameter where that
    /// is not the default, e.g. `trapezoidal (accel fraction 0.25)`.
    pub fn title(&self) -> String {
        let kind = self.kind_title();
        match *self {
            Profile::Trapezoidal { accel_fraction }
                if accel_fraction != Self::DEFAULT_ACCEL_FRACTION =>
            {
                format!("{kind} (accel fraction {accel_fraction})")
            }
            Profile::SCurve { jerk_fraction } if jerk_fraction != Self::DEFAULT_JERK_FRACTION => {
                format!("{kind} (jerk fraction {jerk_fraction})")
            }
            _ => kind.to_string(),
        }
    }
}

impl fmt::Display for Profile {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Profile::Quintic => f.write_str("quintic"),
            Profile::BangBang => f.write_str("bang-bang"),
            Profile::Cycloidal => f.write_str("cycloidal"),
            Profile::Trapezoidal { accel_fraction } => {
                if accel_fraction == Self::DEFAULT_ACCEL_FRACTION {
                    f.write_str("trapezoidal")
                } else {
                    write!(f, "trapezoidal:{accel_fraction}")
                }
            }
            Profile::SCurve { jerk_fraction } => {
                if jerk_fraction == Self::DEFAULT_JERK_FRACTION {
                    f.write_str("s-curve")
                } else {
                    write!(f, "s-curve:{jerk_fraction}")
                }
            }
        }
    }
}

impl FromStr for Profile {
    type Err = ProfileError;

    /// `quintic`, `bang-bang`, `cycloidal`, `trapezoidal[:ACCEL_FRACTION]`, `s-curve[:JERK_FRACTION]`.
    fn from_str(text: &str) -> Result<Self, Self::Err> {
        let (name, parameter) = match text.split_once(':') {
            Some((name, parameter)) => (name, Some(parameter)),
            None => (text, None),
        };
        let number = |name: &'static str, default: f64| -> Result<f64, ProfileError> {
            match parameter {
                None => Ok(default),
                Some(value) => {
                    value
                        .trim()
                        .parse::<f64>()
                        .map_err(|_| ProfileError::BadParameter {
                            name,
                            value: value.to_string(),
                            requirement: "is not a number",
                        })
                }
            }
        };
        let no_parameter = |name: &'static str, profile: Profile| match parameter {
            None => Ok(profile),
            Some(value) => Err(ProfileError::BadParameter {
                name,
                value: value.to_string(),
                requirement: "is not accepted (this profile takes none)",
            }),
        };
        let profile = match name.trim() {
            "quintic" => no_parameter("quintic", Profile::Quintic)?,
            "bang-bang" => no_parameter("bang-bang", Profile::BangBang)?,
            "cycloidal" => no_parameter("cycloidal", Profile::Cycloidal)?,
            "trapezoidal" => Profile::Trapezoidal {
                accel_fraction: number("trapezoidal", Self::DEFAULT_ACCEL_FRACTION)?,
            },
            "s-curve" => Profile::SCurve {
                jerk_fraction: number("s-curve", Self::DEFAULT_JERK_FRACTION)?,
            },
            _ => return Err(ProfileError::Unknown(text.to_string())),
        };
        profile.validate()?;
        Ok(profile)
    }
}
