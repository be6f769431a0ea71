//! Robot parameters: geometry, masses, mass-centre fractions and leg inertia, with TOML loading.

use serde::{Deserialize, Serialize};

use super::error::ParamError;
use super::param_table::{Access, CONFIGURATION_SIGN, LEG_INERTIA, ParamSpec, ROBOT_FIELDS};

/// Leg length, slider offset and the configuration signs of eq. (1)-(3).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Geometry {
    /// L = |B_i C_i|.
    pub leg_length_m: f64,
    /// l: the offset of A_i from B_i, l along axis i and l along one other axis
    /// (`A_x = (rho_x + l, 0, l)`, and y, z in turn).
    pub slider_offset_m: f64,
    /// s_x, s_y, s_z, each +1 or -1.
    pub configuration_signs: [f64; 3],
}

impl Default for Geometry {
    fn default() -> Self {
        Self {
            leg_length_m: 0.31,
            slider_offset_m: 0.1,
            configuration_signs: [1.0; 3],
        }
    }
}

/// Link masses; the platform carries the payload.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Masses {
    /// m1: one parallelogram leg.
    pub leg_kg: f64,
    /// m2: one slider (input link).
    pub slider_kg: f64,
    /// The platform alone.
    pub platform_kg: f64,
    /// Carried at P, added to the platform: m3 = platform + payload.
    pub payload_kg: f64,
}

impl Default for Masses {
    fn default() -> Self {
        Self {
            leg_kg: 0.396,
            slider_kg: 0.248,
            platform_kg: 0.905,
            payload_kg: 0.0,
        }
    }
}

/// Where the mass centres sit, as fractions along the links (docs/model.md, "Mass model").
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct MassCentres {
    /// lambda: leg mass centre at B_i + lambda (C_i - B_i).
    pub leg_fraction: f64,
    /// mu: slider mass centre at B_i + mu (A_i - B_i).
    pub slider_fraction: f64,
}

impl Default for MassCentres {
    fn default() -> Self {
        Self {
            leg_fraction: 0.5,
            slider_fraction: 0.5,
        }
    }
}

/// The leg's moment of inertia about its mass centre, for axes across the rod.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Inertia {
    /// None: a slender rod, m1 L^2 / 12.
    pub leg_transverse_kgm2: Option<f64>,
}

/// What acts on the robot from outside: gravity, in the robot frame.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Environment {
    /// z is up in the robot frame (the scene's convention), so the default points down it.
    pub gravity_mps2: [f64; 3],
}

impl Default for Environment {
    fn default() -> Self {
        Self {
            gravity_mps2: [0.0, 0.0, -9.81],
        }
    }
}

/// Everything that defines one Orthoglide. Defaults are the LS2N prototype of the paper.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RobotParams {
    /// Leg length, slider offset and configuration signs.
    pub geometry: Geometry,
    /// The link masses m1 and m2, and the platform with its payload.
    pub masses: Masses,
    /// The fractions lambda and mu that place the leg and slider mass centres.
    pub mass_centres: MassCentres,
    /// The legs' transverse moment of inertia, when it is not the slender rod's.
    pub inertia: Inertia,
    /// Gravity, which loads the actuators but not the shaking force.
    pub environment: Environment,
}

/// Why a parameter file could not be used.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ConfigError {
    /// The text is not valid TOML or names an unknown key; holds the parser's message on one line.
    #[error("malformed TOML: {0}")]
    Syntax(String),
    /// The file parses but one of its values is out of range.
    #[error(transparent)]
    Invalid(#[from] ParamError),
}

/// Checks one value against its declaration.
pub fn check(spec: &ParamSpec, value: f64) -> Result<(), ParamError> {
    if spec.accepts(value) {
        Ok(())
    } else {
        Err(ParamError { id: spec.id, value })
    }
}

impl RobotParams {
    /// Parses and validates a TOML parameter file's text (not in the web build, which has no
    /// files to read and is size-bound).
    #[cfg(not(target_arch = "wasm32"))]
    pub fn from_toml_str(text: &str) -> Result<Self, ConfigError> {
        let params: RobotParams = toml::from_str(text).map_err(|err| {
            // toml's messages span several lines; the CLI promises one.
            let message = err.to_string();
            ConfigError::Syntax(message.split_whitespace().collect::<Vec<_>>().join(" "))
        })?;
        params.validate()?;
        Ok(params)
    }

