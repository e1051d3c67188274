//! Numbers as the outputs write them: the shortest text that reads back as
//! the same `f64`.

/// The shortest round-trip text of `value`: Rust's shortest digits, in
/// plain or exponent form, whichever is shorter (plain on a tie); `None`
/// for a value that is not finite (written as missing).
///
/// ```
/// use tt_app::output::number::shortest;
/// assert_eq!(shortest(0.1).as_deref(), Some("0.1"));
/// assert_eq!(shortest(155.0).as_deref(), Some("155"));
/// assert_eq!(shortest(1e100).as_deref(), Some("1e100"));
/// assert_eq!(shortest(-2.5e-7).as_deref(), Some("-2.5e-7"));
/// assert_eq!(shortest(f64::NAN), None);
/// ```
pub fn shortest(value: f64) -> Option<String> {
    let mut buffer = Buffer::new();
    buffer.format(value).map(str::to_string)
}

/// The longest [`shortest`] text: the exponent form of a negative number
/// with 17 digits and a three-digit negative exponent
/// (`-1.2345678901234567e-308`, 24 bytes); the plain form is taken only
/// where it is not longer.
const LONGEST: usize = 24;

/// A stack buffer that [`shortest`]'s text is laid out in, without
/// allocating: the outputs write millions of numbers.
///
/// ```
/// use tt_app::output::number::Buffer;
/// let mut buffer = Buffer::new();
/// assert_eq!(buffer.format(3.008e-6), Some("3.008e-6"));
/// assert_eq!(buffer.format(-155.0), Some("-155"));
/// assert_eq!(buffer.format(f64::NAN), None);
/// ```
#[derive(Debug, Clone)]
pub struct Buffer {
    bytes: [u8; 2 * LONGEST],
}

impl Default for Buffer {
    fn default() -> Self {
        Buffer::new()
    }
}

impl Buffer {
    /// An empty buffer.
    pub fn new() -> Self {
        Buffer {
            bytes: [0; 2 * LONGEST],
        }
    }

    /// The [`shortest`] text of `value`, in this buffer; `None` for a value
    /// that is not finite. Rust's shortest digits are taken once, from its
    /// exponent form (`{:e}`), and laid out plain (`{}`) where that is not
    /// longer, as Rust would print it.
    pub fn format(&mut self, value: f64) -> Option<&str> {
        use std::io::Write;
        if !value.is_finite() {
            return None;
        }
        let (exponent_form, plain) = self.bytes.split_at_mut(LONGEST);
        let mut cursor = &mut exponent_form[..];
        write!(cursor, "{value:e}").ok()?;
        let len = LONGEST - cursor.len();
        let text = &exponent_form[..len];
        // sign, digits (without the point) and exponent of d.ddd e E
        let negative = text[0] == b'-';
        let body = &text[usize::from(negative)..];
        let e_at = body.iter().position(|&b| b == b'e')?;
        let (mantissa, exponent) = (&body[..e_at], &body[e_at + 1..]);
        let exponent: i32 = std::str::from_utf8(exponent).ok()?.parse().ok()?;
        let digits = mantissa.iter().filter(|b| b.is_ascii_digit()).count() as i32;
        let plain_len = usize::from(negative)
            + if exponent >= digits - 1 {
                (exponent + 1) as usize
            } else if exponent >= 0 {
                digits as usize + 1
            } else {
                (digits + 1 - exponent) as usize
            };
        if len < plain_len || plain_len > LONGEST {
            return std::str::from_utf8(&exponent_form[..len]).ok();
        }
        let mut n = 0;
        let mut push = |b: u8| {
            plain[n] = b;
            n += 1;
        };
        if negative {
            push(b'-');
        }
        let digit_bytes = mantissa.iter().copied().filter(u8::is_ascii_digit);
        if exponent < 0 {
            push(b'0');
            push(b'.');
            for _ in 0..(-exponent - 1) {
                push(b'0');
            }
            digit_bytes.for_each(&mut push);
        } else {
            for (i, digit) in digit_bytes.enumerate() {
                if i as i32 == exponent + 1 {
                    push(b'.');
                }
                push(digit);
            }
            for _ in digits..=exponent {
                push(b'0');
            }
        }
        std::str::from_utf8(&plain[..n]).ok()
    }
}

