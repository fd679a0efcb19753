//! Orientations: `quat`, `axisangle`, `euler` (with the compiler's `eulerseq` and angle
//! unit), `xyaxes` and `zaxis`, at most one per element, as MuJoCo requires.

use super::super::HandError;
use super::attributes::Resolved;
use super::Compiler;
use crate::numbers::Quantity;
use nalgebra::{Matrix3, Rotation3, Unit, UnitQuaternion, Vector3};

/// The orientation attributes, in the order used when only defaults give several.
const SPECIFIERS: [&str; 5] = ["quat", "axisangle", "euler", "xyaxes", "zaxis"];

impl Compiler {
    /// An angle in the compiler's unit, in radians.
    pub fn angle(&self, a: f64) -> f64 {
        if self.degrees {
            a.to_radians()
        } else {
            a
        }
    }

    /// The orientation an element gives: its own specifier, else its class's, else the
    /// identity. Two specifiers on one element are an error.
    pub fn orientation(&self, r: &Resolved) -> Result<UnitQuaternion<f64>, HandError> {
        let node = r.node;
        let own: Vec<&str> = SPECIFIERS
            .iter()
            .copied()
            .filter(|s| node.attribute(s).is_some())
            .collect();
        if own.len() > 1 {
            return Err(node.error(format!(
                "has {} orientations ({}): give one",
                own.len(),
                own.join(", ")
            )));
        }
        let chosen = own
            .first()
            .copied()
            .or_else(|| SPECIFIERS.iter().copied().find(|s| r.get(s).is_some()));
        let q = match chosen {
            None => UnitQuaternion::identity(),
            Some("quat") => {
                let [w, x, y, z] = r.vector::<4>("quat", Quantity::Factor)?.unwrap_or_default();
                let q = nalgebra::Quaternion::new(w, x, y, z);
                if q.norm() == 0.0 {
                    return Err(node.error("quat must not be zero"));
                }
                UnitQuaternion::from_quaternion(q)
            }
            Some("axisangle") => {
                let [x, y, z, a] = r
                    .vector::<4>("axisangle", Quantity::Factor)?
                    .unwrap_or_default();
                let axis = Unit::try_new(Vector3::new(x, y, z), 0.0)
                    .ok_or_else(|| node.error("axisangle needs a non-zero axis"))?;
                UnitQuaternion::from_axis_angle(&axis, self.angle(a))
            }
            Some("euler") => {
                let e = r.vector::<3>("euler", Quantity::Angle)?.unwrap_or_default();
                let mut q = UnitQuaternion::identity();
                for (c, a) in self.eulerseq.iter().zip(e) {
                    let axis = match c.to_ascii_lowercase() {
                        'x' => Vector3::x_axis(),
                        'y' => Vector3::y_axis(),
                        _ => Vector3::z_axis(),
                    };
                    let rot = UnitQuaternion::from_axis_angle(&axis, self.angle(a));
                    q = if c.is_ascii_lowercase() {
                        q * rot
                    } else {
                        rot * q
                    };
                }
                q
            }
            Some("xyaxes") => {
                let v = r
                    .vector::<6>("xyaxes", Quantity::Factor)?
                    .unwrap_or_default();
                let x = Vector3::new(v[0], v[1], v[2])
                    .try_normalize(0.0)
                    .ok_or_else(|| node.error("xyaxes needs a non-zero x axis"))?;
                let y = Vector3::new(v[3], v[4], v[5]);
                let y = (y - x * x.dot(&y))
                    .try_normalize(1e-12)
                    .ok_or_else(|| node.error("xyaxes needs a y axis not parallel to x"))?;
                let m = Matrix3::from_columns(&[x, y, x.cross(&y)]);
                UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(m))
            }
            Some(_) => {
                let v = r
                    .vector::<3>("zaxis", Quantity::Factor)?
                    .unwrap_or_default();
                let z = Vector3::from(v)
                    .try_normalize(0.0)
                    .ok_or_else(|| node.error("zaxis must not be zero"))?;
                z_to(&z)
            }
        };
        Ok(q)
    }
}

/// The rotation taking +z to the unit vector `z` (a half turn about x for −z).
pub fn z_to(z: &Vector3<f64>) -> UnitQuaternion<f64> {
    UnitQuaternion::rotation_between(&Vector3::z(), z).unwrap_or_else(|| {
        UnitQuaternion::from_axis_angle(&Vector3::x_axis(), std::f64::consts::PI)
    })
}
