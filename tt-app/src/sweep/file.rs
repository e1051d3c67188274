//! `tt sweep --body-file PATH`: the body file, read and derived once when the
//! sweep starts (and again by `tt sweep merge`, for the keys and the figure's
//! caption), with the FNV-1a hash of its content for the sweep's definition
//! ([`crate::sweep::fingerprint`]).
//!
//! The path is written in the definition line, which `tt sweep merge` reads
//! back word by word: a path with white space (or not UTF-8) is refused.

use std::fmt;
use std::path::Path;

use tt_description::file::{self, Diagnostic};
use tt_symbolic::DerivedBody;

use crate::Error;
use crate::sweep::fingerprint::{fnv1a, hex};

/// A body file as a sweep uses it.
pub struct SweepFile {
    /// The path as given (and as the definition line writes it).
    pub path: String,
    /// The FNV-1a hash of the file's bytes.
    pub hash: u64,
    /// The body's name (the file's stem, as `tt simulate` names it).
    pub name: &'static str,
    /// The parameters' names, in the file's order.
    pub parameters: &'static [&'static str],
    /// The parameters' defaults, where the file gives one.
    pub defaults: Vec<Option<f64>>,
    /// The state's names (theta first), as the interpreted body has them.
    pub state: &'static [&'static str],
    /// The file's initial state (`init = (...)`; empty if it has none).
    pub initial: Vec<file::InitialValue>,
    /// The body as the engine derived it.
    pub body: DerivedBody,
}

impl fmt::Debug for SweepFile {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("SweepFile")
            .field("path", &self.path)
            .field("hash", &hex(self.hash))
            .field("name", &self.name)
            .field("parameters", &self.parameters)
            .field("state", &self.state)
            .finish_non_exhaustive()
    }
}

/// The most bytes of a body file that a sweep reads (and hashes): a body
/// file is a few kilobytes ([`tt_description::limits::MAX_FILE_BYTES`], the
/// limit of every body file read).
pub const MAX_BODY_FILE_BYTES: u64 = tt_description::limits::MAX_FILE_BYTES;

/// A name made to live as long as the process (a run names its parameters
/// and state by `&'static str`, as the built-in bodies do); once per sweep.
fn leak(s: &str) -> &'static str {
    tt_model::interned::name(s)
}

impl SweepFile {
    /// Reads and derives the file at `path`; refuses a path the definition
    /// line cannot hold, a file that cannot be read or derived (its
    /// diagnostic, `path:line:column`), and, given `expected`, a file whose
    /// content has another hash.
    pub fn load(path: &Path, expected: Option<u64>) -> Result<SweepFile, Error> {
        let shown = path
            .to_str()
            .filter(|p| !p.is_empty() && !p.contains(char::is_whitespace))
            .ok_or_else(|| {
                Error::Usage(format!(
                    "--body-file {:?}: the sweep's definition line (the first line of its CSV) \
                     cannot hold a path with white space or that is not UTF-8; give the file a \
                     path without",
                    path.display().to_string()
                ))
            })?
            .to_string();
        let refuse =
            |message: String| Error::BodyFile(Diagnostic::whole(&shown, message).to_string());
        // a regular file of at most 1 MiB, refused otherwise before it is read
        let bytes = file::read_bytes(path).map_err(refuse)?;
        let hash = fnv1a(&bytes);
        if let Some(expected) = expected.filter(|e| *e != hash) {
            return Err(Error::Usage(format!(
                "--body-file {shown}: not the file the sweep was defined with: the FNV-1a hash \
                 of its content is {}, --body-file-hash says {} (the file was changed?)",
                hex(hash),
                hex(expected)
            )));
        }
        let source = String::from_utf8(bytes).map_err(|_| {
            refuse("cannot read the body file: stream did not contain valid UTF-8".into())
        })?;
        let stem = path
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_else(|| "body".to_string());
        let file =
            file::parse(&source, &shown, &stem).map_err(|d| Error::BodyFile(d.to_string()))?;
        let parameters: Vec<&'static str> = file.parameters.iter().map(|p| leak(&p.name)).collect();
        let state: Vec<&'static str> = file
            .body
            .derivation
            .state_names()
            .into_iter()
            .map(leak)
            .collect();
        Ok(SweepFile {
            path: shown,
            hash,
            name: leak(&file.name),
            parameters: tt_model::interned::list(parameters),
            defaults: file.parameters.iter().map(|p| p.default).collect(),
            state: tt_model::interned::list(state),
            initial: file.initial,
            body: file.body,
        })
    }

    /// The file's default of the parameter `name`, if it gives one.
    pub fn default_of(&self, name: &str) -> Option<f64> {
        let i = self.parameters.iter().position(|p| *p == name)?;
        self.defaults[i]
    }

    /// Whether the body has a vector form (every body but a planar one).
    pub fn has_vector_form(&self) -> bool {
        self.body.vector.is_some()
    }
}
