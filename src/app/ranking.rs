//! Every profile of the core in both planning modes, ranked by peak force for the current motion.

use super::settings::Settings;
use crate::physics::{CaseResult, CaseSpec, CaseSummary, PlanningMode, Profile};

/// One row of the ranking.
#[derive(Debug, Clone, PartialEq)]
pub struct RankRow {
    /// The planning mode and profile.
    pub case: CaseSpec,
    /// The case's figures, or why it cannot be planned (its solver failed).
    pub summary: Result<CaseSummary, String>,
}

/// Rows sorted by peak force; unplannable cases last.
pub fn rank(settings: &Settings) -> Vec<RankRow> {
    let request = settings.request();
    let mut rows: Vec<RankRow> = PlanningMode::ALL
        .iter()
        .flat_map(|&mode| Profile::catalogue().map(move |profile| CaseSpec { mode, profile }))
        .map(|case| RankRow {
            case,
            summary: CaseResult::simulate(&settings.params, &request, &case)
                .map(|result| result.summary)
                .map_err(|err| err.to_string()),
        })
        .collect();
    rows.sort_by(|a, b| match (&a.summary, &b.summary) {
        (Ok(sa), Ok(sb)) => sa.peak_force_n.total_cmp(&sb.peak_force_n),
        (Ok(_), Err(_)) => std::cmp::Ordering::Less,
        (Err(_), Ok(_)) => std::cmp::Ordering::Greater,
        (Err(_), Err(_)) => std::cmp::Ordering::Equal,
    });
    rows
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
}
