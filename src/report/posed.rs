//! A posed grasp as pictures and exported scenes see it: the object and the hand's collision
//! geoms as triangle meshes at their scene poses, the contacts, and optionally the contact
//! forces of the limiting task wrench.

use crate::grasp::{Scene, SceneContact};
use crate::metric::Quality;
use crate::object::TriangleMesh;
use nalgebra::{Isometry3, Point3, Vector3, Vector6};

/// What a part of the scene is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PartKind {
    /// The object.
    Object,
    /// A collision geom of the hand.
    Hand,
}

/// A rigid part: a triangle mesh in its own frame and its pose in the scene.
#[derive(Debug, Clone, PartialEq)]
pub struct Part {
    /// Its name: the object's file stem, or the geom's name (`BODY geom K` for an unnamed
    /// geom).
    pub name: String,
    /// What it is.
    pub kind: PartKind,
    /// The surface, in the part's frame.
    pub mesh: TriangleMesh,
    /// Part frame → scene.
    pub pose: Isometry3<f64>,
    /// Whether the surface is closed and outward (its back faces are hidden by its front).
    pub closed: bool,
}

/// A contact to mark.
#[derive(Debug, Clone, PartialEq)]
pub struct ContactMark {
    /// The point (scene frame, m).
    pub point: Point3<f64>,
    /// The unit normal into the object (scene frame).
    pub normal: Vector3<f64>,
    /// The hand body, and its pad when it has one (`rh_ffdistal/ff_distal_pad`).
    pub name: String,
}

/// The contact forces the metric found along one task wrench, with the friction they obey.
#[derive(Debug, Clone, PartialEq)]
pub struct ContactForces {
    /// Which task wrench (index in the task).
    pub task: usize,
    /// That wrench (object's frame rotated into the scene; force, torque).
    pub wrench: Vector6<f64>,
    /// The force each contact applies to the object (scene frame, N), in contact order.
    pub forces: Vec<Vector3<f64>>,
    /// The friction coefficient μ: each force lies in the cone of half-angle `atan μ` about
    /// its contact's normal.
    pub friction: f64,
}

impl ContactForces {
    /// The optimal contact forces of the limiting task wrench of `quality` (the one that
    /// attains Q), for contacts of friction `friction`; `None` when no wrench limits Q or its
    /// optimum has no forces.
    pub fn limiting(quality: &Quality, friction: f64) -> Option<ContactForces> {
        let task = quality.limiting_task?;
        let direction = quality.directions.get(task)?;
        let forces = &direction.solution.contact_forces;
        (!forces.is_empty()).then(|| ContactForces {
            task,
            wrench: direction.task,
            forces: forces.clone(),
            friction,
        })
    }

    /// The largest force's magnitude (N).
    pub fn largest(&self) -> f64 {
        self.forces.iter().map(|f| f.norm()).fold(0.0, f64::max)
    }
}

/// A posed grasp: its parts, the object's pose (views are named in its frame), its contacts
/// and, optionally, its contact forces.
#[derive(Debug, Clone, PartialEq)]
pub struct PosedGrasp {
    /// The object first, then the hand's collision geoms in the hand file's order.
    pub parts: Vec<Part>,
    /// The object's frame → scene.
    pub object_pose: Isometry3<f64>,
    /// The contacts, in the order of the grasp's scores.
    pub contacts: Vec<ContactMark>,
    /// The contact forces to draw.
    pub forces: Option<ContactForces>,
}

impl PosedGrasp {
    /// The parts of `scene` (the object's repaired mesh; every hand geom that takes part in
    /// collisions, as its collider's surface, [`crate::object::Collider::surface`]) and
    /// `contacts`.
    pub fn new(scene: &Scene, contacts: &[SceneContact]) -> PosedGrasp {
        let world = &scene.world;
        let hand = &world.hand;
        let object_name = world
            .object_path
            .file_stem()
            .map_or_else(|| "object".to_string(), |s| s.to_string_lossy().to_string());
        let mut parts = vec![Part {
            name: object_name,
            kind: PartKind::Object,
            mesh: world.object.mesh().clone(),
            pose: world.object_pose,
            closed: world.object.is_watertight(),
        }];
        let body_name = |b: usize| {
            hand.bodies[b]
                .name
                .clone()
                .unwrap_or_else(|| format!("body {b}"))
        };
        for (g, geom) in hand.geoms.iter().enumerate() {
            let Some(mesh) = hand.colliders[g]
                .as_ref()
                .filter(|_| geom.collision)
                .and_then(|c| c.surface())
            else {
                continue;
            };
            parts.push(Part {
                name: geom
                    .name
                    .clone()
                    .unwrap_or_else(|| format!("{} geom {g}", body_name(geom.body))),
                kind: PartKind::Hand,
                mesh,
                pose: scene.base_pose * scene.state.geom_pose(hand, g),
                closed: true,
            });
        }
        let contacts = contacts
            .iter()
            .map(|c| ContactMark {
                point: Point3::from(c.point),
                normal: c.normal,
                name: match &c.pad {
                    Some(pad) => format!("{}/{pad}", body_name(c.body)),
                    None => body_name(c.body),
                },
            })
            .collect();
        PosedGrasp {
            parts,
            object_pose: world.object_pose,
            contacts,
            forces: None,
        }
    }

    /// The same grasp with contact forces to draw (one per contact).
    pub fn with_forces(self, forces: ContactForces) -> PosedGrasp {
        PosedGrasp {
            forces: Some(forces),
            ..self
        }
    }

    /// The object's part.
    pub fn object(&self) -> &Part {
        &self.parts[0]
    }

    /// The diagonal of the object's bounding box (m): the length scale of marks and arrows.
    pub fn object_size(&self) -> f64 {
        self.object().mesh.diagonal()
    }
}
