//! The force manipulability ellipsoid of a hand at its contacts.
//!
//! Contact forces `f` (and torsional moments at soft contacts) load the joints with
//! `τ = Jᵀ f` and the object with `w = G f`, `G` the grasp matrix (rows of torque divided by
//! the reference length `L`, [`super::TorqueReference`]). The actuators give `τ = M a`. The
//! ellipsoid is the set of object wrenches that activations of unit Euclidean norm produce
//! through the least-squares contact forces `f = (Jᵀ)⁺ M a`:
//!
//! ```text
//! E = { A a : ‖a‖ ≤ 1 },   A = G (Jᵀ)⁺ M
//! ```
//!
//! Its semi-axes are the singular values of `A`, along its left singular vectors. It is the
//! symmetric measure the tendon-aware metric is compared against: every actuator is taken as
//! able to push and pull alike, friction is ignored, and passive constraints (columns of `M`
//! without finite bounds) are left out. `M`'s columns are scaled to each actuator's reach
//! (`max(|lower|, |upper|)`), so that `a` is in units of each actuator's largest force.

use super::wrench_space::TorqueReference;
use crate::metric::{MetricError, Problem};
use nalgebra::{DMatrix, Vector6};

/// The force manipulability ellipsoid.
#[derive(Debug, Clone, PartialEq)]
pub struct ForceEllipsoid {
    /// The semi-axes, largest first (N, with torques divided by the reference length); six of
    /// them, zeros where `A` has rank below 6.
    pub semi_axes: [f64; 6],
    /// The unit wrench direction of each semi-axis (scaled torques).
    pub axes: [Vector6<f64>; 6],
}

impl ForceEllipsoid {
    /// The smallest semi-axis: the force the hand is least able to apply in the symmetric model.
    pub fn smallest(&self) -> f64 {
        self.semi_axes[5]
    }
}

/// The force manipulability ellipsoid of `problem`'s hand (see the module's documentation); an
/// error for the abstract contact model (no hand).
pub fn force_ellipsoid(
    problem: &Problem,
    reference: &TorqueReference,
) -> Result<ForceEllipsoid, MetricError> {
    let Some(transmission) = problem.transmission() else {
        return Err(MetricError::invalid(
            "transmission",
            "the force manipulability ellipsoid needs a hand (the abstract contact model has none)",
        ));
    };
    let rows = problem.jacobian_row_count();
    let mut g = DMatrix::zeros(6, rows);
    for (j, row) in problem.jacobian_row_offsets().into_iter().enumerate() {
        let w = problem.wrench_map(j);
        for c in 0..3 {
            g.set_column(row + c, &w.column(c));
        }
        if problem.contacts()[j].is_soft() {
            g.set_column(row + 3, &problem.torsion_wrench(j));
        }
    }
    for mut row in g.rows_mut(3, 3).row_iter_mut() {
        row /= reference.length;
    }
    // The torque origin moves from the problem's to the reference's: τ' = τ + (o − o') × f.
    let shift = problem.wrench_origin() - reference.origin;
    for c in 0..rows {
        let f = g.fixed_view::<3, 1>(0, c).into_owned();
        let extra = shift.cross(&f) / reference.length;
        for k in 0..3 {
            g[(3 + k, c)] += extra[k];
        }
    }
    let a = &transmission.actuation;
    let actuators: Vec<usize> = (0..a.matrix.ncols())
        .filter(|&k| a.lower[k].is_finite() && a.upper[k].is_finite())
        .collect();
    let mut m = DMatrix::zeros(a.matrix.nrows(), actuators.len());
    for (c, &k) in actuators.iter().enumerate() {
        let reach = a.lower[k].abs().max(a.upper[k].abs());
        m.set_column(c, &(a.matrix.column(k) * reach));
    }
    let jt = transmission.jacobian.transpose();
    let pinv = jt
        .clone()
        .pseudo_inverse(1e-12 * jt.amax().max(f64::MIN_POSITIVE))
        .map_err(|e| MetricError::Solver(e.to_string()))?;
    let map = g * pinv * m;
    let svd = map.svd(true, false);
    let u = svd.u.expect("requested");
    let mut pairs: Vec<(f64, Vector6<f64>)> = svd
        .singular_values
        .iter()
        .enumerate()
        .map(|(k, &s)| (s, Vector6::from_iterator(u.column(k).iter().copied())))
        .collect();
    pairs.sort_by(|x, y| y.0.total_cmp(&x.0));
    let mut semi_axes = [0.0; 6];
    let mut axes = [Vector6::zeros(); 6];
    for (k, (s, v)) in pairs.into_iter().take(6).enumerate() {
        semi_axes[k] = s;
        axes[k] = v;
    }
    Ok(ForceEllipsoid { semi_axes, axes })
}
