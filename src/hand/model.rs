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

/// A geom's shape, in its own frame (MuJoCo's conventions: capsules and cylinders along z).
#[derive(Debug, Clone, PartialEq)]
pub enum GeomShape {
    /// A sphere.
    Sphere {
        /// Radius (m).
        radius: f64,
    },
    /// A capsule: a segment along z of half-length `half_length`, swept by a sphere.
    Capsule {
        /// Radius (m).
        radius: f64,
        /// Half the segment's length (m).
        half_length: f64,
    },
    /// A cylinder along z.
    Cylinder {
        /// Radius (m).
        radius: f64,
        /// Half its height (m).
        half_length: f64,
    },
    /// An ellipsoid with semi-axes along x, y, z.
    Ellipsoid {
        /// Semi-axes (m).
        radii: Vector3<f64>,
    },
    /// A box.
    Box {
        /// Half extents along x, y, z (m).
        half_extents: Vector3<f64>,
    },
    /// A plane z = 0 (half extents along x and y, 0 for infinite).
    Plane {
        /// Half extents (m).
        half_extents: [f64; 2],
    },
    /// A triangle mesh, vertices in the geom's frame (scale applied).
    Mesh(std::sync::Arc<crate::object::TriangleMesh>),
}

/// A geom: a shape fixed to a body.
#[derive(Debug, Clone, PartialEq)]
pub struct Geom {
    /// Name.
    pub name: Option<String>,
    /// The body.
    pub body: usize,
    /// Shape.
    pub shape: GeomShape,
    /// Position in the body's frame (m).
    pub pos: Vector3<f64>,
    /// Orientation in the body's frame.
    pub quat: UnitQuaternion<f64>,
    /// Whether it takes part in collisions (`contype` or `conaffinity` non-zero); geoms that do
    /// not are visual only.
    pub collision: bool,
}

/// What an actuator drives.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ActuatorTarget {
    /// A hinge or slide joint.
    Joint(usize),
    /// A fixed tendon (a linear coupling of joints).
    FixedTendon(usize),
    /// A spatial tendon (routed through sites): its moment arms depend on the pose and are
    /// not modelled here.
    SpatialTendon,
}

/// An actuator: a transmission with a gear and a force range.
#[derive(Debug, Clone, PartialEq)]
pub struct Actuator {
    /// Name.
    pub name: Option<String>,
    /// What it drives.
    pub target: ActuatorTarget,
    /// Gear ratio (MJCF `gear`, first entry).
    pub gear: f64,
    /// Force range `[lower, upper]` (N or N·m at the transmission), if limited.
    pub force_range: Option<[f64; 2]>,
}

/// A fixed tendon: length `L = Σ coef_i q_i`, so its moment arm on joint i is `coef_i`.
#[derive(Debug, Clone, PartialEq)]
pub struct FixedTendon {
    /// Name.
    pub name: Option<String>,
    /// `(joint, coefficient)` pairs.
    pub coefficients: Vec<(usize, f64)>,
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
    /// Geoms, grouped by body in tree order (a body's in document order).
    pub geoms: Vec<Geom>,
    /// Fixed tendons.
    pub tendons: Vec<FixedTendon>,
    /// Actuators.
    pub actuators: Vec<Actuator>,
    /// Contact pads (see [`crate::hand::find_pads`]).
    pub pads: Vec<crate::hand::Pad>,
    /// Number of position values.
    pub nq: usize,
    /// Number of degrees of freedom.
    pub nv: usize,
}

impl HandModel {
    /// A model with only the world body (body 0), for loaders to fill.
    pub fn world_only() -> Self {
        HandModel {
            bodies: vec![Body {
                name: Some("world".into()),
                parent: None,
                pos: Vector3::zeros(),
                quat: UnitQuaternion::identity(),
                joints: Vec::new(),
            }],
            joints: Vec::new(),
            sites: Vec::new(),
            geoms: Vec::new(),
            tendons: Vec::new(),
            actuators: Vec::new(),
            pads: Vec::new(),
            nq: 0,
            nv: 0,
        }
    }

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

    /// Actuator `a`'s joint-space moment vector (length nv): the gear on its joint's degree of
    /// freedom, or the gear times the fixed tendon's coefficient on each joint it couples
    /// (MuJoCo's `actuator_moment`); `None` for a spatial tendon.
    pub fn actuator_moment(&self, a: usize) -> Option<Vec<f64>> {
        let actuator = &self.actuators[a];
        let mut moment = vec![0.0; self.nv];
        match actuator.target {
            ActuatorTarget::Joint(j) => moment[self.joints[j].dof_address] = actuator.gear,
            ActuatorTarget::FixedTendon(t) => {
                for &(j, coef) in &self.tendons[t].coefficients {
                    moment[self.joints[j].dof_address] += actuator.gear * coef;
                }
            }
            ActuatorTarget::SpatialTendon => return None,
        }
        Some(moment)
    }

    /// The body of a name.
    pub fn body(&self, name: &str) -> Option<usize> {
        self.bodies
            .iter()
            .position(|b| b.name.as_deref() == Some(name))
    }
}
