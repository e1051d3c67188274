//! Where an event function first turns bad inside one accepted step: a sign
//! change between the points at which it was evaluated, or a minimum between
//! them that reaches the bad side and comes back (which the ends of the step
//! alone never show).

/// The points inside each accepted step, equally spaced, at which the event
/// functions are evaluated on the dense output (besides the step's ends).
pub(crate) const INTERIOR_POINTS: usize = 3;

/// The most evaluations spent looking for the minimum of an event function
/// whose samples suggest it dips to the bad side between them.
const MINIMUM_ITERATIONS: usize = 40;

/// A minimum is searched for when the polynomial through the samples comes
/// below this fraction of the smallest sampled value.
const UNRESOLVED_MINIMUM: f64 = 0.5;

/// Whether `a > b` fails, NaN included (neither is above the other).
#[inline]
pub(crate) fn not_above(a: f64, b: f64) -> bool {
    !matches!(a.partial_cmp(&b), Some(std::cmp::Ordering::Greater))
}

/// An interval `[a, b]` with the event function good at `a` (value `va`)
/// and bad at `b` (value `vb`): what [`crate::simulate::roots::locate`]
/// narrows to the event time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Bracket {
    pub(crate) a: f64,
    pub(crate) b: f64,
    pub(crate) va: f64,
    pub(crate) vb: f64,
}

/// The first bracket in which the event function turns bad, given its
/// values `vs` at the increasing times `ts` (the step's ends and its
/// interior points; `vs[0]` good), `bad` telling a bad value (at least every
/// value not above 0, and NaN) and `v` evaluating it anywhere in the step.
///
/// The first bad sample ends the bracket and its predecessor starts it,
/// unless the function dips to the bad side between the good samples
/// before: where the polynomial through them comes below
/// [`UNRESOLVED_MINIMUM`] times the smallest, the minimum near the
/// polynomial's is searched for (successive parabolas and golden sections,
/// at most [`MINIMUM_ITERATIONS`] evaluations) and a bad value found there
/// ends the bracket. `None` if the function stays good.
#[inline]
pub(crate) fn first_bracket(
    ts: &[f64],
    vs: &[f64],
    bad: impl Fn(f64) -> bool,
    v: impl FnMut(f64) -> f64,
) -> Option<Bracket> {
    debug_assert_eq!(ts.len(), vs.len());
    // the common case, inline: every sample good and far from the bad side
    let mut smallest = f64::INFINITY;
    let mut largest = f64::NEG_INFINITY;
    for (k, &value) in vs.iter().enumerate() {
        if bad(value) {
            return (k > 0)
                .then(|| bracket_before(ts, vs, k, &bad, v))
                .flatten();
        }
        smallest = smallest.min(value);
        largest = largest.max(value);
    }
    if far(smallest, largest) {
        return None;
    }
    dip(ts, vs, &bad, &mut { v })
}

/// Whether samples between `smallest` and `largest` (all good) keep the
/// polynomial through them (at most 5 equally spaced points) above
/// [`UNRESOLVED_MINIMUM`] times `smallest`: it stays within [`LEBESGUE`]
/// times their half range of their middle.
#[inline]
fn far(smallest: f64, largest: f64) -> bool {
    let (middle, half_range) = (0.5 * (largest + smallest), 0.5 * (largest - smallest));
    middle - LEBESGUE * half_range >= UNRESOLVED_MINIMUM * smallest
}

/// The bracket ending at the first bad sample `k` (> 0), or earlier where the
/// function dips to the bad side between the good samples before it.
#[inline(never)]
fn bracket_before(
    ts: &[f64],
    vs: &[f64],
    k: usize,
    bad: &impl Fn(f64) -> bool,
    mut v: impl FnMut(f64) -> f64,
) -> Option<Bracket> {
    let sampled = Bracket {
        a: ts[k - 1],
        b: ts[k],
        va: vs[k - 1],
        vb: vs[k],
    };
    Some(dip(&ts[..k], &vs[..k], bad, &mut v).unwrap_or(sampled))
}

