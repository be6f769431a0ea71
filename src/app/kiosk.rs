//! Kiosk mode (`?kiosk=1`), for a stand that runs all day: the target tours the workspace by
//! itself, gliding from one pose to the next and showing each motion twice; a visitor's touch
//! hands the app over, and the tour resumes after a quiet minute.

use super::settings::to_millimetres;
use crate::physics::Vec3;

/// Targets across the workspace, all inside the conditioned cube and plannable in both modes
/// for the prototype (a unit test solves each leg of the tour).
pub(super) const TOUR_M: [[f64; 3]; 6] = [
    [-0.1, 0.07, -0.11],
    [0.08, -0.05, 0.04],
    [-0.06, -0.08, 0.07],
    [0.07, 0.08, -0.06],
    [0.0, 0.09, 0.08],
    [-0.09, 0.0, -0.05],
];

/// How long the target glides to the next pose.
const GLIDE_S: f64 = 2.5;
/// How many times each motion is shown before the next glide.
const SHOWINGS: f64 = 2.0;
/// A visitor's quiet time after which the tour takes over again.
const IDLE_RESUME_S: f64 = 60.0;

#[derive(Debug, Clone, Copy, PartialEq)]
enum Phase {
    /// From `from` to the tour's pose `to_index`, started at `since_s`.
    Glide {
        from: Vec3,
        to_index: usize,
        since_s: f64,
    },
    /// Showing the motion to the tour's pose `index` since `since_s`.
    Show { index: usize, since_s: f64 },
    /// A visitor has the app; the tour waits for quiet.
    Visitor { last_touch_s: f64 },
}

/// The tour's state.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Kiosk {
    phase: Phase,
}

/// Eases a glide in and out: no jolt at either end.
fn smoothstep(x: f64) -> f64 {
    let x = x.clamp(0.0, 1.0);
    x * x * (3.0 - 2.0 * x)
}

impl Kiosk {
    /// A tour that starts by gliding from `current` to its first pose, at `now_s`.
    pub(super) fn new(current: Vec3, now_s: f64) -> Self {
        Self {
            phase: Phase::Glide {
                from: current,
                to_index: 0,
                since_s: now_s,
            },
        }
    }

    /// Gives up the current glide or showing and glides from `current` to the following pose.
    pub(super) fn skip(&mut self, now_s: f64, current: Vec3) {
        let index = match self.phase {
            Phase::Glide { to_index, .. } => to_index,
            Phase::Show { index, .. } => index,
            Phase::Visitor { .. } => return,
        };
        self.phase = Phase::Glide {
            from: current,
            to_index: (index + 1) % TOUR_M.len(),
            since_s: now_s,
        };
    }

    /// Whether a visitor has the app now.
    pub(super) fn visitor_active(&self) -> bool {
        matches!(self.phase, Phase::Visitor { .. })
    }

    /// The phase by name, for tools: `glide`, `show` or `visitor`.
    pub(super) fn phase_name(&self) -> &'static str {
        match self.phase {
            Phase::Glide { .. } => "glide",
            Phase::Show { .. } => "show",
            Phase::Visitor { .. } => "visitor",
        }
    }

    /// Advances to `now_s`; `touched` says whether a visitor gave input this frame, `current`
    /// is the target shown, `motion_s` the motion's duration. Returns the target to show next
    /// when it should change.
    pub(super) fn step(
        &mut self,
        now_s: f64,
        touched: bool,
        current: Vec3,
        motion_s: f64,
    ) -> Option<Vec3> {
        if touched {
            self.phase = Phase::Visitor {
                last_touch_s: now_s,
            };
            return None;
        }
        match self.phase {
            Phase::Visitor { last_touch_s } => {
                if now_s - last_touch_s >= IDLE_RESUME_S {
                    let next = TOUR_M
                        .iter()
                        .position(|p| Vec3::from(*p) == current)
                        .map_or(0, |i| (i + 1) % TOUR_M.len());
                    self.phase = Phase::Glide {
                        from: current,
                        to_index: next,
                        since_s: now_s,
                    };
                }
                None
            }
            Phase::Glide {
                from,
                to_index,
                since_s,
            } => {
                let share = (now_s - since_s) / GLIDE_S;
                let to = Vec3::from(TOUR_M[to_index]);
                if share >= 1.0 {
                    self.phase = Phase::Show {
                        index: to_index,
                        since_s: now_s,
                    };
                    return Some(to);
                }
                let glided = from.lerp(&to, smoothstep(share)).map(to_millimetres);
                (glided != current).then_some(glided)
            }
            Phase::Show { index, since_s } => {
                if now_s - since_s >= SHOWINGS * motion_s.max(1.0) {
                    self.phase = Phase::Glide {
                        from: current,
                        to_index: (index + 1) % TOUR_M.len(),
                        since_s: now_s,
                    };
                }
                None
            }
        }
    }
}

