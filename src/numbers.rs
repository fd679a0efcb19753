//! The bounds every number read from a file keeps, and the one set of checks every loader
//! (MJCF, URDF, meshes, tasks, problem files) applies to them.
//!
//! Finite is not enough: a coordinate of 1e200 m is finite, but its square overflows in parry
//! and its fifth power in a mesh's inertia, and a force of 1e308 N overflows the norm of a task
//! wrench. The bounds are far beyond any hand, object or task (a hand is centimetres across and
//! pushes with tens of newtons) and far inside what the geometry and the solvers compute
//! without overflow or loss of every digit: lengths up to [`MAX_LENGTH`], forces and torques up
//! to [`MAX_FORCE`], dimensionless factors (gears, friction coefficients, activations, tendon
//! coefficients) up to [`MAX_FACTOR`].

/// Largest length (m): coordinates, positions, sizes, lever arms.
pub const MAX_LENGTH: f64 = 1e6;

/// Largest force or torque (N, N·m): force caps and ranges, task wrenches, joint torques per
/// unit activation.
pub const MAX_FORCE: f64 = 1e12;

/// Largest dimensionless factor: gears, friction coefficients, activation bounds, tendon
/// coefficients, mimic multipliers, mesh scales.
pub const MAX_FACTOR: f64 = 1e6;

/// What a number measures, for its bound and its message.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Quantity {
    /// A length or coordinate (m).
    Length,
    /// A force or torque (N, N·m).
    Force,
    /// A dimensionless factor.
    Factor,
    /// An angle (radians or degrees as written): finite, within ±[`MAX_FACTOR`].
    Angle,
}

impl Quantity {
    fn bound(self) -> f64 {
        match self {
            Quantity::Length => MAX_LENGTH,
            Quantity::Force => MAX_FORCE,
            Quantity::Factor | Quantity::Angle => MAX_FACTOR,
        }
    }

    fn unit(self) -> &'static str {
        match self {
            Quantity::Length => " m",
            Quantity::Force => " N (or N·m)",
            Quantity::Factor | Quantity::Angle => "",
        }
    }
}

/// `x` is a finite number within the bound of its quantity; else what is wrong.
pub fn check(x: f64, quantity: Quantity) -> Result<f64, String> {
    if !x.is_finite() {
        return Err(format!("{x} is not a finite number"));
    }
    let bound = quantity.bound();
    if x.abs() > bound {
        return Err(format!(
            "{x:.3e} is beyond ±{bound:.0e}{}, the largest accepted",
            quantity.unit()
        ));
    }
    Ok(x)
}

/// Every entry of `values` passes [`check`].
pub fn check_all(values: &[f64], quantity: Quantity) -> Result<(), String> {
    values
        .iter()
        .try_for_each(|&x| check(x, quantity).map(|_| ()))
}

/// `x` passes [`check`] and is > 0.
pub fn check_positive(x: f64, quantity: Quantity) -> Result<f64, String> {
    check(x, quantity)?;
    if x > 0.0 {
        Ok(x)
    } else {
        Err(format!("{x} must be > 0"))
    }
}

/// `[lower, upper]` with both ends passing [`check`] and `lower ≤ upper`.
pub fn check_range(lower: f64, upper: f64, quantity: Quantity) -> Result<[f64; 2], String> {
    check(lower, quantity)?;
    check(upper, quantity)?;
    if lower > upper {
        return Err(format!(
            "the lower end {lower} exceeds the upper end {upper}: write the range as `lower upper`"
        ));
    }
    Ok([lower, upper])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bounds_and_order_are_checked() {
        assert!(check(1e200, Quantity::Length).is_err());
        assert!(check(f64::NAN, Quantity::Force).is_err());
        assert_eq!(check(-3.0, Quantity::Length), Ok(-3.0));
        assert!(check_positive(0.0, Quantity::Length).is_err());
        assert!(check_range(1.0, -1.0, Quantity::Angle)
            .unwrap_err()
            .contains("exceeds"));
        assert_eq!(check_range(-1.0, 1.0, Quantity::Angle), Ok([-1.0, 1.0]));
    }
}