/// A bracket where `v` dips to the bad side between the good samples `vs`
/// at `ts`: where the polynomial through them comes below
/// [`UNRESOLVED_MINIMUM`] times the smallest sample, the minimum near the
/// polynomial's is searched for, and a bad value found there ends the
/// bracket.
#[inline(never)]
fn dip(
    ts: &[f64],
    vs: &[f64],
    bad: &impl Fn(f64) -> bool,
    v: &mut impl FnMut(f64) -> f64,
) -> Option<Bracket> {
    let n = vs.len();
    if n < 3 {
        return None;
    }
    let smallest = vs.iter().copied().fold(f64::INFINITY, f64::min);
    let largest = vs.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    if far(smallest, largest) {
        return None;
    }
    let polynomial = Newton::through(ts, vs);
    let (mut t_min, mut p_min) = (ts[0], vs[0]);
    for k in 0..n - 1 {
        for j in 1..GRID {
            let t = ts[k] + (ts[k + 1] - ts[k]) * j as f64 / GRID as f64;
            let p = polynomial.at(t);
            if p < p_min {
                (t_min, p_min) = (t, p);
            }
        }
    }
    if not_above(UNRESOLVED_MINIMUM * smallest, p_min) {
        return None;
    }
    // the samples around the polynomial's minimum
    let right = ts.partition_point(|&t| t <= t_min).clamp(1, n - 1);
    let (p0, p2) = ((ts[right - 1], vs[right - 1]), (ts[right], vs[right]));
    let v_min = v(t_min);
    if bad(v_min) {
        return Some(Bracket {
            a: p0.0,
            b: t_min,
            va: p0.1,
            vb: v_min,
        });
    }
    search_minimum(p0, p2, (t_min, v_min), bad, v)
}

/// The Lebesgue constant of interpolation at 5 equally spaced points (2.21,
/// rounded up; fewer points have smaller ones).
const LEBESGUE: f64 = 2.25;

/// The points per interval between samples at which the interpolating
/// polynomial is evaluated for its minimum.
const GRID: usize = 16;

/// The interpolating polynomial in Newton's form (at most 5 points).
struct Newton {
    ts: [f64; 5],
    coefficients: [f64; 5],
    n: usize,
}

impl Newton {
    fn through(ts: &[f64], vs: &[f64]) -> Self {
        let n = ts.len().min(5);
        let mut c = [0.0; 5];
        let mut x = [0.0; 5];
        c[..n].copy_from_slice(&vs[..n]);
        x[..n].copy_from_slice(&ts[..n]);
        for j in 1..n {
            for i in (j..n).rev() {
                c[i] = (c[i] - c[i - 1]) / (x[i] - x[i - j]);
            }
        }
        Newton {
            ts: x,
            coefficients: c,
            n,
        }
    }

    fn at(&self, t: f64) -> f64 {
        let mut p = self.coefficients[self.n - 1];
        for i in (0..self.n - 1).rev() {
            p = p * (t - self.ts[i]) + self.coefficients[i];
        }
        p
    }
}

/// The vertex `(t, v)` of the parabola through three points, if it opens
/// upwards and its vertex lies between the outer two.
fn parabola_minimum(p0: (f64, f64), p1: (f64, f64), p2: (f64, f64)) -> Option<(f64, f64)> {
    let (t0, v0) = p0;
    let (t1, v1) = p1;
    let (t2, v2) = p2;
    let d01 = (v1 - v0) / (t1 - t0);
    let d12 = (v2 - v1) / (t2 - t1);
    let curvature = (d12 - d01) / (t2 - t0);
    if not_above(curvature, 0.0) {
        return None;
    }
    // v(t) = v1 + slope (t - t1) + curvature (t - t1)^2
    let slope = d01 + curvature * (t1 - t0);
    let t = t1 - slope / (2.0 * curvature);
    if !(t > t0 && t < t2) {
        return None;
    }
    let value = v1 + slope * (t - t1) + curvature * (t - t1) * (t - t1);
    Some((t, value))
}

