//! Time columns as logs write them: integer microseconds (PX4), 19-digit nanoseconds (ROS),
//! or decimal seconds. A time stamp is read exactly, as an integer count of 10⁻⁹ of its unit
//! (never through a float: an `f64` cannot hold 1.7·10¹⁸ ns to the nanosecond), and two
//! stamps are differenced as integers before the difference is converted to seconds.

use std::fmt;

/// The unit of a time column (`--time-unit`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum TimeUnit {
    /// Seconds.
    S,
    /// Milliseconds.
    Ms,
    /// Microseconds (PX4's `timestamp`).
    Us,
    /// Nanoseconds (ROS's `%time` and `header.stamp`).
    Ns,
}

impl TimeUnit {
    /// Nano-units (the resolution of a [`Stamp`]) per second: `10⁹ / unit`, exact in an `f64`.
    const fn ticks_per_second(self) -> f64 {
        match self {
            TimeUnit::S => 1e9,
            TimeUnit::Ms => 1e12,
            TimeUnit::Us => 1e15,
            TimeUnit::Ns => 1e18,
        }
    }

    /// The unit's name as `--time-unit` takes it.
    pub const fn name(self) -> &'static str {
        match self {
            TimeUnit::S => "s",
            TimeUnit::Ms => "ms",
            TimeUnit::Us => "us",
            TimeUnit::Ns => "ns",
        }
    }
}

impl fmt::Display for TimeUnit {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A time stamp: an integer count of 10⁻⁹ of its column's unit (1 ns for seconds, 10⁻¹⁸ s for
/// nanoseconds).
pub type Stamp = i128;

/// Nano-units per unit.
const TICKS: i128 = 1_000_000_000;

/// The largest magnitude of a time stamp, in its unit: that of a signed 64-bit integer.
const LIMIT: i128 = i64::MAX as i128;

/// Why a time field is not a time stamp.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum StampError {
    /// Not a decimal number.
    NotANumber,
    /// Empty.
    Empty,
    /// Larger in magnitude than a signed 64-bit integer of its unit.
    TooLarge,
}

impl StampError {
    /// A message about `field` (its text).
    pub fn describe(&self, field: &[u8]) -> String {
        match self {
            StampError::NotANumber => format!(
                "{} is not a time (an integer, or a decimal number such as 12.5)",
                crate::input::quote(field)
            ),
            StampError::Empty => "empty field (a time is missing)".into(),
            StampError::TooLarge => format!(
                "{} is too large for a time (at most 9223372036854775807 of its unit)",
                crate::input::quote(field)
            ),
        }
    }
}

/// Reads a time field (already without spaces and quotes): an optional sign, digits with an
/// optional decimal point, and an optional exponent (`1.5e-3`). The value is kept exactly to
/// 10⁻⁹ of the unit; finer digits are rounded to the nearest (halves away from zero).
pub fn parse_stamp(field: &[u8]) -> Result<Stamp, StampError> {
    if field.is_empty() {
        return Err(StampError::Empty);
    }
    let (negative, rest) = match field[0] {
        b'-' => (true, &field[1..]),
        b'+' => (false, &field[1..]),
        _ => (false, field),
    };
    let (number, exponent) = match rest.iter().position(|&b| b == b'e' || b == b'E') {
        Some(i) => (&rest[..i], Some(&rest[i + 1..])),
        None => (rest, None),
    };
    let (int, frac) = match number.iter().position(|&b| b == b'.') {
        Some(i) => (&number[..i], &number[i + 1..]),
        None => (number, &number[number.len()..]),
    };
    let digits = |t: &[u8]| t.iter().all(u8::is_ascii_digit);
    if (int.is_empty() && frac.is_empty()) || !digits(int) || !digits(frac) {
        return Err(StampError::NotANumber);
    }
    let mut exp: i64 = match exponent {
        None => 0,
        Some(e) => {
            let (neg, e) = match e.first() {
                Some(b'-') => (true, &e[1..]),
                Some(b'+') => (false, &e[1..]),
                _ => (false, e),
            };
            if e.is_empty() || !digits(e) {
                return Err(StampError::NotANumber);
            }
            // More than four digits of exponent: far out of range either way.
            let v: i64 = if e.len() > 4 {
                10_000
            } else {
                std::str::from_utf8(e)
                    .ok()
                    .and_then(|s| s.parse().ok())
                    .ok_or(StampError::NotANumber)?
            };
            if neg {
                -v
            } else {
                v
            }
        }
    };
    // The value is 0.DIGITS · 10^exp with DIGITS = int frac and `exp` the number of digits
    // before the point; leading zeros are dropped from DIGITS (and from `exp`).
    let total = int.len() + frac.len();
    let lead = int.iter().chain(frac).take_while(|&&b| b == b'0').count();
    if lead == total {
        return Ok(0);
    }
    exp += int.len() as i64 - lead as i64;
    let significant = int.iter().chain(frac).skip(lead);
    // The digits before the point of value · 10⁹ (the nano-units) are the first `exp + 9`
    // significant digits; the next one rounds.
    let keep = exp + 9;
    if keep < 0 {
        return Ok(0);
    }
    if keep > 30 {
        return Err(StampError::TooLarge);
    }
    let mut ticks: i128 = 0;
    let mut taken = 0i64;
    let mut round_up = false;
    for &d in significant {
        if taken < keep {
            ticks = ticks * 10 + i128::from(d - b'0');
        } else {
            round_up = d >= b'5';
            break;
        }
        taken += 1;
    }
    while taken < keep {
        ticks *= 10;
        taken += 1;
    }
    if round_up {
        ticks += 1;
    }
    if ticks > LIMIT * TICKS {
        return Err(StampError::TooLarge);
    }
    Ok(if negative { -ticks } else { ticks })
}

