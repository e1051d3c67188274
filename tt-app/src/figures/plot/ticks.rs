//! The ticks of an axis: nice numbers (1, 2, 2.5 or 5 times a power of ten),
//! a shared power of ten moved into the axis label, multiples of π/4 for an
//! angle in radians, and the deviation from the first value for a quantity
//! that is constant to within rounding.

use std::f64::consts::PI;

/// A range below this fraction of its size is drawn as the deviation from the
/// first value (a conserved quantity's rounding noise, not a drift).
pub const DEVIATION_BELOW: f64 = 1e-9;

/// An axis ready to draw: its range, its ticks (value, label) and its label.
#[derive(Debug, Clone, PartialEq)]
pub struct Axis {
    /// The lower end of the axis (in the drawn values).
    pub low: f64,
    /// The upper end of the axis.
    pub high: f64,
    /// The ticks: the position (in the drawn values) and the label.
    pub ticks: Vec<(f64, String)>,
    /// The axis label, with the shared factor and the offset where there are.
    pub label: String,
    /// What is subtracted from each value before it is drawn (0 unless the
    /// axis shows a deviation).
    pub offset: f64,
    /// What each value is multiplied by before it is drawn (1, or 180/π for
    /// degrees).
    pub factor: f64,
    /// What the reader needs besides the label: the value a deviation is
    /// taken from, to 15 digits ("E(0) = 0.0421504820313631 J").
    pub note: Option<String>,
}

impl Axis {
    /// The drawn coordinate of `value`.
    pub fn map(&self, value: f64) -> f64 {
        (value - self.offset) * self.factor
    }
}

/// How an axis labels its quantity: its symbol and its unit (may be empty).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Quantity<'a> {
    /// The symbol, e.g. "E" or "θ".
    pub symbol: &'a str,
    /// The unit, e.g. "J"; empty for a pure number.
    pub unit: &'a str,
}

/// The smallest nice step (1, 2, 2.5 or 5 times a power of ten) that is at
/// least `span / max_ticks`; 1 for an empty or non-finite span.
///
/// ```
/// use tt_app::figures::plot::ticks::nice_step;
/// assert_eq!(nice_step(10.0, 5), 2.0);
/// assert_eq!(nice_step(1.0, 4), 0.25);
/// assert_eq!(nice_step(0.003, 6), 0.0005);
/// ```
pub fn nice_step(span: f64, max_ticks: usize) -> f64 {
    let raw = span / max_ticks.max(1) as f64;
    if !(raw.is_finite() && raw > 0.0) {
        return 1.0;
    }
    let power = 10f64.powf(raw.log10().floor());
    for mantissa in [1.0, 2.0, 2.5, 5.0, 10.0] {
        let step = mantissa * power;
        // a little slack: 0.3 / 3 is 0.09999999999999999
        if step >= raw * (1.0 - 1e-9) {
            return step;
        }
    }
    10.0 * power
}

/// The multiples of `step` in `[low, high]`, each rounded to a whole number
/// of steps (no 0.30000000000000004).
pub fn multiples(low: f64, high: f64, step: f64) -> Vec<f64> {
    if !(low.is_finite() && high.is_finite() && step.is_finite() && step > 0.0) {
        return Vec::new();
    }
    let first = (low / step - 1e-9).ceil() as i64;
    let last = (high / step + 1e-9).floor() as i64;
    (first..=last.min(first + 1000))
        .map(|k| k as f64 * step)
        .collect()
}

