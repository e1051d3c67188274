//! The outputs of a command checked against each other and against its
//! inputs before any work ([`check_outputs`]): an output may not be one of
//! the inputs (it would replace what is being read), two outputs may not be
//! the same file (one would replace the other), and an output may not be a
//! symbolic link (writing it would replace the file the link points to,
//! which may be anything: the command refuses rather than guess).
//!
//! "The same file" is decided by the file system, not by the spelling of the
//! paths: where both files exist, by their device and inode (so that a
//! symbolic link, a hard link, `./x` and `dir/../x` are all recognised);
//! where a file does not exist yet, by its folder's canonical path and its
//! name.
//!
//! ```
//! use std::path::Path;
//! use tt_app::paths::check_outputs;
//!
//! let dir = tempfile::tempdir()?;
//! let body = dir.path().join("egg.body");
//! std::fs::write(&body, "...")?;
//! let out = dir.path().join("run.csv");
//! assert!(check_outputs(&[("--output", &out)], &[("--body-file", &body)]).is_ok());
//! // the body file again, spelled differently
//! let again = dir.path().join(".").join("egg.body");
//! let error = check_outputs(&[("--output", &again)], &[("--body-file", &body)]).unwrap_err();
//! assert_eq!(error.exit_code(), 2);
//! assert!(error.to_string().contains("is the --body-file"), "{error}");
//! // two outputs at one path
//! let error = check_outputs(&[("--output", &out), ("--plot", &out)], &[]).unwrap_err();
//! assert!(error.to_string().contains("are the same file"), "{error}");
//! # Ok::<(), std::io::Error>(())
//! ```

use std::fs;
use std::path::{Component, Path, PathBuf};

use crate::Error;

/// What identifies a file.
#[derive(Debug, Clone, PartialEq, Eq)]
enum Identity {
    /// An existing file: its device and inode.
    #[cfg(unix)]
    Inode(u64, u64),
    /// A path that names no file yet (or, off Unix, any path): its folder's
    /// canonical path and its name.
    Path(PathBuf),
}

/// The identity of the file at `path` (a link followed).
fn identity(path: &Path) -> Identity {
    #[cfg(unix)]
    if let Ok(meta) = fs::metadata(path) {
        use std::os::unix::fs::MetadataExt;
        return Identity::Inode(meta.dev(), meta.ino());
    }
    if let Ok(canonical) = fs::canonicalize(path) {
        return Identity::Path(canonical);
    }
    let folder = match path.parent() {
        Some(parent) if !parent.as_os_str().is_empty() => parent,
        _ => Path::new("."),
    };
    let folder = fs::canonicalize(folder).unwrap_or_else(|_| lexical(folder));
    Identity::Path(match path.file_name() {
        Some(name) => folder.join(name),
        None => folder,
    })
}

/// `path` without `.` components (for a folder that does not exist, whose
/// canonical path cannot be had).
fn lexical(path: &Path) -> PathBuf {
    path.components()
        .filter(|c| *c != Component::CurDir)
        .collect()
}

/// Whether `a` and `b` name the same file.
///
/// ```
/// use tt_app::paths::same_file;
/// let dir = tempfile::tempdir()?;
/// let a = dir.path().join("a.csv");
/// std::fs::write(&a, "x")?;
/// assert!(same_file(&a, &dir.path().join("./a.csv")));
/// assert!(!same_file(&a, &dir.path().join("b.csv")));
/// // neither exists: the same folder and name
/// assert!(same_file(&dir.path().join("new.csv"), &dir.path().join("./new.csv")));
/// # Ok::<(), std::io::Error>(())
/// ```
pub fn same_file(a: &Path, b: &Path) -> bool {
    identity(a) == identity(b)
}

/// The refusal of an output that is a symbolic link, or `None`.
fn link_refusal(flag: &str, path: &Path) -> Option<Error> {
    let meta = fs::symlink_metadata(path).ok()?;
    if !meta.file_type().is_symlink() {
        return None;
    }
    let target = fs::read_link(path)
        .map(|t| format!(" (to {})", t.display()))
        .unwrap_or_default();
    Some(Error::Usage(format!(
        "{flag} {}: is a symbolic link{target}; tt does not write through a link, which \
         would replace the file it points to: give the path of the file itself, or remove \
         the link",
        path.display()
    )))
}

