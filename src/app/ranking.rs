//! Every profile of the core in both planning modes, ranked by peak force for the current motion.

use super::settings::Settings;
use crate::physics::summary::reduction_percent;
use crate::physics::{CaseResult, CaseSpec, CaseSummary, PlanningMode, Profile};
use crate::ui::wording::{self, Way};

/// One row of the ranking.
#[derive(Debug, Clone, PartialEq)]
pub struct RankRow {
    /// The planning mode and profile.
    pub case: CaseSpec,
    /// The case's figures, or why it cannot be planned (its solver failed).
    pub summary: Result<CaseSummary, String>,
}

/// `case` for `settings`' motion and robot.
fn row(settings: &Settings, case: CaseSpec) -> RankRow {
    RankRow {
        case,
        summary: CaseResult::simulate(&settings.params, &settings.request(), &case)
            .map(|result| result.summary)
            .map_err(|err| err.to_string()),
    }
}

/// Rows sorted by peak force; unplannable cases last.
pub fn rank(settings: &Settings) -> Vec<RankRow> {
    let mut rows: Vec<RankRow> = PlanningMode::ALL
        .iter()
        .flat_map(|&mode| Profile::catalogue().map(move |profile| CaseSpec { mode, profile }))
        .map(|case| row(settings, case))
        .collect();
    rows.sort_by(|a, b| match (&a.summary, &b.summary) {
        (Ok(sa), Ok(sb)) => sa.peak_force_n.total_cmp(&sb.peak_force_n),
        (Ok(_), Err(_)) => std::cmp::Ordering::Less,
        (Err(_), Ok(_)) => std::cmp::Ordering::Greater,
        (Err(_), Err(_)) => std::cmp::Ordering::Equal,
    });
    rows
}

/// How much of a com-line/bang-bang reduction the profile alone gives, and how much planning in
/// COM space adds, both against the same baseline, in %.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Lesson {
    /// platform-line/bang-bang against the baseline.
    pub profile_percent: f64,
    /// com-line/bang-bang against the baseline.
    pub total_percent: f64,
}

impl Lesson {
    /// What planning in COM space adds to the bang-bang profile, in percentage points.
    pub fn planning_points(&self) -> f64 {
        self.total_percent - self.profile_percent
    }

    /// The lesson in the headline's words: "bang-bang on the COM line lowers the peak shaking
    /// force by 32.1 %; the bang-bang profile alone, on the platform line, lowers it by 27.5 %,
    /// so planning in COM space adds 4.6 points." ("Of com-line/bang-bang's \u{2212}32.1 % peak
    /// force, ..." left a newcomer parsing signs, and the cases' code names read as code.)
    pub fn sentence(&self) -> String {
        format!(
            "bang-bang on the COM line {}; the bang-bang profile alone, on the platform line, {}, \
             so planning in COM space {}.",
            wording::lowers_by(&format!("the {}", wording::PEAK_FORCE), self.total_percent),
            wording::lowers_by("it", self.profile_percent),
            wording::points_added(self.planning_points()),
        )
    }

    /// The lesson against `baseline`: where case 1 is the bang-bang profile on the platform
    /// line already, the profile has nothing left to give ("the bang-bang profile alone ...
    /// leaves it unchanged" said nothing), and all the change is planning in COM space.
    pub fn sentence_against(&self, baseline: &CaseSpec) -> String {
        if *baseline == CaseSpec::PLATFORM_BANG_BANG {
            format!(
                "the bang-bang profile is case 1's already, so the change is planning in COM \
                 space alone: bang-bang on the COM line {}.",
                wording::lowers_by(&format!("the {}", wording::PEAK_FORCE), self.total_percent)
            )
        } else {
            self.sentence()
        }
    }
}

/// The lesson for `settings`' motion and robot from its two bang-bang cases alone, for the
/// Explain panel, which has no ranking to take them from.
pub fn lesson_for(settings: &Settings, baseline_peak_force_n: f64) -> Option<Lesson> {
    let rows: Vec<RankRow> = PlanningMode::ALL
        .iter()
        .map(|&mode| {
            let profile = Profile::BangBang;
            row(settings, CaseSpec { mode, profile })
        })
        .collect();
    lesson(&rows, baseline_peak_force_n)
}

