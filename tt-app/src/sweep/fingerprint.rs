//! The fingerprint of a body file's content in a sweep's definition
//! (`--body-file-hash`): the 64-bit FNV-1a hash of its bytes, written as 16
//! hexadecimal digits, so that the parts of a sweep run against different
//! versions of a file are told apart. It detects edits, not attacks: FNV-1a
//! is no cryptographic hash, and a file made on purpose to have another's
//! hash would pass. The file hashed is read with a size limit
//! ([`crate::sweep::file::MAX_BODY_FILE_BYTES`]).

/// The 64-bit FNV-1a hash of `bytes`.
///
/// ```
/// use tt_app::sweep::fingerprint::fnv1a;
/// assert_eq!(fnv1a(b""), 0xcbf2_9ce4_8422_2325);
/// assert_eq!(fnv1a(b"a"), 0xaf63_dc4c_8601_ec8c);
/// assert_eq!(fnv1a(b"foobar"), 0x8594_4171_f739_67e8);
/// ```
pub fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |hash, byte| {
        (hash ^ u64::from(*byte)).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

/// The hash as written: 16 lower-case hexadecimal digits.
///
/// ```
/// use tt_app::sweep::fingerprint::{hex, parse_hex};
/// assert_eq!(hex(0xaf63_dc4c_8601_ec8c), "af63dc4c8601ec8c");
/// assert_eq!(parse_hex("af63dc4c8601ec8c"), Ok(0xaf63_dc4c_8601_ec8c));
/// ```
pub fn hex(hash: u64) -> String {
    format!("{hash:016x}")
}

/// Reads a hash written by [`hex`] (the value of `--body-file-hash`).
///
/// ```
/// use tt_app::sweep::fingerprint::parse_hex;
/// assert_eq!(parse_hex("00000000000000ff"), Ok(255));
/// assert!(parse_hex("ff").is_err());
/// assert!(parse_hex("+f63dc4c8601ec8c").is_err());
/// assert!(parse_hex("zz63dc4c8601ec8c").is_err());
/// ```
pub fn parse_hex(text: &str) -> Result<u64, String> {
    let bad = || format!("expected 16 hexadecimal digits (an FNV-1a hash), got {text:?}");
    if text.len() != 16 || !text.bytes().all(|b| b.is_ascii_hexdigit()) {
        return Err(bad());
    }
    u64::from_str_radix(text, 16).map_err(|_| bad())
}
