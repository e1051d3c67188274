//! The lines of a sweep's CSV read back (by `tt sweep merge` and `tt sweep
//! --resume`), each with its line number, a last line without its end of
//! line refused: the file was cut short (a row whose last number lost its
//! exponent still parses, so the end of line is what shows it).

use std::fs::File;
use std::io::{self, BufRead, BufReader};
use std::path::{Path, PathBuf};

use crate::Error;

/// The lines of a file being read.
#[derive(Debug)]
pub struct Lines {
    path: PathBuf,
    reader: BufReader<File>,
    /// The number of the last line read (1-based).
    pub number: usize,
}

impl Lines {
    /// Opens the file at `path`.
    pub fn open(path: &Path) -> Result<Lines, Error> {
        let file = File::open(path).map_err(read_error(path))?;
        Ok(Lines {
            path: path.to_path_buf(),
            reader: BufReader::new(file),
            number: 0,
        })
    }

    /// The file's path.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// The next line without its end of line; `None` at the end of the file;
    /// a usage error naming the file and the line for a last line cut short.
    pub fn next_line(&mut self) -> Result<Option<String>, Error> {
        let mut line = String::new();
        let read = self
            .reader
            .read_line(&mut line)
            .map_err(read_error(&self.path))?;
        if read == 0 {
            return Ok(None);
        }
        self.number += 1;
        if !line.ends_with('\n') {
            return Err(Error::Usage(format!(
                "{}:{}: the line is cut short (the file ends inside it, without an end of line): \
                 the file is incomplete",
                self.path.display(),
                self.number
            )));
        }
        line.pop();
        if line.ends_with('\r') {
            line.pop();
        }
        Ok(Some(line))
    }
}

/// An I/O error reading `path`.
pub fn read_error(path: &Path) -> impl Fn(io::Error) -> Error + '_ {
    move |e| Error::Io(format!("{}: cannot be read: {e}", path.display()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_last_line_without_its_end_is_refused() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("p.csv");
        std::fs::write(&path, "a\r\nb\nc").unwrap();
        let mut lines = Lines::open(&path).unwrap();
        assert_eq!(lines.next_line().unwrap().as_deref(), Some("a"));
        assert_eq!(lines.next_line().unwrap().as_deref(), Some("b"));
        let error = lines.next_line().unwrap_err().to_string();
        assert!(error.contains("p.csv:3: the line is cut short"), "{error}");
        std::fs::write(&path, "a\n").unwrap();
        let mut lines = Lines::open(&path).unwrap();
        assert_eq!(lines.next_line().unwrap().as_deref(), Some("a"));
        assert_eq!(lines.next_line().unwrap(), None);
    }
}