/// A number as a tick label: the shortest decimal that shows it at the
/// precision of `step` (trailing zeros dropped), with a true minus sign.
///
/// ```
/// use tt_app::figures::plot::ticks::label;
/// assert_eq!(label(1.5, 0.5), "1.5");
/// assert_eq!(label(2.0, 0.5), "2");
/// assert_eq!(label(0.25, 0.25), "0.25");
/// assert_eq!(label(-0.5, 0.5), "−0.5");
/// assert_eq!(label(-0.0, 1.0), "0");
/// ```
pub fn label(value: f64, step: f64) -> String {
    let decimals = if step > 0.0 && step.is_finite() {
        // 2.5e-3 needs 4 decimals, 5e-3 three
        let mut d = (-step.log10().floor()).max(0.0) as usize;
        let scaled = step * 10f64.powi(d as i32);
        if (scaled - scaled.round()).abs() > 1e-6 {
            d += 1;
        }
        d.min(15)
    } else {
        6
    };
    let mut text = format!("{value:.decimals$}");
    if text.contains('.') {
        text = text.trim_end_matches('0').trim_end_matches('.').to_string();
    }
    if text.chars().all(|c| c == '0' || c == '-' || c == '.') {
        return "0".into();
    }
    text.replacen('-', "−", 1)
}

/// `n` in superscript digits: 10⁻³.
///
/// ```
/// assert_eq!(tt_app::figures::plot::ticks::superscript(-12), "⁻¹²");
/// ```
pub fn superscript(n: i32) -> String {
    const DIGITS: [char; 10] = ['⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹'];
    let mut text = String::new();
    if n < 0 {
        text.push('⁻');
    }
    for c in n.unsigned_abs().to_string().chars() {
        text.push(DIGITS[c.to_digit(10).unwrap_or(0) as usize]);
    }
    text
}

/// The low and high of the finite `values`, or `None` if there are none.
pub fn extent(values: impl IntoIterator<Item = f64>) -> Option<(f64, f64)> {
    let (low, high) = values
        .into_iter()
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        });
    (low <= high).then_some((low, high))
}

/// The axis label of `quantity`: "E [J]", "E [×10⁻³ J]", "λ [×10⁻⁶]".
fn axis_label(symbol: &str, unit: &str, exponent: i32) -> String {
    match (exponent, unit.is_empty()) {
        (0, true) => symbol.to_string(),
        (0, false) => format!("{symbol} [{unit}]"),
        (e, true) => format!("{symbol} [×10{}]", superscript(e)),
        (e, false) => format!("{symbol} [×10{} {unit}]", superscript(e)),
    }
}

/// A linear axis over `[low, high]` with at most about `max_ticks` ticks at
/// nice numbers; where the numbers are large or small (beyond 10⁴ or below
/// 10⁻²) the labels share a power of ten, written in the axis label.
pub fn linear(low: f64, high: f64, max_ticks: usize, quantity: Quantity<'_>) -> Axis {
    let (low, high) = if low.is_finite() && high.is_finite() && low < high {
        (low, high)
    } else if low.is_finite() && low == high {
        let half = if low == 0.0 { 1.0 } else { 0.1 * low.abs() };
        (low - half, low + half)
    } else {
        (-1.0, 1.0)
    };
    let biggest = low.abs().max(high.abs());
    let exponent = if (1e-2..1e4).contains(&biggest) {
        0
    } else {
        biggest.log10().floor() as i32
    };
    let scale = 10f64.powi(exponent);
    let step = nice_step((high - low) / scale, max_ticks);
    let ticks = multiples(low / scale, high / scale, step)
        .into_iter()
        .map(|v| (v * scale, label(v, step)))
        .collect();
    Axis {
        low,
        high,
        ticks,
        label: axis_label(quantity.symbol, quantity.unit, exponent),
        offset: 0.0,
        factor: 1.0,
        note: None,
    }
}

