//! Parsing of user-typed values, shared by the CLI, the app's fields and URLs.

use crate::physics::Vec3;

/// A value quoted in a message, cut short so a huge input cannot flood the screen.
pub fn quote(text: &str) -> String {
    const MAX_CHARS: usize = 40;
    let mut quoted: String = text.chars().take(MAX_CHARS).collect();
    if text.chars().count() > MAX_CHARS {
        quoted.push_str("...");
    }
    format!("'{quoted}'")
}

/// One finite number.
pub fn parse_number(text: &str) -> Result<f64, String> {
    let number: f64 = text
        .trim()
        .parse()
        .map_err(|_| format!("{} is not a number", quote(text.trim())))?;
    if number.is_finite() {
        Ok(number)
    } else {
        Err(format!("{} is not a finite number", quote(text.trim())))
    }
}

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
        *value = parse_number(part)?;
    }
    Ok(Vec3::from(values))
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
        assert!(parse_vector("1e400,0,0").unwrap_err().contains("finite"));
    }

    #[test]
    fn huge_inputs_are_quoted_short() {
        let huge = "x".repeat(100_000);
        assert!(parse_number(&huge).unwrap_err().len() < 80);
    }
}
