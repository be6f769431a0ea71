//! Orthoglide kinematics: inverse (eq. 1-3), closed-form forward, Jacobian and conditioning.
//!
//! Working mode. Two platform poses share the same actuators and the same
//! configuration signs: they are mirror images through the plane of the three
//! slider points B_i (at home, p = 0 and p = (2L/3)(1, 1, 1) both give
//! rho = (L, L, L)). The robot lives on one side of that parallel singularity,
//! where det(d rho / d p) > 0 (at home the Jacobian is the identity), so
//! reachability and the forward kinematics both use that sign as well.

use nalgebra::{Matrix3, Vector3};

use super::error::{Axis, KinematicsError};
use super::params::Geometry;

/// A point, velocity, acceleration or force in the robot frame, in SI units.
pub type Vec3 = Vector3<f64>;
/// A 3 x 3 matrix in the robot frame, such as J = d rho / d p.
pub type Mat3 = Matrix3<f64>;

/// The inverse kinematics evaluated at one platform pose.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IkPoint {
    /// rho: the slider positions along their axes.
    pub actuators_m: Vec3,
    /// r_i = sqrt(L^2 - sum_{j != i} p_j^2): the leg's reach across its axis.
    pub roots_m: Vec3,
    /// 1 / r_i, kept because every rate needs it.
    pub inverse_roots_per_m: Vec3,
    /// d rho / d p.
    pub jacobian: Mat3,
}

/// The square-root arguments L^2 - sum_{j != i} p_j^2 of eq. (1)-(3), per axis.
#[inline]
pub fn sqrt_args_m2(geometry: &Geometry, platform_m: &Vec3) -> Vec3 {
    let l2 = geometry.leg_length_m * geometry.leg_length_m;
    let sq = platform_m.component_mul(platform_m);
    Vec3::new(l2 - sq.y - sq.z, l2 - sq.x - sq.z, l2 - sq.x - sq.y)
}

fn check_finite(v: &Vec3) -> Result<(), KinematicsError> {
    if v.iter().all(|c| c.is_finite()) {
        Ok(())
    } else {
        Err(KinematicsError::NotFinite {
            values: [v.x, v.y, v.z],
        })
    }
}

/// Why `evaluate` refused a pose whose square-root arguments were not all positive.
#[cold]
#[inline(never)]
fn refusal(platform_m: &Vec3, args: &Vec3) -> KinematicsError {
    if let Err(err) = check_finite(platform_m) {
        return err;
    }
    let axis = Axis::ALL
        .into_iter()
        .find(|axis| args[axis.index()] <= 0.0)
        .unwrap_or(Axis::X);
    KinematicsError::Unreachable {
        pose_m: [platform_m.x, platform_m.y, platform_m.z],
        axis,
        sqrt_arg_m2: args[axis.index()],
    }
}

/// Inverse kinematics with its Jacobian, refusing poses outside the working mode.
// Always inlined: returned through memory, the IK point cost more than its square roots.
#[inline(always)]
pub fn evaluate(geometry: &Geometry, platform_m: &Vec3) -> Result<IkPoint, KinematicsError> {
    let args = sqrt_args_m2(geometry, platform_m);
    // A NaN coordinate fails this test too.
    if args.x.min(args.y).min(args.z) <= 0.0 || args.iter().any(|a| a.is_nan()) {
        return Err(refusal(platform_m, &args));
    }
    let roots = Vec3::new(args.x.sqrt(), args.y.sqrt(), args.z.sqrt());
    let s = &geometry.configuration_signs;
    let p = platform_m;
    let actuators = Vec3::new(
        p.x + s[0] * roots.x,
        p.y + s[1] * roots.y,
        p.z + s[2] * roots.z,
    );
    let inverse_roots = Vec3::new(1.0 / roots.x, 1.0 / roots.y, 1.0 / roots.z);
    let (gx, gy, gz) = (
        s[0] * inverse_roots.x,
        s[1] * inverse_roots.y,
        s[2] * inverse_roots.z,
    );
    #[rustfmt::skip]
    let jacobian = Mat3::new(
        1.0,       -gx * p.y, -gx * p.z,
        -gy * p.x, 1.0,       -gy * p.z,
        -gz * p.x, -gz * p.y, 1.0,
    );
    let det = jacobian.determinant();
    // Also refuses the NaN an infinite coordinate makes.
    if det.is_nan() || det <= 0.0 {
        return Err(if p.iter().all(|c| c.is_finite()) {
            KinematicsError::ParallelSingularity {
                pose_m: [p.x, p.y, p.z],
                jacobian_det: det,
            }
        } else {
            KinematicsError::NotFinite {
                values: [p.x, p.y, p.z],
            }
        });
    }
    Ok(IkPoint {
        actuators_m: actuators,
        roots_m: roots,
        inverse_roots_per_m: inverse_roots,
        jacobian,
    })
}

/// rho(p), eq. (1)-(3).
pub fn inverse_kinematics(geometry: &Geometry, platform_m: &Vec3) -> Result<Vec3, KinematicsError> {
    evaluate(geometry, platform_m).map(|ik| ik.actuators_m)
}

impl IkPoint {
    /// The part of rho'' that does not depend on p'': rho'' = J p'' + this.
    #[inline]
    pub fn velocity_term(
        &self,
        geometry: &Geometry,
        platform_m: &Vec3,
        velocity_mps: &Vec3,
    ) -> Vec3 {
        let s = &geometry.configuration_signs;
        let (p, v, inv) = (platform_m, velocity_mps, &self.inverse_roots_per_m);
        // For leg i, with w = sum_{j != i} p_j v_j:
        // r'' = -(sum_{j != i} (v_j^2 + p_j a_j)) / r - w^2 / r^3, and the a_j part is in J.
        let term = |sign: f64, inv: f64, v2: f64, w: f64| -sign * inv * (v2 + w * w * inv * inv);
        Vec3::new(
            term(s[0], inv.x, v.y * v.y + v.z * v.z, p.y * v.y + p.z * v.z),
            term(s[1], inv.y, v.x * v.x + v.z * v.z, p.x * v.x + p.z * v.z),
            term(s[2], inv.z, v.x * v.x + v.y * v.y, p.x * v.x + p.y * v.y),
        )
    }

