//! Numbers in messages, printed the way a person reads them.
//!
//! `{}` on an `f64` prints the shortest decimal that reads back to the same
//! bits, so a step computed as `0.1 + 1.4e-15` shows as
//! `0.10000000000000142`. [`Num`] rounds to [`Num::DIGITS`] significant
//! digits instead and drops the trailing zeros, which is what an error
//! message wants: `0.1`, `28.44`, `500`.

use core::fmt::{self, Write};

/// An `f64` that displays with at most [`Num::DIGITS`] significant digits,
/// trailing zeros (and a trailing decimal point) removed.
///
/// The form is that of C's `%.12g` without its padding:
///
/// - decimal notation when the rounded number's decimal exponent `e`
///   (that of `d.ddd × 10^e`) is in `-5 < e < 12`: `0.1`, `500`,
///   `-28.44`, `0.0001`, `123456789012`;
/// - otherwise scientific notation with an unpadded exponent, as Rust
///   writes it: `1e-7`, `1.5e-5`, `1e12`, `1.79769313486e308`;
/// - `NaN`, `inf`, `-inf` as Rust writes them; `-0` for negative zero.
///
/// It allocates nothing and works without `std`. Flags of the format string
/// (width, precision) are ignored.
///
/// ```
/// use auv_core::fmt::Num;
///
/// assert_eq!(format!("h = {}", Num(0.10000000000000142)), "h = 0.1");
/// assert_eq!(format!("{}", Num(1e-7)), "1e-7");
/// assert_eq!(format!("{}", Num(500.0)), "500");
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Num(pub f64);

impl Num {
    /// Most significant digits printed.
    pub const DIGITS: usize = 12;
}

/// Longest scientific form of an `f64` with [`Num::DIGITS`] digits:
/// `-d.ddddddddddde-308`.
const SCI_LEN: usize = 1 + 1 + 1 + (Num::DIGITS - 1) + 2 + 3;

/// A fixed buffer that `write!` fills (no allocation).
struct Buf {
    bytes: [u8; SCI_LEN],
    len: usize,
}

impl Write for Buf {
    fn write_str(&mut self, s: &str) -> fmt::Result {
        let end = self.len + s.len();
        self.bytes
            .get_mut(self.len..end)
            .ok_or(fmt::Error)?
            .copy_from_slice(s.as_bytes());
        self.len = end;
        Ok(())
    }
}

/// Writes `n` zeros.
fn zeros(f: &mut fmt::Formatter<'_>, n: usize) -> fmt::Result {
    for _ in 0..n {
        f.write_char('0')?;
    }
    Ok(())
}

impl fmt::Display for Num {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let x = self.0;
        if x.is_nan() {
            return f.write_str("NaN");
        }
        if x.is_infinite() {
            return f.write_str(if x > 0.0 { "inf" } else { "-inf" });
        }
        // Rust rounds the scientific form correctly to the digits asked
        // for, carrying into the exponent (9.9999999999995 gives 1.0e1).
        let mut buf = Buf {
            bytes: [0; SCI_LEN],
            len: 0,
        };
        write!(buf, "{:.*e}", Num::DIGITS - 1, x)?;
        let sci = core::str::from_utf8(&buf.bytes[..buf.len]).map_err(|_| fmt::Error)?;
        let (mantissa, exp) = sci.split_once('e').ok_or(fmt::Error)?;
        let exp: i32 = exp.parse().map_err(|_| fmt::Error)?;
        let (sign, mantissa) = match mantissa.strip_prefix('-') {
            Some(m) => ("-", m),
            None => ("", mantissa),
        };
        // The significant digits `d.ddd` without the point, then without
        // the trailing zeros (at least one digit stays: zero is "0").
        let (lead, frac) = mantissa.split_once('.').unwrap_or((mantissa, ""));
        let frac = frac.trim_end_matches('0');
        f.write_str(sign)?;
        if !(-5 < exp && exp < Num::DIGITS as i32) {
            f.write_str(lead)?;
            if !frac.is_empty() {
                f.write_char('.')?;
                f.write_str(frac)?;
            }
            return write!(f, "e{exp}");
        }
        if exp < 0 {
            // 0.000ddd: -exp - 1 zeros after the point.
            f.write_str("0.")?;
            zeros(f, (-exp - 1) as usize)?;
            f.write_str(lead)?;
            return f.write_str(frac);
        }
        // ddd.ddd: the first exp + 1 digits before the point, padded with
        // zeros when there are fewer.
        let whole = exp as usize;
        f.write_str(lead)?;
        if frac.len() <= whole {
            f.write_str(frac)?;
            zeros(f, whole - frac.len())
        } else {
            f.write_str(&frac[..whole])?;
            f.write_char('.')?;
            f.write_str(&frac[whole..])
        }
    }
}

