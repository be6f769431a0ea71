//! Shared argument parsers and the mapping of physics errors onto the flags that caused them.

use crate::physics::{PhysicsError, RobotParams, Vec3};

use super::CliError;

/// `X,Y,Z` in metres; each part must be a finite number.
pub fn parse_vector(text: &str) -> Result<Vec3, String> {
    let parts: Vec<&str> = text.split(',').collect();
    if parts.len() != 3 {
        return Err(format!(
            "expected three comma-separated numbers X,Y,Z, got {}",
            parts.len()
        ));
    }
    let mut values = [0.0; 3];
    for (value, part) in values.iter_mut().zip(&parts) {
        let number: f64 = part
            .trim()
            .parse()
            .map_err(|_| format!("'{}' is not a number", part.trim()))?;
        if !number.is_finite() {
            return Err(format!("'{}' is not a finite number", part.trim()));
        }
        *value = number;
    }
    Ok(Vec3::from(values))
}

/// Loads `--config` or the prototype's defaults.
pub fn load_params(path: Option<&std::path::Path>) -> Result<RobotParams, CliError> {
    let Some(path) = path else {
        return Ok(RobotParams::default());
    };
    let text = std::fs::read_to_string(path)
        .map_err(|err| CliError(format!("--config {}: {err}", path.display())))?;
    RobotParams::from_toml_str(&text)
        .map_err(|err| CliError(format!("--config {}: {err}", path.display())))
}

/// Names the flag behind a physics error, so the message points at what to change.
pub fn flag_error(err: PhysicsError) -> CliError {
    let message = match &err {
        PhysicsError::Pose {
            which: "start",
            source,
        } => format!("--from: {source}"),
        PhysicsError::Pose {
            which: "end",
            source,
        } => format!("--to: {source}"),
        PhysicsError::Param(param) if param.field == "duration" => {
            format!("--duration {}: must be a finite time > 0 s", param.value)
        }
        PhysicsError::Param(param) if param.field == "samples" => {
            format!("--samples {}: must be at least 2", param.value)
        }
        _ => err.to_string(),
    };
    CliError(message)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn vectors_parse_and_refuse_garbage() {
        assert_eq!(
            parse_vector("-0.1, 0.07,-0.11").unwrap(),
            Vec3::new(-0.1, 0.07, -0.11)
        );
        assert!(parse_vector("1,2").unwrap_err().contains("got 2"));
        assert!(parse_vector("1,2,x").unwrap_err().contains("'x'"));
        assert!(parse_vector("1,NaN,0").unwrap_err().contains("finite"));
        assert!(parse_vector("inf,0,0").unwrap_err().contains("finite"));
    }
}