    /// rho' and rho'' from the platform's velocity and acceleration.
    #[inline]
    pub fn actuator_rates(
        &self,
        geometry: &Geometry,
        platform_m: &Vec3,
        velocity_mps: &Vec3,
        acceleration_mps2: &Vec3,
    ) -> (Vec3, Vec3) {
        let speed = self.jacobian * velocity_mps;
        let accel = self.jacobian * acceleration_mps2
            + self.velocity_term(geometry, platform_m, velocity_mps);
        (speed, accel)
    }
}

/// Jacobian d rho / d p at a reachable pose.
pub fn jacobian(geometry: &Geometry, platform_m: &Vec3) -> Result<Mat3, KinematicsError> {
    evaluate(geometry, platform_m).map(|ik| ik.jacobian)
}

/// sigma_min / sigma_max of d rho / d p: 1 at home, tending to 0 at either kind of singularity.
pub fn inverse_condition_number(
    geometry: &Geometry,
    platform_m: &Vec3,
) -> Result<f64, KinematicsError> {
    let jacobian = jacobian(geometry, platform_m)?;
    let sv = jacobian.singular_values();
    let (min, max) = (sv.min(), sv.max());
    Ok(if max > 0.0 { min / max } else { 0.0 })
}

/// Platform pose from actuator positions: the working-mode intersection of |P - B_i| = L.
pub fn forward_kinematics(
    geometry: &Geometry,
    actuators_m: &Vec3,
) -> Result<Vec3, KinematicsError> {
    check_finite(actuators_m)?;
    let rho = actuators_m;
    let no_assembly = |reason| KinematicsError::NoAssembly {
        actuators_m: [rho.x, rho.y, rho.z],
        reason,
    };
    // Subtracting sphere 1 from spheres 2 and 3 leaves two planes n_k . p = c_k.
    let n1 = Vec3::new(rho.x, -rho.y, 0.0);
    let n2 = Vec3::new(rho.x, 0.0, -rho.z);
    let c1 = 0.5 * (rho.x * rho.x - rho.y * rho.y);
    let c2 = 0.5 * (rho.x * rho.x - rho.z * rho.z);
    let direction = n1.cross(&n2);
    let d2 = direction.norm_squared();
    if d2 < 1e-300 {
        return Err(no_assembly("two sliders sit at the origin"));
    }
    let (n11, n22, n12) = (n1.dot(&n1), n2.dot(&n2), n1.dot(&n2));
    let base = ((c1 * n22 - c2 * n12) * n1 + (c2 * n11 - c1 * n12) * n2) / d2;
    // |base + t d - B_1|^2 = L^2, a quadratic in t.
    let b1 = Vec3::new(rho.x, 0.0, 0.0);
    let offset = base - b1;
    let half_b = direction.dot(&offset);
    let c = offset.norm_squared() - geometry.leg_length_m * geometry.leg_length_m;
    let discriminant = half_b * half_b - d2 * c;
    if discriminant < 0.0 {
        return Err(no_assembly("the legs are too short to meet"));
    }
    let sq = discriminant.sqrt();
    // Citardauq form avoids cancellation when one root is near zero.
    let q = -(half_b + half_b.signum() * sq);
    let roots = if q == 0.0 {
        [0.0, 0.0]
    } else {
        [q / d2, c / q]
    };
    let mut best: Option<(f64, Vec3)> = None;
    for t in roots {
        let candidate = base + t * direction;
        if let Ok(ik) = evaluate(geometry, &candidate) {
            let error = (ik.actuators_m - rho).amax();
            if best.is_none_or(|(e, _)| error < e) {
                best = Some((error, candidate));
            }
        }
    }
    let tolerance = 1e-9 * (1.0 + rho.amax());
    match best {
        Some((error, pose)) if error <= tolerance => Ok(pose),
        _ => Err(no_assembly(
            "no intersection lies in the working mode with these signs",
        )),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn home_pose_has_identity_jacobian_and_perfect_conditioning() {
        let g = Geometry::default();
        let ik = evaluate(&g, &Vec3::zeros()).unwrap();
        assert_eq!(ik.actuators_m, Vec3::repeat(0.31));
        assert_eq!(ik.jacobian, Mat3::identity());
        assert!((inverse_condition_number(&g, &Vec3::zeros()).unwrap() - 1.0).abs() < 1e-12);
    }

    #[test]
    fn mirror_assembly_mode_is_refused() {
        // p = (2L/3)(1,1,1) gives the same rho as home but lies beyond the parallel singularity.
        let g = Geometry::default();
        let mirror = Vec3::repeat(2.0 * 0.31 / 3.0);
        assert!(matches!(
            evaluate(&g, &mirror),
            Err(KinematicsError::ParallelSingularity { .. })
        ));
        assert!(forward_kinematics(&g, &Vec3::repeat(0.31)).unwrap().norm() < 1e-12);
    }

    #[test]
    fn unreachable_pose_names_the_axis() {
        let g = Geometry::default();
        match evaluate(&g, &Vec3::new(0.0, 0.3, 0.1)) {
            Err(KinematicsError::Unreachable { axis, .. }) => assert_eq!(axis, Axis::X),
            other => panic!("expected unreachable, got {other:?}"),
        }
    }
}
