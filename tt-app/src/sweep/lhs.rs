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

/// The most samples of a Latin hypercube ([`LatinHypercube::new`] keeps a
/// permutation of the strata per key: 4 bytes a sample and key, 40 MB a key
/// at this cap).
pub const MAX_SAMPLES: usize = 10_000_000;

/// The increment of [`SplitMix64`]'s state per draw.
const GOLDEN: u64 = 0x9e37_79b9_7f4a_7c15;

/// One coordinate of a Latin hypercube: its interval, the stratum of each
/// sample, and the generator's state before the draws inside the strata.
#[derive(Debug, Clone, PartialEq)]
struct Coordinate {
    low: f64,
    high: f64,
    strata: Vec<u32>,
    /// The state from which sample `i`'s point in its stratum is drawn,
    /// the `i + 1`-th draw after it (SplitMix64 is a counter: any draw can be
    /// made directly).
    state: u64,
}

/// A Latin hypercube of `samples` points over boxes of keys: each point made
/// when asked ([`LatinHypercube::point`]), from one permutation of the
/// strata per coordinate (`u32`, [`MAX_SAMPLES`] at most), so that the memory
/// is 4 bytes a sample and key, never a row of values per sample. The points
/// are those of [`latin_hypercube`], bit for bit.
///
/// ```
/// use tt_app::sweep::lhs::{LatinHypercube, latin_hypercube};
/// let design = LatinHypercube::new(&[(0.0, 1.0), (10.0, 20.0)], 4, 7).unwrap();
/// assert_eq!(design.len(), 4);
/// assert_eq!(design.heap_bytes(), 2 * 4 * 4);
/// let points: Vec<Vec<f64>> = (0..4).map(|i| design.point(i)).collect();
/// assert_eq!(points, latin_hypercube(&[(0.0, 1.0), (10.0, 20.0)], 4, 7));
/// assert!(LatinHypercube::new(&[(0.0, 1.0)], 10_000_001, 0).is_err());
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct LatinHypercube {
    samples: usize,
    coordinates: Vec<Coordinate>,
}

impl LatinHypercube {
    /// The hypercube of `samples` points over `ranges` (each `(low, high)`)
    /// drawn from `seed`: for each coordinate a random permutation of the
    /// strata (Fisher-Yates), and a uniform point inside each stratum. More
    /// than [`MAX_SAMPLES`] samples are refused, with a sentence.
    pub fn new(ranges: &[(f64, f64)], samples: usize, seed: u64) -> Result<Self, String> {
        if samples > MAX_SAMPLES {
            return Err(format!(
                "--lhs {samples}: a Latin hypercube keeps a permutation of its samples for each \
                 --range key (4 bytes a sample and key), so it has at most {MAX_SAMPLES} samples; \
                 sample more with several sweeps of different --seed"
            ));
        }
        let mut rng = SplitMix64::new(seed);
        let mut coordinates = Vec::with_capacity(ranges.len());
        for &(low, high) in ranges {
            // samples <= MAX_SAMPLES < 2^32
            let mut strata: Vec<u32> = (0..samples as u32).collect();
            for i in (1..samples).rev() {
                let j = rng.below(i as u64 + 1) as usize;
                strata.swap(i, j);
            }
            coordinates.push(Coordinate {
                low,
                high,
                strata,
                state: rng.0,
            });
            rng.0 = rng.0.wrapping_add(GOLDEN.wrapping_mul(samples as u64));
        }
        Ok(LatinHypercube {
            samples,
            coordinates,
        })
    }

    /// The number of points.
    pub fn len(&self) -> usize {
        self.samples
    }

    /// Whether it has no point.
    pub fn is_empty(&self) -> bool {
        self.samples == 0
    }

    /// The bytes it holds beyond its own size: the strata, 4 a sample and
    /// coordinate.
    pub fn heap_bytes(&self) -> usize {
        self.coordinates
            .iter()
            .map(|c| c.strata.capacity() * std::mem::size_of::<u32>())
            .sum()
    }

    /// Point `index` (`< len()`), one value per coordinate.
    pub fn point(&self, index: usize) -> Vec<f64> {
        self.coordinates
            .iter()
            .map(|c| {
                let mut rng = SplitMix64(c.state.wrapping_add(GOLDEN.wrapping_mul(index as u64)));
                let u = (f64::from(c.strata[index]) + rng.next_unit()) / self.samples as f64;
                c.low + (c.high - c.low) * u
            })
            .collect()
    }
}

/// `samples` points of a Latin hypercube over `ranges` (each `(low, high)`),
/// as `samples` rows of one value per range ([`LatinHypercube`], all made at
/// once: for small designs). At most [`MAX_SAMPLES`] samples (fewer are
/// given beyond).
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
    LatinHypercube::new(ranges, samples.min(MAX_SAMPLES), seed)
        .map(|design| (0..design.len()).map(|i| design.point(i)).collect())
        .unwrap_or_default()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The points as the first versions made them, all at once.
    fn eager(ranges: &[(f64, f64)], samples: usize, seed: u64) -> Vec<Vec<f64>> {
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

    #[test]
    fn the_points_made_when_asked_are_those_made_at_once() {
        let ranges = [(0.0, 1.0), (-2.0, 2.0), (5.0, 6.0)];
        for (samples, seed) in [(1, 0), (2, 1), (50, 42), (997, 7)] {
            assert_eq!(
                latin_hypercube(&ranges, samples, seed),
                eager(&ranges, samples, seed)
            );
        }
    }

    #[test]
    fn memory_is_a_permutation_per_key_and_capped() {
        let design = LatinHypercube::new(&[(0.0, 1.0), (2.0, 3.0)], 100_000, 3).unwrap();
        assert_eq!(design.heap_bytes(), 2 * 100_000 * 4);
        let error = LatinHypercube::new(&[(0.0, 1.0)], 100_000_000, 3).unwrap_err();
        assert!(error.contains("at most 10000000 samples"), "{error}");
    }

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
