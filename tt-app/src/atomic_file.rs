//! Create a file atomically: open a temporary file in the target's folder up
//! front, write it, and rename it over the target on success.
//!
//! [`AtomicFile::create`] fails at once where the target could not be written
//! (a folder that does not exist or is not writable, a target that is a
//! folder or a read-only file), so that a command can check its output
//! before it computes anything. The bytes go to a temporary file beside the
//! target (`.NAME.XXXXXX.tmp`) through a buffer (so that a serializer that
//! writes token by token makes few system calls); [`AtomicFile::commit`]
//! flushes the buffer, syncs the file and renames it
//! to the target, which therefore holds either its old content or the whole
//! new one, never a half-written file. An `AtomicFile` dropped without a
//! commit (an error, a panic) removes its temporary file; only a killed
//! process leaves one behind.
//!
//! A new file gets the permissions a plain `File::create` would give
//! (0666 less the umask); a replaced file keeps its permissions. A symbolic
//! link at the target is refused: writing through it would replace the file
//! it points to, which may be anything (the commands say so before any work,
//! [`crate::paths::check_outputs`]).
//!
//! ```
//! use std::io::Write;
//! use tt_app::atomic_file::AtomicFile;
//!
//! let dir = tempfile::tempdir()?;
//! let path = dir.path().join("figure.svg");
//! let mut file = AtomicFile::create(&path)?;
//! file.write_all(b"<svg/>")?;
//! assert!(!path.exists()); // nothing under the final name yet
//! file.commit()?;
//! assert_eq!(std::fs::read(&path)?, b"<svg/>");
//! // a folder, or a folder that does not exist, fails up front
//! assert!(AtomicFile::create(dir.path()).is_err());
//! assert!(AtomicFile::create(dir.path().join("no/such/figure.svg")).is_err());
//! # Ok::<(), std::io::Error>(())
//! ```

use std::ffi::OsString;
use std::fs::{self, File, OpenOptions};
use std::io::{self, BufWriter, Write};
use std::path::{Path, PathBuf};

use tempfile::NamedTempFile;

/// A file being written under a temporary name, renamed to its final path
/// by [`AtomicFile::commit`]. Writes go through [`Write`] or [`AtomicFile::writer`];
/// a library that wants a path can write to [`AtomicFile::path_for_writing`].
#[derive(Debug)]
pub struct AtomicFile {
    /// The temporary file behind its buffer, removed when dropped.
    temp: NamedTempFile<BufWriter<File>>,
    /// The final path (never a symbolic link).
    target: PathBuf,
    /// The final path as given.
    path: PathBuf,
}

