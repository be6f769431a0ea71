//! Orthoglide Balance Lab: shaking-force balancing of the Orthoglide, from physics to pixels.

pub mod export;
pub mod physics;

#[cfg(not(target_arch = "wasm32"))]
pub mod cli;
