//! Mass properties of a closed mesh of uniform density.

use super::error::ObjectError;
use super::mesh::TriangleMesh;
use super::repair::RepairReport;
use nalgebra::{Matrix3, Point3, Vector3};

/// Volume, centre of mass and inertia of a solid of uniform density bounded by a watertight,
/// outward-oriented mesh.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MassProperties {
    /// Volume (m³).
    pub volume: f64,
    /// Centre of mass (m).
    pub center_of_mass: Point3<f64>,
    /// Mass (kg).
    pub mass: f64,
    /// Inertia tensor about the centre of mass, in the mesh frame (kg·m²).
    pub inertia: Matrix3<f64>,
}

impl MassProperties {
    /// The mass properties for a total `mass` (kg).
    ///
    /// Each triangle `(a, b, c)` with a reference point `o` (the vertex centroid, for accuracy)
    /// spans a signed tetrahedron of volume `V_t = (a − o)·((b − o) × (c − o)) / 6`; the solid's
    /// volume is `Σ V_t`, its centre of mass `o + Σ V_t (a + b + c − 3o)/4 / Σ V_t`, and its
    /// second moments `Σ V_t/20 (Σ_i x_i x_iᵀ + (Σ_i x_i)(Σ_i x_i)ᵀ)` over the tetrahedron's
    /// corners `x_i` (with the apex `o` at 0), shifted to the centre of mass by the parallel-axis
    /// theorem; inertia `I = tr(S) 1 − S`.
    pub fn with_mass(
        mesh: &TriangleMesh,
        report: &RepairReport,
        mass: f64,
    ) -> Result<Self, ObjectError> {
        let (volume, center_of_mass, second) = integrate(mesh, report)?;
        let s = second * (mass / volume);
        Ok(MassProperties {
            volume,
            center_of_mass,
            mass,
            inertia: Matrix3::identity() * s.trace() - s,
        })
    }

    /// The mass properties for a uniform `density` (kg/m³).
    pub fn with_density(
        mesh: &TriangleMesh,
        report: &RepairReport,
        density: f64,
    ) -> Result<Self, ObjectError> {
        let (volume, _, _) = integrate(mesh, report)?;
        Self::with_mass(mesh, report, volume * density)
    }
}

/// Volume, centre of mass and the second moment `∫ (x − c)(x − c)ᵀ dV` about it.
fn integrate(
    mesh: &TriangleMesh,
    report: &RepairReport,
) -> Result<(f64, Point3<f64>, Matrix3<f64>), ObjectError> {
    if !report.watertight() {
        return Err(ObjectError::NotWatertight("mass properties"));
    }
    let n = mesh.vertices.len().max(1) as f64;
    let o = Point3::from(
        mesh.vertices
            .iter()
            .fold(Vector3::zeros(), |s, v| s + v.coords)
            / n,
    );
    let mut volume = 0.0;
    let mut first = Vector3::zeros();
    let mut second = Matrix3::zeros();
    for t in 0..mesh.triangles.len() {
        let [a, b, c] = mesh.corners(t).map(|p| p - o);
        let v = a.dot(&b.cross(&c)) / 6.0;
        volume += v;
        let sum = a + b + c;
        first += sum * (v / 4.0);
        second +=
            (a * a.transpose() + b * b.transpose() + c * c.transpose() + sum * sum.transpose())
                * (v / 20.0);
    }
    if !(volume.is_finite() && volume > 0.0) {
        return Err(ObjectError::Unusable(
            "mass properties need a mesh that encloses a volume (this one encloses none)",
        ));
    }
    let centroid = first / volume;
    Ok((
        volume,
        o + centroid,
        second - centroid * centroid.transpose() * volume,
    ))
}