/// A `serde_json` formatter that writes every `f64` in its [`shortest`]
/// form (`155`, `3.008e-6`) instead of `serde_json`'s own (`155.0`); the
/// serializer writes a non-finite number as `null` before asking it.
///
/// ```
/// use tt_app::output::number::Shortest;
/// let mut out = Vec::new();
/// let mut serializer = serde_json::Serializer::with_formatter(&mut out, Shortest);
/// serde::Serialize::serialize(&[155.0, 1e-10, f64::NAN], &mut serializer).unwrap();
/// assert_eq!(String::from_utf8(out).unwrap(), "[155,1e-10,null]");
/// ```
#[derive(Debug, Clone, Copy, Default)]
pub struct Shortest;

impl serde_json::ser::Formatter for Shortest {
    fn write_f64<W: ?Sized + std::io::Write>(
        &mut self,
        writer: &mut W,
        value: f64,
    ) -> std::io::Result<()> {
        match Buffer::new().format(value) {
            Some(text) => writer.write_all(text.as_bytes()),
            None => writer.write_all(b"null"),
        }
    }

    fn write_f32<W: ?Sized + std::io::Write>(
        &mut self,
        writer: &mut W,
        value: f32,
    ) -> std::io::Result<()> {
        self.write_f64(writer, f64::from(value))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trips() {
        let mut x = 0x2545_f491_4f6c_dd1d_u64;
        for _ in 0..10_000 {
            // xorshift: bit patterns across the whole range of f64
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            let value = f64::from_bits(x);
            if let Some(text) = shortest(value) {
                assert_eq!(
                    text.parse::<f64>().unwrap().to_bits(),
                    value.to_bits(),
                    "{text}"
                );
                assert!(text.len() <= 24, "{text}");
            }
        }
    }

    /// The definition: Rust's plain and exponent forms, the shorter one.
    fn by_definition(value: f64) -> Option<String> {
        if !value.is_finite() {
            return None;
        }
        let (plain, exponent) = (format!("{value}"), format!("{value:e}"));
        Some(if exponent.len() < plain.len() {
            exponent
        } else {
            plain
        })
    }

    #[test]
    fn the_layout_is_the_definitions() {
        let mut x = 0x9e37_79b9_7f4a_7c15_u64;
        let mut buffer = Buffer::new();
        let mut check = |value: f64| {
            assert_eq!(
                buffer.format(value).map(str::to_string),
                by_definition(value),
                "{value:e}"
            );
        };
        for _ in 0..100_000 {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            // bit patterns across the whole range, and numbers of the
            // size a run writes (round ones too: integers, powers of ten)
            check(f64::from_bits(x));
            let scale = 10f64.powi((x % 40) as i32 - 20);
            check((x >> 11) as f64 / (1u64 << 53) as f64 * scale);
            check(((x >> 40) as f64) * scale);
        }
        for value in [
            0.0,
            -0.0,
            1.0,
            10.0,
            1e15,
            1e16,
            1e21,
            1e22,
            0.1,
            1e-5,
            1e-7,
            123456.0,
            f64::MAX,
            f64::MIN_POSITIVE,
            5e-324,
            -1.5e-300,
        ] {
            check(value);
        }
    }

    #[test]
    fn the_shorter_form() {
        assert_eq!(shortest(0.01).unwrap(), "0.01");
        assert_eq!(shortest(1.5e-5).unwrap(), "1.5e-5");
        assert_eq!(shortest(12.0).unwrap(), "12");
        assert_eq!(shortest(1e21).unwrap(), "1e21");
        assert_eq!(shortest(-0.0).unwrap(), "-0");
        assert_eq!(shortest(f64::INFINITY), None);
    }
}
