//! Orthoglide Balance Lab: shaking-force balancing of the Orthoglide, from physics to pixels.

pub mod export;
pub mod physics;
pub mod render;
pub mod scene;
pub mod ui;

#[cfg(not(target_arch = "wasm32"))]
pub mod figure;

#[cfg(not(target_arch = "wasm32"))]
pub mod cli;
