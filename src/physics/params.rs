//! Robot parameters: geometry, masses, mass-centre fractions and leg inertia, with TOML loading.

use serde::{Deserialize, Serialize};

use super::error::ParamError;

/// Leg length, slider offset and the configuration signs of eq. (1)-(3).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Geometry {
    /// L = |B_i C_i|.
    pub leg_length_m: f64,
    /// l: the offset of A_i from B_i along both of its non-axial directions.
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

/// Where the mass centres sit, as fractions along the links (model.md, "general form").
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

/// Everything that defines one Orthoglide. Defaults are the LS2N prototype of the paper.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RobotParams {
    pub geometry: Geometry,
    pub masses: Masses,
    pub mass_centres: MassCentres,
    pub inertia: Inertia,
}

/// Why a parameter file could not be used.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ConfigError {
    #[error("malformed TOML: {0}")]
    Syntax(String),
    #[error(transparent)]
    Invalid(#[from] ParamError),
}

/// Upper bounds that keep every square and product of the model finite.
const MAX_LENGTH_M: f64 = 100.0;
const MAX_MASS_KG: f64 = 1e6;

fn require(
    field: &'static str,
    value: f64,
    ok: bool,
    requirement: &'static str,
) -> Result<(), ParamError> {
    if value.is_finite() && ok {
        Ok(())
    } else {
        Err(ParamError {
            field,
            value,
            requirement,
        })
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

    /// Checks every parameter against its physical range.
    pub fn validate(&self) -> Result<(), ParamError> {
        let g = &self.geometry;
        require(
            "geometry.leg_length_m",
            g.leg_length_m,
            g.leg_length_m > 0.0 && g.leg_length_m <= MAX_LENGTH_M,
            "must be a length in (0, 100] m",
        )?;
        require(
            "geometry.slider_offset_m",
            g.slider_offset_m,
            g.slider_offset_m >= 0.0 && g.slider_offset_m <= MAX_LENGTH_M,
            "must be a length in [0, 100] m",
        )?;
        for sign in g.configuration_signs {
            require(
                "geometry.configuration_signs",
                sign,
                sign == 1.0 || sign == -1.0,
                "each sign must be +1 or -1",
            )?;
        }
        let m = &self.masses;
        require(
            "masses.leg_kg",
            m.leg_kg,
            m.leg_kg > 0.0 && m.leg_kg <= MAX_MASS_KG,
            "must be a mass in (0, 1e6] kg",
        )?;
        require(
            "masses.slider_kg",
            m.slider_kg,
            m.slider_kg > 0.0 && m.slider_kg <= MAX_MASS_KG,
            "must be a mass in (0, 1e6] kg",
        )?;
        require(
            "masses.platform_kg",
            m.platform_kg,
            m.platform_kg > 0.0 && m.platform_kg <= MAX_MASS_KG,
            "must be a mass in (0, 1e6] kg",
        )?;
        require(
            "masses.payload_kg",
            m.payload_kg,
            m.payload_kg >= 0.0 && m.payload_kg <= MAX_MASS_KG,
            "must be a mass in [0, 1e6] kg",
        )?;
        let c = &self.mass_centres;
        require(
            "mass_centres.leg_fraction",
            c.leg_fraction,
            (0.0..=1.0).contains(&c.leg_fraction),
            "must lie in [0, 1]",
        )?;
        require(
            "mass_centres.slider_fraction",
            c.slider_fraction,
            (0.0..=1.0).contains(&c.slider_fraction),
            "must lie in [0, 1]",
        )?;
        if let Some(inertia) = self.inertia.leg_transverse_kgm2 {
            require(
                "inertia.leg_transverse_kgm2",
                inertia,
                inertia >= 0.0,
                "must be a finite moment of inertia >= 0",
            )?;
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
        for (text, field) in [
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
        ] {
            match RobotParams::from_toml_str(text) {
                Err(ConfigError::Invalid(err)) => assert_eq!(err.field, field, "{text}"),
                other => panic!("{text}: expected an invalid {field}, got {other:?}"),
            }
        }
    }

    #[test]
    fn slender_rod_inertia_is_the_default() {
        let params = RobotParams::default();
        assert!((params.leg_inertia_kgm2() - 0.396 * 0.31 * 0.31 / 12.0).abs() < 1e-15);
    }
}