/// The minimum of `v` on `[a, b]` (good at both ends, values `va` and `vb`,
/// and at `inner` between them, below both), searched for by successive
/// parabolas through the best point and its neighbours, with a golden
/// section where a parabola gives no new point; stops at the first bad value
/// (the bracket from the nearest good point before it) or once a parabola's
/// prediction of a good minimum is confirmed.
fn search_minimum(
    (a, va): (f64, f64),
    (b, vb): (f64, f64),
    inner: (f64, f64),
    bad: &impl Fn(f64) -> bool,
    v: &mut impl FnMut(f64) -> f64,
) -> Option<Bracket> {
    const GOLDEN: f64 = 0.381_966_011_250_105_1; // (3 - sqrt 5) / 2
    // every point evaluated, in time order
    let mut seen: Vec<(f64, f64)> = vec![(a, va), inner, (b, vb)];
    for _ in 0..MINIMUM_ITERATIONS {
        let k = (1..seen.len() - 1)
            .min_by(|&i, &j| seen[i].1.total_cmp(&seen[j].1))
            .unwrap_or(1);
        let (p0, p1, p2) = (seen[k - 1], seen[k], seen[k + 1]);
        let width = p2.0 - p0.0;
        if width <= 1e-12 * p2.0.abs().max(p0.0.abs()).max(1e-300) {
            break;
        }
        let vertex = parabola_minimum(p0, p1, p2).filter(|&(t, _)| {
            (t - p1.0).abs() > 1e-3 * width && t - p0.0 > 1e-3 * width && p2.0 - t > 1e-3 * width
        });
        let t = match vertex {
            Some((t, _)) => t,
            None if p1.0 - p0.0 > p2.0 - p1.0 => p1.0 - GOLDEN * (p1.0 - p0.0),
            None => p1.0 + GOLDEN * (p2.0 - p1.0),
        };
        let vt = v(t);
        if bad(vt) {
            let (ga, gva) = seen
                .iter()
                .copied()
                .rfind(|&(s, _)| s < t)
                .unwrap_or((a, va));
            return Some(Bracket {
                a: ga,
                b: t,
                va: gva,
                vb: vt,
            });
        }
        let at = seen.partition_point(|&(s, _)| s < t);
        seen.insert(at, (t, vt));
        if let Some((_, predicted)) = vertex {
            // the parabola predicted this value well, and it is good: the
            // minimum is found and the function stays good
            if (vt - predicted).abs() < 0.1 * vt.abs() && vt < p1.1 {
                break;
            }
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    fn points(f: impl Fn(f64) -> f64, a: f64, b: f64) -> (Vec<f64>, Vec<f64>) {
        let n = INTERIOR_POINTS + 1;
        let ts: Vec<f64> = (0..=n).map(|k| a + (b - a) * k as f64 / n as f64).collect();
        let vs = ts.iter().map(|&t| f(t)).collect();
        (ts, vs)
    }

    fn not_positive(v: f64) -> bool {
        not_above(v, 0.0)
    }

    #[test]
    fn a_sign_change_between_samples_is_bracketed_where_it_happens() {
        let f = |t: f64| 0.3 - t;
        let (ts, vs) = points(f, 0.0, 1.0);
        let bracket = first_bracket(&ts, &vs, not_positive, f).expect("found");
        assert_eq!((bracket.a, bracket.b), (0.25, 0.5));
        assert!(bracket.va > 0.0 && bracket.vb <= 0.0);
    }

    #[test]
    fn the_first_of_two_sign_changes_is_bracketed() {
        // bad on (0.3, 0.45) and after 0.8: positive at both ends of no
        // interval but the first
        let f = |t: f64| 1e-3 - (t - 0.3) * (t - 0.45) * (t - 0.8);
        let (ts, vs) = points(f, 0.0, 1.0);
        let bracket = first_bracket(&ts, &vs, not_positive, f).expect("found");
        assert!(bracket.b <= 0.5, "{bracket:?}");
    }

    #[test]
    fn a_dip_between_samples_is_found() {
        // a parabola with its minimum -1e-6 at t = 0.6, positive at every
        // sample (0, 0.25, 0.5, 0.75, 1)
        let f = |t: f64| 200.0 * (t - 0.6) * (t - 0.6) - 1e-6;
        let (ts, vs) = points(f, 0.0, 1.0);
        assert!(vs.iter().all(|&v| v > 0.0), "{vs:?}");
        let bracket = first_bracket(&ts, &vs, not_positive, f).expect("found");
        assert!(bracket.va > 0.0 && bracket.vb <= 0.0, "{bracket:?}");
        let root = 0.6 - (1e-6f64 / 200.0).sqrt();
        assert!(bracket.a <= root && root <= bracket.b, "{bracket:?} {root}");
    }

    #[test]
    fn a_dip_that_stays_good_is_no_event() {
        let f = |t: f64| 200.0 * (t - 0.6) * (t - 0.6) + 1e-6;
        let (ts, vs) = points(f, 0.0, 1.0);
        assert_eq!(first_bracket(&ts, &vs, not_positive, f), None);
        // a function far from 0 is not searched at all
        let mut calls = 0;
        let g = |t: f64| 1.0 + t * t;
        let (ts, vs) = points(g, 0.0, 1.0);
        let found = first_bracket(&ts, &vs, not_positive, |t| {
            calls += 1;
            g(t)
        });
        assert_eq!((found, calls), (None, 0));
    }

    #[test]
    fn a_nan_is_bad() {
        let f = |t: f64| if t < 0.6 { 1.0 } else { f64::NAN };
        let (ts, vs) = points(f, 0.0, 1.0);
        let bracket = first_bracket(&ts, &vs, not_positive, f).expect("found");
        assert_eq!((bracket.a, bracket.b), (0.5, 0.75));
    }

    #[test]
    fn a_bad_start_is_no_bracket() {
        let f = |t: f64| t - 0.5;
        let (ts, vs) = points(f, 0.0, 1.0);
        assert_eq!(first_bracket(&ts, &vs, not_positive, f), None);
    }
}