/// The axis of the quantity with `values` (its samples, in order): the range
/// padded by 5 %, linear ticks; a quantity whose range is below
/// [`DEVIATION_BELOW`] of its size is drawn as its deviation from the first
/// value ("E − E(0)", with the value to 15 digits in [`Axis::note`]), and one
/// that is exactly constant as a flat line on an axis around it.
///
/// ```
/// use tt_app::figures::plot::ticks::{data_axis, Quantity};
/// let e = Quantity { symbol: "E", unit: "J" };
/// let axis = data_axis(&[2.0, 2.0 + 1e-13, 2.0 - 1e-13], 6, e);
/// assert_eq!(axis.offset, 2.0);
/// assert_eq!(axis.label, "E − E(0) [×10⁻¹³ J]");
/// assert_eq!(axis.note.as_deref(), Some("E(0) = 2 J"));
/// ```
pub fn data_axis(values: &[f64], max_ticks: usize, quantity: Quantity<'_>) -> Axis {
    let Some((low, high)) = extent(values.iter().copied()) else {
        return linear(-1.0, 1.0, max_ticks, quantity);
    };
    let first = values
        .iter()
        .copied()
        .find(|v| v.is_finite())
        .unwrap_or(low);
    let size = low.abs().max(high.abs());
    if high > low && high - low < DEVIATION_BELOW * size {
        let pad = 0.05 * (high - low);
        let symbol = format!("{0} − {0}(0)", quantity.symbol);
        let mut axis = linear(
            low - first - pad,
            high - first + pad,
            max_ticks,
            Quantity {
                symbol: &symbol,
                unit: quantity.unit,
            },
        );
        axis.offset = first;
        // 15 digits: within 10⁻¹⁵ of the value, far below the deviations
        // drawn (above 10⁻⁹ is drawn as it is)
        let value = significant(first, 15);
        axis.note = Some(if quantity.unit.is_empty() {
            format!("{}(0) = {value}", quantity.symbol)
        } else {
            format!("{}(0) = {value} {}", quantity.symbol, quantity.unit)
        });
        return axis;
    }
    if high == low {
        return linear(low, low, max_ticks, quantity);
    }
    let pad = 0.05 * (high - low);
    linear(low - pad, high + pad, max_ticks, quantity)
}

/// `value` to `digits` significant digits, trailing zeros dropped, with a
/// true minus sign (an exponent where the number is large or small).
pub fn significant(value: f64, digits: usize) -> String {
    if value == 0.0 || !value.is_finite() {
        return "0".into();
    }
    let magnitude = value.abs().log10().floor() as i32;
    if !(-3..6).contains(&magnitude) {
        let text = format!("{:.*e}", digits.saturating_sub(1), value);
        let (mantissa, exponent) = text.split_once('e').unwrap_or((&text, "0"));
        let mantissa = if mantissa.contains('.') {
            mantissa.trim_end_matches('0').trim_end_matches('.')
        } else {
            mantissa
        };
        let exponent: i32 = exponent.parse().unwrap_or(0);
        return format!("{mantissa}×10{}", superscript(exponent)).replacen('-', "−", 1);
    }
    let decimals = (digits as i32 - 1 - magnitude).max(0) as usize;
    let text = format!("{value:.decimals$}");
    let text = if text.contains('.') {
        text.trim_end_matches('0').trim_end_matches('.')
    } else {
        &text
    };
    text.replacen('-', "−", 1)
}

/// A logarithmic axis over `[log_low, log_high]` (the values' base-10
/// logarithms): ticks at the powers of ten ("10⁻³"), or at 1, 2 and 5 times
/// them where the range spans less than two decades.
///
/// ```
/// use tt_app::figures::plot::ticks::{log_axis, Quantity};
/// let axis = log_axis(-3.2, 0.1, Quantity { symbol: "F", unit: "J" });
/// let labels: Vec<&str> = axis.ticks.iter().map(|(_, l)| l.as_str()).collect();
/// assert_eq!(labels, ["10⁻³", "10⁻²", "10⁻¹", "1"]);
/// ```
pub fn log_axis(log_low: f64, log_high: f64, quantity: Quantity<'_>) -> Axis {
    let (low, high) = if log_low.is_finite() && log_high.is_finite() && log_low < log_high {
        (log_low, log_high)
    } else {
        (-1.0, 1.0)
    };
    let mantissas: &[f64] = if high - low >= 2.0 {
        &[1.0]
    } else {
        &[1.0, 2.0, 5.0]
    };
    let mut ticks = Vec::new();
    for n in (low.floor() as i32)..=(high.ceil() as i32) {
        for &m in mantissas {
            let v = n as f64 + f64::log10(m);
            if v >= low - 1e-9 && v <= high + 1e-9 {
                let label = match (m == 1.0, n) {
                    (true, 0) => "1".to_string(),
                    (true, _) => format!("10{}", superscript(n)),
                    (false, 0) => format!("{m}"),
                    (false, _) => format!("{m}×10{}", superscript(n)),
                };
                ticks.push((v, label));
            }
        }
    }
    Axis {
        low,
        high,
        ticks,
        label: axis_label(quantity.symbol, quantity.unit, 0),
        offset: 0.0,
        factor: 1.0,
        note: None,
    }
}

