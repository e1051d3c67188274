//! Latin hypercube samples: `N` points in a box such that each coordinate's
//! range, cut into `N` equal strata, has exactly one point in each; drawn
//! from a seeded generator of our own ([`SplitMix64`]), so that a seed gives
//! the same points on every machine and with every version of the tool.

/// Sebastiano Vigna's SplitMix64 generator: 64 bits of state, fully
/// specified, so its sequence never changes.
#[derive(Debug, Clone)]
pub struct SplitMix64(u64);

impl SplitMix64 {
    /// The generator started from `seed`.
    pub fn new(seed: u64) -> Self {
        SplitMix64(seed)
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    /// A uniform number in `[0, 1)` (53 random bits).
    pub fn next_unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    /// A uniform integer in `0..n` (`n > 0`), without modulo bias.
    pub fn below(&mut self, n: u64) -> u64 {
        let zone = u64::MAX - u64::MAX % n;
        loop {
            let x = self.next_u64();
            if x < zone {
                return x % n;
            }
        }
    }
}

/// `samples` points of a Latin hypercube over `ranges` (each `(low, high)`),
/// as `samples` rows of one value per range: for each coordinate a random
/// permutation of the strata (Fisher-Yates), and a uniform point inside
/// each stratum.
///
/// ```
/// use tt_app::sweep::lhs::latin_hypercube;
/// let points = latin_hypercube(&[(0.0, 1.0), (10.0, 20.0)], 4, 7);
/// assert_eq!(points.len(), 4);
/// let mut strata: Vec<usize> = points.iter().map(|p| (p[0] * 4.0) as usize).collect();
/// strata.sort();
/// assert_eq!(strata, [0, 1, 2, 3]);
/// assert_eq!(points, latin_hypercube(&[(0.0, 1.0), (10.0, 20.0)], 4, 7));
/// ```
pub fn latin_hypercube(ranges: &[(f64, f64)], samples: usize, seed: u64) -> Vec<Vec<f64>> {
    let mut rng = SplitMix64::new(seed);
    let mut points = vec![Vec::with_capacity(ranges.len()); samples];
    for &(low, high) in ranges {
        let mut strata: Vec<usize> = (0..samples).collect();
        for i in (1..samples).rev() {
            let j = rng.below(i as u64 + 1) as usize;
            strata.swap(i, j);
        }
        for (point, stratum) in points.iter_mut().zip(strata) {
            let u = (stratum as f64 + rng.next_unit()) / samples as f64;
            point.push(low + (high - low) * u);
        }
    }
    points
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_generator_is_fixed() {
        // SplitMix64 from seed 0: its published first output
        assert_eq!(SplitMix64::new(0).next_u64(), 0xe220_a839_7b1d_cdaf);
    }

    #[test]
    fn one_point_per_stratum_in_every_coordinate() {
        let n = 50;
        let points = latin_hypercube(&[(0.0, 1.0), (-2.0, 2.0), (5.0, 6.0)], n, 42);
        for (d, (low, high)) in [(0.0, 1.0), (-2.0, 2.0), (5.0, 6.0)]
            .into_iter()
            .enumerate()
        {
            let mut seen = vec![false; n];
            for p in &points {
                assert!(p[d] >= low && p[d] < high);
                let s = ((p[d] - low) / (high - low) * n as f64) as usize;
                assert!(!seen[s]);
                seen[s] = true;
            }
        }
        assert_ne!(
            points,
            latin_hypercube(&[(0.0, 1.0), (-2.0, 2.0), (5.0, 6.0)], n, 43)
        );
    }
}
