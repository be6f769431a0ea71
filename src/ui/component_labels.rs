//! Which curve of a chart of components is x, y or z: a letter beside each pair of curves, where
//! that pair stands apart from the other two.
//!
//! Six curves (three components of two cases) told apart by dash style alone were a puzzle: the
//! key under the time axis is small, and a dotted and a dashed line 2 pt wide look alike from a
//! few metres away. The letter goes where its curves leave the most room, and stays there while
//! the cursor moves, so that nothing jumps during a playback.

use egui_plot::PlotPoint;

use super::chart_marks::thinning_stride;
use super::charts::{CaseSeries, ChartKind};
use super::colour32;
use super::halo_label::{HALO_PT, HaloLabel};
use crate::scene::palette;

/// The gap between a letter and its curves, in points.
const LIFT_PT: f64 = 2.0;

/// The components' names, as the letters write them.
const LETTERS: [&str; 3] = ["x", "y", "z"];

/// A component's two cases at one time: the lowest and the highest of their values.
pub(super) type Band = (f64, f64);

/// The cases' values of the three components at one sample time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Bands {
    pub(super) t_s: f64,
    pub(super) xyz: [Band; 3],
}

/// The room a letter has on a chart, in plot units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct LetterRoom {
    /// A letter's width and height, its halo included.
    pub(super) size: (f64, f64),
    /// The gap kept between a letter and its own curves.
    pub(super) lift: f64,
    /// The times a letter may stand at (its centre): inside the plot, clear of its edges.
    pub(super) time_s: (f64, f64),
    /// The values a letter may take: the plot's bottom and its top under the legend.
    pub(super) value: (f64, f64),
}

/// Where a component's letter goes: centred on `t_s`, its near edge `lift` from its curves at
/// `value`, above them or below.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct LetterPlace {
    pub(super) t_s: f64,
    pub(super) value: f64,
    pub(super) above: bool,
}

impl LetterPlace {
    /// The value of the letter's centre, for a letter `height` tall.
    pub(super) fn centre_value(&self, height: f64, lift: f64) -> f64 {
        let offset = lift + height / 2.0;
        if self.above {
            self.value + offset
        } else {
            self.value - offset
        }
    }
}

/// The room beside `component`'s band at one sample: from its top up to the nearest band or
/// the plot's top above it, and from its bottom down to the nearest below.
fn room_beside(bands: &Bands, component: usize, value_range: (f64, f64)) -> (f64, f64) {
    let (low, high) = bands.xyz[component];
    let mut up_to = value_range.1;
    let mut down_to = value_range.0;
    for (other, &(other_low, other_high)) in bands.xyz.iter().enumerate() {
        if other == component {
            continue;
        }
        if other_low >= high {
            up_to = up_to.min(other_low);
        } else if other_high <= low {
            down_to = down_to.max(other_high);
        } else {
            // The bands overlap here: no room on either side.
            return (0.0, 0.0);
        }
    }
    (up_to - high, low - down_to)
}

/// Each component's letter place, or `None` where a chart has no samples in `room`'s times.
///
/// A component's best sample is the one with the most room on both sides of its curves (up to
/// a letter and a half's worth each): on the letter's side for the letter, and on the other
/// side so that no curve close under a letter written above its own reads as the letter's.
/// A tie goes to the sample nearer four fifths of the way, where a reader's eye ends a curve,
/// and not the middle, where the time cursor stands when the app opens; room is rounded to a
/// tenth of a letter for the tie, so that a flat stretch does not hand the letter to the plot's
/// edge by a rounding error. Each letter takes a time of its own, a letter and a half wide
/// apart, so that no two share a gap between curves; the component with the least room chooses
/// first, as it has the fewest good places.
pub(super) fn letter_places(samples: &[Bands], room: LetterRoom) -> [Option<LetterPlace>; 3] {
    let (width, height) = room.size;
    let cap = 1.5 * (height + room.lift);
    let preferred_s = room.time_s.0 + 0.8 * (room.time_s.1 - room.time_s.0);
    let best = |component: usize, taken: &[f64]| -> Option<(f64, LetterPlace)> {
        samples
            .iter()
            .filter(|s| s.t_s >= room.time_s.0 && s.t_s <= room.time_s.1)
            .filter(|s| taken.iter().all(|t| (s.t_s - t).abs() >= 1.5 * width))
            .map(|s| {
                let (above, below) = room_beside(s, component, room.value);
                let (low, high) = s.xyz[component];
                let place = LetterPlace {
                    t_s: s.t_s,
                    value: if above >= below { high } else { low },
                    above: above >= below,
                };
                let room = (above.min(cap) + below.min(cap)) / (0.1 * height);
                (room.floor(), -(s.t_s - preferred_s).abs(), place)
            })
            .max_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)))
            .map(|(room, _, place)| (room, place))
    };
    let mut places = [None; 3];
    let mut taken = Vec::with_capacity(3);
    let mut left: Vec<usize> = (0..3).collect();
    while let Some((i, component, place)) = left
        .iter()
        .enumerate()
        .filter_map(|(i, &component)| best(component, &taken).map(|best| (i, component, best)))
        .min_by(|a, b| a.2.0.total_cmp(&b.2.0))
        .map(|(i, component, (_, place))| (i, component, place))
    {
        taken.push(place.t_s);
        places[component] = Some(place);
        left.remove(i);
    }
    places
}

