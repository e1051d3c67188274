//! The axes of a sweep as the command line gives them: `--grid
//! KEY=START:END:COUNT` (COUNT evenly spaced values, both ends included),
//! `--list KEY=V1,V2,...` and `--range KEY=LOW:HIGH` (the interval a Latin
//! hypercube samples), each parsed into the values it stands for.

use crate::output::number::shortest;

/// One axis of a grid or a list: its key and its values.
#[derive(Debug, Clone, PartialEq)]
pub struct AxisSpec {
    /// The key as written (resolved later against the body).
    pub key: String,
    /// How it was given.
    pub kind: AxisKind,
    /// The values, in the order the runs take them.
    pub values: Vec<f64>,
}

/// How an axis was given.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum AxisKind {
    /// `--grid KEY=START:END:COUNT`.
    Grid {
        /// The first value.
        start: f64,
        /// The last value.
        end: f64,
    },
    /// `--list KEY=V1,V2,...`.
    List,
}

impl AxisSpec {
    /// The axis as the command line spells it, numbers in their shortest
    /// round-trip form (`alpha=0.05:0.6:100`, `mu=0.1,0.3`).
    pub fn canonical(&self) -> String {
        let text = |v: f64| shortest(v).unwrap_or_default();
        match self.kind {
            AxisKind::Grid { start, end } => format!(
                "{}={}:{}:{}",
                self.key,
                text(start),
                text(end),
                self.values.len()
            ),
            AxisKind::List => {
                let values: Vec<String> = self.values.iter().map(|v| text(*v)).collect();
                format!("{}={}", self.key, values.join(","))
            }
        }
    }
}

/// An interval of `--range KEY=LOW:HIGH`.
#[derive(Debug, Clone, PartialEq)]
pub struct RangeSpec {
    /// The key as written.
    pub key: String,
    /// The lower end.
    pub low: f64,
    /// The upper end (above `low`).
    pub high: f64,
}

impl RangeSpec {
    /// The range as the command line spells it.
    pub fn canonical(&self) -> String {
        format!(
            "{}={}:{}",
            self.key,
            shortest(self.low).unwrap_or_default(),
            shortest(self.high).unwrap_or_default()
        )
    }
}

/// Splits `KEY=REST` (the key trimmed, not empty).
fn key_and_rest<'a>(text: &'a str, form: &str) -> Result<(String, &'a str), String> {
    let (key, rest) = text
        .split_once('=')
        .ok_or_else(|| format!("expected {form}, got {text:?}"))?;
    let key = key.trim();
    if key.is_empty() {
        return Err(format!("expected {form}, got {text:?} (no key)"));
    }
    Ok((key.to_string(), rest))
}

/// A finite number, or a message naming `what` of `key`.
fn number(text: &str, key: &str, what: &str) -> Result<f64, String> {
    let value: f64 = text
        .trim()
        .parse()
        .map_err(|_| format!("the {what} of {key} is not a number (got {text:?})"))?;
    if value.is_finite() {
        Ok(value)
    } else {
        Err(format!("the {what} of {key} is not finite (got {text:?})"))
    }
}

/// The most values an axis may have.
pub const MAX_AXIS_VALUES: usize = 1_000_000;

/// Parses `--grid KEY=START:END:COUNT`: COUNT (at least 1) values evenly
/// spaced from START to END, both included; START < END for more than one
/// value, START = END for one.
///
/// ```
/// use tt_app::sweep::grid::parse_grid;
/// let axis = parse_grid("alpha=0.1:0.3:3").unwrap();
/// assert_eq!(axis.values, [0.1, 0.2, 0.3]);
/// assert!(parse_grid("alpha=0.3:0.1:3").unwrap_err().contains("reversed"));
/// assert!(parse_grid("alpha=0.1:0.3:0").unwrap_err().contains("no points"));
/// ```
pub fn parse_grid(text: &str) -> Result<AxisSpec, String> {
    let form = "KEY=START:END:COUNT";
    let (key, rest) = key_and_rest(text, form)?;
    let parts: Vec<&str> = rest.split(':').collect();
    let [start, end, count] = parts[..] else {
        return Err(format!("expected {form}, got {text:?}"));
    };
    let start = number(start, &key, "start")?;
    let end = number(end, &key, "end")?;
    let count: usize = count
        .trim()
        .parse()
        .map_err(|_| format!("the count of {key} is not a whole number (got {count:?})"))?;
    if count == 0 {
        return Err(format!("the grid of {key} has no points (count 0)"));
    }
    if count > MAX_AXIS_VALUES {
        return Err(format!(
            "the grid of {key} has {count} points; at most {MAX_AXIS_VALUES}"
        ));
    }
    if start > end {
        return Err(format!(
            "the grid of {key} is reversed: start {start} > end {end}"
        ));
    }
    if count > 1 && start == end {
        return Err(format!(
            "the grid of {key} has {count} points between equal ends {start}; give count 1"
        ));
    }
    if count == 1 && start != end {
        return Err(format!(
            "the grid of {key} has one point but two ends ({start}, {end}); give start = end or a count of 2 or more"
        ));
    }
    let values = (0..count)
        .map(|i| {
            if i + 1 == count {
                end
            } else {
                start + (end - start) * i as f64 / (count - 1) as f64
            }
        })
        .collect();
    Ok(AxisSpec {
        key,
        kind: AxisKind::Grid { start, end },
        values,
    })
}