/// An angle axis over `[low, high]` (radians): ticks at multiples of π/4 (or
/// of π/2, π where the range is wide) labelled "π/4", "π/2", "3π/4"; a range
/// narrower than π/4 gets nice numbers of radians. With `degrees`, the values
/// are drawn in degrees with ticks at multiples of 15°, 30°, 45° or 90° (nice
/// numbers below 15°).
pub fn angle(low: f64, high: f64, max_ticks: usize, symbol: &str, degrees: bool) -> Axis {
    let (low, high) = if low.is_finite() && high.is_finite() && low < high {
        (low, high)
    } else {
        (0.0, PI)
    };
    if degrees {
        let (dlow, dhigh) = (low.to_degrees(), high.to_degrees());
        let raw = (dhigh - dlow) / max_ticks.max(1) as f64;
        let step = [15.0, 30.0, 45.0, 90.0, 180.0]
            .into_iter()
            .find(|&s| s >= raw)
            .filter(|_| raw > 10.0)
            .unwrap_or_else(|| nice_step(dhigh - dlow, max_ticks));
        let ticks = multiples(dlow, dhigh, step)
            .into_iter()
            .map(|v| (v, format!("{}°", label(v, step))))
            .collect();
        return Axis {
            low: dlow,
            high: dhigh,
            ticks,
            label: format!("{symbol} [°]"),
            offset: 0.0,
            factor: 180.0 / PI,
            note: None,
        };
    }
    let quarters = (high - low) / (PI / 4.0);
    if quarters < 1.0 {
        return linear(
            low,
            high,
            max_ticks,
            Quantity {
                symbol,
                unit: "rad",
            },
        );
    }
    let per_tick = [1i64, 2, 4, 8]
        .into_iter()
        .find(|&k| quarters / k as f64 <= max_ticks.max(1) as f64)
        .unwrap_or(8);
    let step = per_tick as f64 * PI / 4.0;
    if multiples(low, high, step).len() < 3 {
        // two multiples of π/4 say little: plain radians
        return linear(
            low,
            high,
            max_ticks,
            Quantity {
                symbol,
                unit: "rad",
            },
        );
    }
    let ticks = multiples(low, high, step)
        .into_iter()
        .map(|v| {
            let quarters = (v / (PI / 4.0)).round() as i64;
            (v, pi_label(quarters))
        })
        .collect();
    Axis {
        low,
        high,
        ticks,
        label: format!("{symbol} [rad]"),
        offset: 0.0,
        factor: 1.0,
        note: None,
    }
}

