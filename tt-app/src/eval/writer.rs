//! The answers' way out: buffered, flushed when a reader may be waiting for
//! them, and quiet when the reader has gone.

use std::io::{self, BufWriter, IsTerminal, Write};

/// When [`crate::eval::eval_stream_with`] hands its buffered answers to the
/// output.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub enum Flush {
    /// After every answer: for a terminal, where each answer should show as
    /// soon as it is made.
    EachLine,
    /// Before every read of the input that may wait (everything read so far
    /// has been answered), and at the end. A program that writes a line and
    /// waits for its answer gets it; a file or a fast pipe is answered in
    /// few large writes.
    #[default]
    BeforeRead,
}

impl Flush {
    /// The policy for the process's stdout: [`Flush::EachLine`] on a
    /// terminal, [`Flush::BeforeRead`] otherwise.
    pub fn for_stdout() -> Flush {
        if io::stdout().is_terminal() {
            Flush::EachLine
        } else {
            Flush::BeforeRead
        }
    }
}

/// A buffered output that notices when its reader has gone: a broken pipe
/// closes it (the buffered rest is dropped, later writes do nothing) instead
/// of being an error.
pub(super) struct Answers<W: Write> {
    /// The output, `None` once its reader has gone.
    out: Option<BufWriter<W>>,
}

impl<W: Write> Answers<W> {
    /// Answers written to `out`.
    pub(super) fn new(out: W) -> Self {
        Answers {
            out: Some(BufWriter::new(out)),
        }
    }

    /// Whether the output's reader has gone (a broken pipe).
    pub(super) fn closed(&self) -> bool {
        self.out.is_none()
    }

    /// Adds `line` and a newline to the buffer (which may write it out).
    pub(super) fn write_line(&mut self, line: &str) -> io::Result<()> {
        self.with_output(|out| {
            out.write_all(line.as_bytes())?;
            out.write_all(b"\n")
        })
    }

    /// Writes out everything buffered.
    pub(super) fn flush(&mut self) -> io::Result<()> {
        self.with_output(BufWriter::flush)
    }

    /// Runs `write` on the output unless it is closed; a broken pipe closes it.
    fn with_output(
        &mut self,
        write: impl FnOnce(&mut BufWriter<W>) -> io::Result<()>,
    ) -> io::Result<()> {
        let Some(out) = &mut self.out else {
            return Ok(());
        };
        match write(out) {
            Err(e) if e.kind() == io::ErrorKind::BrokenPipe => {
                // Nobody reads the rest: drop it rather than let the
                // BufWriter try to write it once more.
                if let Some(out) = self.out.take() {
                    let (_output, _unwritten) = out.into_parts();
                }
                Ok(())
            }
            other => other,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A writer that records each write call, takes `room` of them, then
    /// fails with `kind`.
    struct Recorder {
        writes: Vec<Vec<u8>>,
        room: usize,
        kind: io::ErrorKind,
    }

    impl Write for &mut Recorder {
        fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
            if self.writes.len() == self.room {
                return Err(io::Error::from(self.kind));
            }
            self.writes.push(buf.to_vec());
            Ok(buf.len())
        }
        fn flush(&mut self) -> io::Result<()> {
            Ok(())
        }
    }

    fn recorder(room: usize, kind: io::ErrorKind) -> Recorder {
        Recorder {
            writes: Vec::new(),
            room,
            kind,
        }
    }

    #[test]
    fn lines_are_buffered_until_a_flush() {
        let mut sink = recorder(usize::MAX, io::ErrorKind::Other);
        let mut answers = Answers::new(&mut sink);
        answers.write_line("a").unwrap();
        answers.write_line("b").unwrap();
        answers.flush().unwrap();
        answers.flush().unwrap();
        answers.write_line("c").unwrap();
        drop(answers);
        assert_eq!(sink.writes, [b"a\nb\n".to_vec(), b"c\n".to_vec()]);
    }

    #[test]
    fn a_broken_pipe_closes_quietly() {
        let mut sink = recorder(0, io::ErrorKind::BrokenPipe);
        let mut answers = Answers::new(&mut sink);
        answers.write_line("a").unwrap();
        assert!(!answers.closed());
        answers.flush().unwrap();
        assert!(answers.closed());
        answers.write_line("b").unwrap();
        answers.flush().unwrap();
        drop(answers);
        assert!(sink.writes.is_empty());
    }

    #[test]
    fn other_errors_are_returned() {
        let mut sink = recorder(0, io::ErrorKind::PermissionDenied);
        let mut answers = Answers::new(&mut sink);
        answers.write_line("a").unwrap();
        let error = answers.flush().unwrap_err();
        assert_eq!(error.kind(), io::ErrorKind::PermissionDenied);
        assert!(!answers.closed());
    }
}