/// Parses `--list KEY=V1,V2,...` (at least one value, no value twice).
///
/// ```
/// use tt_app::sweep::grid::parse_list;
/// assert_eq!(parse_list("mu=0.3, 0.1").unwrap().values, [0.3, 0.1]);
/// assert!(parse_list("mu=").is_err());
/// ```
pub fn parse_list(text: &str) -> Result<AxisSpec, String> {
    let (key, rest) = key_and_rest(text, "KEY=V1,V2,...")?;
    if rest.trim().is_empty() {
        return Err(format!("the list of {key} has no values"));
    }
    let values = rest
        .split(',')
        .map(|v| number(v, &key, "value"))
        .collect::<Result<Vec<f64>, String>>()?;
    if values.len() > MAX_AXIS_VALUES {
        return Err(format!(
            "the list of {key} has more than {MAX_AXIS_VALUES} values"
        ));
    }
    for (i, v) in values.iter().enumerate() {
        if values[..i].contains(v) {
            return Err(format!("the list of {key} has the value {v} twice"));
        }
    }
    Ok(AxisSpec {
        key,
        kind: AxisKind::List,
        values,
    })
}

/// Parses `--range KEY=LOW:HIGH` (LOW < HIGH).
///
/// ```
/// use tt_app::sweep::grid::parse_range;
/// assert_eq!(parse_range("alpha=0.1:0.5").unwrap().high, 0.5);
/// assert!(parse_range("alpha=0.5:0.1").unwrap_err().contains("reversed"));
/// ```
pub fn parse_range(text: &str) -> Result<RangeSpec, String> {
    let form = "KEY=LOW:HIGH";
    let (key, rest) = key_and_rest(text, form)?;
    let Some((low, high)) = rest.split_once(':') else {
        return Err(format!("expected {form}, got {text:?}"));
    };
    let low = number(low, &key, "lower end")?;
    let high = number(high, &key, "upper end")?;
    if low > high {
        return Err(format!("the range of {key} is reversed: {low} > {high}"));
    }
    if low == high {
        return Err(format!("the range of {key} is empty: {low} = {high}"));
    }
    Ok(RangeSpec { key, low, high })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn grids_include_both_ends() {
        let axis = parse_grid("gamma=0.7:1.4:100").unwrap();
        assert_eq!(axis.values.len(), 100);
        assert_eq!(axis.values[0], 0.7);
        assert_eq!(axis.values[99], 1.4);
        assert_eq!(axis.canonical(), "gamma=0.7:1.4:100");
        assert_eq!(parse_grid("mu=0.5:0.5:1").unwrap().values, [0.5]);
    }

    #[test]
    fn bad_grids_say_why() {
        for (bad, why) in [
            ("alpha", "expected"),
            ("=0:1:2", "no key"),
            ("alpha=0:1", "expected"),
            ("alpha=0:x:2", "not a number"),
            ("alpha=0:inf:2", "not finite"),
            ("alpha=0:1:-2", "whole number"),
            ("alpha=0:1:0", "no points"),
            ("alpha=1:0:2", "reversed"),
            ("alpha=1:1:2", "equal ends"),
            ("alpha=0:1:1", "one point"),
        ] {
            let error = parse_grid(bad).unwrap_err();
            assert!(error.contains(why), "{bad}: {error}");
        }
    }

    #[test]
    fn lists_and_ranges() {
        let list = parse_list("init.omega3=100,155,200").unwrap();
        assert_eq!(list.canonical(), "init.omega3=100,155,200");
        assert!(parse_list("mu=0.1,0.1").unwrap_err().contains("twice"));
        assert!(parse_list("mu=0.1,,0.2").is_err());
        assert_eq!(parse_range("mu=0:1").unwrap().canonical(), "mu=0:1");
        assert!(parse_range("mu=1:1").unwrap_err().contains("empty"));
    }
}