/// `k π/4` as a label: 0, π/4, π/2, 3π/4, π, 5π/4, −π/2, 2π.
///
/// ```
/// use tt_app::figures::plot::ticks::pi_label;
/// assert_eq!(pi_label(2), "π/2");
/// assert_eq!(pi_label(3), "3π/4");
/// assert_eq!(pi_label(-4), "−π");
/// assert_eq!(pi_label(8), "2π");
/// ```
pub fn pi_label(quarters: i64) -> String {
    if quarters == 0 {
        return "0".into();
    }
    let sign = if quarters < 0 { "−" } else { "" };
    let mut numerator = quarters.unsigned_abs();
    let mut denominator = 4u64;
    while denominator > 1 && numerator & 1 == 0 {
        numerator /= 2;
        denominator /= 2;
    }
    let numerator = if numerator == 1 {
        String::new()
    } else {
        numerator.to_string()
    };
    if denominator == 1 {
        format!("{sign}{numerator}π")
    } else {
        format!("{sign}{numerator}π/{denominator}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const E: Quantity<'static> = Quantity {
        symbol: "E",
        unit: "J",
    };

    fn labels(axis: &Axis) -> Vec<&str> {
        axis.ticks.iter().map(|(_, l)| l.as_str()).collect()
    }

    #[test]
    fn nice_steps_are_1_2_2_5_5_times_a_power_of_ten() {
        for (span, ticks, step) in [
            (10.0, 5, 2.0),
            (10.0, 10, 1.0),
            (12.0, 6, 2.0),
            (12.0, 5, 2.5),
            (1.0, 3, 0.5),
            (0.9, 3, 0.5),
            (3.0, 10, 0.5),
            (0.3, 3, 0.1),
            (7e-6, 6, 2e-6),
            (1.0, 4, 0.25),
            (1.0, 1, 1.0),
        ] {
            let got = nice_step(span, ticks);
            assert!(
                (got - step).abs() <= 1e-12 * step,
                "{span} / {ticks}: {got}"
            );
        }
        assert_eq!(nice_step(0.0, 5), 1.0);
        assert_eq!(nice_step(f64::NAN, 5), 1.0);
    }

    #[test]
    fn plain_labels() {
        let axis = linear(
            0.0,
            12.0,
            6,
            Quantity {
                symbol: "t",
                unit: "s",
            },
        );
        assert_eq!(labels(&axis), ["0", "2", "4", "6", "8", "10", "12"]);
        assert_eq!(axis.label, "t [s]");
        let axis = linear(-0.1, 1.05, 5, E);
        assert_eq!(labels(&axis), ["0", "0.25", "0.5", "0.75", "1"]);
        let axis = linear(-1.2, 0.2, 6, E);
        assert_eq!(labels(&axis)[0], "−1");
        assert_eq!(labels(&axis)[1], "−0.75");
        // no 0.30000000000000004
        let axis = linear(0.0, 0.9, 9, E);
        assert!(labels(&axis).contains(&"0.3"), "{:?}", labels(&axis));
    }

    #[test]
    fn a_shared_power_of_ten_goes_into_the_label() {
        let axis = linear(
            0.0,
            7.5e-6,
            5,
            Quantity {
                symbol: "λ",
                unit: "kg m³/s",
            },
        );
        assert_eq!(axis.label, "λ [×10⁻⁶ kg m³/s]");
        assert_eq!(labels(&axis), ["0", "2", "4", "6"]);
        assert!((axis.ticks[1].0 - 2e-6).abs() < 1e-18);
        let axis = linear(0.0, 1.55e5, 4, E);
        assert_eq!(axis.label, "E [×10⁵ J]");
        assert_eq!(labels(&axis), ["0", "0.5", "1", "1.5"]);
        // no label is written with an exponent
        for axis in [linear(3e-3, 4e-3, 5, E), linear(-2e7, 2e7, 5, E)] {
            assert!(labels(&axis).iter().all(|l| !l.contains('e')), "{axis:?}");
        }
    }

    #[test]
    fn angles_in_multiples_of_pi() {
        let axis = angle(0.0, PI, 5, "θ", false);
        assert_eq!(labels(&axis), ["0", "π/4", "π/2", "3π/4", "π"]);
        assert_eq!(axis.label, "θ [rad]");
        let axis = angle(0.0, 2.0 * PI, 5, "θ", false);
        assert_eq!(labels(&axis), ["0", "π/2", "π", "3π/2", "2π"]);
        // a narrow range, or one with two multiples of π/4: plain radians
        let axis = angle(0.03, 1.6, 5, "θ", false);
        assert_eq!(labels(&axis), ["0.5", "1", "1.5"]);
        let axis = angle(0.1, 0.3, 5, "θ", false);
        assert_eq!(axis.label, "θ [rad]");
        assert!(labels(&axis).contains(&"0.2"), "{:?}", labels(&axis));
        let axis = angle(0.0, PI, 4, "θ", true);
        assert_eq!(labels(&axis), ["0°", "45°", "90°", "135°", "180°"]);
        assert_eq!(axis.label, "θ [°]");
        assert!((axis.map(PI / 2.0) - 90.0).abs() < 1e-12);
    }

    #[test]
    fn a_conserved_quantity_is_drawn_as_its_deviation() {
        let values: Vec<f64> = (0..100)
            .map(|k| 155.0 + 1e-12 * ((k * 37 % 11) as f64))
            .collect();
        let axis = data_axis(
            &values,
            6,
            Quantity {
                symbol: "ω₃",
                unit: "rad/s",
            },
        );
        assert_eq!(axis.offset, values[0]);
        assert!(axis.label.starts_with("ω₃ − ω₃(0) "), "{}", axis.label);
        assert_eq!(axis.note.as_deref(), Some("ω₃(0) = 155 rad/s"));
        assert!(axis.label.ends_with("[×10⁻¹¹ rad/s]"), "{}", axis.label);
        // the deviations span the axis, and its ticks are distinct
        let drawn: Vec<f64> = values.iter().map(|&v| axis.map(v)).collect();
        let (low, high) = extent(drawn).unwrap();
        assert!(axis.low <= low && high <= axis.high);
        assert!(axis.high - axis.low < 1e-10);
        // the first value is drawn at 0, a higher one above it
        assert_eq!(axis.map(values[0]), 0.0);
        assert!(axis.map(values[0] + 2e-12) > 0.0);
        let labels = labels(&axis);
        let mut unique = labels.clone();
        unique.dedup();
        assert_eq!(unique.len(), labels.len(), "{labels:?}");
        assert!(labels.len() >= 3);
        // a real change is drawn as it is
        let axis = data_axis(&[1.0, 0.5, 0.2], 6, E);
        assert_eq!(axis.offset, 0.0);
        assert_eq!(axis.label, "E [J]");
        assert_eq!(axis.note, None);
    }

    #[test]
    fn a_constant_is_a_flat_line_on_a_sane_axis() {
        let axis = data_axis(
            &[0.0; 50],
            6,
            Quantity {
                symbol: "ω₃",
                unit: "rad/s",
            },
        );
        assert_eq!((axis.low, axis.high, axis.offset), (-1.0, 1.0, 0.0));
        assert_eq!(axis.label, "ω₃ [rad/s]");
        assert!(labels(&axis).contains(&"0"));
        let axis = data_axis(&[155.0; 3], 6, E);
        assert!(axis.low < 155.0 && axis.high > 155.0 && axis.offset == 0.0);
        assert_eq!(axis.label, "E [J]");
        // nothing finite: a default axis, not NaN
        let axis = data_axis(&[f64::NAN], 6, E);
        assert!(axis.low.is_finite() && axis.high.is_finite());
    }

    #[test]
    fn numbers_to_significant_digits() {
        assert_eq!(significant(0.04215048203136305, 6), "0.0421505");
        assert_eq!(significant(155.0, 10), "155");
        assert_eq!(significant(-2.5e-9, 3), "−2.5×10⁻⁹");
        assert_eq!(significant(6.894441e-6, 4), "6.894×10⁻⁶");
    }

    #[test]
    fn pi_labels() {
        let got: Vec<String> = (-2..=5).map(pi_label).collect();
        assert_eq!(
            got,
            ["−π/2", "−π/4", "0", "π/4", "π/2", "3π/4", "π", "5π/4"]
        );
    }
}
