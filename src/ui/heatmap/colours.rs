//! The map's colours: which reduction they show, the diverging scale fitted to the map's range,
//! and a colour of its own for each way a cell can fail.

use egui::Color32;

use crate::physics::map::ReductionMap;
use crate::physics::sampling::Detail;
use crate::physics::summary::Figure;
use crate::physics::sweep::{Status, SweepPoint};
use crate::ui::wording;

/// Which reduction the colours show.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum MapQuantity {
    /// Of the peak shaking force.
    #[default]
    Force,
    /// Of the peak shaking moment.
    Moment,
    /// Of the peak actuator power: what the balance costs the actuators (mostly an increase).
    ActuatorPower,
}

impl MapQuantity {
    /// All three, in the order the map offers them.
    pub const ALL: [MapQuantity; 3] = [
        MapQuantity::Force,
        MapQuantity::Moment,
        MapQuantity::ActuatorPower,
    ];

    /// Its word in links (`show=actuator-power`), as the command line's `--quantity` spells it.
    pub fn name(self) -> &'static str {
        match self {
            MapQuantity::Force => "force",
            MapQuantity::Moment => "moment",
            MapQuantity::ActuatorPower => "actuator-power",
        }
    }

    /// The figure in the headline's words: "peak shaking force", "peak moment", "peak actuator
    /// power".
    pub fn figure(self) -> &'static str {
        match self {
            MapQuantity::Force => wording::PEAK_FORCE,
            MapQuantity::Moment => wording::PEAK_MOMENT,
            MapQuantity::ActuatorPower => wording::PEAK_ACTUATOR_POWER,
        }
    }

    /// A cell's change in the headline's words: a reduction of a load is better or worse
    /// ("peak shaking force 32.1 % lower", "+8.0 % (worse than the baseline)"), the actuators'
    /// power a cost, neither ("peak actuator power 7.3 % higher"), as the headline says it.
    pub fn worded(self, reduction_percent: f64) -> String {
        self.worded_as(self.figure(), reduction_percent)
    }

    /// [`Self::worded`] with `what` for the figure's name ("" leaves "7.3 % higher" after a
    /// space): the same way of saying the change, where the name was said before.
    pub fn worded_as(self, what: &str, reduction_percent: f64) -> String {
        match self {
            MapQuantity::Force | MapQuantity::Moment => {
                wording::reduction(what, reduction_percent).0
            }
            MapQuantity::ActuatorPower => wording::change(what, reduction_percent),
        }
    }

    /// The per-case figure of a simulated case's summary that this quantity compares.
    pub fn summary_figure(self) -> Figure {
        match self {
            MapQuantity::Force => Figure::PeakForce,
            MapQuantity::Moment => Figure::PeakMoment,
            MapQuantity::ActuatorPower => Figure::PeakActuatorPower,
        }
    }

    /// What a map must work out for this quantity: the actuators only where it shows them
    /// (they take the map about 1.4 times as long).
    pub fn detail(self) -> Detail {
        match self {
            MapQuantity::Force | MapQuantity::Moment => Detail::Loads,
            MapQuantity::ActuatorPower => Detail::Full,
        }
    }

    /// This quantity's reduction at a point, in %.
    pub fn of(self, point: &SweepPoint) -> Option<f64> {
        match self {
            MapQuantity::Force => point.force_reduction_percent(),
            MapQuantity::Moment => point.moment_reduction_percent(),
            MapQuantity::ActuatorPower => point.actuator_power_reduction_percent(),
        }
    }
}

/// The colour of a failed cell; each status keeps its own so none hides behind another.
pub fn status_colour(status: Status) -> Color32 {
    match status {
        Status::Ok => Color32::WHITE,
        Status::Unreachable => Color32::from_rgb(0x4A, 0x4D, 0x52),
        Status::LeavesReachableSet => Color32::from_rgb(0xA8, 0xA6, 0xA0),
        Status::Singular => Color32::from_rgb(0x7B, 0x3F, 0x98),
    }
}

/// White (no change) towards teal green (lower peaks: balancing pays) or red (higher peaks),
/// for `value` in [-1, 1]; the two ends differ in lightness too, so greyscale keeps the order.
/// Not blue: beside the charts, blue is case 1's colour, and a deep blue cell read as "case 1
/// wins there".
pub fn diverging(value: f64) -> Color32 {
    let v = value.clamp(-1.0, 1.0) as f32;
    let (end, t) = if v >= 0.0 {
        ([0x00, 0x4A, 0x3E], v)
    } else {
        ([0x8C, 0x10, 0x20], -v)
    };
    let mix = |a: u8, b: u8| (f32::from(a) + (f32::from(b) - f32::from(a)) * t).round() as u8;
    Color32::from_rgb(mix(0xF7, end[0]), mix(0xF7, end[1]), mix(0xF7, end[2]))
}

/// The colour bar's range, in % of reduction: the map's own range, so that a map where the
/// method pays off everywhere by 31 to 33 % still shows where it pays most. Zero stays white
/// whenever the range holds it; a range of one sign runs from a pale to a deep shade.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ColourScale {
    /// The lowest reduction on the bar (at its bottom).
    pub low_percent: f64,
    /// The highest reduction on the bar (at its top).
    pub high_percent: f64,
}

impl ColourScale {
    /// The range of the map's reductions, rounded outwards to whole percent.
    pub fn of(map: &ReductionMap, quantity: MapQuantity) -> Self {
        let (low, high) = map
            .cells
            .iter()
            .filter_map(|cell| quantity.of(&cell.point))
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), r| {
                (lo.min(r), hi.max(r))
            });
        if !(low.is_finite() && high.is_finite()) {
            return Self {
                low_percent: -10.0,
                high_percent: 10.0,
            };
        }
        let (low, high) = (low.floor(), high.ceil());
        Self {
            low_percent: low,
            high_percent: if high > low { high } else { low + 1.0 },
        }
    }

    /// The colour of a reduction on this scale.
    pub fn colour(&self, reduction_percent: f64) -> Color32 {
        let (lo, hi) = (self.low_percent, self.high_percent);
        if lo >= 0.0 {
            // All better: from a pale green at the bottom of the range to the deepest at its top.
            diverging(0.15 + 0.85 * (reduction_percent - lo) / (hi - lo))
        } else if hi <= 0.0 {
            diverging(-0.15 - 0.85 * (hi - reduction_percent) / (hi - lo))
        } else {
            diverging(reduction_percent / lo.abs().max(hi))
        }
    }

    /// The reduction at a fraction of the bar's height, 0 at the bottom.
    pub fn at(&self, fraction: f64) -> f64 {
        self.low_percent + fraction * (self.high_percent - self.low_percent)
    }
}
