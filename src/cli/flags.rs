//! The checks of the numbers given on the command line: the bounds of
//! [`tendongrasp::numbers`] (finite, within the quantity's bound) and each flag's own domain,
//! every error naming the flag.

use std::fmt::Display;
use tendongrasp::metric::{MAX_FRICTION, MIN_FRICTION};
use tendongrasp::numbers::{self, Quantity};

/// `value` of `flag` passes [`numbers::check`] as `quantity`.
pub fn number(flag: &str, value: f64, quantity: Quantity) -> anyhow::Result<f64> {
    numbers::check(value, quantity).map_err(|reason| anyhow::anyhow!("{flag}: {reason}"))
}

/// `value` of `flag` passes [`numbers::check_positive`] as `quantity` (> 0).
pub fn positive(flag: &str, value: f64, quantity: Quantity) -> anyhow::Result<f64> {
    numbers::check_positive(value, quantity).map_err(|reason| anyhow::anyhow!("{flag}: {reason}"))
}

/// `value` of `flag` passes [`numbers::check`] as `quantity` and is ≥ 0.
pub fn non_negative(flag: &str, value: f64, quantity: Quantity) -> anyhow::Result<f64> {
    number(flag, value, quantity)?;
    if value >= 0.0 {
        Ok(value)
    } else {
        anyhow::bail!("{flag}: {value} must be ≥ 0")
    }
}

/// A friction coefficient μ of `flag`: 0 (frictionless) or within the metric's
/// [`MIN_FRICTION`]..=[`MAX_FRICTION`], the bounds every metric problem keeps.
pub fn friction(flag: &str, value: f64) -> anyhow::Result<f64> {
    if value == 0.0 || (MIN_FRICTION..=MAX_FRICTION).contains(&value) {
        Ok(value)
    } else {
        anyhow::bail!(
            "{flag}: must be 0 (frictionless) or a number between {MIN_FRICTION:.0e} and {MAX_FRICTION:.0e}, got {}",
            shown(value)
        )
    }
}

/// `value` for a message: as written when moderate, else in scientific notation (1e300, not
/// three hundred digits).
pub fn shown(value: f64) -> String {
    if value == 0.0 || (1e-4..1e6).contains(&value.abs()) || !value.is_finite() {
        value.to_string()
    } else {
        format!("{value:.3e}")
    }
}

/// `value` of `flag` is finite and within `min..=max`; `what` names the domain and its unit
/// ("a depth in millimetres").
pub fn within(flag: &str, value: f64, min: f64, max: f64, what: &str) -> anyhow::Result<f64> {
    if value.is_finite() && (min..=max).contains(&value) {
        Ok(value)
    } else {
        anyhow::bail!(
            "{flag}: must be {what} between {} and {}, got {}",
            shown(min),
            shown(max),
            shown(value)
        )
    }
}

/// A count of `flag` within `1..=max`.
pub fn count<T: PartialOrd + Display + From<u8>>(
    flag: &str,
    value: T,
    max: T,
) -> anyhow::Result<T> {
    if value < T::from(1) || value > max {
        anyhow::bail!("{flag}: must be between 1 and {max}, got {value}");
    }
    Ok(value)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn errors_name_the_flag() {
        let e = number("--x", f64::INFINITY, Quantity::Length).unwrap_err();
        assert!(e.to_string().starts_with("--x: "), "{e}");
        assert!(positive("--y", 0.0, Quantity::Force).is_err());
        assert!(non_negative("--z", -1.0, Quantity::Length).is_err());
        assert_eq!(non_negative("--z", 0.0, Quantity::Length).unwrap(), 0.0);
        assert!(friction("--friction", 1e12)
            .unwrap_err()
            .to_string()
            .contains("--friction"));
        assert!(friction("--friction", 1e-9).is_err());
        assert_eq!(friction("--friction", 0.0).unwrap(), 0.0);
        assert!(count("--top", 0usize, 10).is_err());
        assert!(count("--top", 11usize, 10).is_err());
        assert_eq!(count("--top", 10usize, 10).unwrap(), 10);
    }
}
