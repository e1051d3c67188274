//! [`AtomicFile`]: an output file that appears under its name only when it
//! is complete. It is a temporary file in the same folder, created up front
//! (so that a path that cannot be written is known before any work is done)
//! and renamed over the final name by [`AtomicFile::commit`]; dropped
//! without a commit (an error, a crash), it leaves nothing behind.

use std::fs::File;
use std::io::{self, BufWriter, Write};
use std::path::{Path, PathBuf};

use tempfile::NamedTempFile;

/// A file being written, under a temporary name until committed.
#[derive(Debug)]
pub struct AtomicFile {
    path: PathBuf,
    temporary: BufWriter<NamedTempFile>,
}

impl AtomicFile {
    /// Creates the temporary file next to `path`. Fails, with a message
    /// naming the path, if the folder does not exist or cannot be written,
    /// or if `path` is a folder.
    ///
    /// ```
    /// use std::io::Write;
    /// let folder = tempfile::tempdir().unwrap();
    /// let path = folder.path().join("run.csv");
    /// let mut file = tt::atomic_file::AtomicFile::create(&path).unwrap();
    /// writeln!(file, "t,theta").unwrap();
    /// assert!(!path.exists()); // not until it is complete
    /// file.commit().unwrap();
    /// assert_eq!(std::fs::read_to_string(&path).unwrap(), "t,theta\n");
    /// assert!(tt::atomic_file::AtomicFile::create(folder.path()).is_err()); // a folder
    /// ```
    pub fn create(path: &Path) -> io::Result<AtomicFile> {
        if path.is_dir() {
            return Err(io::Error::new(
                io::ErrorKind::IsADirectory,
                "it is a folder, not a file",
            ));
        }
        let folder = match path.parent() {
            Some(parent) if !parent.as_os_str().is_empty() => parent,
            _ => Path::new("."),
        };
        let name = path
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default();
        if !folder.is_dir() {
            return Err(io::Error::new(
                io::ErrorKind::NotFound,
                format!("the folder {} does not exist", folder.display()),
            ));
        }
        let prefix = format!(".{name}.");
        let mut builder = tempfile::Builder::new();
        builder.prefix(&prefix).suffix(".partial");
        // an ordinary file once renamed (tempfile's default is private, 0600)
        #[cfg(unix)]
        builder.permissions(std::os::unix::fs::PermissionsExt::from_mode(0o666));
        let temporary = builder.tempfile_in(folder).map_err(|e| {
            // the reason, without the temporary name tempfile adds
            io::Error::new(
                e.kind(),
                format!("cannot create a file in {}: {}", folder.display(), e.kind()),
            )
        })?;
        Ok(AtomicFile {
            path: path.to_path_buf(),
            temporary: BufWriter::new(temporary),
        })
    }

    /// The final path.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// The temporary file's handle (for reading back what was written).
    pub fn file(&mut self) -> io::Result<&mut File> {
        self.temporary.flush()?;
        Ok(self.temporary.get_mut().as_file_mut())
    }

    /// Flushes the file and renames it to its final path, replacing what
    /// was there.
    pub fn commit(self) -> io::Result<()> {
        let temporary = self.temporary.into_inner().map_err(|e| e.into_error())?;
        temporary.as_file().sync_data()?;
        temporary.persist(&self.path).map_err(|e| e.error)?;
        Ok(())
    }
}

impl Write for AtomicFile {
    fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
        self.temporary.write(buf)
    }

    fn write_all(&mut self, buf: &[u8]) -> io::Result<()> {
        self.temporary.write_all(buf)
    }

    fn flush(&mut self) -> io::Result<()> {
        self.temporary.flush()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nothing_is_left_without_a_commit() {
        let folder = tempfile::tempdir().unwrap();
        let path = folder.path().join("x.json");
        {
            let mut file = AtomicFile::create(&path).unwrap();
            file.write_all(b"{\"half\": ").unwrap();
        }
        assert!(!path.exists());
        assert_eq!(std::fs::read_dir(folder.path()).unwrap().count(), 0);
    }

    #[test]
    fn a_commit_replaces_the_old_file() {
        let folder = tempfile::tempdir().unwrap();
        let path = folder.path().join("x.csv");
        std::fs::write(&path, "old").unwrap();
        let mut file = AtomicFile::create(&path).unwrap();
        file.write_all(b"new").unwrap();
        assert_eq!(std::fs::read_to_string(&path).unwrap(), "old");
        file.commit().unwrap();
        assert_eq!(std::fs::read_to_string(&path).unwrap(), "new");
        assert_eq!(std::fs::read_dir(folder.path()).unwrap().count(), 1);
    }

    #[test]
    fn a_missing_folder_is_an_error_up_front() {
        let error = AtomicFile::create(Path::new("/nonexistent/folder/x.csv")).unwrap_err();
        assert_eq!(
            error.to_string(),
            "the folder /nonexistent/folder does not exist"
        );
    }
}
