//! Actuator moment vectors at a pose (MuJoCo's `actuator_moment`), spatial tendons included.

use super::kinematics::HandState;
use super::model::{ActuatorTarget, GeomShape, HandModel, PathElement};
use super::wrap::{wrap, WrapKind};
use nalgebra::Vector3;

/// The entries `(dof, moment)` of actuator `a`'s moment vector when it does not depend on the
/// pose: a joint's gear on its degree of freedom, a fixed tendon's `gear · coef` on each of its
/// joints (a joint named twice gives two entries, to be summed). `None` for a spatial tendon.
pub fn constant_moment(model: &HandModel, a: usize) -> Option<Vec<(usize, f64)>> {
    let actuator = &model.actuators[a];
    match actuator.target {
        ActuatorTarget::Joint(j) => Some(vec![(model.joints[j].dof_address, actuator.gear)]),
        ActuatorTarget::FixedTendon(t) => Some(
            model.tendons[t]
                .coefficients
                .iter()
                .map(|&(j, coef)| (model.joints[j].dof_address, actuator.gear * coef))
                .collect(),
        ),
        ActuatorTarget::SpatialTendon(_) => None,
    }
}

impl HandState {
    /// Actuator `a`'s joint-space moment vector at the current pose (after
    /// [`HandState::forward`]), written into `moment` (length nv): the joint torques per unit
    /// actuator force, `τ = moment · force`. For a joint it is the gear on the joint's degree
    /// of freedom; for a tendon of length `L(q)` it is `gear · ∂L/∂q` (a fixed tendon's
    /// coefficients; a spatial tendon's path derivative, see
    /// [`HandState::spatial_tendon_jacobian`]). A tendon that pulls has a negative force, so
    /// its moment arm on a joint is `−moment`.
    pub fn actuator_moment(&self, model: &HandModel, a: usize, moment: &mut [f64]) {
        let actuator = &model.actuators[a];
        moment.fill(0.0);
        match constant_moment(model, a) {
            Some(entries) => entries.iter().for_each(|&(dof, m)| moment[dof] += m),
            None => {
                let ActuatorTarget::SpatialTendon(t) = actuator.target else {
                    unreachable!("joint and fixed-tendon moments are constant");
                };
                self.spatial_tendon_jacobian(model, t, moment);
                moment.iter_mut().for_each(|m| *m *= actuator.gear);
            }
        }
    }

    /// The length of spatial tendon `t` at the current pose, with its Jacobian `∂L/∂q̇` written
    /// into `jacobian` (length nv).
    ///
    /// The path is a chain of points: its sites, and for each wrapping geom the two points where
    /// the path meets and leaves it ([`wrap`]). `L = Σ |p_{k+1} − p_k| / divisor` plus the arcs
    /// on the wrapping surfaces. Each straight piece between points on different bodies adds
    /// `eᵀ (J(p_{k+1}) − J(p_k)) / divisor` with `e` its unit direction and `J` the point
    /// Jacobians, the surface points counted as fixed to the geom's body: since the wrapped
    /// path is the shortest one, moving its surface points does not change its length to first
    /// order, and an arc between two points of one body keeps its length. This is MuJoCo's
    /// tendon Jacobian.
    pub fn spatial_tendon_jacobian(
        &self,
        model: &HandModel,
        t: usize,
        jacobian: &mut [f64],
    ) -> f64 {
        jacobian.fill(0.0);
        let path = &model.spatial_tendons[t].path;
        let mut divisor = 1.0;
        let mut length = 0.0;
        let mut j = 0;
        while j + 1 < path.len() {
            let (first, second) = (path[j], path[j + 1]);
            if let PathElement::Pulley { divisor: d } = first {
                divisor = d;
                j += 1;
                continue;
            }
            let PathElement::Site(s0) = first else {
                unreachable!("the loader puts a site before every wrap and pulley");
            };
            if matches!(second, PathElement::Pulley { .. }) {
                j += 1;
                continue;
            }
            let start = (self.site_pos[s0], model.sites[s0].body);
            let (points, count, step) = match second {
                PathElement::Site(s1) => (
                    [
                        start,
                        (self.site_pos[s1], model.sites[s1].body),
                        start,
                        start,
                    ],
                    2,
                    1,
                ),
                PathElement::Wrap { geom, side } => {
                    let PathElement::Site(s1) = path[j + 2] else {
                        unreachable!("the loader puts a site after every wrap");
                    };
                    let end = (self.site_pos[s1], model.sites[s1].body);
                    match self.wrap_points(model, geom, side, &start.0, &end.0) {
                        Some(w) => {
                            let body = model.geoms[geom].body;
                            length += w.length / divisor;
                            ([start, (w.first, body), (w.second, body), end], 4, 2)
                        }
                        None => ([start, end, start, start], 2, 2),
                    }
                }
                PathElement::Pulley { .. } => unreachable!("handled above"),
            };
            for k in 0..count - 1 {
                let ((p0, b0), (p1, b1)) = (points[k], points[k + 1]);
                let piece = p1 - p0;
                length += piece.norm() / divisor;
                if b0 == b1 {
                    continue;
                }
                let e = piece.try_normalize(0.0).unwrap_or_else(Vector3::zeros) / divisor;
                self.for_each_jacobian_column(model, b1, &p1, |dof, c| jacobian[dof] += e.dot(&c));
                self.for_each_jacobian_column(model, b0, &p0, |dof, c| jacobian[dof] -= e.dot(&c));
            }
            j += step;
        }
        length
    }

    /// The wrap of the piece `x0 → x1` around `geom` (a sphere or cylinder) at the current pose.
    fn wrap_points(
        &self,
        model: &HandModel,
        geom: usize,
        side: Option<usize>,
        x0: &Vector3<f64>,
        x1: &Vector3<f64>,
    ) -> Option<super::wrap::Wrapped> {
        let g = &model.geoms[geom];
        let (kind, radius) = match g.shape {
            GeomShape::Sphere { radius } => (WrapKind::Sphere, radius),
            GeomShape::Cylinder { radius, .. } => (WrapKind::Cylinder, radius),
            _ => unreachable!("the loader accepts sphere and cylinder wrapping geoms only"),
        };
        let q = self.body_quat[g.body];
        let centre = self.body_pos[g.body] + q * g.pos;
        let frame = (q * g.quat).to_rotation_matrix().into_inner();
        let side = side.map(|s| self.site_pos[s]);
        wrap(x0, x1, &centre, &frame, radius, kind, side.as_ref())
    }
}
