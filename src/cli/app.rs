//! `orthoglide` with no subcommand (or `orthoglide app`): the interactive app in a native window.

use clap::Args;

use super::CliError;
use crate::app::OrthoglideApp;

#[derive(Args, Default)]
pub(super) struct AppArgs {
    /// Start from a shared state: the query part of a link, e.g. "to=-0.1,0.07,-0.11&duration=1".
    #[arg(long, value_name = "QUERY", default_value = "")]
    state: String,
}

/// Why there can be no window, where that is knowable before trying.
fn missing_display() -> Option<&'static str> {
    let unix_without_windows = cfg!(all(unix, not(target_os = "macos")));
    let no_display =
        std::env::var_os("DISPLAY").is_none() && std::env::var_os("WAYLAND_DISPLAY").is_none();
    (unix_without_windows && no_display).then_some(
        "no display (neither DISPLAY nor WAYLAND_DISPLAY is set): the native window cannot open here; \
         run ./scripts/run.sh for the browser app, or `orthoglide render` for PNG frames",
    )
}

pub(super) fn run(args: &AppArgs) -> Result<(), CliError> {
    if let Some(reason) = missing_display() {
        return Err(CliError(reason.into()));
    }
    let options = eframe::NativeOptions {
        viewport: egui::ViewportBuilder::default()
            .with_title("Orthoglide Balance Lab")
            .with_inner_size([1400.0, 900.0]),
        ..Default::default()
    };
    let query = args.state.clone();
    eframe::run_native(
        "Orthoglide Balance Lab",
        options,
        Box::new(move |cc| Ok(Box::new(OrthoglideApp::new(cc, &query, None)))),
    )
    .map_err(|err| CliError(format!("the window could not open: {err}")))
}
