//! The input split into lines, with a bound on what a line may hold in memory.
//!
//! A line is everything up to a newline (`\n`) or the end of the input. At
//! most [`MAX_LINE_BYTES`] of it are kept: the rest of a longer line is read
//! and dropped as it comes, so that one endless line cannot use up the
//! memory, and the line is answered as too long. The reader also says
//! whether the next read of the input may have to wait for it
//! ([`LineReader::read_line`] calls its `before_read` then), which is when
//! the answers so far must be flushed.

use std::io::{self, BufRead};

/// The longest line read, in bytes, not counting its newline: 1 MiB.
pub const MAX_LINE_BYTES: usize = 1024 * 1024;

/// The UTF-8 encoding of the byte-order mark U+FEFF.
const BOM: &[u8] = b"\xEF\xBB\xBF";

/// What a line holds, as the evaluator sees it.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(super) enum Line<'a> {
    /// Empty, or only ASCII spaces, tabs and carriage returns: no answer.
    Blank,
    /// UTF-8 text to evaluate.
    Text(&'a str),
    /// A line that cannot be evaluated: the message of its error answer.
    Bad(String),
}

/// Reads lines from a [`BufRead`], keeping at most [`MAX_LINE_BYTES`] of each.
pub(super) struct LineReader<R> {
    input: R,
    /// The current line's first bytes (at most [`MAX_LINE_BYTES`]), without
    /// its newline.
    bytes: Vec<u8>,
    /// The current line's length, kept bytes and dropped ones.
    length: usize,
    /// Whether all the input read so far has been consumed, so that the
    /// next `fill_buf` reads from the source (and may wait).
    drained: bool,
}

impl<R: BufRead> LineReader<R> {
    /// A reader of the lines of `input`.
    pub(super) fn new(input: R) -> Self {
        LineReader {
            input,
            bytes: Vec::new(),
            length: 0,
            drained: true,
        }
    }

    /// Reads the next line; `false` at the end of the input. `before_read`
    /// is called before every read of `input` that may wait for more data
    /// (when everything read before has been consumed); its error ends the
    /// reading.
    pub(super) fn read_line(
        &mut self,
        mut before_read: impl FnMut() -> io::Result<()>,
    ) -> io::Result<bool> {
        self.bytes.clear();
        self.length = 0;
        let mut started = false;
        loop {
            if self.drained {
                before_read()?;
            }
            let chunk = match self.input.fill_buf() {
                Ok(chunk) => chunk,
                Err(e) if e.kind() == io::ErrorKind::Interrupted => continue,
                Err(e) => return Err(e),
            };
            if chunk.is_empty() {
                // The end of the input: a last line without a newline, or none.
                return Ok(started);
            }
            started = true;
            let (piece, used, ended) = match chunk.iter().position(|&b| b == b'\n') {
                Some(at) => (&chunk[..at], at + 1, true),
                None => (chunk, chunk.len(), false),
            };
            let room = MAX_LINE_BYTES - self.bytes.len();
            self.bytes
                .extend_from_slice(&piece[..piece.len().min(room)]);
            self.length = self.length.saturating_add(piece.len());
            self.drained = used == chunk.len();
            self.input.consume(used);
            if ended {
                return Ok(true);
            }
        }
    }

    /// What the line last read holds.
    pub(super) fn line(&self) -> Line<'_> {
        if self.length > MAX_LINE_BYTES {
            return Line::Bad(format!("longer than 1 MiB ({MAX_LINE_BYTES} bytes)"));
        }
        if is_blank(&self.bytes) {
            return Line::Blank;
        }
        if self.bytes.starts_with(BOM) {
            return Line::Bad(
                "starts with a UTF-8 byte-order mark (U+FEFF); remove it".to_string(),
            );
        }
        match std::str::from_utf8(&self.bytes) {
            Ok(text) => Line::Text(text),
            Err(e) => Line::Bad(not_utf8(&self.bytes, &e)),
        }
    }

    /// The room the reader holds for a line's bytes.
    #[cfg(test)]
    fn capacity(&self) -> usize {
        self.bytes.capacity()
    }
}

/// Whether `line` (without its newline) is empty or only ASCII spaces,
/// tabs and carriage returns. Other whitespace (a form feed, U+00A0, U+2028)
/// makes a line non-blank, answered like any other.
pub(super) fn is_blank(line: &[u8]) -> bool {
    line.iter().all(|b| matches!(b, b' ' | b'\t' | b'\r'))
}

