//! The live solver: re-solves both cases on every change, reusing sample buffers, and keeps the
//! last valid solution when a change is refused.

use super::settings::Settings;
use crate::physics::sampling::simulate_into;
use crate::physics::{CaseResult, Comparison, PhysicsError, Sample};

#[derive(Default)]
pub(super) struct LiveSolver {
    spare: Vec<Vec<Sample>>,
}

impl LiveSolver {
    /// Solves `settings`; on error nothing the caller holds is touched.
    pub(super) fn solve(&mut self, settings: &Settings) -> Result<Comparison, PhysicsError> {
        let request = settings.request();
        let mut cases = Vec::with_capacity(settings.cases.len());
        for spec in &settings.cases {
            let mut samples = self.spare.pop().unwrap_or_default();
            if let Err(err) = simulate_into(&settings.params, &request, spec, &mut samples) {
                self.spare.push(samples);
                self.recycle_cases(cases);
                return Err(err);
            }
            cases.push(CaseResult::from_samples(spec, samples));
        }
        Ok(Comparison {
            params: settings.params,
            request,
            cases,
        })
    }

    /// Hands a superseded solution's buffers back for the next solve.
    pub(super) fn recycle(&mut self, old: Comparison) {
        self.recycle_cases(old.cases);
    }

    fn recycle_cases(&mut self, cases: Vec<CaseResult>) {
        self.spare
            .extend(cases.into_iter().map(|case| case.samples));
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::Vec3;

    #[test]
    fn a_refused_change_leaves_a_usable_solver() {
        let mut solver = LiveSolver::default();
        let good = solver.solve(&Settings::default()).unwrap();
        let bad = Settings {
            to_m: Vec3::new(0.3, 0.3, 0.3),
            ..Settings::default()
        };
        assert!(solver.solve(&bad).is_err());
        solver.recycle(good.clone());
        let again = solver.solve(&Settings::default()).unwrap();
        assert_eq!(again, good);
    }
}