/// The lesson the ranking holds, against `baseline_peak_force_n`; None where either bang-bang
/// case cannot be planned.
pub fn lesson(rows: &[RankRow], baseline_peak_force_n: f64) -> Option<Lesson> {
    let peak = |mode: PlanningMode| {
        rows.iter()
            .find(|row| row.case.mode == mode && row.case.profile == Profile::BangBang)
            .and_then(|row| row.summary.as_ref().ok())
            .map(|summary| summary.peak_force_n)
    };
    let reduction = |peak: f64| reduction_percent(baseline_peak_force_n, peak);
    Some(Lesson {
        profile_percent: reduction(peak(PlanningMode::PlatformLine)?)?,
        total_percent: reduction(peak(PlanningMode::ComLine)?)?,
    })
}

/// What the ranking says of the actuators: of the profiles that lower the peak shaking force
/// below case 1's, the one that asks the least peak actuator power, with both changes against
/// case 1, in % (positive: lower). The paper's bang-bang lowers the force most and costs the
/// actuators 7 % more; a profile of lower peak speed can lower both.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CostLesson {
    /// The profile and planning mode.
    pub case: CaseSpec,
    /// Its peak shaking force against case 1's.
    pub force_percent: f64,
    /// Its peak actuator power against case 1's.
    pub power_percent: f64,
}

impl CostLesson {
    /// "Of the profiles that lower the peak shaking force, COM line · trapezoidal asks the least
    /// of the actuators: its peak actuator power 11.2 % lower than case 1's, with the peak
    /// shaking force 23.6 % lower."
    ///
    /// Where every such profile costs the actuators more, the sentence says so rather than
    /// call the least increase a saving.
    pub fn sentence(&self) -> String {
        let power = wording::PEAK_ACTUATOR_POWER;
        // The headline's rule for which way a change goes, and when it is none.
        let (verb, change) = match Way::of(self.power_percent) {
            Way::Unchanged => (
                "asks the least of the actuators",
                format!("its {power} the same as case 1's"),
            ),
            Way::Up(lower) => (
                "asks the least of the actuators",
                format!("its {power} {lower:.1} % lower than case 1's"),
            ),
            Way::Down(higher) => (
                "costs the actuators least, and still more than case 1",
                format!("its {power} {higher:.1} % higher than case 1's"),
            ),
        };
        format!(
            "Of the profiles that lower the {}, {} {verb}: {change}, with the {}.",
            wording::PEAK_FORCE,
            self.case.title(),
            wording::reduction(wording::PEAK_FORCE, self.force_percent).0
        )
    }
}

