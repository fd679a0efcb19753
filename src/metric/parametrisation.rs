//! How each contact's force is written in a solver's variables: `f_j = B_j z_j`, with a
//! constraint on `z_j` that describes the friction set.

use super::contact::{Contact, ContactFrame};
use super::friction::{pyramid_edges, pyramid_facet_normals, FrictionModel};
use nalgebra::Vector3;

/// Which description of the friction pyramid a solver uses. Both describe the same set.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum PyramidForm {
    /// `f = Σ λ_k e_k`, `λ ≥ 0`: one variable per edge and no friction rows.
    Edges,
    /// `f` free with one inequality `g_k·f ≥ 0` per facet.
    #[default]
    Facets,
}

/// The constraint on a contact's variables `z`.
#[derive(Debug, Clone, PartialEq)]
pub enum ForceSet {
    /// `z ≥ 0` (pyramid edge form, or a frictionless contact with `z = f_n`).
    Nonnegative,
    /// `g_k·z ≥ 0` for each facet normal `g_k` (with `z = f`).
    Facets(Vec<Vector3<f64>>),
    /// `‖(t1·z, t2·z)‖ ≤ μ n·z` (with `z = f`).
    Cone {
        /// μ > 0.
        friction: f64,
        /// The contact frame.
        frame: ContactFrame,
    },
}

/// A contact's force parametrisation `f = B z`.
#[derive(Debug, Clone, PartialEq)]
pub struct ForceParametrisation {
    /// The columns of `B` (3 × dim z).
    pub basis: Vec<Vector3<f64>>,
    /// The constraint on `z`.
    pub set: ForceSet,
    /// The contact frame.
    pub frame: ContactFrame,
}

impl ForceParametrisation {
    /// The parametrisation of `contact` under `model` (pyramids in `form`). A frictionless contact
    /// (μ = 0) is always the single variable `z = f_n ≥ 0` with `B = n`.
    pub fn new(contact: &Contact, model: FrictionModel, form: PyramidForm) -> Self {
        let frame = contact.frame();
        let identity = vec![Vector3::x(), Vector3::y(), Vector3::z()];
        let (basis, set) = if contact.friction == 0.0 {
            (vec![frame.normal], ForceSet::Nonnegative)
        } else {
            match (model, form) {
                (FrictionModel::Pyramid { sides }, PyramidForm::Edges) => (
                    pyramid_edges(&frame, contact.friction, sides),
                    ForceSet::Nonnegative,
                ),
                (FrictionModel::Pyramid { sides }, PyramidForm::Facets) => {
                    let edges = pyramid_edges(&frame, contact.friction, sides);
                    (identity, ForceSet::Facets(pyramid_facet_normals(&edges)))
                }
                (FrictionModel::Cone, _) => (
                    identity,
                    ForceSet::Cone {
                        friction: contact.friction,
                        frame,
                    },
                ),
            }
        };
        ForceParametrisation { basis, set, frame }
    }

    /// Number of variables `z`.
    pub fn dim(&self) -> usize {
        self.basis.len()
    }

    /// The row `nᵀ B`: the normal force `f_n = (nᵀ B) z`.
    pub fn normal_row(&self) -> Vec<f64> {
        self.basis
            .iter()
            .map(|b| self.frame.normal.dot(b))
            .collect()
    }

    /// The force `f = B z`.
    pub fn force(&self, z: &[f64]) -> Vector3<f64> {
        self.basis
            .iter()
            .zip(z)
            .fold(Vector3::zeros(), |f, (b, &zi)| f + b * zi)
    }
}
