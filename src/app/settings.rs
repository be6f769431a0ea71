//! What the app shows: the motion and robot (solved) and the view (not solved), both shareable.

use crate::physics::map::Plane;
use crate::physics::{CaseSpec, MotionRequest, RobotParams, Vec3};
use crate::scene::OrbitCamera;
use crate::ui::heatmap::MapQuantity;

/// Everything the physics depends on.
#[derive(Debug, Clone, PartialEq)]
pub struct Settings {
    /// The start platform pose.
    pub from_m: Vec3,
    /// The target platform pose, what the handles drag.
    pub to_m: Vec3,
    /// The duration of the motion.
    pub duration_s: f64,
    /// The baseline first, the balanced case second (the reductions compare them).
    pub cases: [CaseSpec; 2],
    /// The robot.
    pub params: RobotParams,
}

/// Samples per case: the paper's resolution, and what the live re-solve budget is sized for.
pub const SAMPLES: usize = 1001;

impl Default for Settings {
    fn default() -> Self {
        let paper = MotionRequest::paper();
        Self {
            from_m: paper.from_m,
            to_m: paper.to_m,
            duration_s: paper.duration_s,
            cases: CaseSpec::PAPER,
            params: RobotParams::default(),
        }
    }
}

impl Settings {
    /// The motion both cases are solved for.
    pub fn request(&self) -> MotionRequest {
        MotionRequest {
            from_m: self.from_m,
            to_m: self.to_m,
            duration_s: self.duration_s,
            samples: SAMPLES,
        }
    }
}

/// How it is shown; never changes the physics.
#[derive(Debug, Clone, PartialEq)]
pub struct View {
    /// The playback time, in [0, duration].
    pub time_s: f64,
    /// Whether the playback runs.
    pub playing: bool,
    /// Playback speed relative to real time.
    pub speed: f64,
    /// Start again at the end.
    pub looping: bool,
    /// Both cases' robots, the baseline translucent; otherwise only the selected one.
    pub show_both: bool,
    /// Which case's robot is animated when only one is shown.
    pub selected_case: usize,
    /// Draw the conditioned workspace cube.
    pub show_workspace: bool,
    /// Draw the exact reachable set of the working mode, as a wire surface.
    pub show_reachable: bool,
    /// What the bottom panel shows.
    pub tab: super::BottomTab,
    /// Large type, looping playback, the force chart only, no editing panels.
    pub presentation: bool,
    /// A stand's tour of the workspace (presentation, driven by itself; kiosk.rs).
    pub kiosk: bool,
    /// What presentation mode's one chart and its readout show.
    pub presented: Presented,
    /// The 3D view's camera.
    pub camera: OrbitCamera,
    /// The *Map* tab's choices, which a link keeps for a lecture prepared beforehand.
    pub map: MapView,
}

/// What the *Map* tab shows: the slice, the quantity, what its panel varies, and the payload
/// the payload panel's plan is made for.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MapView {
    /// The slice through the target.
    pub plane: Plane,
    /// What the map colours and the sweep panels chart.
    pub quantity: MapQuantity,
    /// What the panel under the target's figures varies.
    pub varied: Varied,
    /// The payload the payload panel's plan assumes, in kg; 0 at first: a plan that ignores
    /// the payload.
    pub planned_payload_kg: f64,
}

impl Default for MapView {
    fn default() -> Self {
        Self {
            plane: Plane::Xy,
            quantity: MapQuantity::Force,
            varied: Varied::Payload,
            planned_payload_kg: 0.0,
        }
    }
}

/// What the *Map* tab's panel varies.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Varied {
    /// The payload carried, under a plan that knows it and one made for another.
    #[default]
    Payload,
    /// The motion's duration.
    Duration,
}

impl Varied {
    /// Both, in the order the panel offers them.
    pub const ALL: [Varied; 2] = [Varied::Payload, Varied::Duration];

    /// Its word in links (`vary=duration`).
    pub fn name(self) -> &'static str {
        match self {
            Varied::Payload => "payload",
            Varied::Duration => "duration",
        }
    }
}

impl Default for View {
    fn default() -> Self {
        Self {
            time_s: 0.5,
            playing: false,
            speed: 1.0,
            looping: true,
            show_both: true,
            selected_case: 1,
            show_workspace: true,
            show_reachable: false,
            tab: super::BottomTab::Charts,
            presentation: false,
            kiosk: false,
            presented: Presented::Force,
            camera: OrbitCamera::default(),
            map: MapView::default(),
        }
    }
}

/// Presentation mode's one chart: the shaking force, which the method lowers, or the moment,
/// which it does not aim at and a lecturer may want to show as honestly, or the largest
/// actuator power, what the balance costs the actuators.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Presented {
    /// |F|(t), the default: what the headline leads with.
    Force,
    /// |M|(t) about O.
    Moment,
    /// max_i |f_i rho_i'|(t).
    Power,
}

impl Presented {
    /// All three, in the order the selector shows them.
    pub const ALL: [Presented; 3] = [Presented::Force, Presented::Moment, Presented::Power];

    /// The chart that shows it.
    pub fn chart_kind(self) -> crate::ui::charts::ChartKind {
        use crate::ui::charts::ChartKind;
        match self {
            Presented::Force => ChartKind::ForceMagnitude,
            Presented::Moment => ChartKind::MomentMagnitude,
            Presented::Power => ChartKind::LargestActuatorPower,
        }
    }

    /// Its word in links (`chart=moment`).
    pub fn name(self) -> &'static str {
        match self {
            Presented::Force => "force",
            Presented::Moment => "moment",
            Presented::Power => "power",
        }
    }

    /// The key that selects it in presentation mode.
    pub fn key(self) -> egui::Key {
        match self {
            Presented::Force => egui::Key::F,
            Presented::Moment => egui::Key::M,
            Presented::Power => egui::Key::P,
        }
    }
}

/// The slowest playback: a twentieth of real time, for a lecture.
pub const MIN_SPEED: f64 = 0.05;

/// A coordinate rounded to the millimetre: what drags, nudges and the kiosk's glide produce, so
/// that the panel and the links show short, readable numbers.
pub(crate) fn to_millimetres(coordinate_m: f64) -> f64 {
    (coordinate_m * 1000.0).round() / 1000.0
}

/// A coordinate rounded to the micrometre, without a sign on zero: a map cell's target, which a
/// link and the panel then write as a person would ("-0.0625", "0", not "-0").
pub(crate) fn to_micrometres(coordinate_m: f64) -> f64 {
    (coordinate_m * 1e6).round() / 1e6 + 0.0
}

/// The fastest playback.
pub const MAX_SPEED: f64 = 8.0;
