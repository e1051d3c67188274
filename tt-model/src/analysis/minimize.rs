//! A robust one-dimensional minimiser: a fine grid finds the bracket of the
//! smallest sampled value, golden-section search refines it.
//!
//! Written here rather than taken from a crate: the optimisation crates
//! (`argmin` and the like) bring a framework of traits and dependencies for
//! what is, for the analysis's smooth functions of one angle, forty lines.
//! The grid makes it robust (the global minimum over the interval is found
//! as long as the grid resolves the function's wells); golden section then
//! converges linearly (factor 0.618 per evaluation) to `tolerance`. Points
//! where the function is not finite (singular ends of an open interval)
//! count as `+inf`.

/// The smallest value of `f` on `[low, high]` and where it is taken:
/// `(x, f(x))`. Samples `f` at `grid + 1` evenly spaced points (the ends
/// included), then narrows the bracket around the best sample by golden
/// section until it is shorter than `tolerance`. `None` if the interval is
/// not finite or reversed, `grid < 2`, or `f` is nowhere finite on the grid.
///
/// ```
/// use tt_model::analysis::minimize::minimize;
/// // two wells: the deeper one at x = 2 is found
/// let f = |x: f64| (x * x - 4.0).powi(2) - x;
/// let (x, fx) = minimize(f, -3.0, 3.0, 200, 1e-12).unwrap();
/// assert!((x - 2.0).abs() < 0.1 && fx < f(-2.0));
/// // a minimum at the end of the interval
/// let (x, _) = minimize(|x: f64| x, 0.0, 1.0, 10, 1e-12).unwrap();
/// assert_eq!(x, 0.0);
/// assert_eq!(minimize(|_| f64::NAN, 0.0, 1.0, 10, 1e-12), None);
/// assert_eq!(minimize(|x| x, 1.0, 0.0, 10, 1e-12), None);
/// ```
pub fn minimize(
    f: impl Fn(f64) -> f64,
    low: f64,
    high: f64,
    grid: usize,
    tolerance: f64,
) -> Option<(f64, f64)> {
    if !(low.is_finite() && high.is_finite() && low < high && grid >= 2) {
        return None;
    }
    let value = |x: f64| {
        let v = f(x);
        if v.is_finite() { v } else { f64::INFINITY }
    };
    let at = |k: usize| low + (high - low) * k as f64 / grid as f64;
    let (best_k, best_v) = (0..=grid)
        .map(|k| (k, value(at(k))))
        .fold((0, f64::INFINITY), |b, c| if c.1 < b.1 { c } else { b });
    if !best_v.is_finite() {
        return None;
    }
    let mut best = (at(best_k), best_v);
    // Golden section on the two grid cells around the best sample.
    let (mut a, mut b) = (at(best_k.saturating_sub(1)), at((best_k + 1).min(grid)));
    let ratio = (5f64.sqrt() - 1.0) / 2.0;
    let (mut x1, mut x2) = (b - ratio * (b - a), a + ratio * (b - a));
    let (mut f1, mut f2) = (value(x1), value(x2));
    let tolerance = tolerance.max(4.0 * f64::EPSILON * (high - low));
    for _ in 0..200 {
        if b - a <= tolerance {
            break;
        }
        if f1 <= f2 {
            (b, x2, f2) = (x2, x1, f1);
            x1 = b - ratio * (b - a);
            f1 = value(x1);
        } else {
            (a, x1, f1) = (x1, x2, f2);
            x2 = a + ratio * (b - a);
            f2 = value(x2);
        }
    }
    for candidate in [(x1, f1), (x2, f2)] {
        if candidate.1 < best.1 {
            best = candidate;
        }
    }
    Some(best)
}
