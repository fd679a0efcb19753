//! Forward kinematics and point Jacobians, on a per-thread state.

use super::model::{HandModel, JointKind};
use super::HandError;
use nalgebra::{Quaternion, Unit, UnitQuaternion, Vector3};

/// Joint values and the world poses they give, for one [`HandModel`]; reused across calls
/// without allocation.
#[derive(Debug, Clone)]
pub struct HandState {
    /// Joint position values (MuJoCo's qpos).
    pub qpos: Vec<f64>,
    /// World position of each body's frame.
    pub body_pos: Vec<Vector3<f64>>,
    /// World orientation of each body's frame.
    pub body_quat: Vec<UnitQuaternion<f64>>,
    /// World position of each site.
    pub site_pos: Vec<Vector3<f64>>,
    /// World orientation of each site.
    pub site_quat: Vec<UnitQuaternion<f64>>,
    /// World anchor of each joint.
    joint_anchor: Vec<Vector3<f64>>,
    /// World axis of each joint (hinge, slide).
    joint_axis: Vec<Vector3<f64>>,
}

impl HandState {
    /// A state at the model's reference configuration, with its kinematics computed.
    pub fn new(model: &HandModel) -> Self {
        let mut s = HandState {
            qpos: model.reference_qpos(),
            body_pos: vec![Vector3::zeros(); model.bodies.len()],
            body_quat: vec![UnitQuaternion::identity(); model.bodies.len()],
            site_pos: vec![Vector3::zeros(); model.sites.len()],
            site_quat: vec![UnitQuaternion::identity(); model.sites.len()],
            joint_anchor: vec![Vector3::zeros(); model.joints.len()],
            joint_axis: vec![Vector3::zeros(); model.joints.len()],
        };
        s.forward(model);
        s
    }

    /// Sets a hinge's or slide's value by name (a MuJoCo qpos value; call
    /// [`HandState::forward`] after). An unknown name, a ball or free joint and a value that is
    /// not finite are errors; a value outside the joint's range is used as given, and the
    /// returned warning says so.
    pub fn set_joint(
        &mut self,
        model: &HandModel,
        name: &str,
        value: f64,
    ) -> Result<Option<String>, HandError> {
        let j = model
            .joint(name)
            .ok_or_else(|| HandError::UnknownJoint(name.to_string()))?;
        let joint = &model.joints[j];
        let invalid = |reason| HandError::JointValue {
            joint: name.to_string(),
            reason,
        };
        if !matches!(joint.kind, JointKind::Hinge | JointKind::Slide) {
            return Err(invalid(
                "is a ball or free joint: give hinge and slide values only",
            ));
        }
        if !value.is_finite() {
            return Err(invalid("must be a finite number"));
        }
        self.qpos[joint.qpos_address] = value;
        Ok(joint.range.and_then(|[lo, hi]| {
            (value < lo || value > hi).then(|| {
                format!("joint `{name}` = {value} is outside its range [{lo}, {hi}]; used as given")
            })
        }))
    }

    /// Computes every body's and site's world pose from `qpos` (MuJoCo's `mj_kinematics`):
    /// a body's frame is its parent's times its own `(pos, quat)`, then each of its joints in
    /// order moves it about the joint's world anchor `a = x + R p_j`: a hinge turns it by
    /// `q − ref` about its axis (`R ← R · rot(axis, q − ref)`, `x ← a − R p_j`), a slide moves
    /// it by `(q − ref)` along `R · axis`, a ball turns it by its quaternion, a free joint sets
    /// its world pose.
    pub fn forward(&mut self, model: &HandModel) {
        for (b, body) in model.bodies.iter().enumerate() {
            let (mut x, mut r) = match body.parent {
                None => (Vector3::zeros(), UnitQuaternion::identity()),
                Some(p) => (
                    self.body_pos[p] + self.body_quat[p] * body.pos,
                    self.body_quat[p] * body.quat,
                ),
            };
            for &j in &body.joints {
                let joint = &model.joints[j];
                let q = &self.qpos[joint.qpos_address..joint.qpos_address + joint.kind.nq()];
                let anchor = x + r * joint.pos;
                self.joint_anchor[j] = anchor;
                self.joint_axis[j] = r * joint.axis;
                match joint.kind {
                    JointKind::Hinge => {
                        let axis = Unit::new_unchecked(joint.axis);
                        r *= UnitQuaternion::from_axis_angle(&axis, q[0] - joint.reference);
                        x = anchor - r * joint.pos;
                    }
                    JointKind::Slide => x += self.joint_axis[j] * (q[0] - joint.reference),
                    JointKind::Ball => {
                        r *= UnitQuaternion::from_quaternion(Quaternion::new(
                            q[0], q[1], q[2], q[3],
                        ));
                        x = anchor - r * joint.pos;
                    }
                    JointKind::Free => {
                        x = Vector3::new(q[0], q[1], q[2]);
                        r = UnitQuaternion::from_quaternion(Quaternion::new(
                            q[3], q[4], q[5], q[6],
                        ));
                        self.joint_anchor[j] = x;
                    }
                }
            }
            self.body_pos[b] = x;
            self.body_quat[b] = r;
        }
        for (s, site) in model.sites.iter().enumerate() {
            self.site_pos[s] = self.body_pos[site.body] + self.body_quat[site.body] * site.pos;
            self.site_quat[s] = self.body_quat[site.body] * site.quat;
        }
    }