/// Checks the `outputs` of a command (each its flag and path) before any
/// work: none is a symbolic link, no two are the same file, none is one of
/// the `inputs` (each its flag and path). A usage error (exit status 2)
/// naming both paths otherwise.
pub fn check_outputs(outputs: &[(&str, &Path)], inputs: &[(&str, &Path)]) -> Result<(), Error> {
    for (i, (flag, path)) in outputs.iter().enumerate() {
        if let Some(refusal) = link_refusal(flag, path) {
            return Err(refusal);
        }
        for (other_flag, other) in &outputs[..i] {
            if same_file(path, other) {
                return Err(Error::Usage(format!(
                    "{other_flag} {} and {flag} {} are the same file: one would replace the \
                     other; give each its own path",
                    other.display(),
                    path.display()
                )));
            }
        }
        for (input_flag, input) in inputs {
            if same_file(path, input) {
                return Err(Error::Usage(format!(
                    "{flag} {} is the {input_flag} {}: writing it would replace the file \
                     being read; give {flag} another path",
                    path.display(),
                    input.display()
                )));
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[cfg(unix)]
    #[test]
    fn links_are_seen_through() {
        let dir = tempfile::tempdir().unwrap();
        let body = dir.path().join("egg.body");
        fs::write(&body, "body").unwrap();
        let hard = dir.path().join("hard.csv");
        fs::hard_link(&body, &hard).unwrap();
        let soft = dir.path().join("soft.csv");
        std::os::unix::fs::symlink(&body, &soft).unwrap();
        let inputs = [("--body-file", body.as_path())];
        let error = check_outputs(&[("--output", &hard)], &inputs).unwrap_err();
        assert!(error.to_string().contains("is the --body-file"), "{error}");
        let error = check_outputs(&[("--output", &soft)], &inputs).unwrap_err();
        assert!(error.to_string().contains("symbolic link"), "{error}");
        // a link to another file is refused as well, and a dangling one
        let other = dir.path().join("other.csv");
        fs::write(&other, "x").unwrap();
        let to_other = dir.path().join("to_other.csv");
        std::os::unix::fs::symlink(&other, &to_other).unwrap();
        assert!(check_outputs(&[("--output", &to_other)], &inputs).is_err());
        let dangling = dir.path().join("dangling.csv");
        std::os::unix::fs::symlink(dir.path().join("none"), &dangling).unwrap();
        assert!(check_outputs(&[("--output", &dangling)], &inputs).is_err());
        // a folder reached through a link is no link at the output
        let real = dir.path().join("real");
        fs::create_dir(&real).unwrap();
        let via = dir.path().join("via");
        std::os::unix::fs::symlink(&real, &via).unwrap();
        fs::write(real.join("in.csv"), "x").unwrap();
        let error = check_outputs(
            &[("--output", &via.join("in.csv"))],
            &[("--trajectory", &real.join("in.csv"))],
        )
        .unwrap_err();
        assert!(error.to_string().contains("is the --trajectory"), "{error}");
        assert!(check_outputs(&[("--output", &via.join("new.csv"))], &inputs).is_ok());
        // two new outputs, one through the linked folder
        let error = check_outputs(
            &[
                ("--output", &via.join("s.svg")),
                ("--plot", &real.join("s.svg")),
            ],
            &[],
        )
        .unwrap_err();
        assert!(error.to_string().contains("same file"), "{error}");
    }

    #[test]
    fn distinct_files_pass() {
        let dir = tempfile::tempdir().unwrap();
        let a = dir.path().join("a.csv");
        let b = dir.path().join("b.svg");
        fs::write(&a, "x").unwrap();
        assert!(check_outputs(&[("--output", &a), ("--plot", &b)], &[]).is_ok());
        assert!(!same_file(&a, &b));
        assert!(same_file(
            Path::new("no/such/x.csv"),
            Path::new("no/./such/x.csv")
        ));
    }
}
