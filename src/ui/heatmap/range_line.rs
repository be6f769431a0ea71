//! The map's range in one sentence under its title: whether balancing lowers the peak on every
//! cell that solves, and by how much at least and at most.
//!
//! The colour bar spans the map's own range, so on a slice where the method pays 30 to 36 %
//! everywhere its palest cells read as "no gain" to a newcomer; the sentence says it pays in
//! all of them.

use super::MapQuantity;
use crate::physics::map::MapCell;
use crate::ui::wording::Way;

/// "lower in every cell: by 30.4 to 35.8 %", "higher in every cell that solves: by 2.0 to
/// 9.1 %", or "of 81 cells: lower in 40 (by up to 12.0 %), higher in 38 (by up to 7.3 %),
/// unchanged in 3" ("of the 77 cells that solve" where some fail); `None` where no cell has a
/// reduction. To 0.1 %, as the headline: inside the colour bar's ends, which are rounded
/// outwards to whole percent. Lower, higher and unchanged by the headline's own rule.
pub(super) fn range_line(cells: &[MapCell], quantity: MapQuantity) -> Option<String> {
    let (mut lower, mut higher, mut unchanged) = (Vec::new(), Vec::new(), 0_usize);
    for reduction in cells.iter().filter_map(|cell| quantity.of(&cell.point)) {
        match Way::of(reduction) {
            Way::Up(lower_by) => lower.push(lower_by),
            Way::Down(higher_by) => higher.push(higher_by),
            Way::Unchanged => unchanged += 1,
        }
    }
    let solved = lower.len() + higher.len() + unchanged;
    if solved == 0 {
        return None;
    }
    let all_solve = solved == cells.len();
    let every = if all_solve {
        "every cell"
    } else {
        "every cell that solves"
    };
    let most = |values: &[f64]| values.iter().copied().fold(0.0, f64::max);
    let span = |values: &[f64]| {
        let least = values.iter().copied().fold(f64::INFINITY, f64::min);
        let most = most(values);
        if format!("{least:.1}") == format!("{most:.1}") {
            format!("by {most:.1} %")
        } else {
            format!("by {least:.1} to {most:.1} %")
        }
    };
    Some(if lower.len() == solved {
        format!("lower in {every}: {}", span(&lower))
    } else if higher.len() == solved {
        format!("higher in {every}: {}", span(&higher))
    } else if unchanged == solved {
        format!("unchanged in {every}")
    } else {
        let mut parts = vec![if all_solve {
            format!("of {solved} cells:")
        } else {
            format!("of the {solved} cells that solve:")
        }];
        if !lower.is_empty() {
            parts.push(format!(
                "lower in {} (by up to {:.1} %),",
                lower.len(),
                most(&lower)
            ));
        }
        if !higher.is_empty() {
            parts.push(format!(
                "higher in {} (by up to {:.1} %),",
                higher.len(),
                most(&higher)
            ));
        }
        if unchanged > 0 {
            parts.push(format!("unchanged in {unchanged},"));
        }
        parts.join(" ").trim_end_matches(',').to_string()
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::Vec3;
    use crate::physics::sweep::{CasePeaks, Status, SweepPoint};

    /// A solved cell whose case 1 peaks at 10 N and case 2 at `force_n` (the moment alike).
    fn cell(force_n: f64) -> MapCell {
        let peaks = |f: f64| CasePeaks {
            peak_force_n: f,
            peak_moment_nm: f,
            peak_actuator_power_w: None,
        };
        MapCell {
            target_m: Vec3::zeros(),
            point: SweepPoint {
                status: Status::Ok,
                peaks: vec![peaks(10.0), peaks(force_n)],
                error: None,
            },
        }
    }

    fn failed() -> MapCell {
        MapCell {
            target_m: Vec3::zeros(),
            point: SweepPoint {
                status: Status::Unreachable,
                peaks: Vec::new(),
                error: Some("out of reach".into()),
            },
        }
    }

    #[test]
    fn a_slice_that_pays_everywhere_says_so_with_its_least_and_most() {
        // 10 N against 6.96, 6.8 and 6.42 N: 30.4, 32 and 35.8 % lower.
        let cells = [cell(6.96), cell(6.8), cell(6.42)];
        assert_eq!(
            range_line(&cells, MapQuantity::Force).as_deref(),
            Some("lower in every cell: by 30.4 to 35.8 %")
        );
        let mut with_a_failure = cells.to_vec();
        with_a_failure.push(failed());
        assert_eq!(
            range_line(&with_a_failure, MapQuantity::Moment).as_deref(),
            Some("lower in every cell that solves: by 30.4 to 35.8 %")
        );
        assert_eq!(
            range_line(&[cell(6.8), cell(6.799)], MapQuantity::Force).as_deref(),
            Some("lower in every cell: by 32.0 %")
        );
    }

    #[test]
    fn a_mixed_slice_counts_each_way_and_a_worse_one_says_higher() {
        // 12 % lower, 10 % and 3 % higher, and 0.01 % lower, which counts as neither.
        let cells = [cell(8.8), cell(11.0), cell(10.3), cell(9.999)];
        assert_eq!(
            range_line(&cells, MapQuantity::Force).as_deref(),
            Some(
                "of 4 cells: lower in 1 (by up to 12.0 %), higher in 2 (by up to 10.0 %), unchanged in 1"
            )
        );
        assert_eq!(
            range_line(&[cell(11.0), cell(10.3)], MapQuantity::Force).as_deref(),
            Some("higher in every cell: by 3.0 to 10.0 %")
        );
        assert_eq!(
            range_line(&[cell(11.0), cell(9.999)], MapQuantity::Force).as_deref(),
            Some("of 2 cells: higher in 1 (by up to 10.0 %), unchanged in 1")
        );
        assert_eq!(
            range_line(&[cell(9.9999)], MapQuantity::Force).as_deref(),
            Some("unchanged in every cell")
        );
        assert_eq!(
            range_line(&[cell(8.8), cell(11.0), failed()], MapQuantity::Force).as_deref(),
            Some(
                "of the 2 cells that solve: lower in 1 (by up to 12.0 %), higher in 1 (by up to 10.0 %)"
            )
        );
        assert_eq!(range_line(&[failed()], MapQuantity::Force), None);
    }
}