impl AtomicFile {
    /// Checks that `path` can be written and opens a temporary file in its
    /// folder. Fails (with the operating system's error where there is one)
    /// if the folder does not exist or is not writable, if `path` is a
    /// folder, ends in a separator, is a symbolic link or names something
    /// other than a regular file, or if it is a file that cannot be opened
    /// for writing.
    pub fn create(path: impl AsRef<Path>) -> io::Result<AtomicFile> {
        let path = path.as_ref();
        if path.as_os_str().is_empty() {
            return Err(io::Error::new(
                io::ErrorKind::InvalidInput,
                "the path is empty",
            ));
        }
        if ends_in_separator(path) {
            return Err(io::Error::new(
                io::ErrorKind::InvalidInput,
                "the path ends in a separator: it names a folder",
            ));
        }
        if fs::symlink_metadata(path).is_ok_and(|meta| meta.file_type().is_symlink()) {
            return Err(io::Error::new(
                io::ErrorKind::InvalidInput,
                "it is a symbolic link: writing through it would replace the file it points to",
            ));
        }
        let target = path.to_path_buf();
        let existing = match fs::metadata(&target) {
            Ok(meta) if meta.is_dir() => {
                // The operating system's own words where it has them
                // ("Is a directory (os error 21)").
                OpenOptions::new().write(true).open(&target)?;
                return Err(io::ErrorKind::IsADirectory.into());
            }
            Ok(meta) if !meta.is_file() => {
                return Err(io::Error::new(
                    io::ErrorKind::InvalidInput,
                    "it is not a regular file",
                ));
            }
            Ok(meta) => {
                // The rename would replace a read-only file: refuse, as
                // writing it in place would.
                OpenOptions::new().write(true).open(&target)?;
                Some(meta.permissions())
            }
            Err(e) if e.kind() == io::ErrorKind::NotFound => None,
            Err(e) => return Err(e),
        };
        let folder = match target.parent() {
            Some(parent) if !parent.as_os_str().is_empty() => parent,
            _ => Path::new("."),
        };
        // The folder's own error (not found, not a folder) rather than the
        // temporary file's.
        if !fs::metadata(folder)?.is_dir() {
            return Err(io::Error::from(io::ErrorKind::NotADirectory));
        }
        let mut prefix = OsString::from(".");
        prefix.push(target.file_name().unwrap_or_default());
        prefix.push(".");
        let temp = tempfile::Builder::new()
            .prefix(&prefix)
            .suffix(".tmp")
            .make_in(folder, |temp_path| {
                let mut options = OpenOptions::new();
                options.write(true).create_new(true);
                #[cfg(unix)]
                {
                    use std::os::unix::fs::OpenOptionsExt;
                    options.mode(0o666);
                }
                options.open(temp_path).map(BufWriter::new)
            })?;
        if let Some(permissions) = existing {
            temp.as_file().get_ref().set_permissions(permissions)?;
        }
        Ok(AtomicFile {
            temp,
            target,
            path: path.to_path_buf(),
        })
    }

    /// The final path, as given to [`AtomicFile::create`].
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// The temporary file's path, for a library that writes to a path
    /// rather than to a writer: whatever it writes there is what
    /// [`AtomicFile::commit`] moves to the final path.
    pub fn path_for_writing(&self) -> &Path {
        self.temp.path()
    }

    /// The temporary file's buffered writer, to write to.
    pub fn writer(&mut self) -> &mut BufWriter<File> {
        self.temp.as_file_mut()
    }

    /// Flushes and syncs the temporary file and renames it to the final
    /// path. On an error the temporary file is removed and the final path
    /// is left as it was.
    pub fn commit(mut self) -> io::Result<()> {
        self.temp.as_file_mut().flush()?;
        self.temp.as_file().get_ref().sync_all()?;
        self.temp
            .persist(&self.target)
            .map(drop)
            .map_err(|e| e.error)
    }
}

impl Write for AtomicFile {
    fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
        self.writer().write(buf)
    }

    fn flush(&mut self) -> io::Result<()> {
        self.writer().flush()
    }
}

