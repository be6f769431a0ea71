//! The `orthoglide` binary: the CLI (and native window) natively, the web app in the browser.

#[cfg(not(target_arch = "wasm32"))]
fn main() {
    std::process::exit(orthoglide::cli::main());
}

#[cfg(target_arch = "wasm32")]
fn main() {
    orthoglide::web::start();
}