/// The ranking's [`CostLesson`] against case 1's figures `baseline`; None where no profile
/// lowers the peak shaking force.
pub fn cost_lesson(rows: &[RankRow], baseline: &CaseSummary) -> Option<CostLesson> {
    rows.iter()
        .filter_map(|row| Some((row.case, row.summary.as_ref().ok()?)))
        .filter_map(|(case, summary)| {
            Some(CostLesson {
                case,
                force_percent: reduction_percent(baseline.peak_force_n, summary.peak_force_n)?,
                power_percent: reduction_percent(
                    baseline.peak_actuator_power_w,
                    summary.peak_actuator_power_w,
                )?,
            })
        })
        // Lower by more than the headline calls unchanged: the baseline itself is no answer.
        .filter(|lesson| matches!(Way::of(lesson.force_percent), Way::Up(_)))
        .max_by(|a, b| a.power_percent.total_cmp(&b.power_percent))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn com_line_bang_bang_has_the_lowest_peak_force() {
        // 4 is the least peak |s''| of any rest-to-rest profile, and com-line applies it to the COM.
        let rows = rank(&Settings::default());
        assert_eq!(rows.len(), 10);
        assert_eq!(rows[0].case.to_string(), "com-line/bang-bang");
        let forces: Vec<f64> = rows
            .iter()
            .map(|r| r.summary.as_ref().unwrap().peak_force_n)
            .collect();
        assert!(forces.windows(2).all(|w| w[0] <= w[1]));
    }

    #[test]
    fn the_lesson_splits_the_reduction_into_profile_and_planning() {
        let settings = Settings::default();
        let rows = rank(&settings);
        let baseline =
            CaseResult::simulate(&settings.params, &settings.request(), &CaseSpec::PAPER[0])
                .unwrap()
                .summary
                .peak_force_n;
        let lesson = lesson(&rows, baseline).unwrap();
        // The paper's motion: 27.5 % from the profile, 32.1 % in all (the CLI's table).
        assert!((lesson.profile_percent - 27.5).abs() < 0.05, "{lesson:?}");
        assert!((lesson.total_percent - 32.1).abs() < 0.05, "{lesson:?}");
        assert!((lesson.planning_points() - 4.6).abs() < 0.1);
        // The two bang-bang cases alone tell the same.
        assert_eq!(lesson_for(&settings, baseline), Some(lesson));
        assert_eq!(
            lesson.sentence(),
            "bang-bang on the COM line lowers the peak shaking force by 32.1 %; the bang-bang \
             profile alone, on the platform line, lowers it by 27.5 %, so planning in COM space \
             adds 4.6 points."
        );
    }

    #[test]
    fn a_lesson_the_other_way_is_worded_the_other_way() {
        let worse = Lesson {
            profile_percent: 3.0,
            total_percent: -5.04,
        };
        assert_eq!(
            worse.sentence(),
            "bang-bang on the COM line raises the peak shaking force by 5.0 %; the bang-bang \
             profile alone, on the platform line, lowers it by 3.0 %, so planning in COM space \
             costs 8.0 points."
        );
        let even = Lesson {
            profile_percent: 0.01,
            total_percent: 0.03,
        };
        assert_eq!(
            even.sentence(),
            "bang-bang on the COM line leaves the peak shaking force unchanged; the bang-bang \
             profile alone, on the platform line, leaves it unchanged, so planning in COM space \
             adds nothing."
        );
    }

    #[test]
    fn against_a_bang_bang_baseline_the_lesson_is_the_com_lines_alone() {
        let planning_alone = Lesson {
            profile_percent: 0.0,
            total_percent: 6.34,
        };
        assert_eq!(
            planning_alone.sentence_against(&CaseSpec::PLATFORM_BANG_BANG),
            "the bang-bang profile is case 1's already, so the change is planning in COM space \
             alone: bang-bang on the COM line lowers the peak shaking force by 6.3 %."
        );
        // Against any other baseline, the split.
        assert_eq!(
            planning_alone.sentence_against(&CaseSpec::PAPER[0]),
            planning_alone.sentence()
        );
    }

    #[test]
    fn of_the_profiles_that_lower_the_force_the_cost_lesson_names_the_cheapest_for_the_actuators() {
        let settings = Settings::default();
        let request = settings.request();
        // Every profile in both modes, simulated here one by one, and the baseline's figures.
        let simulate = |case: &CaseSpec| {
            CaseResult::simulate(&settings.params, &request, case)
                .expect("the paper's motion")
                .summary
        };
        let baseline = simulate(&CaseSpec::PAPER[0]);
        let lower = |of: f64, baseline: f64| 100.0 * (baseline - of) / baseline;
        let (cheapest, least_w) = PlanningMode::ALL
            .iter()
            .flat_map(|&mode| Profile::catalogue().map(move |profile| CaseSpec { mode, profile }))
            .map(|case| (case, simulate(&case)))
            .filter(|(_, s)| lower(s.peak_force_n, baseline.peak_force_n) >= 0.05)
            .map(|(case, s)| (case, s.peak_actuator_power_w))
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .expect("bang-bang lowers the force");
        let lesson = cost_lesson(&rank(&settings), &baseline).expect("a profile lowers it");
        assert_eq!(lesson.case, cheapest);
        // For the paper's motion: the COM line's trapezoid, its peak speed 1.5 S / T, not
        // bang-bang's 2 S / T.
        assert_eq!(lesson.case.to_string(), "com-line/trapezoidal");
        let power = lower(least_w, baseline.peak_actuator_power_w);
        assert!((lesson.power_percent - power).abs() < 1e-9);
        assert!(power > 5.0, "{power}");
        let force = lower(simulate(&cheapest).peak_force_n, baseline.peak_force_n);
        assert!((lesson.force_percent - force).abs() < 1e-9, "{force}");
        assert_eq!(
            lesson.sentence(),
            format!(
                "Of the profiles that lower the peak shaking force, COM line \u{b7} trapezoidal \
                 asks the least of the actuators: its peak actuator power {power:.1} % lower \
                 than case 1's, with the peak shaking force {force:.1} % lower."
            )
        );
    }

    #[test]
    fn where_every_profile_that_lowers_the_force_costs_more_the_sentence_says_so() {
        let costly = CostLesson {
            case: CaseSpec::PAPER[1],
            force_percent: 32.1,
            power_percent: -7.3,
        };
        assert_eq!(
            costly.sentence(),
            "Of the profiles that lower the peak shaking force, COM line \u{b7} bang-bang costs \
             the actuators least, and still more than case 1: its peak actuator power 7.3 % \
             higher than case 1's, with the peak shaking force 32.1 % lower."
        );
        let even = CostLesson {
            power_percent: 0.01,
            ..costly
        };
        assert!(
            even.sentence().contains(
                "the least of the actuators: its peak actuator power the same as case 1's,"
            ),
            "{}",
            even.sentence()
        );
    }
}
