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
    /// MuJoCo's collision bits: two geoms collide when `contype₁ & conaffinity₂` or
    /// `contype₂ & conaffinity₁` is non-zero.
    pub contype: u32,
    /// See `contype`.
    pub conaffinity: u32,
}

/// What an actuator drives.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ActuatorTarget {
    /// A hinge or slide joint.
    Joint(usize),
    /// A fixed tendon (a linear coupling of joints).
    FixedTendon(usize),
    /// A spatial tendon (routed through sites and wrapping geoms), whose moment arms depend on
    /// the pose.
    SpatialTendon(usize),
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
    /// A `<muscle>`'s peak active force F0 (its `force` attribute, N) when given: MuJoCo's
    /// muscle force lies in `[−F0, 0]` (it only pulls).
    pub muscle_force: Option<f64>,
    /// Whether it is a position servo: a `<position>`, or a `<general>` with an affine bias
    /// whose length term is negative (`biasprm[1] < 0`, force `kp (ctrl − gear·length)`).
    pub position_servo: bool,
}

impl Actuator {
    /// The force interval the metric uses: the force range, else `[−F0, 0]` for a muscle with
    /// a peak force, else none.
    pub fn force_limits(&self) -> Option<[f64; 2]> {
        self.force_range
            .or_else(|| self.muscle_force.map(|f0| [-f0, 0.0]))
    }
}

/// A fixed tendon: length `L = Σ coef_i q_i`, so its moment arm on joint i is `coef_i`.
#[derive(Debug, Clone, PartialEq)]
pub struct FixedTendon {
    /// Name.
    pub name: Option<String>,
    /// `(joint, coefficient)` pairs.
    pub coefficients: Vec<(usize, f64)>,
}

/// One element of a spatial tendon's path.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PathElement {
    /// A site the tendon passes through.
    Site(usize),
    /// A sphere or cylinder geom the tendon wraps around (between two sites), on the side of
    /// the optional side site.
    Wrap {
        /// The geom.
        geom: usize,
        /// The side site.
        side: Option<usize>,
    },
    /// A pulley: the path's following branch counts `1 / divisor` of its length.
    Pulley {
        /// The divisor.
        divisor: f64,
    },
}

/// A spatial tendon: a path through sites, wrapping around geoms.
#[derive(Debug, Clone, PartialEq)]
pub struct SpatialTendon {
    /// Name.
    pub name: Option<String>,
    /// The path, in order.
    pub path: Vec<PathElement>,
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
    /// Spatial tendons.
    pub spatial_tendons: Vec<SpatialTendon>,
    /// Actuators.
    pub actuators: Vec<Actuator>,
    /// Contact pads (see [`crate::hand::find_pads`]).
    pub pads: Vec<crate::hand::Pad>,
    /// Number of position values.
    pub nq: usize,
    /// Number of degrees of freedom.
    pub nv: usize,
    /// Notes the file carries for its readers (MJCF `<custom><text name data>`), by name:
    /// provenance of the numbers, caveats.
    pub notes: Vec<(String, String)>,
    /// The passive constraints the hand file (or its sidecar) declares (see
    /// [`crate::hand::passive`]).
    pub passive: crate::hand::PassiveConstraints,
    /// Body pairs whose geoms never collide with each other (MJCF `<contact><exclude>`).
    pub contact_exclusions: Vec<[usize; 2]>,
    /// Each geom's collider ([`GeomShape::collider`]), built once at load; `None` for visual
    /// geoms and planes.
    pub colliders: Vec<Option<crate::object::Collider>>,
    /// What the loader found questionable but not wrong (a URDF joint without an effort limit,
    /// which no motor drives), each naming the file and line.
    pub warnings: Vec<String>,
    /// An MJCF file's `<compiler>` folders for asset files (`meshdir`, `texturedir`,
    /// `assetdir`), each resolved against the hand file's folder, in file order: a scene that
    /// includes the file from another folder restates them.
    pub asset_dirs: Vec<(String, std::path::PathBuf)>,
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
            spatial_tendons: Vec::new(),
            actuators: Vec::new(),
            pads: Vec::new(),
            nq: 0,
            nv: 0,
            notes: Vec::new(),
            passive: Default::default(),
            contact_exclusions: Vec::new(),
            colliders: Vec::new(),
            warnings: Vec::new(),
            asset_dirs: Vec::new(),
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

    /// The body of a name.
    pub fn body(&self, name: &str) -> Option<usize> {
        self.bodies
            .iter()
            .position(|b| b.name.as_deref() == Some(name))
    }
}
