//! The key to a frame: what its marks mean, with or without the frame itself.

use super::{CaseView, RobotLook, SceneOptions, arrows, case_views, payload};
use crate::physics::Comparison;
use crate::scene::palette;
use crate::scene::{LegendEntry, Swatch};

/// The legend's rows for `cases` drawn with `options` (the arrows at `arrow_scale`):
/// what the picture's marks mean.
pub(super) fn legend_rows(
    cases: &[CaseView],
    options: &SceneOptions,
    arrow_scale: Option<arrows::ArrowScale>,
    payload_kg: f64,
) -> Vec<LegendEntry> {
    // Each robot drawn carries its ball and its arrow: with two, "the" centre of mass beside
    // two balls read as one; with one, "arrows at each COM" spoke of a second arrow nowhere to
    // be seen.
    let only_robot = match options.robots.as_slice() {
        [(only, _)] => Some(*only),
        _ => None,
    };
    let mut rows = vec![LegendEntry {
        // Named as the view labels it: "COM" over the ball, and "common centre of mass" here,
        // left a newcomer to match the two; "each robot's common centre" read as a
        // contradiction.
        text: if only_robot.is_some() {
            "COM: the centre of mass of all moving parts".into()
        } else {
            "COM: the solid robot's centre of mass (all moving parts); the translucent robot's \
             as a halo"
                .into()
        },
        colour: palette::COM,
        swatch: Swatch::Marker,
    }];
    if let Some(scale) = arrow_scale {
        let colour_of = |index: usize| cases.get(index).map_or(palette::TEXT, |c| c.colour);
        let (text, first, last) = match only_robot {
            Some(only) => ("arrow at the COM, in the case's colour", only, only),
            None => (
                "arrows at each COM, in the case's colour (the translucent robot's wider)",
                0,
                cases.len().saturating_sub(1),
            ),
        };
        rows.push(LegendEntry {
            text: format!("{text}: shaking force F ({})", arrows::scale_text(scale)),
            colour: colour_of(first),
            swatch: Swatch::Arrows(colour_of(last)),
        });
    }
    for (index, case) in cases.iter().enumerate() {
        let ghost = options
            .robots
            .iter()
            .any(|&(i, look)| i == index && look == RobotLook::Ghost);
        let suffix = if ghost { " (translucent robot)" } else { "" };
        rows.push(LegendEntry {
            text: format!("{}: platform path{suffix}", case.name),
            colour: case.colour,
            swatch: Swatch::Line,
        });
        rows.push(LegendEntry {
            text: format!("{}: COM path", case.name),
            colour: case.colour,
            swatch: Swatch::Dots,
        });
    }
    rows.extend(payload::legend_row(payload_kg));
    rows
}

/// The legend a frame of `comparison` drawn with `options` would carry, without building the
/// frame: for a key shown outside the 3D view.
pub fn comparison_legend(comparison: &Comparison, options: &SceneOptions) -> Vec<LegendEntry> {
    let views = case_views(comparison);
    let arrow_scale = options
        .show_force_arrows
        .then(|| arrows::scale_for(&views, &options.robots))
        .flatten();
    legend_rows(
        &views,
        options,
        arrow_scale,
        comparison.params.masses.payload_kg,
    )
}
