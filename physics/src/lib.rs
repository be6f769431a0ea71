//! The physics layer: kinematics, the COM model, the COM-space solver, profiles and shaking loads.
//!
//! No graphics: nalgebra for the maths, serde and toml for parameter files, rayon for sweeps
//! (natively). The renderer and the apps build on it; it knows nothing of them.

pub mod com;
pub mod dynamics;
pub mod error;
pub mod kinematics;
mod lane_com_line;
mod lane_kinematics;
mod lane_sampler;
mod lane_samples;
mod lanes;
pub mod map;
pub mod param_table;
pub mod params;
mod peaks;
pub mod plan;
pub mod profile;
pub mod reachable;
mod sample_slots;
pub mod sampling;
mod seeded_roots;
pub mod solver;
pub mod summary;
pub mod sweep;
pub mod workspace;

pub use com::ComModel;
pub use error::{
    Axis, Endpoint, KinematicsError, ParamError, PhysicsError, SolveError, SolveFailure,
};
pub use kinematics::{Mat3, Vec3};
pub use param_table::{ParamId, ParamSpec};
pub use params::{ConfigError, RobotParams};
pub use plan::{CaseSpec, MotionRequest, PlanningMode, Sample};
pub use profile::Profile;
pub use summary::{CaseResult, CaseSummary, Comparison, Keep};