#[cfg(test)]
mod tests {
    extern crate std;
    use std::format;
    use std::string::String;

    use super::Num;

    fn show(x: f64) -> String {
        format!("{}", Num(x))
    }

    #[test]
    fn rounding_noise_is_dropped() {
        assert_eq!(show(0.10000000000000142), "0.1");
        assert_eq!(show(0.1 + 0.2), "0.3");
        assert_eq!(show(1.0 / 3.0), "0.333333333333");
        assert_eq!(show(2.0 / 3.0), "0.666666666667");
        assert_eq!(show(28.44), "28.44");
        assert_eq!(show(-28.44), "-28.44");
        assert_eq!(show(0.9 * 3.0), "2.7");
    }

    #[test]
    fn whole_numbers_have_no_point() {
        assert_eq!(show(500.0), "500");
        assert_eq!(show(-5.0), "-5");
        assert_eq!(show(2e6), "2000000");
        assert_eq!(show(0.0), "0");
        assert_eq!(show(-0.0), "-0");
        assert_eq!(show(123456789012.0), "123456789012");
        assert_eq!(show(100.5), "100.5");
    }

    #[test]
    fn small_and_large_numbers_are_scientific() {
        assert_eq!(show(1e-7), "1e-7");
        assert_eq!(show(-1.5e-5), "-1.5e-5");
        assert_eq!(show(0.0001), "0.0001");
        assert_eq!(show(0.00012345), "0.00012345");
        assert_eq!(show(1e12), "1e12");
        assert_eq!(show(1234567890123.0), "1.23456789012e12");
        assert_eq!(show(f64::MAX), "1.79769313486e308");
        assert_eq!(show(f64::MIN_POSITIVE), "2.22507385851e-308");
        assert_eq!(show(5e-324), "4.94065645841e-324");
    }

    /// Rounding to 12 digits that carries into a new decade moves the
    /// point, or the exponent, and the form is chosen after it.
    #[test]
    fn rounding_carries_into_the_exponent() {
        assert_eq!(show(9.9999999999996), "10");
        assert_eq!(show(999999999999.6), "1e12");
        assert_eq!(show(0.000099999999999996), "0.0001");
        assert_eq!(show(1.0000000000004), "1");
        assert_eq!(show(1.000000000005), "1.00000000001");
    }

    #[test]
    fn non_finite_values_as_rust_writes_them() {
        assert_eq!(show(f64::NAN), "NaN");
        assert_eq!(show(f64::INFINITY), "inf");
        assert_eq!(show(f64::NEG_INFINITY), "-inf");
    }

    /// Where Rust's own form already has at most 12 digits, the two agree.
    #[test]
    fn short_numbers_print_as_rust_prints_them() {
        for x in [
            1.0, -1.0, 0.5, 0.25, 3.75, 42.0, 0.01, 1e-3, 65535.0, 7.125e-4,
        ] {
            assert_eq!(show(x), format!("{x}"), "{x}");
        }
    }
}
