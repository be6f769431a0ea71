//! The native window's side: files in the working directory, no address bar.

/// Saves bytes for the user as a file in the working directory.
pub fn download(file_name: &str, _mime: &str, bytes: &[u8]) -> Result<String, String> {
    let path = std::path::Path::new(file_name);
    std::fs::write(path, bytes).map_err(|err| format!("{file_name}: {err}"))?;
    let shown = std::fs::canonicalize(path).unwrap_or_else(|_| path.to_path_buf());
    Ok(format!("saved {}", shown.display()))
}

/// A window has no query string.
pub fn initial_query() -> String {
    String::new()
}

/// A window has no address bar to keep in step.
pub fn replace_query(_query: &str) {}

/// A link that opens this state elsewhere: the query alone (`orthoglide app --state` takes it).
pub fn share_link(query: &str) -> String {
    format!("?{query}")
}

/// A window has no live region; the screen reader reads egui's own widgets.
pub fn announce(_text: &str) {}

/// A window has no page load to time from.
pub fn page_time_ms() -> Option<f64> {
    None
}

/// No page waits for the first frame.
pub fn first_frame_done() {}

/// Nor an entry point that a page loads.
pub fn entry_time_ms() -> Option<f64> {
    None
}

/// A window keeps the screen's own pixels: natively the GPU (or lavapipe) draws them.
pub fn draw_page_at(_ctx: &egui::Context, _pixels_per_css_px: f32) {}

/// Nor does a window ever leave them.
pub fn draw_page_at_screen(_ctx: &egui::Context) {}

/// Nothing to keep natively.
pub fn keep_page_at_its_ratio(_ctx: &egui::Context) {}

/// So a window is never at fewer.
pub fn page_at_fewer_pixels() -> bool {
    false
}

/// A window that draws counts as seen (winit stops drawing a minimised one).
pub fn page_visible() -> bool {
    true
}

/// Full screen for presentation mode.
pub fn set_fullscreen(ctx: &egui::Context, on: bool) {
    ctx.send_viewport_cmd(egui::ViewportCommand::Fullscreen(on));
}

/// Whether the window left full screen since the last call: natively Esc reaches the app, which
/// leaves presentation itself.
pub fn fullscreen_left() -> bool {
    false
}

/// Recording the view is the browser's (MediaRecorder); natively `orthoglide render --gif`
/// writes the same frames.
pub struct Recorder;

impl Recorder {
    /// Always refused natively, with what to use instead.
    pub fn start(_file_name: &str) -> Result<Self, String> {
        Err(
            "recording is done in the browser; here use `orthoglide render --frames N --gif FILE` (or --apng)"
                .to_string(),
        )
    }

    /// Never: nothing records natively.
    pub fn has_started(&self) -> bool {
        false
    }

    /// Nothing to stop.
    pub fn stop(self) {}
}
