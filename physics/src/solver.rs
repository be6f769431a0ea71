//! COM-space solver: the platform pose whose common centre of mass is a given point (eq. 12).

use super::com::ComModel;
use super::error::SolveFailure;
use super::kinematics::{self, IkPoint, Mat3, Vec3};

/// Newton's stopping rule.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SolverSettings {
    /// |S(p) - S_target| below this ends the iteration.
    pub tolerance_m: f64,
    /// Newton steps allowed before the solver reports `NotConverged`.
    pub max_iterations: usize,
}

impl Default for SolverSettings {
    fn default() -> Self {
        Self {
            tolerance_m: 1e-12,
            max_iterations: 40,
        }
    }
}

/// A converged platform pose.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ComSolution {
    /// The platform pose p whose COM is the target, in metres.
    pub platform_m: Vec3,
    /// The inverse kinematics at that pose, so the caller need not evaluate it again.
    pub ik: IkPoint,
    /// |S(p) - S_target| at that pose, in metres; below the tolerance.
    pub residual_m: f64,
    /// The Newton steps taken; 0 when the guess already met the target.
    pub iterations: usize,
}

/// Below this |det dS/dp| the COM map is treated as singular (at home it is about 0.7).
pub(crate) const SINGULAR_DETERMINANT: f64 = 1e-14;

/// (dS/dp)^-1 by cofactors, refusing a (near-)singular map.
#[inline]
pub fn invert_com_jacobian(jacobian: &Mat3) -> Result<Mat3, SolveFailure> {
    let m = jacobian;
    let cofactor = |r0: usize, r1: usize, c0: usize, c1: usize| {
        m[(r0, c0)] * m[(r1, c1)] - m[(r0, c1)] * m[(r1, c0)]
    };
    #[rustfmt::skip]
    let adjugate = Mat3::new(
        cofactor(1, 2, 1, 2), -cofactor(0, 2, 1, 2), cofactor(0, 1, 1, 2),
        -cofactor(1, 2, 0, 2), cofactor(0, 2, 0, 2), -cofactor(0, 1, 0, 2),
        cofactor(1, 2, 0, 1), -cofactor(0, 2, 0, 1), cofactor(0, 1, 0, 1),
    );
    let determinant =
        m[(0, 0)] * adjugate[(0, 0)] + m[(0, 1)] * adjugate[(1, 0)] + m[(0, 2)] * adjugate[(2, 0)];
    if determinant.is_nan() || determinant.abs() <= SINGULAR_DETERMINANT {
        return Err(SolveFailure::SingularJacobian { determinant });
    }
    // One division and nine products, not nine divisions.
    Ok(adjugate * (1.0 / determinant))
}

/// Halvings of a Newton step before it counts as unable to stay reachable or to descend.
const MAX_HALVINGS: usize = 40;

/// One full Newton step from a guess close to the answer, as `solve_platform` would take it,
/// or `None` where that step does not meet the tolerance (the caller then runs the full solver).
///
/// Inlined into the sampling loop: a warm-started sample needs exactly this step, and the
/// general solver's call, line search and bookkeeping were half of a COM-line sample's time.
/// Where it returns a solution, it is bit for bit the one `solve_platform` finds from `guess_m`.
#[inline(always)]
pub fn newton_step_from_close_guess(
    model: &ComModel,
    target_com_m: &Vec3,
    guess_m: &Vec3,
    settings: &SolverSettings,
) -> Option<ComSolution> {
    let ik = kinematics::evaluate(&model.geometry, guess_m).ok()?;
    let residual = model.com_of_state(&ik.actuators_m, guess_m) - target_com_m;
    // The same test as `solve_platform`'s (the norm, not its square against tolerance^2), so
    // that both stop at the same step.
    let residual_m = residual.norm();
    if residual_m < settings.tolerance_m {
        return Some(ComSolution {
            platform_m: *guess_m,
            ik,
            residual_m,
            iterations: 0,
        });
    }
    let inverse = invert_com_jacobian(&model.jacobian(&ik)).ok()?;
    let platform = guess_m - inverse * residual;
    let ik = kinematics::evaluate(&model.geometry, &platform).ok()?;
    let residual_m = (model.com_of_state(&ik.actuators_m, &platform) - target_com_m).norm();
    (residual_m < settings.tolerance_m).then_some(ComSolution {
        platform_m: platform,
        ik,
        residual_m,
        iterations: 1,
    })
}

/// Newton with the analytic Jacobian and a backtracking line search that never leaves the
/// working-mode reachable set; `guess` must be reachable.
pub fn solve_platform(
    model: &ComModel,
    target_com_m: &Vec3,
    guess_m: &Vec3,
    settings: &SolverSettings,
) -> Result<ComSolution, SolveFailure> {
    if !target_com_m.iter().all(|c| c.is_finite()) {
        return Err(SolveFailure::NotFinite);
    }
    let mut platform = *guess_m;
    let mut ik = kinematics::evaluate(&model.geometry, &platform).map_err(|_| {
        SolveFailure::LeftReachableSet {
            residual_m: f64::INFINITY,
        }
    })?;
    let mut residual = model.com_of_state(&ik.actuators_m, &platform) - target_com_m;
    let mut residual_norm = residual.norm();
    for iteration in 0..=settings.max_iterations {
        if residual_norm < settings.tolerance_m {
            return Ok(ComSolution {
                platform_m: platform,
                ik,
                residual_m: residual_norm,
                iterations: iteration,
            });
        }
        if iteration == settings.max_iterations {
            break;
        }
        let inverse = invert_com_jacobian(&model.jacobian(&ik))?;
        let step = inverse * residual;
        let mut scale = 1.0;
        let mut accepted = false;
        let mut stayed_reachable = false;
        for _ in 0..MAX_HALVINGS {
            let candidate = platform - scale * step;
            if let Ok(candidate_ik) = kinematics::evaluate(&model.geometry, &candidate) {
                stayed_reachable = true;
                let candidate_residual =
                    model.com_of_state(&candidate_ik.actuators_m, &candidate) - target_com_m;
                let candidate_norm = candidate_residual.norm();
                if candidate_norm < residual_norm {
                    platform = candidate;
                    ik = candidate_ik;
                    residual = candidate_residual;
                    residual_norm = candidate_norm;
                    accepted = true;
                    break;
                }
            }
            scale *= 0.5;
        }
        if !accepted {
            return Err(if stayed_reachable {
                SolveFailure::NotConverged {
                    iterations: iteration,
                    residual_m: residual_norm,
                }
            } else {
                SolveFailure::LeftReachableSet {
                    residual_m: residual_norm,
                }
            });
        }
    }
    Err(SolveFailure::NotConverged {
        iterations: settings.max_iterations,
        residual_m: residual_norm,
    })
}
