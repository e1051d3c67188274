//! Exact coefficients: the rational numbers [`Coeff`], and their arithmetic
//! with a fast path for small ones.
//!
//! Almost every coefficient the derivation meets has a numerator and a
//! denominator that fit in an `i64` (`2`, `-1/2`, `3/5`, ...). For those the
//! sum and the product are computed in `i128` and reduced by a machine-word
//! gcd; anything larger goes through [`BigRational`]'s own arithmetic. The
//! result is the same reduced fraction either way: a rational number has one
//! reduced form with a positive denominator.

use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::ToPrimitive;

/// An exact rational coefficient.
pub type Coeff = BigRational;

/// Makes an integer coefficient.
pub fn int(n: i64) -> Coeff {
    BigRational::from_integer(BigInt::from(n))
}

/// Makes the rational coefficient `num/den`.
///
/// ```
/// use tt_symbolic::coeff::{ratio, int};
/// assert_eq!(ratio(4, 8), ratio(1, 2));
/// assert_eq!(ratio(6, 3), int(2));
/// ```
pub fn ratio(num: i64, den: i64) -> Coeff {
    BigRational::new(BigInt::from(num), BigInt::from(den))
}

/// A coefficient as the nearest f64.
pub fn coeff_to_f64(c: &Coeff) -> f64 {
    c.to_f64().unwrap_or(f64::NAN)
}

/// The numerator and the (positive) denominator, if both fit in an `i64`.
fn small(c: &Coeff) -> Option<(i64, i64)> {
    Some((c.numer().to_i64()?, c.denom().to_i64()?))
}

/// The greatest common divisor (`gcd(0, n) = n`).
fn gcd(mut a: u128, mut b: u128) -> u128 {
    while b != 0 {
        (a, b) = (b, a % b);
    }
    a
}

/// `num / den` reduced, for `den > 0`.
fn reduced(num: i128, den: i128) -> Coeff {
    let g = gcd(num.unsigned_abs(), den.unsigned_abs());
    // g divides both and is at least 1 (den > 0); |num / g| and den / g fit in i128
    let g = g as i128;
    BigRational::new_raw(BigInt::from(num / g), BigInt::from(den / g))
}

/// The units of the derivation's budget ([`crate::budget`]) an operation on
/// big coefficients costs: 8 times the square of their size in 64-bit
/// words, as the reduction by their gcd does (measured: a unit of this
/// costs about what a unit of the polynomials' does).
fn spend_big(a: &Coeff, b: &Coeff) {
    let bits = a.numer().bits() + a.denom().bits() + b.numer().bits() + b.denom().bits();
    let words = (1 + bits / 64) as usize;
    crate::budget::spend(words.saturating_mul(words).saturating_mul(8));
}

/// `a * b`, exact.
///
/// ```
/// use tt_symbolic::coeff;
/// use tt_symbolic::coeff::ratio;
/// assert_eq!(coeff::mul(&ratio(2, 3), &ratio(-9, 4)), ratio(-3, 2));
/// ```
pub fn mul(a: &Coeff, b: &Coeff) -> Coeff {
    match (small(a), small(b)) {
        (Some((an, ad)), Some((bn, bd))) => reduced(
            i128::from(an) * i128::from(bn),
            i128::from(ad) * i128::from(bd),
        ),
        _ => {
            spend_big(a, b);
            a * b
        }
    }
}

/// `a + b`, exact.
///
/// ```
/// use tt_symbolic::coeff;
/// use tt_symbolic::coeff::{int, ratio};
/// assert_eq!(coeff::add(&ratio(1, 6), &ratio(1, 3)), ratio(1, 2));
/// assert_eq!(coeff::add(&int(2), &int(-2)), int(0));
/// ```
pub fn add(a: &Coeff, b: &Coeff) -> Coeff {
    match (small(a), small(b)) {
        (Some((an, ad)), Some((bn, bd))) => {
            // |an bd|, |bn ad| <= 2^126: the sum fits in an i128
            let num = i128::from(an) * i128::from(bd) + i128::from(bn) * i128::from(ad);
            reduced(num, i128::from(ad) * i128::from(bd))
        }
        _ => {
            spend_big(a, b);
            a + b
        }
    }
}

/// `a - b`, exact.
///
/// ```
/// use tt_symbolic::coeff;
/// use tt_symbolic::coeff::ratio;
/// assert_eq!(coeff::sub(&ratio(1, 2), &ratio(1, 3)), ratio(1, 6));
/// ```
pub fn sub(a: &Coeff, b: &Coeff) -> Coeff {
    match (small(a), small(b)) {
        (Some((an, ad)), Some((bn, bd))) => {
            let num = i128::from(an) * i128::from(bd) - i128::from(bn) * i128::from(ad);
            reduced(num, i128::from(ad) * i128::from(bd))
        }
        _ => {
            spend_big(a, b);
            a - b
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Small values and the edges of the fast path, with big ones beyond it.
    fn samples() -> Vec<Coeff> {
        let mut out = Vec::new();
        for (n, d) in [
            (0, 1),
            (1, 1),
            (-1, 1),
            (2, 3),
            (-9, 4),
            (5, 12),
            (7, 1),
            (-14, 15),
            (i64::MAX, 1),
            (i64::MIN, 1),
            (i64::MAX, i64::MAX - 1),
            (i64::MIN + 1, i64::MAX),
            (1, i64::MAX),
            (-1, i64::MAX - 2),
        ] {
            out.push(ratio(n, d));
        }
        let big = BigRational::new(BigInt::from(i64::MAX) * 3, BigInt::from(7));
        out.push(big.clone());
        out.push(-big.recip());
        out.push(BigRational::from_integer(BigInt::from(i64::MIN) - 1));
        out
    }

    #[test]
    fn agrees_with_big_rational_arithmetic() {
        for a in &samples() {
            for b in &samples() {
                let (sum, product) = (add(a, b), mul(a, b));
                assert_eq!(sub(a, b), a - b, "{a} - {b}");
                assert_eq!(sub(a, b).denom(), (a - b).denom(), "{a} - {b}");
                assert_eq!(sum, a + b, "{a} + {b}");
                assert_eq!(product, a * b, "{a} * {b}");
                // the reduced form itself, not only the value
                assert_eq!(sum.numer(), (a + b).numer(), "{a} + {b}");
                assert_eq!(sum.denom(), (a + b).denom(), "{a} + {b}");
                assert_eq!(product.numer(), (a * b).numer(), "{a} * {b}");
                assert_eq!(product.denom(), (a * b).denom(), "{a} * {b}");
            }
        }
    }

    #[test]
    fn zero_has_denominator_one() {
        let z = add(&ratio(3, 4), &ratio(-3, 4));
        assert_eq!((z.numer(), z.denom()), (int(0).numer(), int(1).numer()));
        let z = mul(&ratio(0, 1), &ratio(-5, 7));
        assert_eq!(z.denom(), int(1).numer());
    }
}
