//! Orthoglide Balance Lab: shaking-force balancing of the Orthoglide, from physics to pixels.

pub mod app;
pub mod export;
pub mod parse;
pub use orthoglide_physics as physics;
pub mod render;
pub mod scene;
pub mod ui;
pub mod units;

#[cfg(not(target_arch = "wasm32"))]
pub mod figure;

#[cfg(not(target_arch = "wasm32"))]
pub mod cli;

#[cfg(target_arch = "wasm32")]
pub mod heap;
#[cfg(target_arch = "wasm32")]
pub mod web;
