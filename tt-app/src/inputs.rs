//! The checks of the values a request is made of, with the messages the
//! command and the Python package both give: `KEY=VALUE` pairs
//! ([`parse_key_value`], the parser of `--param` and `--init`), numbers
//! that must be finite and positive ([`parse_positive`], [`positive`]),
//! named numbers ([`named`]), whole numbers given as numbers ([`count`]) and
//! the names of bodies ([`body`]). The command's clap value parsers call
//! these functions, and so does tt-py. (The command's whole-number options,
//! `--max-steps`, `--curves`, `--lhs`, `--threads`, `--seed`, keep clap's
//! own integer parsers, whose messages this crate does not copy.)

use std::str::FromStr;

use crate::registry::BodyName;

/// Parses `KEY=VALUE` with a finite number as the value: the parser of
/// `--param` and `--init`. The key is trimmed and may not be empty; every bad
/// input gives a message (clap adds the flag and exits with status 2).
///
/// ```
/// use tt_app::inputs::parse_key_value;
/// assert_eq!(parse_key_value(" mu = 0.5"), Ok(("mu".to_string(), 0.5)));
/// assert!(parse_key_value("mu=inf").unwrap_err().contains("not finite"));
/// assert!(parse_key_value("=1").is_err());
/// ```
pub fn parse_key_value(text: &str) -> Result<(String, f64), String> {
    let (key, value) = text
        .split_once('=')
        .ok_or_else(|| format!("expected KEY=VALUE, got {text:?}"))?;
    let key = key.trim();
    if key.is_empty() {
        return Err(format!("expected KEY=VALUE, got {text:?} (no key)"));
    }
    let number: f64 = value
        .trim()
        .parse()
        .map_err(|_| format!("the value of {key} is not a number (got {value:?})"))?;
    if !number.is_finite() {
        return Err(format!("the value of {key} is not finite (got {value:?})"));
    }
    Ok((key.to_string(), number))
}

/// Parses a finite number > 0 (`--t-end`, `--rtol`, `--atol`, `--dt`, ...).
///
/// ```
/// use tt_app::inputs::parse_positive;
/// assert_eq!(parse_positive("12"), Ok(12.0));
/// assert!(parse_positive("0").is_err() && parse_positive("NaN").is_err());
/// ```
pub fn parse_positive(text: &str) -> Result<f64, String> {
    let number: f64 = text
        .trim()
        .parse()
        .map_err(|_| format!("not a number: {text:?}"))?;
    if number.is_finite() && number > 0.0 {
        Ok(number)
    } else {
        Err(format!("must be a finite number > 0, got {text:?}"))
    }
}

/// A number given as a number (not text) that must be finite and > 0: the
/// check of [`parse_positive`], its message prefixed with the option's `name`.
///
/// ```
/// use tt_app::inputs::positive;
/// assert_eq!(positive(0.5, "rtol"), Ok(0.5));
/// assert_eq!(positive(-1.0, "rtol").unwrap_err(), "rtol: must be a finite number > 0, got \"-1\"");
/// ```
pub fn positive(value: f64, name: &str) -> Result<f64, String> {
    parse_positive(&value.to_string()).map_err(|message| format!("{name}: {message}"))
}

/// Named numbers (`params`, `init`) given as numbers: each value finite, as
/// [`parse_key_value`] requires; the message names `what` and the key.
///
/// ```
/// use tt_app::inputs::named;
/// assert!(named(vec![("mu".into(), 0.5)], "params").is_ok());
/// assert_eq!(
///     named(vec![("mu".into(), f64::NAN)], "params").unwrap_err(),
///     "params: the value of mu is not finite (got NaN)"
/// );
/// ```
pub fn named(values: Vec<(String, f64)>, what: &str) -> Result<Vec<(String, f64)>, String> {
    if let Some((key, value)) = values.iter().find(|(_, v)| !v.is_finite()) {
        return Err(format!(
            "{what}: the value of {key} is not finite (got {value})"
        ));
    }
    Ok(values)
}

/// A whole number given as a number that must lie in `low..=high` (tt-py's
/// `threads`, `lhs`); the message names the option.
///
/// ```
/// use tt_app::inputs::count;
/// assert_eq!(count(3, "threads", 1, 65_535), Ok(3));
/// assert_eq!(count(70_000, "threads", 1, 65_535).unwrap_err(), "threads: 70000 is not in 1..=65535");
/// ```
pub fn count(value: u64, name: &str, low: u64, high: u64) -> Result<u64, String> {
    if (low..=high).contains(&value) {
        Ok(value)
    } else {
        Err(format!("{name}: {value} is not in {low}..={high}"))
    }
}

/// The built-in body called `name`, or the message listing the names.
///
/// ```
/// use tt_app::inputs::body;
/// assert!(body("tippe-top").is_ok());
/// assert!(body("egg").unwrap_err().starts_with("unknown body \"egg\"; expected one of tippe-top"));
/// ```
pub fn body(name: &str) -> Result<BodyName, String> {
    BodyName::from_str(name)
}