impl super::OrthoglideApp {
    /// Kiosk mode: the tour moves the target unless a visitor has the app.
    pub(super) fn run_kiosk(&mut self, ctx: &egui::Context) {
        if !self.view.kiosk {
            return;
        }
        let now_s = ctx.input(|i| i.time);
        // Any sign of a visitor: a press, a held button, a move, the wheel, a pinch, a key.
        let touched = ctx.input(|i| {
            i.pointer.any_pressed()
                || i.pointer.any_down()
                || i.events.iter().any(|e| {
                    matches!(
                        e,
                        egui::Event::Key { .. }
                            | egui::Event::Touch { .. }
                            | egui::Event::PointerMoved(_)
                            | egui::Event::MouseWheel { .. }
                            | egui::Event::Zoom(_)
                    )
                })
        });
        let target = self.settings.to_m;
        let kiosk = self.kiosk.get_or_insert_with(|| Kiosk::new(target, now_s));
        let next = kiosk.step(now_s, touched, target, self.settings.duration_s);
        if !kiosk.visitor_active() {
            self.view.presentation = true;
            self.view.playing = true;
            self.view.looping = true;
        }
        if let Some(target) = next {
            self.propose_target(target);
            // A pose this robot cannot take (its parameters came from a link): on to the next.
            if self.status.refusal().is_some()
                && let Some(kiosk) = &mut self.kiosk
            {
                kiosk.skip(now_s, self.settings.to_m);
            }
        }
        ctx.request_repaint();
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::{CaseSpec, Comparison, MotionRequest, RobotParams};

    #[test]
    fn every_leg_of_the_tour_plans_in_both_modes() {
        let params = RobotParams::default();
        for (k, from) in TOUR_M.iter().enumerate() {
            let to = TOUR_M[(k + 1) % TOUR_M.len()];
            for start in [[0.0; 3], *from] {
                let request = MotionRequest {
                    from_m: Vec3::from(start),
                    to_m: Vec3::from(to),
                    ..MotionRequest::paper()
                };
                Comparison::run(&params, &request, &CaseSpec::PAPER)
                    .unwrap_or_else(|err| panic!("{start:?} -> {to:?}: {err}"));
            }
        }
    }

    #[test]
    fn the_tour_glides_shows_and_yields_to_a_visitor() {
        let home = Vec3::zeros();
        let mut kiosk = Kiosk::new(home, 0.0);
        // Half way through the glide: half way there, eased.
        let mid = kiosk.step(0.5 * GLIDE_S, false, home, 1.0).unwrap();
        let first = Vec3::from(TOUR_M[0]);
        assert!((mid - 0.5 * first).amax() < 1e-3, "{mid:?}");
        assert_eq!(kiosk.phase_name(), "glide");
        assert_eq!(kiosk.step(GLIDE_S, false, mid, 1.0), Some(first));
        assert_eq!(kiosk.phase_name(), "show");
        // Shown twice, then off to the next pose.
        assert_eq!(kiosk.step(GLIDE_S + 1.0, false, first, 1.0), None);
        assert_eq!(kiosk.step(GLIDE_S + 2.0, false, first, 1.0), None);
        assert!(kiosk.step(GLIDE_S + 2.0 + 0.1, false, first, 1.0).is_some());
        // A touch stops the tour until a quiet minute has passed.
        assert_eq!(kiosk.step(10.0, true, first, 1.0), None);
        assert!(kiosk.visitor_active());
        assert_eq!(kiosk.phase_name(), "visitor");
        assert_eq!(
            kiosk.step(10.0 + IDLE_RESUME_S - 1.0, false, first, 1.0),
            None
        );
        kiosk.step(10.0 + IDLE_RESUME_S, false, first, 1.0);
        assert!(!kiosk.visitor_active());
        let resumed = kiosk.step(10.0 + IDLE_RESUME_S + GLIDE_S, false, first, 1.0);
        assert_eq!(resumed, Some(Vec3::from(TOUR_M[1])));
    }
}
