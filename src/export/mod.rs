//! Output formats for a comparison: a text summary, JSON (the contract for other tools) and CSV.

pub mod csv;
pub mod json;
pub mod sweeps;
pub mod table;

fn triple(v: &crate::physics::Vec3) -> [f64; 3] {
    [v.x, v.y, v.z]
}
