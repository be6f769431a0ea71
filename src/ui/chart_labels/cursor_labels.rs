//! Where the cursor's value labels stand in time, which every other label keeps clear of.

/// Where the cursor's value labels stand in time: beside the cursor at `t_s`, to its right or
/// left, `width_s` wide (the widest of them, with its clearance from the line), from `from_s`.
/// The labels and everything kept off them (`peak_label_place`, `constant_label_place`,
/// `LabelRoom`) read their place from here.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(in crate::ui) struct CursorLabels {
    pub(in crate::ui) t_s: f64,
    pub(in crate::ui) right: bool,
    pub(super) width_s: f64,
    pub(super) from_s: f64,
}

impl CursorLabels {
    /// Right of the cursor in the first half of the motion and left in the second, unless
    /// they would run past the plot's edge (`time_s`) there and fit on the other side: at the
    /// middle of a narrow chart, "peak 0.03282 N m" lost its unit at the right edge. Where they
    /// fit on neither, on the side with more room, moved in to end at the plot's edge (over the
    /// cursor's line, which the halos interrupt less than a cut unit would).
    pub(in crate::ui) fn beside(
        t_s: f64,
        duration_s: f64,
        width_s: f64,
        time_s: (f64, f64),
    ) -> Self {
        let (room_left, room_right) = (t_s - time_s.0, time_s.1 - t_s);
        let right = match (room_right >= width_s, room_left >= width_s) {
            (true, true) => t_s <= 0.5 * duration_s,
            (false, false) => room_right >= room_left,
            (fits_right, _) => fits_right,
        };
        Self::moved_in(t_s, right, width_s, time_s)
    }

    /// On the `right` (or left) side of the cursor, where they fit there inside the plot's
    /// `time_s`; `None` where they would run past its edge.
    pub(in crate::ui) fn on_side(
        t_s: f64,
        right: bool,
        width_s: f64,
        time_s: (f64, f64),
    ) -> Option<Self> {
        let room_s = if right {
            time_s.1 - t_s
        } else {
            t_s - time_s.0
        };
        (room_s >= width_s).then(|| Self::moved_in(t_s, right, width_s, time_s))
    }

    /// On the given side, moved in to end at the plot's edge where they would run past it.
    fn moved_in(t_s: f64, right: bool, width_s: f64, time_s: (f64, f64)) -> Self {
        let from_s = if right {
            t_s.min(time_s.1 - width_s)
        } else {
            (t_s - width_s).max(time_s.0)
        };
        Self {
            t_s,
            right,
            width_s,
            from_s,
        }
    }

    /// The times they take.
    pub(in crate::ui) fn span_s(&self) -> (f64, f64) {
        (self.from_s, self.from_s + self.width_s)
    }
}