    /// Checks every parameter against its declared range (param_table.rs).
    pub fn validate(&self) -> Result<(), ParamError> {
        for field in &ROBOT_FIELDS {
            match field.access {
                Access::Scalar { get, .. } => check(&field.spec, get(self))?,
                Access::Vector { get, .. } => {
                    for component in get(self) {
                        check(&field.spec, component)?;
                    }
                }
            }
        }
        for sign in self.geometry.configuration_signs {
            check(&CONFIGURATION_SIGN, sign)?;
        }
        if let Some(inertia) = self.inertia.leg_transverse_kgm2 {
            check(&LEG_INERTIA, inertia)?;
        }
        Ok(())
    }

    /// m3: what moves with the platform, payload included.
    pub fn platform_total_kg(&self) -> f64 {
        self.masses.platform_kg + self.masses.payload_kg
    }

    /// M = 3 (m1 + m2) + m3.
    pub fn total_mass_kg(&self) -> f64 {
        3.0 * (self.masses.leg_kg + self.masses.slider_kg) + self.platform_total_kg()
    }

    /// I of one leg about its mass centre, across the rod.
    pub fn leg_inertia_kgm2(&self) -> f64 {
        self.inertia.leg_transverse_kgm2.unwrap_or_else(|| {
            self.masses.leg_kg * self.geometry.leg_length_m * self.geometry.leg_length_m / 12.0
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paper_toml_gives_the_prototype() {
        let text = "[geometry]\nleg_length_m = 0.31\nslider_offset_m = 0.1\n\
                    [masses]\nleg_kg = 0.396\nslider_kg = 0.248\nplatform_kg = 0.905\n\
                    [mass_centres]\nleg_fraction = 0.5\nslider_fraction = 0.5\n";
        let params = RobotParams::from_toml_str(text).unwrap();
        assert_eq!(params, RobotParams::default());
        // M = 3 (0.396 + 0.248) + 0.905, written out.
        assert!((params.total_mass_kg() - 2.837).abs() < 1e-12);
    }

    #[test]
    fn missing_sections_take_defaults_and_typos_are_refused() {
        let params = RobotParams::from_toml_str("[masses]\npayload_kg = 0.5\n").unwrap();
        assert_eq!(params.platform_total_kg(), 1.405);
        assert!(matches!(
            RobotParams::from_toml_str("[masses]\nleg_kgg = 0.5\n"),
            Err(ConfigError::Syntax(_))
        ));
    }

    #[test]
    fn out_of_range_values_name_their_field() {
        for (text, key) in [
            ("[masses]\nleg_kg = 0.0\n", "masses.leg_kg"),
            ("[masses]\nslider_kg = -1.0\n", "masses.slider_kg"),
            (
                "[mass_centres]\nleg_fraction = 1.5\n",
                "mass_centres.leg_fraction",
            ),
            ("[geometry]\nleg_length_m = nan\n", "geometry.leg_length_m"),
            (
                "[geometry]\nconfiguration_signs = [1.0, 0.5, 1.0]\n",
                "geometry.configuration_signs",
            ),
            (
                "[environment]\ngravity_mps2 = [0.0, 0.0, -1e5]\n",
                "environment.gravity_mps2",
            ),
            (
                "[environment]\ngravity_mps2 = [0.0, inf, 0.0]\n",
                "environment.gravity_mps2",
            ),
        ] {
            match RobotParams::from_toml_str(text) {
                Err(ConfigError::Invalid(err)) => assert_eq!(err.spec().key, key, "{text}"),
                other => panic!("{text}: expected an invalid {key}, got {other:?}"),
            }
        }
    }

    #[test]
    fn slender_rod_inertia_is_the_default() {
        let params = RobotParams::default();
        assert!((params.leg_inertia_kgm2() - 0.396 * 0.31 * 0.31 / 12.0).abs() < 1e-15);
    }
}
