//! Link dynamics: the shaking moment about O and the actuator forces by inverse dynamics, with
//! the rigid-rod leg model of docs/model.md ("Shaking moment", "Actuator forces").

use super::kinematics::{Mat3, Vec3};
use super::params::RobotParams;

/// Positions and accelerations that the moment and the actuator forces need, for one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinkMotion {
    /// The platform tool point P, in metres.
    pub platform_m: Vec3,
    /// The platform's acceleration P'', in m/s^2.
    pub platform_accel_mps2: Vec3,
    /// The slider positions rho along the x, y, z axes, in metres.
    pub actuators_m: Vec3,
    /// The sliders' accelerations rho'', in m/s^2.
    pub actuator_accel_mps2: Vec3,
}

/// Mass properties, folded into the coefficients of the closed-form moment and force sums.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DynamicsModel {
    /// Multiplies rho_i'' in actuator i's own equation: slider, the legs' translation
    /// ((1 - lambda)^2) and spin (I / L^2).
    pub(crate) actuator_coefficient_kg: f64,
    /// (m1 (1 - lambda) + m2) g: the weight carried along with the sliders.
    pub(crate) actuator_weight_n: Vec3,
    /// (3 lambda m1 + m3) g: the weight carried along with the platform.
    pub(crate) platform_weight_n: Vec3,
    /// Multiplies P x P'': platform, legs' translation (lambda^2) and spin (3 I / L^2).
    pub(crate) platform_coefficient_kg: f64,
    /// lambda (1 - lambda) m1 - I / L^2: the legs' coupling of slider and platform, in the
    /// moment (times rho x P'' + P x rho'') and in both loads of the actuator forces.
    pub(crate) cross_coefficient_kg: f64,
    /// Multiplies (rho_z'', rho_x'', rho_y''): the sliders' offset mass centres, m2 mu l.
    slider_offset_coefficient_kgm: f64,
}

impl DynamicsModel {
    /// Folds masses, mass-centre fractions, leg inertia and gravity into the coefficients.
    pub fn new(params: &RobotParams) -> Self {
        let lambda = params.mass_centres.leg_fraction;
        let leg_length = params.geometry.leg_length_m;
        let spin = params.leg_inertia_kgm2() / (leg_length * leg_length);
        let m1 = params.masses.leg_kg;
        let gravity = Vec3::from(params.environment.gravity_mps2);
        Self {
            actuator_coefficient_kg: params.masses.slider_kg
                + m1 * (1.0 - lambda) * (1.0 - lambda)
                + spin,
            actuator_weight_n: (m1 * (1.0 - lambda) + params.masses.slider_kg) * gravity,
            platform_weight_n: (3.0 * lambda * m1 + params.platform_total_kg()) * gravity,
            platform_coefficient_kg: params.platform_total_kg()
                + 3.0 * lambda * lambda * m1
                + 3.0 * spin,
            cross_coefficient_kg: m1 * lambda * (1.0 - lambda) - spin,
            slider_offset_coefficient_kgm: params.masses.slider_kg
                * params.mass_centres.slider_fraction
                * params.geometry.slider_offset_m,
        }
    }

    /// The coefficients of the moment's three sums (P x P'', the legs' coupling, the sliders'
    /// offsets), for the lane version of `shaking_moment_nm`.
    #[inline]
    pub(crate) fn moment_coefficients(&self) -> (f64, f64, f64) {
        (
            self.platform_coefficient_kg,
            self.cross_coefficient_kg,
            self.slider_offset_coefficient_kgm,
        )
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

    /// The forces the three actuators exert on their sliders along +x, +y, +z (no friction).
    ///
    /// By virtual work (docs/model.md): with the rod's spin term I u''.du, the work of the links
    /// splits into a part that moves with d rho and one that moves with dP = J^-1 d rho, so
    /// f = q_rho + J^-T q_P, where `jacobian` is J = d rho / d p at this pose.
    #[inline]
    pub fn actuator_forces_n(&self, motion: &LinkMotion, jacobian: &Mat3) -> Vec3 {
        let p_acc = &motion.platform_accel_mps2;
        let rho_acc = &motion.actuator_accel_mps2;
        let along_sliders = self.actuator_coefficient_kg * rho_acc
            + self.cross_coefficient_kg * p_acc
            - self.actuator_weight_n;
        let along_platform = self.platform_coefficient_kg * p_acc
            + self.cross_coefficient_kg * rho_acc
            - self.platform_weight_n;
        along_sliders + solve_transposed(jacobian, &along_platform)
    }
}

/// y with J^T y = b, by Cramer's rule on the rows of J (J^T's columns); J is invertible wherever
/// the kinematics accepted the pose (det J > 0 there).
#[inline]
fn solve_transposed(jacobian: &Mat3, b: &Vec3) -> Vec3 {
    let row = |i: usize| Vec3::new(jacobian[(i, 0)], jacobian[(i, 1)], jacobian[(i, 2)]);
    let (r0, r1, r2) = (row(0), row(1), row(2));
    let (c0, c1, c2) = (r1.cross(&r2), r2.cross(&r0), r0.cross(&r1));
    // One division and three products, not three divisions: the lanes do the same (a tenth of
    // a stored platform-line sample), and the two must agree to the last bit.
    Vec3::new(b.dot(&c0), b.dot(&c1), b.dot(&c2)) * (1.0 / r0.dot(&c0))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_transposed_solve_inverts_a_general_matrix() {
        #[rustfmt::skip]
        let j = Mat3::new(
            1.0, -0.3, 0.2,
            0.1, 0.9, -0.4,
            -0.25, 0.35, 1.1,
        );
        let b = Vec3::new(0.7, -1.3, 2.1);
        let y = solve_transposed(&j, &b);
        assert!((j.transpose() * y - b).amax() < 1e-14);
    }
}
