//! What each chart plots: its quantity, its unit, its samples' values and its peak.

use crate::physics::{CaseSummary, Sample, Vec3};
use crate::units::DisplayUnit;

/// What a chart plots.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ChartKind {
    /// |F|(t), peaks marked.
    ForceMagnitude,
    /// F_x, F_y, F_z.
    ForceComponents,
    /// |M|(t), peaks marked.
    MomentMagnitude,
    /// rho_x, rho_y, rho_z.
    ActuatorPositions,
    /// rho_x', rho_y', rho_z'.
    ActuatorSpeeds,
    /// f_x, f_y, f_z: what the actuators exert, gravity included.
    ActuatorForces,
    /// f_i rho_i' per actuator.
    ActuatorPowers,
    /// max_i |f_i rho_i'|(t): the most loaded actuator's power, whose peak is the peak actuator
    /// power the headline compares (what the balance costs the actuators), peaks marked.
    LargestActuatorPower,
}

impl ChartKind {
    /// The charts the charts panel offers, in its order. The largest actuator power is
    /// presentation's one chart of the actuators' cost: the panel has each actuator's power, and
    /// an eighth checkbox took a row of its own from a 1024 px laptop's charts.
    pub const IN_PANEL: [ChartKind; 7] = [
        ChartKind::ForceMagnitude,
        ChartKind::ForceComponents,
        ChartKind::MomentMagnitude,
        ChartKind::ActuatorPositions,
        ChartKind::ActuatorSpeeds,
        ChartKind::ActuatorForces,
        ChartKind::ActuatorPowers,
    ];

    /// What the app's chart toggles say.
    pub fn short_name(self) -> &'static str {
        match self {
            ChartKind::ForceMagnitude => "|F|",
            ChartKind::ForceComponents => "F x, y, z",
            ChartKind::MomentMagnitude => "|M|",
            ChartKind::ActuatorPositions => "actuator positions",
            ChartKind::ActuatorSpeeds => "actuator speeds",
            ChartKind::ActuatorForces => "actuator forces",
            ChartKind::ActuatorPowers => "actuator powers",
            ChartKind::LargestActuatorPower => "max |P|",
        }
    }

    /// What the chart plots, without its unit: also the chart's id.
    pub fn quantity(self) -> &'static str {
        match self {
            ChartKind::ForceMagnitude => "shaking force |F|",
            ChartKind::ForceComponents => "force components",
            ChartKind::MomentMagnitude => "shaking moment |M|",
            ChartKind::ActuatorPositions => "actuators rho",
            ChartKind::ActuatorSpeeds => "actuator speeds",
            ChartKind::ActuatorForces => "actuator forces",
            ChartKind::ActuatorPowers => "actuator powers",
            ChartKind::LargestActuatorPower => "largest actuator power |f \u{3c1}'|",
        }
    }

    /// The quantity in a few characters, for a chart too short for `quantity` along its y axis.
    fn short_quantity(self) -> &'static str {
        match self {
            ChartKind::ForceMagnitude => "|F|",
            ChartKind::ForceComponents => "F",
            ChartKind::MomentMagnitude => "|M|",
            ChartKind::ActuatorPositions => "rho",
            ChartKind::ActuatorSpeeds => "rho'",
            ChartKind::ActuatorForces => "f",
            ChartKind::ActuatorPowers => "P",
            ChartKind::LargestActuatorPower => "max |P|",
        }
    }

    /// The SI unit of what the chart plots, before any prefix.
    pub fn base_unit(self) -> &'static str {
        match self {
            ChartKind::ForceMagnitude | ChartKind::ForceComponents | ChartKind::ActuatorForces => {
                "N"
            }
            ChartKind::MomentMagnitude => "N m",
            ChartKind::ActuatorPositions => "m",
            ChartKind::ActuatorSpeeds => "m/s",
            ChartKind::ActuatorPowers | ChartKind::LargestActuatorPower => "W",
        }
    }

    /// The axis label in `unit`: "shaking force |F| [mN]".
    pub fn title(self, unit: DisplayUnit) -> String {
        format!("{} [{}]", self.quantity(), unit.name())
    }

    /// The short axis label in `unit`: "|F| [mN]".
    pub fn short_title(self, unit: DisplayUnit) -> String {
        format!("{} [{}]", self.short_quantity(), unit.name())
    }

    /// The axis labels in `unit`, longest first: a chart takes the first that fits beside it.
    /// The moment's longest says about which point it is taken, which no chart said.
    pub fn titles(self, unit: DisplayUnit) -> Vec<String> {
        let about = (self == ChartKind::MomentMagnitude)
            .then(|| format!("{} about O [{}]", self.quantity(), unit.name()));
        about
            .into_iter()
            .chain([self.title(unit), self.short_title(unit)])
            .collect()
    }

    /// x, y and z lines per case rather than one magnitude.
    pub(in crate::ui) fn has_components(self) -> bool {
        self.components(&Sample::default()).is_some()
    }

    pub(in crate::ui) fn components(self, sample: &Sample) -> Option<Vec3> {
        match self {
            ChartKind::ForceComponents => Some(sample.force_n),
            ChartKind::ActuatorPositions => Some(sample.actuators_m),
            ChartKind::ActuatorSpeeds => Some(sample.actuator_speed_mps),
            ChartKind::ActuatorForces => Some(sample.actuator_forces_n),
            ChartKind::ActuatorPowers => Some(sample.actuator_powers_w),
            ChartKind::ForceMagnitude
            | ChartKind::MomentMagnitude
            | ChartKind::LargestActuatorPower => None,
        }
    }

    pub(in crate::ui) fn magnitude(self, sample: &Sample) -> f64 {
        match self {
            ChartKind::MomentMagnitude => sample.moment_nm.norm(),
            ChartKind::LargestActuatorPower => sample.actuator_powers_w.amax(),
            _ => sample.force_n.norm(),
        }
    }

    /// The time and value of a magnitude chart's peak, from the case's figures.
    pub(in crate::ui) fn peak(self, summary: &CaseSummary) -> Option<(f64, f64)> {
        match self {
            ChartKind::ForceMagnitude => Some((summary.peak_force_time_s, summary.peak_force_n)),
            ChartKind::MomentMagnitude => {
                Some((summary.peak_moment_time_s, summary.peak_moment_nm))
            }
            ChartKind::LargestActuatorPower => Some((
                summary.peak_actuator_power_time_s,
                summary.peak_actuator_power_w,
            )),
            _ => None,
        }
    }
}
