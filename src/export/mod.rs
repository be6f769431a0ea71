//! Output formats for a comparison: a text summary, JSON (the contract for other tools) and CSV.

pub mod csv;
pub mod json;
pub mod table;

use std::str::FromStr;

/// Which writer `simulate` uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    Table,
    Json,
    Csv,
}

impl FromStr for Format {
    type Err = String;

    fn from_str(text: &str) -> Result<Self, Self::Err> {
        match text {
            "table" => Ok(Format::Table),
            "json" => Ok(Format::Json),
            "csv" => Ok(Format::Csv),
            other => Err(format!(
                "unknown format '{other}' (expected table, json or csv)"
            )),
        }
    }
}

fn triple(v: &crate::physics::Vec3) -> [f64; 3] {
    [v.x, v.y, v.z]
}
