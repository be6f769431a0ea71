//! Link positions and the shaking moment about O (model.md's rigid-rod leg model).

use super::error::Axis;
use super::kinematics::Vec3;
use super::params::{Geometry, RobotParams};

/// B_i: the slider point on axis i.
pub fn slider_point_m(axis: Axis, actuator_m: f64) -> Vec3 {
    let mut point = Vec3::zeros();
    point[axis.index()] = actuator_m;
    point
}

/// A_i - B_i: the slider's offset joint, fixed on the slider (paper, section 2.2).
pub fn slider_offset_m(geometry: &Geometry, axis: Axis) -> Vec3 {
    let l = geometry.slider_offset_m;
    match axis {
        Axis::X => Vec3::new(l, 0.0, l),
        Axis::Y => Vec3::new(l, l, 0.0),
        Axis::Z => Vec3::new(0.0, l, l),
    }
}

/// Positions and accelerations that the moment needs, for one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinkMotion {
    pub platform_m: Vec3,
    pub platform_accel_mps2: Vec3,
    pub actuators_m: Vec3,
    pub actuator_accel_mps2: Vec3,
}

/// Mass properties, folded into the three coefficients of the closed-form moment sum.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DynamicsModel {
    /// Multiplies P x P'': platform, legs' translation (lambda^2) and spin (3 I / L^2).
    platform_coefficient_kg: f64,
    /// Multiplies rho x P'' + P x rho'': the legs' cross terms, less their spin.
    cross_coefficient_kg: f64,
    /// Multiplies (rho_z'', rho_x'', rho_y''): the sliders' offset mass centres, m2 mu l.
    slider_offset_coefficient_kgm: f64,
}

impl DynamicsModel {
    pub fn new(params: &RobotParams) -> Self {
        let lambda = params.mass_centres.leg_fraction;
        let leg_length = params.geometry.leg_length_m;
        let spin = params.leg_inertia_kgm2() / (leg_length * leg_length);
        let m1 = params.masses.leg_kg;
        Self {
            platform_coefficient_kg: params.platform_total_kg()
                + 3.0 * lambda * lambda * m1
                + 3.0 * spin,
            cross_coefficient_kg: m1 * lambda * (1.0 - lambda) - spin,
            slider_offset_coefficient_kgm: params.masses.slider_kg
                * params.mass_centres.slider_fraction
                * params.geometry.slider_offset_m,
        }
    }

    /// The moment the moving links exert on the frame about O: -sum(r x m a + I alpha).
    ///
    /// Summed in closed form (it runs once per sample): with B_i = rho_i e_i, every
    /// B_i x B_i'' vanishes, sum_i B_i is the vector rho, a leg's spin is
    /// I/L^2 (P - B_i) x (P'' - B_i''), and sum_i (A_i - B_i) x B_i'' = l (rho_z'', rho_x'', rho_y'').
    /// tests/shaking.rs checks it against the link-by-link angular momentum.
    #[inline]
    pub fn shaking_moment_nm(&self, motion: &LinkMotion) -> Vec3 {
        let p = &motion.platform_m;
        let p_acc = &motion.platform_accel_mps2;
        let rho = &motion.actuators_m;
        let rho_acc = &motion.actuator_accel_mps2;
        let rate_of_angular_momentum = self.platform_coefficient_kg * p.cross(p_acc)
            + self.cross_coefficient_kg * (rho.cross(p_acc) + p.cross(rho_acc))
            + self.slider_offset_coefficient_kgm * Vec3::new(rho_acc.z, rho_acc.x, rho_acc.y);
        -rate_of_angular_momentum
    }
}
