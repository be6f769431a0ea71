//! What differs between the browser and a native window: downloads, the page URL, full screen.
//!
//! Each target has one module with the same functions; exactly one is compiled.

#[cfg(not(target_arch = "wasm32"))]
mod native;
#[cfg(target_arch = "wasm32")]
mod web;

#[cfg(not(target_arch = "wasm32"))]
pub use native::*;
#[cfg(target_arch = "wasm32")]
pub use web::*;
