//! Lines to the host over semihosting, without `core::fmt`: its float formatting has
//! panicking paths (slice indexing in `flt2dec`) that would defeat the panic-free link check,
//! so numbers are written by hand here, by code that cannot panic (no indexing, no slicing,
//! no division by a variable).
//!
//! Every value is printed twice: an approximate decimal for the reader, and its exact f32
//! bits in hex, which is what the host comparison parses.

use cortex_m_semihosting::hio::{self, HostStream};

/// One output line, up to `CAP` bytes (longer lines are cut, never overflow).
pub struct Line {
    buf: [u8; CAP],
    len: usize,
}

const CAP: usize = 192;

impl Line {
    pub fn new() -> Line {
        Line { buf: [0; CAP], len: 0 }
    }

    pub fn bytes(&mut self, s: &[u8]) -> &mut Line {
        for &b in s {
            if let Some(slot) = self.buf.get_mut(self.len) {
                *slot = b;
                self.len += 1;
            }
        }
        self
    }

    pub fn str(&mut self, s: &str) -> &mut Line {
        self.bytes(s.as_bytes())
    }

    /// A decimal integer.
    pub fn uint(&mut self, x: u32) -> &mut Line {
        self.padded(x, 1)
    }

    /// A decimal integer with at least `width` digits (leading zeros), dividing only by
    /// the constant 10.
    fn padded(&mut self, mut x: u32, width: usize) -> &mut Line {
        let mut digits = [b'0'; 10];
        let mut n = 0;
        for d in digits.iter_mut() {
            *d = b'0' + (x % 10) as u8;
            x /= 10;
            n += 1;
            if x == 0 && n >= width {
                break;
            }
        }
        for d in digits.iter().take(n).rev() {
            self.bytes(&[*d]);
        }
        self
    }

    /// `0x` and the eight hex digits of x's bits.
    pub fn hex(&mut self, x: f32) -> &mut Line {
        let bits = x.to_bits();
        self.str("0x");
        for shift in (0..8).rev() {
            let nibble = ((bits >> (4 * shift)) & 0xf) as u8;
            let c = if nibble < 10 { b'0' + nibble } else { b'a' + nibble - 10 };
            self.bytes(&[c]);
        }
        self
    }

    /// x as `-1.2345678e-1`, eight significant digits, correctly rounded (integer
    /// arithmetic) for 1e-10 < |x| < 1e12; outside that range, approximate and marked `~`.
    /// The hex bits beside it are exact either way.
    pub fn decimal(&mut self, x: f32) -> &mut Line {
        if x.is_nan() {
            return self.str("NaN");
        }
        if x.is_sign_negative() {
            self.str("-");
        }
        let m = x.abs();
        if m == f32::INFINITY {
            return self.str("inf");
        }
        if m == 0.0 {
            return self.str("0");
        }
        let bits = m.to_bits();
        let biased = ((bits >> 23) & 0xff) as i32;
        let (mantissa, e2) = match biased {
            0 => (u64::from(bits & 0x007f_ffff), -149),
            _ => (u64::from((bits & 0x007f_ffff) | 0x0080_0000), biased - 150),
        };
        let mut exp = decimal_exponent(m);
        // The estimate can be one off near a power of ten.
        for _ in 0..3 {
            match scaled(mantissa, e2, 7 - exp) {
                Some(d) if d >= 100_000_000 => exp += 1,
                Some(d) if d < 10_000_000 => exp -= 1,
                Some(d) => return self.digits(d as u32, exp),
                None => break,
            }
        }
        let approx = times_pow10(m, 7 - exp) as u32;
        self.str("~").digits(approx.clamp(10_000_000, 99_999_999), exp)
    }

    /// `d.ddddddde<exp>` from eight digits.
    fn digits(&mut self, digits: u32, exp: i32) -> &mut Line {
        self.uint(digits / 10_000_000).str(".").padded(digits % 10_000_000, 7).str("e");
        if exp < 0 {
            self.str("-");
        }
        self.uint(exp.unsigned_abs())
    }

    /// Both forms of x: `-1.2345678e-1 0xbdfcd6e9`.
    pub fn value(&mut self, x: f32) -> &mut Line {
        self.decimal(x).str(" ").hex(x)
    }

    /// Sends the line and a newline; output is best effort (a host without a console is
    /// not an error the firmware could report anywhere).
    pub fn send(&mut self, out: &mut Option<HostStream>) {
        self.bytes(b"\n");
        if let (Some(out), Some(bytes)) = (out.as_mut(), self.buf.get(..self.len)) {
            let _ = out.write_all(bytes);
        }
        self.len = 0;
    }
}

/// The host's stdout, if there is one.
pub fn stdout() -> Option<HostStream> {
    hio::hstdout().ok()
}

/// floor(log10(m)) for a finite m > 0, possibly one off (corrected by the caller).
fn decimal_exponent(m: f32) -> i32 {
    let (mut probe, mut exp) = (m, 0);
    while probe >= 10.0 {
        probe /= 10.0;
        exp += 1;
    }
    while probe < 1.0 {
        probe *= 10.0;
        exp -= 1;
    }
    exp
}

/// round(mantissa * 2^e2 * 10^p) in integers: 10^p = 5^p 2^p, the powers of two merged;
/// `None` where it does not fit in u64.
fn scaled(mantissa: u64, e2: i32, p: i32) -> Option<u64> {
    let five = 5u64.checked_pow(p.unsigned_abs())?;
    let (mut num, mut den) = if p >= 0 { (mantissa.checked_mul(five)?, 1) } else { (mantissa, five) };
    let shift = e2 + p;
    let two = 1u64.checked_shl(shift.unsigned_abs())?;
    if shift >= 0 {
        num = num.checked_mul(two)?;
    } else {
        den = den.checked_mul(two)?;
    }
    num.checked_add(den / 2)?.checked_div(den)
}

/// m * 10^k with as few roundings as f32 allows: 10^j is exact in f32 for j <= 10.
fn times_pow10(mut m: f32, mut k: i32) -> f32 {
    while k >= 10 {
        m *= 1e10;
        k -= 10;
    }
    while k <= -10 {
        m /= 1e10;
        k += 10;
    }
    let mut p = 1.0f32;
    for _ in 0..k.unsigned_abs().min(10) {
        p *= 10.0;
    }
    if k >= 0 {
        m * p
    } else {
        m / p
    }
}
