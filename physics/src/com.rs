//! The common centre of mass as a function of the platform pose: general eq. (7) and (12).

use super::error::KinematicsError;
use super::kinematics::{self, IkPoint, Mat3, Vec3};
use super::params::{Geometry, RobotParams};

/// S(p) = (a rho(p) + b p + c (1, 1, 1)) / M, with the general mass model of docs/model.md.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ComModel {
    /// The geometry the inverse kinematics needs to turn p into rho.
    pub geometry: Geometry,
    /// M = 3 (m1 + m2) + m3, in kilograms.
    pub total_mass_kg: f64,
    /// a = m1 (1 - lambda) + m2: what moves with the slider.
    pub actuator_weight_kg: f64,
    /// b = 3 lambda m1 + m3: what moves with the platform.
    pub platform_weight_kg: f64,
    /// c = 2 mu m2 l: the sliders' offset mass centres, the same on every axis.
    pub offset_moment_kgm: f64,
    /// a / M, b / M and c / M: the sampler multiplies by these on every sample, where dividing
    /// by M would cost a division per component (a dozen per sample, most of its divisions).
    shares: (f64, f64, f64),
}

impl ComModel {
    /// Folds the robot's masses and mass-centre fractions into a, b, c and M.
    pub fn new(params: &RobotParams) -> Self {
        let m = &params.masses;
        let lambda = params.mass_centres.leg_fraction;
        let mu = params.mass_centres.slider_fraction;
        let total_mass_kg = params.total_mass_kg();
        let actuator_weight_kg = m.leg_kg * (1.0 - lambda) + m.slider_kg;
        let platform_weight_kg = 3.0 * lambda * m.leg_kg + params.platform_total_kg();
        let offset_moment_kgm = 2.0 * mu * m.slider_kg * params.geometry.slider_offset_m;
        Self {
            geometry: params.geometry,
            total_mass_kg,
            actuator_weight_kg,
            platform_weight_kg,
            offset_moment_kgm,
            shares: (
                actuator_weight_kg / total_mass_kg,
                platform_weight_kg / total_mass_kg,
                offset_moment_kgm / total_mass_kg,
            ),
        }
    }

    /// a / M: the share of the COM that moves with the sliders.
    #[inline]
    pub fn actuator_share(&self) -> f64 {
        self.shares.0
    }

    /// b / M: the share of the COM that moves with the platform.
    #[inline]
    pub fn platform_share(&self) -> f64 {
        self.shares.1
    }

    /// c / M: the offset of the COM on every axis, in metres.
    #[inline]
    pub fn offset_share(&self) -> f64 {
        self.shares.2
    }

    /// Eq. (7) in general form, from actuators and platform (no kinematics involved).
    #[inline]
    pub fn com_of_state(&self, actuators_m: &Vec3, platform_m: &Vec3) -> Vec3 {
        let (actuator_share, platform_share, offset_m) = self.shares;
        actuator_share * actuators_m + platform_share * platform_m + Vec3::repeat(offset_m)
    }

    /// S(p), the general eq. (12).
    pub fn com(&self, platform_m: &Vec3) -> Result<Vec3, KinematicsError> {
        let ik = kinematics::evaluate(&self.geometry, platform_m)?;
        Ok(self.com_of_state(&ik.actuators_m, platform_m))
    }

    /// dS/dp at an evaluated pose.
    #[inline]
    pub fn jacobian(&self, ik: &IkPoint) -> Mat3 {
        self.actuator_share() * ik.jacobian + Mat3::from_diagonal_element(self.platform_share())
    }

    /// d^2 S_k / dp dp for k = x, y, z.
    pub fn hessians(&self, platform_m: &Vec3) -> Result<[Mat3; 3], KinematicsError> {
        let ik = kinematics::evaluate(&self.geometry, platform_m)?;
        let scale = self.actuator_share();
        let p = platform_m;
        Ok(std::array::from_fn(|k| {
            // rho_k = p_k + s_k r_k; r_k depends on the two other coordinates only.
            let r = ik.roots_m[k];
            let sign = self.geometry.configuration_signs[k];
            Mat3::from_fn(|j, m| {
                if j == k || m == k {
                    0.0
                } else {
                    let delta = if j == m { 1.0 } else { 0.0 };
                    scale * sign * (-delta / r - p[j] * p[m] / (r * r * r))
                }
            })
        }))
    }

    /// S'' from the platform's pose, velocity and acceleration, by the chain rule.
    pub fn acceleration(
        &self,
        ik: &IkPoint,
        platform_m: &Vec3,
        velocity_mps: &Vec3,
        acceleration_mps2: &Vec3,
    ) -> Vec3 {
        let (_, actuator_accel) =
            ik.actuator_rates(&self.geometry, platform_m, velocity_mps, acceleration_mps2);
        self.actuator_share() * actuator_accel + self.platform_share() * acceleration_mps2
    }
}