/// The message for `line`, which is not UTF-8 as `error` says.
fn not_utf8(line: &[u8], error: &std::str::Utf8Error) -> String {
    let at = error.valid_up_to();
    match line.get(at) {
        Some(byte) => format!("not UTF-8 text from byte {} (0x{byte:02X}) on", at + 1),
        None => "not UTF-8 text".to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::io::{BufReader, Read};

    /// The lines of `input` as the reader classifies them (owned), and how
    /// many times it would have flushed.
    fn read_all(input: impl BufRead) -> (Vec<Result<String, String>>, usize) {
        let mut reader = LineReader::new(input);
        let mut lines = Vec::new();
        let mut flushes = 0;
        while reader
            .read_line(|| {
                flushes += 1;
                Ok(())
            })
            .unwrap()
        {
            lines.push(match reader.line() {
                Line::Blank => Ok(String::new()),
                Line::Text(text) => Ok(text.to_string()),
                Line::Bad(message) => Err(message),
            });
        }
        (lines, flushes)
    }

    #[test]
    fn lines_and_endings() {
        let (lines, _) = read_all(&b"a\n\nb\r\n  \t\r\nc"[..]);
        let ok = |s: &str| Ok(s.to_string());
        assert_eq!(lines, [ok("a"), ok(""), ok("b\r"), ok(""), ok("c")]);
        let (lines, _) = read_all(&b"a\n"[..]);
        assert_eq!(lines.len(), 1);
        let (lines, _) = read_all(&b""[..]);
        assert!(lines.is_empty());
    }

    #[test]
    fn only_ascii_space_tab_and_cr_are_blank() {
        assert!(is_blank(b"") && is_blank(b" \t\r "));
        for other in ["\x0c", "\u{a0}", "\u{2028}", "\u{feff}", "\x0b", " x"] {
            assert!(!is_blank(other.as_bytes()), "{other:?}");
        }
    }

    #[test]
    fn a_byte_order_mark_is_named() {
        let (lines, _) = read_all(&b"\xEF\xBB\xBF{}\n{}\n\xEF\xBB\xBF"[..]);
        let bom = Err("starts with a UTF-8 byte-order mark (U+FEFF); remove it".to_string());
        assert_eq!(lines, [bom.clone(), Ok("{}".to_string()), bom]);
    }

    #[test]
    fn invalid_utf8_is_located() {
        let (lines, _) = read_all(&b"ab\xFFc\n\xC3\n"[..]);
        assert_eq!(
            lines,
            [
                Err("not UTF-8 text from byte 3 (0xFF) on".to_string()),
                Err("not UTF-8 text from byte 1 (0xC3) on".to_string()),
            ]
        );
    }

    #[test]
    fn the_limit_is_exact() {
        let mut input = vec![b'x'; MAX_LINE_BYTES];
        input.extend(b"\n");
        input.extend(vec![b'y'; MAX_LINE_BYTES + 1]);
        input.extend(b"\r\nz");
        let (lines, _) = read_all(&input[..]);
        assert_eq!(lines.len(), 3);
        assert_eq!(lines[0].as_ref().map(String::len), Ok(MAX_LINE_BYTES));
        assert_eq!(
            lines[1],
            Err("longer than 1 MiB (1048576 bytes)".to_string())
        );
        assert_eq!(lines[2], Ok("z".to_string()));
    }

    #[test]
    fn a_long_blank_line_is_too_long() {
        let mut input = vec![b' '; MAX_LINE_BYTES + 1];
        input.extend(b"\n");
        input.extend(vec![b' '; MAX_LINE_BYTES]);
        let mut reader = LineReader::new(&input[..]);
        assert!(reader.read_line(|| Ok(())).unwrap());
        assert!(matches!(reader.line(), Line::Bad(_)));
        assert!(reader.read_line(|| Ok(())).unwrap());
        assert_eq!(reader.line(), Line::Blank);
    }

    #[test]
    fn a_long_line_is_not_kept() {
        // 64 MiB of one line, then a short one, read in the 8 KiB chunks of
        // a BufReader: the reader's room stays at the limit.
        let long = io::repeat(b'a').take(64 << 20);
        let input = BufReader::new(long.chain(&b"\n{}\n"[..]));
        let mut reader = LineReader::new(input);
        assert!(reader.read_line(|| Ok(())).unwrap());
        assert!(matches!(reader.line(), Line::Bad(_)));
        assert!(reader.capacity() <= MAX_LINE_BYTES, "{}", reader.capacity());
        assert!(reader.read_line(|| Ok(())).unwrap());
        assert_eq!(reader.line(), Line::Text("{}"));
        assert!(!reader.read_line(|| Ok(())).unwrap());
    }

    #[test]
    fn before_read_is_called_when_the_buffer_is_used_up() {
        // All the input in one buffer: one call for the first read, one for
        // the read that finds the end.
        let (_, flushes) = read_all(&b"a\nb\nc\n"[..]);
        assert_eq!(flushes, 2);
        // A buffer of 2 bytes: "a\n", "b\n", "c\n" each use it up.
        let (_, flushes) = read_all(BufReader::with_capacity(2, &b"a\nb\nc\n"[..]));
        assert_eq!(flushes, 4);
        // A line across buffers: a call before each refill.
        let (lines, flushes) = read_all(BufReader::with_capacity(2, &b"abcd\n"[..]));
        assert_eq!(lines, [Ok("abcd".to_string())]);
        assert_eq!(flushes, 4);
    }

    #[test]
    fn a_before_read_error_ends_the_reading() {
        let mut reader = LineReader::new(&b"a\n"[..]);
        let error = reader
            .read_line(|| Err(io::Error::from(io::ErrorKind::BrokenPipe)))
            .unwrap_err();
        assert_eq!(error.kind(), io::ErrorKind::BrokenPipe);
    }
}
