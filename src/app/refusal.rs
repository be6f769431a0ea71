//! Refused input in plain words, shown beside its cause, with the precise reason kept for a
//! tooltip.

use crate::physics::{Endpoint, KinematicsError, PhysicsError};

/// Where a refused change came from, so that only that place is marked.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Cause {
    /// Dragging or nudging the target.
    Target,
    /// A typed field, by its id.
    Field(&'static str),
    /// A choice without a field of its own (a case, the prototype button).
    Other,
}

/// A refused typed value and the value its field went back to, both as the field writes them.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Typed {
    pub(crate) refused: String,
    pub(crate) kept: String,
}

/// A refusal: what the screen says, and the precise reason for the tooltip.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Refusal {
    pub(crate) cause: Cause,
    /// Plain words: "target too far: the z leg cannot reach it".
    pub(crate) plain: String,
    /// The physics' own message, with its formula and numbers.
    pub(crate) detail: String,
    /// The value typed into a field, which the marked field goes on showing, and the last
    /// valid one, which the app keeps.
    pub(crate) typed: Option<Typed>,
}

impl Refusal {
    /// A solve or a check that failed.
    pub(crate) fn of_physics(cause: Cause, err: &PhysicsError) -> Self {
        Self {
            cause,
            plain: plain_physics(err),
            detail: err.to_string(),
            typed: None,
        }
    }

    /// A target pose the kinematics refused before any solve.
    pub(crate) fn of_target(err: &KinematicsError) -> Self {
        Self {
            cause: Cause::Target,
            plain: format!("target {}", plain_kinematics(err)),
            detail: err.to_string(),
            typed: None,
        }
    }

    /// Text that is not a number, in a field.
    pub(crate) fn of_field(id: &'static str, reason: String) -> Self {
        Self {
            cause: Cause::Field(id),
            plain: reason.clone(),
            detail: reason,
            typed: None,
        }
    }

    /// The words on screen: with the typed value and the value kept instead ("kept 1 s": the
    /// marked field goes on showing the refused "0", and the app runs on 1 s).
    pub(crate) fn shown(&self) -> String {
        match &self.typed {
            // Quoted: "0 refused" read as "nothing was refused".
            Some(typed) => format!(
                "\u{201c}{}\u{201d} refused: {}; kept {}",
                typed.refused, self.plain, typed.kept
            ),
            None => self.plain.clone(),
        }
    }
}

fn plain_kinematics(err: &KinematicsError) -> String {
    match err {
        KinematicsError::Unreachable { axis, .. } => {
            format!("too far: the {axis} leg cannot reach it")
        }
        KinematicsError::ParallelSingularity { .. } => {
            "beyond the parallel singularity: the legs would lose control of the platform"
                .to_string()
        }
        KinematicsError::NotFinite { .. } => "not a number".to_string(),
        KinematicsError::NoAssembly { .. } => "not a pose the robot can assemble".to_string(),
    }
}

fn plain_physics(err: &PhysicsError) -> String {
    match err {
        PhysicsError::Param(param) => {
            let spec = param.spec();
            crate::ui::wording::with_symbols(&format!("{} {}", spec.label, spec.requirement()))
        }
        PhysicsError::Profile(profile) => profile.to_string(),
        PhysicsError::Pose { which, source } => {
            let which = match which {
                Endpoint::Start => "start",
                Endpoint::End => "target",
            };
            format!("{which} {}", plain_kinematics(source))
        }
        PhysicsError::Solve { case, source } => format!(
            "{}: the COM line leaves the reachable set at t = {:.3} s",
            case.title(),
            source.t_s
        ),
        PhysicsError::Sample { case, source, .. } => format!(
            "{}: the straight platform path leaves the workspace ({})",
            case.title(),
            plain_kinematics(source)
        ),
        PhysicsError::PlanGeometry => "the plan was made for a robot with other legs".to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::param_table::ParamId;
    use crate::physics::{Axis, ParamError};

    #[test]
    fn refusals_read_as_plain_words_and_keep_the_formula_for_the_tooltip() {
        let unreachable = KinematicsError::Unreachable {
            pose_m: [0.0, 0.3, 0.2],
            axis: Axis::Z,
            sqrt_arg_m2: -0.0059,
        };
        let refusal = Refusal::of_target(&unreachable);
        assert_eq!(refusal.plain, "target too far: the z leg cannot reach it");
        assert!(
            refusal.detail.contains("L^2 - x^2 - y^2"),
            "{}",
            refusal.detail
        );
        let duration = PhysicsError::Param(ParamError {
            id: ParamId::Duration,
            value: 0.0,
        });
        let refusal = Refusal::of_physics(Cause::Field("duration"), &duration);
        assert_eq!(refusal.plain, "duration must lie in [0.001, 10000] s");
        assert_eq!(refusal.cause, Cause::Field("duration"));
    }
}
