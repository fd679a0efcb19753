//! The world a grasp is made in: a hand model and an object with its pose, read-only and shared
//! by every thread of a search.

use super::GraspError;
use crate::hand::{load_hand, HandModel};
use crate::object::{load_mesh, repair, MassProperties, ObjectShape, TriangleMesh};
use nalgebra::{Isometry3, Point3, Vector3};
use std::path::{Path, PathBuf};

/// The read-only part of a grasp: the hand, the object (its queries built once), the object's
/// pose and centre of mass. `Send + Sync`: a search's chains share one.
pub struct World {
    /// The hand.
    pub hand: HandModel,
    /// Its file.
    pub hand_path: PathBuf,
    /// The object, in its own frame.
    pub object: ObjectShape,
    /// Its file.
    pub object_path: PathBuf,
    /// The factor the mesh's coordinates were multiplied by.
    pub object_scale: f64,
    /// The object's centre of mass in its own frame (uniform density; the area centroid of an
    /// open mesh), the origin of task torques.
    pub center_of_mass: Point3<f64>,
    /// The object's volume (m³; `None` for an open mesh).
    pub volume: Option<f64>,
    /// The object's frame → scene.
    pub object_pose: Isometry3<f64>,
    /// Things the user should know about the files (the hand loader's warnings, an open mesh,
    /// a mesh in millimetres).
    pub warnings: Vec<String>,
}

impl World {
    /// The object as the fit's obstacle: its shape at its pose in the scene.
    pub fn obstacle(&self) -> crate::ik::Obstacle<'_> {
        crate::ik::Obstacle {
            shape: &self.object,
            pose: self.object_pose,
        }
    }

    /// A world from a loaded hand and a mesh (already scaled), repaired and validated here.
    pub fn new(
        hand: HandModel,
        hand_path: PathBuf,
        mesh: &TriangleMesh,
        object_path: PathBuf,
        object_scale: f64,
        object_pose: Isometry3<f64>,
    ) -> Result<World, GraspError> {
        let (mesh, report) = repair(mesh);
        // The hand loader's warnings (a skipped visual mesh, a joint no motor drives) concern
        // every command that uses the hand.
        let mut warnings = hand.warnings.clone();
        let (center_of_mass, volume) = if report.watertight() {
            let mass = MassProperties::with_density(&mesh, &report, 1.0)?;
            (mass.center_of_mass, Some(mass.volume))
        } else {
            warnings.push(format!(
                "{}: the mesh is not watertight: penetration is measured against its surface only, and torques are about its area centroid",
                object_path.display()
            ));
            (area_centroid(&mesh), None)
        };
        let object = ObjectShape::new(mesh, report.watertight())?;
        Ok(World {
            hand,
            hand_path,
            object,
            object_path,
            object_scale,
            center_of_mass,
            volume,
            object_pose,
            warnings,
        })
    }

    /// A world from a hand file and a mesh file (`object_scale` multiplies its coordinates).
    pub fn from_files(
        hand_path: &Path,
        object_path: &Path,
        object_scale: f64,
        object_pose: Isometry3<f64>,
    ) -> Result<World, GraspError> {
        let hand = load_hand(hand_path)?;
        World::from_hand(
            hand,
            hand_path.to_path_buf(),
            object_path,
            object_scale,
            object_pose,
        )
    }

    /// A world from a loaded hand and a mesh file.
    pub fn from_hand(
        hand: HandModel,
        hand_path: PathBuf,
        object_path: &Path,
        object_scale: f64,
        object_pose: Isometry3<f64>,
    ) -> Result<World, GraspError> {
        let loaded = load_mesh(object_path, object_scale)?;
        let mut world = World::new(
            hand,
            hand_path,
            &loaded.mesh,
            object_path.to_path_buf(),
            object_scale,
            object_pose,
        )?;
        let mut warnings = loaded.warnings;
        warnings.append(&mut world.warnings);
        world.warnings = warnings;
        Ok(world)
    }

    /// The object's centre of mass in the scene.
    pub fn center_of_mass_in_scene(&self) -> Vector3<f64> {
        (self.object_pose * self.center_of_mass).coords
    }
}

/// The area-weighted centroid of a mesh's triangles.
fn area_centroid(mesh: &TriangleMesh) -> Point3<f64> {
    let mut sum = Vector3::zeros();
    let mut area = 0.0;
    for t in 0..mesh.triangles.len() {
        let a = mesh.triangle_area(t);
        let [p, q, r] = mesh.corners(t);
        sum += (p.coords + q.coords + r.coords) * (a / 3.0);
        area += a;
    }
    Point3::from(if area > 0.0 { sum / area } else { sum })
}