/// The cases' bands at the samples a curve is drawn through (the cases of a comparison share
/// their sample times; a case sampled otherwise is left out of the bands).
fn bands(kind: ChartKind, cases: &[CaseSeries]) -> Vec<Bands> {
    let Some(first) = cases.first() else {
        return Vec::new();
    };
    let same_times: Vec<&CaseSeries> = cases
        .iter()
        .filter(|case| case.samples.len() == first.samples.len())
        .collect();
    (0..first.samples.len())
        .step_by(thinning_stride(first.samples.len()))
        .filter_map(|i| {
            let mut xyz = [(f64::INFINITY, f64::NEG_INFINITY); 3];
            for case in &same_times {
                let v = kind.components(case.samples.get(i)?)?;
                for (band, value) in xyz.iter_mut().zip([v.x, v.y, v.z]) {
                    *band = (band.0.min(value), band.1.max(value));
                }
            }
            Some(Bands {
                t_s: first.samples[i].t_s,
                xyz,
            })
        })
        .collect()
}

/// Writes x, y and z beside their curves on a chart of components, `legend_pt` of its top
/// kept for the legend.
pub(super) fn draw_letters(
    plot: &mut egui_plot::PlotUi,
    kind: ChartKind,
    cases: &[CaseSeries],
    legend_pt: f32,
) {
    if !kind.has_components() {
        return;
    }
    let [per_pt_s, per_pt_value] = plot.transform().dvalue_dpos().map(f64::abs);
    // In body text, a size over the peak labels': one letter small and light was easy to miss.
    let font = egui::TextStyle::Body.resolve(&plot.ctx().global_style());
    let letter_pt = plot.ctx().fonts_mut(|fonts| {
        fonts
            .layout_no_wrap("x".to_owned(), font, egui::Color32::PLACEHOLDER)
            .size()
    }) + egui::Vec2::splat(2.0 * HALO_PT);
    let width = f64::from(letter_pt.x) * per_pt_s;
    let height = f64::from(letter_pt.y) * per_pt_value;
    let lift = LIFT_PT * per_pt_value;
    let bounds = plot.plot_bounds();
    // Half a letter and a little air from either side edge.
    let edge_s = 0.5 * width + 4.0 * per_pt_s;
    let room = LetterRoom {
        size: (width, height),
        lift,
        time_s: (bounds.min()[0] + edge_s, bounds.max()[0] - edge_s),
        value: (
            bounds.min()[1],
            bounds.max()[1] - f64::from(legend_pt) * per_pt_value,
        ),
    };
    let places = letter_places(&bands(kind, cases), room);
    for (letter, place) in LETTERS.iter().zip(places) {
        let Some(place) = place else { continue };
        let at = PlotPoint::new(place.t_s, place.centre_value(height, lift));
        plot.add(
            HaloLabel::new(
                ("component letter", *letter),
                at,
                (*letter).to_string(),
                colour32(palette::TEXT),
                egui::Align2::CENTER_CENTER,
            )
            .in_style(egui::TextStyle::Body),
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const ROOM: LetterRoom = LetterRoom {
        size: (0.04, 1.0),
        lift: 0.2,
        time_s: (0.05, 0.95),
        value: (-10.0, 30.0),
    };

    /// 101 samples over one second, each component's two cases `spread` apart round `curve`.
    fn sampled(curves: [fn(f64) -> f64; 3], spread: f64) -> Vec<Bands> {
        (0..=100)
            .map(|i| {
                let t_s = f64::from(i) / 100.0;
                Bands {
                    t_s,
                    xyz: curves.map(|curve| (curve(t_s), curve(t_s) + spread)),
                }
            })
            .collect()
    }

    /// A letter's box, as `letter_places` promises it: centred on its time, `lift` off its band.
    fn letter_box(place: LetterPlace) -> ((f64, f64), (f64, f64)) {
        let centre = place.centre_value(ROOM.size.1, ROOM.lift);
        let (half_w, half_h) = (ROOM.size.0 / 2.0, ROOM.size.1 / 2.0);
        (
            (place.t_s - half_w, place.t_s + half_w),
            (centre - half_h, centre + half_h),
        )
    }

    /// Whether a letter's box keeps clear of every curve of the other components, checked on
    /// each sample under the letter.
    fn clear_of_other_curves(samples: &[Bands], component: usize, place: LetterPlace) -> bool {
        let ((from_s, to_s), (bottom, top)) = letter_box(place);
        samples
            .iter()
            .filter(|s| s.t_s >= from_s && s.t_s <= to_s)
            .all(|s| {
                s.xyz
                    .iter()
                    .enumerate()
                    .filter(|&(other, _)| other != component)
                    .all(|(_, &(low, high))| high <= bottom || low >= top)
            })
    }

    #[test]
    fn level_curves_get_a_letter_each_in_their_gaps() {
        // The actuator forces of the paper's motion: about -3, 1 and 20 N.
        let samples = sampled([|_| -3.0, |_| 1.0, |_| 20.0], 0.5);
        let places = letter_places(&samples, ROOM);
        let [x, y, z] = places.map(|p| p.expect("every component has its letter"));
        // z, on top, has the plot's top above it (10 N) against 18.5 N below: below.
        assert!(!z.above && z.value == 20.0, "{z:?}");
        // y, between: 19 N above it against 3.5 N below.
        assert!(y.above && y.value == 1.5, "{y:?}");
        // x, lowest: 3.5 N up to y against 7 N down to the plot's bottom.
        assert!(!x.above && x.value == -3.0, "{x:?}");
        for (component, place) in [x, y, z].into_iter().enumerate() {
            assert!(
                clear_of_other_curves(&samples, component, place),
                "{place:?}"
            );
        }
        // Each at a time of its own.
        for (a, b) in [(x, y), (y, z), (x, z)] {
            assert!((a.t_s - b.t_s).abs() >= 1.5 * ROOM.size.0, "{a:?} {b:?}");
        }
    }

    #[test]
    fn crossing_curves_are_labelled_where_they_stand_apart() {
        // x and y cross at t = 0.5 and are 8 apart at either end; z lies far above both.
        let samples = sampled([|t| 8.0 * t - 4.0, |t| 4.0 - 8.0 * t, |_| 25.0], 0.0);
        let places = letter_places(&samples, ROOM);
        for component in [0, 1] {
            let place = places[component].expect("a letter");
            // Where it stands, the other curve is at least a letter and its gap away from its
            // own, on either side: the letter cannot be read as the other's.
            let gap = (16.0 * place.t_s - 8.0).abs();
            assert!(
                gap >= ROOM.size.1 + ROOM.lift,
                "component {component}'s letter near the crossing: {place:?}"
            );
            assert!(
                clear_of_other_curves(&samples, component, place),
                "{place:?}"
            );
        }
    }

    #[test]
    fn a_letter_stays_inside_the_plot_and_its_times() {
        // Everything at zero but a short bulge of z in the middle.
        let samples = sampled(
            [
                |_| 0.0,
                |_| 0.0,
                |t| if (0.4..=0.6).contains(&t) { 6.0 } else { 0.0 },
            ],
            0.0,
        );
        for place in letter_places(&samples, ROOM).into_iter().flatten() {
            let ((from_s, to_s), (bottom, top)) = letter_box(place);
            assert!(from_s >= ROOM.time_s.0 - ROOM.size.0 && to_s <= ROOM.time_s.1 + ROOM.size.0);
            assert!(bottom >= ROOM.value.0 && top <= ROOM.value.1, "{place:?}");
        }
        // z finds its letter on the bulge, above it.
        let z = letter_places(&samples, ROOM)[2].expect("z's letter");
        assert!(
            (0.4..=0.6).contains(&z.t_s) && z.above && z.value == 6.0,
            "{z:?}"
        );
    }

    #[test]
    fn no_samples_in_the_plot_no_letters() {
        let samples = sampled([|_| 0.0, |_| 1.0, |_| 2.0], 0.0);
        let outside = LetterRoom {
            time_s: (2.0, 3.0),
            ..ROOM
        };
        assert_eq!(letter_places(&samples, outside), [None; 3]);
    }
}