/// Whether `path` ends in a path separator (`Path` forgets it: `a.svg/` has
/// the file name `a.svg`).
fn ends_in_separator(path: &Path) -> bool {
    let text = path.as_os_str().as_encoded_bytes();
    text.last()
        .is_some_and(|&b| std::path::is_separator(char::from(b)))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The names in `dir`.
    fn names(dir: &Path) -> Vec<String> {
        let mut names: Vec<String> = fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        names.sort();
        names
    }

    #[test]
    fn nothing_is_under_the_final_name_until_the_commit() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("out.svg");
        let mut file = AtomicFile::create(&path).unwrap();
        assert_eq!(file.path(), path);
        file.write_all(b"half").unwrap();
        file.flush().unwrap();
        assert!(!path.exists());
        // the bytes are in a temporary file beside it
        let temp = file.path_for_writing().to_path_buf();
        assert_eq!(temp.parent(), Some(dir.path()));
        let name = temp.file_name().unwrap().to_string_lossy().into_owned();
        assert!(
            name.starts_with(".out.svg.") && name.ends_with(".tmp"),
            "{name}"
        );
        assert_eq!(fs::read(&temp).unwrap(), b"half");
        file.writer().write_all(b" and whole").unwrap();
        file.commit().unwrap();
        assert_eq!(fs::read(&path).unwrap(), b"half and whole");
        assert_eq!(names(dir.path()), ["out.svg"]);
    }

    #[test]
    fn a_dropped_file_leaves_nothing() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("out.svg");
        {
            let mut file = AtomicFile::create(&path).unwrap();
            file.write_all(b"never committed").unwrap();
        }
        assert!(names(dir.path()).is_empty(), "{:?}", names(dir.path()));
        // an old file under the final name is left as it was
        fs::write(&path, b"old").unwrap();
        {
            let mut file = AtomicFile::create(&path).unwrap();
            file.write_all(b"new").unwrap();
        }
        assert_eq!(fs::read(&path).unwrap(), b"old");
        assert_eq!(names(dir.path()), ["out.svg"]);
    }

    #[test]
    fn a_commit_replaces_an_old_file() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("out.svg");
        fs::write(&path, b"an old and longer content").unwrap();
        let mut file = AtomicFile::create(&path).unwrap();
        file.write_all(b"new").unwrap();
        file.commit().unwrap();
        assert_eq!(fs::read(&path).unwrap(), b"new");
    }

    #[test]
    fn a_library_may_write_to_the_temporary_path() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("out.svg");
        let file = AtomicFile::create(&path).unwrap();
        fs::write(file.path_for_writing(), b"by path").unwrap();
        assert!(!path.exists());
        file.commit().unwrap();
        assert_eq!(fs::read(&path).unwrap(), b"by path");
    }

    #[test]
    fn unwritable_targets_fail_up_front() {
        let dir = tempfile::tempdir().unwrap();
        let missing = AtomicFile::create(dir.path().join("no/such/out.svg")).unwrap_err();
        assert_eq!(missing.kind(), io::ErrorKind::NotFound, "{missing}");
        let folder = AtomicFile::create(dir.path()).unwrap_err();
        assert_eq!(folder.kind(), io::ErrorKind::IsADirectory, "{folder}");
        let mut slash = dir.path().join("out.svg").into_os_string();
        slash.push("/");
        assert!(AtomicFile::create(PathBuf::from(slash)).is_err());
        fs::write(dir.path().join("file"), b"").unwrap();
        let under_a_file = AtomicFile::create(dir.path().join("file/out.svg")).unwrap_err();
        assert_eq!(
            under_a_file.kind(),
            io::ErrorKind::NotADirectory,
            "{under_a_file}"
        );
        assert!(AtomicFile::create("").is_err());
        // nothing was left behind
        assert_eq!(names(dir.path()), ["file"]);
    }

    #[cfg(unix)]
    #[test]
    fn permissions_are_those_of_a_plain_create_or_kept() {
        use std::os::unix::fs::PermissionsExt;
        let dir = tempfile::tempdir().unwrap();
        let plain = dir.path().join("plain");
        File::create(&plain).unwrap();
        let path = dir.path().join("new.svg");
        AtomicFile::create(&path).unwrap().commit().unwrap();
        let mode = |p: &Path| fs::metadata(p).unwrap().permissions().mode() & 0o777;
        assert_eq!(mode(&path), mode(&plain));
        fs::set_permissions(&path, fs::Permissions::from_mode(0o640)).unwrap();
        AtomicFile::create(&path).unwrap().commit().unwrap();
        assert_eq!(mode(&path), 0o640);
    }

    #[cfg(unix)]
    #[test]
    fn a_symbolic_link_is_refused() {
        let dir = tempfile::tempdir().unwrap();
        let real = dir.path().join("real.svg");
        fs::write(&real, b"old").unwrap();
        let link = dir.path().join("link.svg");
        std::os::unix::fs::symlink(&real, &link).unwrap();
        let error = AtomicFile::create(&link).unwrap_err();
        assert_eq!(error.kind(), io::ErrorKind::InvalidInput, "{error}");
        assert!(error.to_string().contains("symbolic link"), "{error}");
        assert_eq!(fs::read(&real).unwrap(), b"old");
        // a dangling link as well, and nothing is left behind
        let dangling = dir.path().join("dangling.svg");
        std::os::unix::fs::symlink(dir.path().join("none"), &dangling).unwrap();
        assert!(AtomicFile::create(&dangling).is_err());
        assert_eq!(names(dir.path()), ["dangling.svg", "link.svg", "real.svg"]);
    }
}
