//! Errors of the engine, each tied to the place in the description it is about.

use std::fmt;

/// An opaque location in the description: the macro maps it back to a span,
/// the text parser uses byte offsets.
pub type Loc = u32;

/// A mistake in a description or a system the engine cannot solve.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Error {
    /// Where the mistake is; `None` for the description as a whole.
    pub loc: Option<Loc>,
    /// What is wrong, for a physicist.
    pub message: String,
}

impl Error {
    /// An error at `loc`.
    pub fn at(loc: Loc, message: impl Into<String>) -> Error {
        Error {
            loc: Some(loc),
            message: message.into(),
        }
    }

    /// An error about the description as a whole.
    pub fn whole(message: impl Into<String>) -> Error {
        Error {
            loc: None,
            message: message.into(),
        }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for Error {}

/// The closest candidate to `word` within a small edit distance, for
/// "did you mean" hints.
///
/// ```
/// assert_eq!(tt_symbolic::did_you_mean("alpah", ["alpha", "R"]), Some("alpha"));
/// assert_eq!(tt_symbolic::did_you_mean("zzz", ["alpha", "R"]), None);
/// ```
pub fn did_you_mean<'a>(
    word: &str,
    candidates: impl IntoIterator<Item = &'a str>,
) -> Option<&'a str> {
    let limit = (word.chars().count() / 3).max(1);
    candidates
        .into_iter()
        .map(|c| (edit_distance(word, c), c))
        .filter(|(d, _)| *d <= limit)
        .min_by_key(|(d, _)| *d)
        .map(|(_, c)| c)
}

fn edit_distance(a: &str, b: &str) -> usize {
    // optimal string alignment: insertions, deletions, substitutions and
    // transpositions of neighbours (`alpah` is one step from `alpha`)
    let a: Vec<char> = a.chars().collect();
    let b: Vec<char> = b.chars().collect();
    let mut d = vec![vec![0usize; b.len() + 1]; a.len() + 1];
    for (i, row) in d.iter_mut().enumerate() {
        row[0] = i;
    }
    for (j, cell) in d[0].iter_mut().enumerate() {
        *cell = j;
    }
    for i in 1..=a.len() {
        for j in 1..=b.len() {
            let cost = usize::from(a[i - 1] != b[j - 1]);
            let mut v = (d[i - 1][j] + 1)
                .min(d[i][j - 1] + 1)
                .min(d[i - 1][j - 1] + cost);
            if i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] {
                v = v.min(d[i - 2][j - 2] + 1);
            }
            d[i][j] = v;
        }
    }
    d[a.len()][b.len()]
}
