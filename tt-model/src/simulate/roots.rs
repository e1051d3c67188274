//! Locating a sign change of an event function inside one step.

/// The most bisection-like iterations of [`locate`].
const MAX_ITERATIONS: usize = 100;

/// The time in `[a, b]` where `g` changes sign, given `g(a) = ga` and
/// `g(b) = gb` of different signs (or `gb == 0`): the Illinois variant of
/// regula falsi, which converges superlinearly on smooth functions and, like
/// bisection, never leaves the bracket. It stops when the bracket is below
/// `4 eps max(|a|, |b|, 1e-300)`, and returns its right end: the first time at
/// which the sign has changed. A non-finite `g` inside the bracket is treated
/// as a changed sign, so that the root found is never past a non-finite value.
pub(crate) fn locate(
    mut g: impl FnMut(f64) -> f64,
    mut a: f64,
    mut b: f64,
    ga: f64,
    gb: f64,
) -> f64 {
    let left_sign = ga > 0.0;
    let (mut fa, mut fb) = (ga, gb);
    // -1: the left end was kept last time, +1: the right end.
    let mut side = 0i8;
    for _ in 0..MAX_ITERATIONS {
        let width = b - a;
        if width <= 4.0 * f64::EPSILON * a.abs().max(b.abs()).max(1e-300) {
            break;
        }
        let mut t = if fa.is_finite() && fb.is_finite() && fa != fb {
            (a * fb - b * fa) / (fb - fa)
        } else {
            0.5 * (a + b)
        };
        // Keep the trial point well inside the bracket.
        if !(t > a + 0.01 * width && t < b - 0.01 * width) {
            t = 0.5 * (a + b);
        }
        let ft = g(t);
        if ft.is_finite() && (ft > 0.0) == left_sign && ft != 0.0 {
            a = t;
            fa = ft;
            if side == -1 {
                fb *= 0.5;
            }
            side = -1;
        } else {
            b = t;
            fb = if ft.is_finite() { ft } else { 0.0 };
            if side == 1 {
                fa *= 0.5;
            }
            side = 1;
        }
    }
    b
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_a_simple_root() {
        let root = locate(|t| t * t - 2.0, 0.0, 2.0, -2.0, 2.0);
        assert!((root - 2f64.sqrt()).abs() < 1e-14, "{root}");
        let root = locate(|t| t.cos(), 1.0, 2.0, 1f64.cos(), 2f64.cos());
        assert!((root - std::f64::consts::FRAC_PI_2).abs() < 1e-14, "{root}");
    }

    #[test]
    fn finds_a_pole_as_a_sign_change() {
        // 1 / (1.5 - t) changes sign at its pole.
        let g = |t: f64| 1.0 / (1.5 - t);
        let root = locate(g, 1.0, 2.0, g(1.0), g(2.0));
        assert!((root - 1.5).abs() < 1e-12, "{root}");
    }

    #[test]
    fn stops_before_a_nan() {
        let g = |t: f64| if t < 0.3 { 1.0 } else { f64::NAN };
        let root = locate(g, 0.0, 1.0, 1.0, f64::NAN);
        assert!((root - 0.3).abs() < 1e-12, "{root}");
    }

    #[test]
    fn a_zero_at_the_right_end() {
        let root = locate(|t| 1.0 - t, 0.0, 1.0, 1.0, 0.0);
        assert!((root - 1.0).abs() < 1e-12, "{root}");
    }
}
