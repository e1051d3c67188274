//! [`Spill`]: one column of the JSON output kept in a temporary file while
//! the run goes, and serialized from it at the end, so that a run of any
//! length takes constant memory.

use std::fs::File;
use std::io::{self, BufReader, BufWriter, Read, Seek, SeekFrom, Write};
use std::path::Path;

use serde::ser::{Error as _, SerializeSeq};
use serde::{Serialize, Serializer};

/// A column's values so far, as the bits of each `f64` (NaN for a missing
/// value) in an unnamed temporary file.
#[derive(Debug)]
pub struct Spill {
    file: BufWriter<File>,
}

impl Spill {
    /// An empty column in a temporary file in `folder`.
    pub fn new(folder: &Path) -> io::Result<Self> {
        Ok(Spill {
            file: BufWriter::new(tempfile::tempfile_in(folder)?),
        })
    }

    /// Appends `value` (`None`: missing, serialized as `null`).
    pub fn push(&mut self, value: Option<f64>) -> io::Result<()> {
        self.file
            .write_all(&value.unwrap_or(f64::NAN).to_le_bytes())
    }

    /// The column, ready to be read back.
    pub fn finish(self) -> io::Result<SpilledColumn> {
        let mut file = self.file.into_inner().map_err(|e| e.into_error())?;
        file.seek(SeekFrom::Start(0))?;
        Ok(SpilledColumn { file })
    }
}

/// A complete column, serialized as an array of numbers (`null` for a
/// missing value) read from its file as it is written out.
#[derive(Debug)]
pub struct SpilledColumn {
    file: File,
}

impl Serialize for SpilledColumn {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let mut reader = BufReader::new(&self.file);
        let mut seq = serializer.serialize_seq(None)?;
        let mut bytes = [0; 8];
        loop {
            match reader.read_exact(&mut bytes) {
                Ok(()) => seq.serialize_element(&f64::from_le_bytes(bytes))?,
                Err(e) if e.kind() == io::ErrorKind::UnexpectedEof => break,
                Err(e) => return Err(S::Error::custom(e)),
            }
        }
        seq.end()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_column_comes_back_as_an_array() {
        let folder = tempfile::tempdir().unwrap();
        let mut spill = Spill::new(folder.path()).unwrap();
        for value in [Some(0.1), None, Some(155.0), Some(-0.0)] {
            spill.push(value).unwrap();
        }
        let column = spill.finish().unwrap();
        assert_eq!(
            serde_json::to_string(&column).unwrap(),
            "[0.1,null,155.0,-0.0]"
        );
        let empty = Spill::new(folder.path()).unwrap().finish().unwrap();
        assert_eq!(serde_json::to_string(&empty).unwrap(), "[]");
    }
}
