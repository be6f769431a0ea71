//! Every profile of the core in both planning modes, ranked by peak force for the current motion.

use super::settings::Settings;
use crate::physics::{CaseResult, CaseSpec, PlanningMode, Profile};

/// One row of the ranking.
#[derive(Debug, Clone, PartialEq)]
pub struct RankRow {
    pub case: CaseSpec,
    /// None where this case cannot be planned (its solver failed), with the reason.
    pub peaks: Result<(f64, f64), String>,
}

/// Rows sorted by peak force; unplannable cases last.
pub fn rank(settings: &Settings) -> Vec<RankRow> {
    let request = settings.request();
    let mut rows: Vec<RankRow> = PlanningMode::ALL
        .iter()
        .flat_map(|&mode| Profile::catalogue().map(move |profile| CaseSpec { mode, profile }))
        .map(|case| RankRow {
            case,
            peaks: CaseResult::simulate(&settings.params, &request, &case)
                .map(|result| (result.summary.peak_force_n, result.summary.peak_moment_nm))
                .map_err(|err| err.to_string()),
        })
        .collect();
    rows.sort_by(|a, b| match (&a.peaks, &b.peaks) {
        (Ok((fa, _)), Ok((fb, _))) => fa.total_cmp(fb),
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
        let forces: Vec<f64> = rows.iter().map(|r| r.peaks.as_ref().unwrap().0).collect();
        assert!(forces.windows(2).all(|w| w[0] <= w[1]));
    }
}