/// The time from `earlier` to `later`, in seconds: the integer difference of the two stamps,
/// then one correctly rounded division by the unit's nano-units per second.
pub fn seconds_between(earlier: Stamp, later: Stamp, unit: TimeUnit) -> f64 {
    // |stamps| ≤ 9.3·10²⁷: the difference cannot overflow an i128.
    (later - earlier) as f64 / unit.ticks_per_second()
}

/// A stamp as text in its unit, for messages (`1700000000.000000001`).
pub fn show(stamp: Stamp) -> String {
    let sign = if stamp < 0 { "-" } else { "" };
    let a = stamp.unsigned_abs();
    let (int, frac) = (a / TICKS as u128, a % TICKS as u128);
    if frac == 0 {
        format!("{sign}{int}")
    } else {
        let f = format!("{frac:09}");
        format!("{sign}{int}.{}", f.trim_end_matches('0'))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(s: &str) -> Result<Stamp, StampError> {
        parse_stamp(s.as_bytes())
    }

    #[test]
    fn integers_are_read_exactly_to_nineteen_digits() {
        assert_eq!(
            p("1700000000123456789"),
            Ok(1_700_000_000_123_456_789 * TICKS)
        );
        assert_eq!(p("9223372036854775807"), Ok(LIMIT * TICKS));
        assert_eq!(p("-9223372036854775807"), Ok(-LIMIT * TICKS));
        assert_eq!(p("9223372036854775808"), Err(StampError::TooLarge));
        assert_eq!(p("123460821"), Ok(123_460_821 * TICKS));
        assert_eq!(p("0"), Ok(0));
        assert_eq!(p("+007"), Ok(7 * TICKS));
    }

    #[test]
    fn decimals_keep_nine_digits_below_the_unit() {
        assert_eq!(p("1700000000.123456789"), Ok(1_700_000_000_123_456_789));
        assert_eq!(p("0.5"), Ok(500_000_000));
        assert_eq!(p(".25"), Ok(250_000_000));
        assert_eq!(p("2."), Ok(2 * TICKS));
        assert_eq!(p("1.5e-3"), Ok(1_500_000));
        assert_eq!(p("1.5E3"), Ok(1500 * TICKS));
        assert_eq!(p("-0.000000001"), Ok(-1));
        // Finer digits round to the nearest nano-unit.
        assert_eq!(p("0.30000000000000004"), Ok(300_000_000));
        assert_eq!(p("0.0000000015"), Ok(2));
        assert_eq!(p("0.0000000014999"), Ok(1));
        assert_eq!(p("1e-30"), Ok(0));
        assert_eq!(p("0.000"), Ok(0));
        assert_eq!(p("1e19"), Err(StampError::TooLarge));
        assert_eq!(p("1e99999"), Err(StampError::TooLarge));
    }

    #[test]
    fn text_that_is_not_a_decimal_number_is_refused() {
        for bad in [
            "", "-", ".", "1.2.3", "1e", "1e+", "0x10", "nan", "inf", "1,5", "1 2", "e5",
        ] {
            assert!(p(bad).is_err(), "{bad:?}");
        }
        assert_eq!(p(""), Err(StampError::Empty));
    }

    #[test]
    fn one_nanosecond_at_1_7e18_ns_is_1e_minus_9_seconds() {
        let a = p("1700000000000000000").unwrap();
        let b = p("1700000000000000001").unwrap();
        assert_eq!(seconds_between(a, b, TimeUnit::Ns), 1e-9);
        // The same stamps as f64 are one number: their difference would be 0.
        assert_eq!(1700000000000000000f64, 1700000000000000001f64);
        let (a, b) = (p("123460821").unwrap(), p("123464861").unwrap());
        assert_eq!(seconds_between(a, b, TimeUnit::Us), 0.00404);
        let (a, b) = (p("1700000000.25").unwrap(), p("1700000000.5").unwrap());
        assert_eq!(seconds_between(a, b, TimeUnit::S), 0.25);
        assert_eq!(seconds_between(0, 3 * TICKS, TimeUnit::Ms), 0.003);
    }

    #[test]
    fn stamps_show_as_their_unit() {
        assert_eq!(
            show(p("1700000000000000001").unwrap()),
            "1700000000000000001"
        );
        assert_eq!(show(p("-1.250").unwrap()), "-1.25");
        assert_eq!(show(p("0.000000001").unwrap()), "0.000000001");
    }
}
