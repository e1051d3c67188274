//! The zero contour of a function sampled on a rectilinear lattice, as line
//! segments (marching squares, with linear interpolation along the cell edges).

/// The segments where `f` crosses 0: `f[i * ys.len() + j]` is its value at
/// `(xs[i], ys[j])` (both increasing); NaN values leave their cells out.
///
/// ```
/// use tt_app::figures::plot::contour::zero_contour;
/// let (xs, ys) = ([0.0, 1.0], [0.0, 1.0]);
/// // f = x - 0.5: the vertical line x = 0.5
/// let segments = zero_contour(&xs, &ys, &[-0.5, -0.5, 0.5, 0.5]);
/// assert_eq!(segments, [((0.5, 0.0), (0.5, 1.0))]);
/// ```
pub fn zero_contour(xs: &[f64], ys: &[f64], f: &[f64]) -> Vec<((f64, f64), (f64, f64))> {
    let ny = ys.len();
    let mut segments = Vec::new();
    if xs.len() < 2 || ny < 2 || f.len() != xs.len() * ny {
        return segments;
    }
    let at = |i: usize, j: usize| f[i * ny + j];
    for i in 0..xs.len() - 1 {
        for j in 0..ny - 1 {
            // the corners counter-clockwise from (i, j)
            let corners = [
                ((xs[i], ys[j]), at(i, j)),
                ((xs[i + 1], ys[j]), at(i + 1, j)),
                ((xs[i + 1], ys[j + 1]), at(i + 1, j + 1)),
                ((xs[i], ys[j + 1]), at(i, j + 1)),
            ];
            if corners.iter().any(|(_, v)| !v.is_finite()) {
                continue;
            }
            let mut crossings = Vec::with_capacity(4);
            for k in 0..4 {
                let ((x0, y0), a) = corners[k];
                let ((x1, y1), b) = corners[(k + 1) % 4];
                if (a < 0.0) != (b < 0.0) {
                    let s = a / (a - b);
                    crossings.push((x0 + s * (x1 - x0), y0 + s * (y1 - y0)));
                }
            }
            // two crossings: one segment; four (a saddle): two, paired in order
            for pair in crossings.chunks_exact(2) {
                segments.push((pair[0], pair[1]));
            }
        }
    }
    segments
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_diagonal_line() {
        let xs = [0.0, 1.0, 2.0];
        let ys = [0.0, 1.0, 2.0];
        // f = y - x
        let f: Vec<f64> = xs
            .iter()
            .flat_map(|x| ys.iter().map(move |y| y - x + 0.5))
            .collect();
        let segments = zero_contour(&xs, &ys, &f);
        assert!(!segments.is_empty());
        for (a, b) in segments {
            assert!((a.1 - a.0 + 0.5).abs() < 1e-12 && (b.1 - b.0 + 0.5).abs() < 1e-12);
        }
    }
}
