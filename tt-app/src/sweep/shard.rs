//! `--shard I/N`: the I-th of N parts of a sweep (1-based, as Slurm numbers
//! an array job `--array=1-N`), the runs whose index is I - 1 modulo N.

use std::fmt;
use std::str::FromStr;

/// One of `count` parts of a sweep.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    /// Which part, 1 to `count`.
    pub part: usize,
    /// How many parts.
    pub count: usize,
}

impl Shard {
    /// The whole sweep as one part.
    pub const WHOLE: Shard = Shard { part: 1, count: 1 };

    /// Whether the run `index` (0-based) belongs to this part.
    pub fn contains(self, index: usize) -> bool {
        index % self.count == self.part - 1
    }

    /// How many of `runs` runs belong to this part.
    pub fn len(self, runs: usize) -> usize {
        if runs >= self.part {
            (runs - self.part) / self.count + 1
        } else {
            0
        }
    }

    /// Whether this part has none of `runs` runs.
    pub fn is_empty(self, runs: usize) -> bool {
        self.len(runs) == 0
    }

    /// The global index of this part's `k`-th run.
    pub fn index(self, k: usize) -> usize {
        self.part - 1 + k * self.count
    }
}

impl fmt::Display for Shard {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}/{}", self.part, self.count)
    }
}

impl FromStr for Shard {
    type Err = String;

    /// Parses `I/N` with 1 <= I <= N.
    ///
    /// ```
    /// use tt_app::sweep::shard::Shard;
    /// let shard: Shard = "2/4".parse().unwrap();
    /// assert!(shard.contains(1) && shard.contains(5) && !shard.contains(2));
    /// assert!("0/4".parse::<Shard>().is_err() && "5/4".parse::<Shard>().is_err());
    /// ```
    fn from_str(text: &str) -> Result<Shard, String> {
        let bad = || format!("expected I/N with 1 <= I <= N (e.g. 3/8), got {text:?}");
        let (part, count) = text.split_once('/').ok_or_else(bad)?;
        let part: usize = part.trim().parse().map_err(|_| bad())?;
        let count: usize = count.trim().parse().map_err(|_| bad())?;
        if count == 0 {
            return Err(format!(
                "the shard count is 0 in {text:?}; expected I/N with N >= 1"
            ));
        }
        if part == 0 || part > count {
            return Err(format!(
                "the shard index {part} is out of range 1 to {count} in {text:?}"
            ));
        }
        Ok(Shard { part, count })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parts_cover_every_run_once() {
        let runs = 23;
        let mut seen = vec![0; runs];
        for part in 1..=4 {
            let shard = Shard { part, count: 4 };
            let mine: Vec<usize> = (0..shard.len(runs)).map(|k| shard.index(k)).collect();
            assert!(mine.iter().all(|&i| shard.contains(i) && i < runs));
            for i in mine {
                seen[i] += 1;
            }
        }
        assert!(seen.iter().all(|&n| n == 1));
        assert_eq!(Shard { part: 5, count: 8 }.len(3), 0);
        assert_eq!(Shard::WHOLE.len(7), 7);
    }
}
