//! Numbers as the outputs write them: the shortest text that reads back as
//! the same `f64`.

/// The shortest round-trip text of `value`: Rust's shortest digits, in
/// plain or exponent form, whichever is shorter (plain on a tie); `None`
/// for a value that is not finite (written as missing).
///
/// ```
/// use tt::output::number::shortest;
/// assert_eq!(shortest(0.1).as_deref(), Some("0.1"));
/// assert_eq!(shortest(155.0).as_deref(), Some("155"));
/// assert_eq!(shortest(1e100).as_deref(), Some("1e100"));
/// assert_eq!(shortest(-2.5e-7).as_deref(), Some("-2.5e-7"));
/// assert_eq!(shortest(f64::NAN), None);
/// ```
pub fn shortest(value: f64) -> Option<String> {
    if !value.is_finite() {
        return None;
    }
    let plain = format!("{value}");
    let exponent = format!("{value:e}");
    Some(if exponent.len() < plain.len() {
        exponent
    } else {
        plain
    })
}

/// A `serde_json` formatter that writes every `f64` in its [`shortest`]
/// form (`155`, `3.008e-6`) instead of `serde_json`'s own (`155.0`); the
/// serializer writes a non-finite number as `null` before asking it.
///
/// ```
/// use tt::output::number::Shortest;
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
        match shortest(value) {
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
