//! The kinematic tree.

use nalgebra::{UnitQuaternion, Vector3};

/// A joint's kind and the size of its position vector (MuJoCo's qpos).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum JointKind {
    /// Rotation about an axis (1 value, radians).
    Hinge,
    /// Translation along an axis (1 value, metres).
    Slide,
    /// Rotation about a point (4 values, a unit quaternion `[w, x, y, z]`).
    Ball,
    /// A free body (7 values: world position, unit quaternion).
    Free,
}

impl JointKind {
    /// Number of position values.
    pub fn nq(self) -> usize {
        match self {
            JointKind::Hinge | JointKind::Slide => 1,
            JointKind::Ball => 4,
            JointKind::Free => 7,
        }
    }

    /// Number of velocity values (degrees of freedom).
    pub fn nv(self) -> usize {
        match self {
            JointKind::Hinge | JointKind::Slide => 1,
            JointKind::Ball => 3,
            JointKind::Free => 6,
        }
    }
}

/// A body: its frame relative to its parent's and the joints that move it.
#[derive(Debug, Clone, PartialEq)]
pub struct Body {
    /// Name (MJCF bodies may be unnamed).
    pub name: Option<String>,
    /// Parent body (`None` only for the world, body 0).
    pub parent: Option<usize>,
    /// Position in the parent's frame (m).
    pub pos: Vector3<f64>,
    /// Orientation in the parent's frame.
    pub quat: UnitQuaternion<f64>,
    /// The joints of this body, indices into [`HandModel::joints`], applied in order.
    pub joints: Vec<usize>,
}

/// A joint.
#[derive(Debug, Clone, PartialEq)]
pub struct Joint {
    /// Name.
    pub name: Option<String>,
    /// Kind.
    pub kind: JointKind,
    /// The body it moves.
    pub body: usize,
    /// Anchor in the body's frame (m).
    pub pos: Vector3<f64>,
    /// Unit axis in the body's frame (hinge, slide).
    pub axis: Vector3<f64>,
    /// Reference position: the value at which the body has its modelled frame.
    pub reference: f64,
    /// Range `[lower, upper]` (radians or metres), if limited.
    pub range: Option<[f64; 2]>,
    /// Index of its first position value.
    pub qpos_address: usize,
    /// Index of its first degree of freedom.
    pub dof_address: usize,
}

/// A named point with a frame on a body.
#[derive(Debug, Clone, PartialEq)]
pub struct Site {
    /// Name.
    pub name: Option<String>,
    /// The body.
    pub body: usize,
    /// Position in the body's frame (m).
    pub pos: Vector3<f64>,
    /// Orientation in the body's frame.
    pub quat: UnitQuaternion<f64>,
}

/// An immutable kinematic model; bodies in tree order (every parent before its children),
/// body 0 the world.
#[derive(Debug, Clone, PartialEq)]
pub struct HandModel {
    /// Bodies.
    pub bodies: Vec<Body>,
    /// Joints, in body order.
    pub joints: Vec<Joint>,
    /// Sites.
    pub sites: Vec<Site>,
    /// Number of position values.
    pub nq: usize,
    /// Number of degrees of freedom.
    pub nv: usize,
}

impl HandModel {
    /// The position vector at which every body has its modelled frame: each hinge and slide
    /// at its reference, each ball at the identity, each free joint at its body's frame.
    pub fn reference_qpos(&self) -> Vec<f64> {
        let mut q = vec![0.0; self.nq];
        for j in &self.joints {
            let a = j.qpos_address;
            match j.kind {
                JointKind::Hinge | JointKind::Slide => q[a] = j.reference,
                JointKind::Ball => q[a] = 1.0,
                JointKind::Free => {
                    let b = &self.bodies[j.body];
                    q[a..a + 3].copy_from_slice(b.pos.as_slice());
                    q[a + 3..a + 7].copy_from_slice(&[b.quat.w, b.quat.i, b.quat.j, b.quat.k]);
                }
            }
        }
        q
    }

    /// The joint of a name.
    pub fn joint(&self, name: &str) -> Option<usize> {
        self.joints
            .iter()
            .position(|j| j.name.as_deref() == Some(name))
    }

    /// The body of a name.
    pub fn body(&self, name: &str) -> Option<usize> {
        self.bodies
            .iter()
            .position(|b| b.name.as_deref() == Some(name))
    }
}