    /// The translational Jacobian of the world point `p` fixed to `body` (after
    /// [`HandState::forward`]): `jacobian[k][dof] = ∂p_k/∂q̇_dof`, written into a `3 × nv` slice
    /// of rows (see [`HandState::for_each_jacobian_column`]); joints not on the body's chain
    /// contribute 0.
    pub fn point_jacobian(
        &self,
        model: &HandModel,
        body: usize,
        p: &Vector3<f64>,
        jacobian: &mut [Vec<f64>; 3],
    ) {
        for row in jacobian.iter_mut() {
            row.clear();
            row.resize(model.nv, 0.0);
        }
        self.for_each_jacobian_column(model, body, p, |dof, v| {
            for k in 0..3 {
                jacobian[k][dof] = v[k];
            }
        });
    }

    /// Calls `column(dof, ∂p/∂q̇_dof)` for every degree of freedom on the chain from `body` to
    /// the root, for the world point `p` fixed to `body`: a hinge gives `u × (p − a)` (`u` its
    /// world axis, `a` its anchor), a slide `u`, a ball `e_k × (p − a)` for the body frame's
    /// axes `e_k`, a free joint the world axes (translation) and `e_k × (p − x)` (rotation).
    pub fn for_each_jacobian_column(
        &self,
        model: &HandModel,
        body: usize,
        p: &Vector3<f64>,
        mut column: impl FnMut(usize, Vector3<f64>),
    ) {
        self.for_each_twist(model, body, p, |dof, _, v| column(dof, v));
    }

    /// Calls `column(dof, ∂ω/∂q̇_dof)` for every degree of freedom on the chain from `body` to
    /// the root: the body's angular velocity per unit joint velocity (zero for slides and a free
    /// joint's translations).
    pub fn for_each_angular_column(
        &self,
        model: &HandModel,
        body: usize,
        mut column: impl FnMut(usize, Vector3<f64>),
    ) {
        self.for_each_twist(model, body, &Vector3::zeros(), |dof, w, _| column(dof, w));
    }

    /// Calls `twist(dof, ω, v)` for every degree of freedom on the chain from `body` to the
    /// root: the body's angular velocity `ω` and the velocity `v` of the world point `p` fixed
    /// to it, per unit velocity of that degree of freedom. A hinge gives `ω = u` (its world
    /// axis) and `v = u × (p − a)` (`a` its anchor), a slide `ω = 0`, `v = u`, a ball
    /// `ω = e_k`, `v = e_k × (p − a)` for the body frame's axes `e_k`, a free joint `ω = 0`,
    /// `v` = the world axes (translation) and `ω = e_k`, `v = e_k × (p − x)` (rotation).
    fn for_each_twist(
        &self,
        model: &HandModel,
        body: usize,
        p: &Vector3<f64>,
        mut twist: impl FnMut(usize, Vector3<f64>, Vector3<f64>),
    ) {
        let mut b = Some(body);
        while let Some(id) = b {
            for &j in &model.bodies[id].joints {
                let joint = &model.joints[j];
                let d = joint.dof_address;
                let lever = p - self.joint_anchor[j];
                let frame = self.body_quat[id];
                let axis = |k: usize| frame * Vector3::ith(k, 1.0);
                match joint.kind {
                    JointKind::Hinge => {
                        let u = self.joint_axis[j];
                        twist(d, u, u.cross(&lever));
                    }
                    JointKind::Slide => twist(d, Vector3::zeros(), self.joint_axis[j]),
                    JointKind::Ball => {
                        for k in 0..3 {
                            twist(d + k, axis(k), axis(k).cross(&lever));
                        }
                    }
                    JointKind::Free => {
                        for k in 0..3 {
                            twist(d + k, Vector3::zeros(), Vector3::ith(k, 1.0));
                            twist(d + 3 + k, axis(k), axis(k).cross(&lever));
                        }
                    }
                }
            }
            b = model.bodies[id].parent;
        }
    }
}
