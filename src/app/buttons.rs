//! The app's two button looks: a framed toggle, and a framed choice among values (tabs, planes),
//! so that every option reads as something to press, not as plain text.

/// A button that stays on while `on`, framed either way: unframed, an off toggle read as plain
/// text beside the bar's buttons.
pub(super) fn toggle(ui: &mut egui::Ui, on: bool, text: &str) -> egui::Response {
    ui.add(
        egui::Button::new(text)
            .selected(on)
            .frame_when_inactive(true),
    )
}

/// One option of a set (a tab, a plane): framed, filled when it is the current one, and a click
/// makes it so.
pub(super) fn choice<T: PartialEq>(
    ui: &mut egui::Ui,
    current: &mut T,
    value: T,
    text: &str,
) -> egui::Response {
    let mut response = toggle(ui, *current == value, text);
    if response.clicked() && *current != value {
        *current = value;
        response.mark_changed();
    }
    response
}
