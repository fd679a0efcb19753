//! Point and soft-finger contacts and their local frames.

use nalgebra::Vector3;

/// One contact between a finger (or palm) and the object.
///
/// The force `f` is the force the finger applies to the object, in the world frame. It must lie in
/// the contact's friction set: with normal force `f_n = n·f` and tangential part
/// `f_t = f − f_n n`, the Coulomb cone is `‖f_t‖ ≤ μ f_n` (or its inscribed pyramid, see
/// [`crate::metric::FrictionModel`]). A soft-finger contact (γ > 0) can also apply a torsional
/// moment `τ_n` about the normal with `|τ_n| ≤ γ f_n`. An optional cap bounds `f_n ≤ N`.
#[derive(Debug, Clone, PartialEq)]
pub struct Contact {
    /// Contact point `p` in the world frame (m).
    pub position: Vector3<f64>,
    /// Unit normal `n` pointing into the object: the direction the finger pushes.
    pub normal: Vector3<f64>,
    /// Coulomb friction coefficient μ ≥ 0 (0 = frictionless).
    pub friction: f64,
    /// Optional first tangent direction of the friction pyramid; projected onto the plane normal to
    /// `n`. Without it, [`default_tangent`] is used.
    pub tangent: Option<Vector3<f64>>,
    /// Torsional friction γ ≥ 0 in metres; γ > 0 makes this a soft-finger contact.
    pub torsional_friction: f64,
    /// Optional cap `N` on the normal force: `f_n ≤ N` (N).
    pub max_normal_force: Option<f64>,
}

impl Contact {
    /// A frictional point contact with no torsional friction and no normal-force cap.
    pub fn point(position: Vector3<f64>, normal: Vector3<f64>, friction: f64) -> Self {
        Contact {
            position,
            normal,
            friction,
            tangent: None,
            torsional_friction: 0.0,
            max_normal_force: None,
        }
    }

    /// Returns the same contact with the normal-force cap `f_n ≤ cap`.
    pub fn with_max_normal_force(mut self, cap: f64) -> Self {
        self.max_normal_force = Some(cap);
        self
    }

    /// Whether this contact can apply a torsional moment about its normal (γ > 0).
    pub fn is_soft(&self) -> bool {
        self.torsional_friction > 0.0
    }

    /// The contact's orthonormal frame `(n, t1, t2)` with `t2 = n × t1`.
    ///
    /// `t1` is the given tangent projected onto the plane normal to `n` and normalised, or
    /// [`default_tangent`] without one. The caller guarantees (see
    /// [`crate::metric::Problem::new`]) that a given tangent is not parallel to `n`.
    pub fn frame(&self) -> ContactFrame {
        let n = self.normal;
        let t1 = match self.tangent {
            Some(t) => (t - n * n.dot(&t)).normalize(),
            None => default_tangent(&n),
        };
        ContactFrame {
            normal: n,
            t1,
            t2: n.cross(&t1),
        }
    }
}

/// An orthonormal right-handed frame at a contact: normal `n` (into the object) and tangents.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactFrame {
    /// Unit normal into the object.
    pub normal: Vector3<f64>,
    /// First tangent.
    pub t1: Vector3<f64>,
    /// Second tangent, `n × t1`.
    pub t2: Vector3<f64>,
}

/// The default first tangent of a contact with unit normal `n`: `t1 = normalize(n × a)`, where `a`
/// is the world axis (x, y, z in that order) with the smallest `|n·a|`, the first one on ties.
pub fn default_tangent(n: &Vector3<f64>) -> Vector3<f64> {
    let mut axis = 0;
    for k in 1..3 {
        if n[k].abs() < n[axis].abs() {
            axis = k;
        }
    }
    n.cross(&Vector3::ith(axis, 1.0)).normalize()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_tangent_of_x_normal_uses_y_axis_first_on_ties() {
        // n = −x: |n·y| = |n·z| = 0, so a = y and t1 = (−x) × y = −z.
        let t = default_tangent(&Vector3::new(-1.0, 0.0, 0.0));
        assert!((t - Vector3::new(0.0, 0.0, -1.0)).norm() < 1e-15);
    }

    #[test]
    fn frame_is_orthonormal_and_right_handed() {
        let c = Contact {
            tangent: Some(Vector3::new(1.0, 2.0, 0.5)),
            ..Contact::point(Vector3::zeros(), Vector3::new(0.0, 0.6, 0.8), 0.5)
        };
        let f = c.frame();
        assert!(f.normal.dot(&f.t1).abs() < 1e-15);
        assert!((f.t1.norm() - 1.0).abs() < 1e-15);
        assert!((f.normal.cross(&f.t1) - f.t2).norm() < 1e-15);
        // t1 is the given tangent's projection, so it lies in span(n, tangent).
        let t = c.tangent.unwrap();
        assert!(t.cross(&f.normal).dot(&f.t1).abs() < 1e-12);
    }
}
