//! The primitive wrenches of a grasp's contacts and the torque scaling of each tool.
//!
//! Contact `j` at `p_j` with inward normal `n_j` and friction μ applies the unit-normal-force
//! edges of its friction pyramid, `e_jk = n_j + μ (cos θ_k t1 + sin θ_k t2)`
//! ([`crate::metric::pyramid_edges`]; one edge `n_j` when μ = 0), as the wrenches
//!
//! ```text
//! w_jk = [ e_jk ; (p_j − o) × e_jk / L ]
//! ```
//!
//! about a torque origin `o`, torques divided by a length `L` ([`TorqueReference`]).

use crate::metric::{pyramid_edges, Problem};
use nalgebra::{Vector3, Vector6};

/// The torque origin `o` and the length `L` that divides torques.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TorqueReference {
    /// The point torques are taken about (m).
    pub origin: Vector3<f64>,
    /// The length dividing torques (m, > 0).
    pub length: f64,
}

/// How torques are made commensurate with forces, as each tool that ranks grasps does.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TorqueScaling {
    /// GraspIt!: torques about the object's centre of mass divided by the object's largest
    /// radius from it (the farthest mesh vertex).
    GraspIt,
    /// Dex-Net: torques about the centre of mass divided by the median moment arm (the median
    /// distance of the mesh's vertices from the centre of mass).
    DexNet,
    /// DexGraspNet and BODex's "Q1": contact points centred on their mean `c̄` and divided by
    /// their mean radius `mean_j ‖p_j − c̄‖` (torques about `c̄`).
    Q1,
}

/// The default torque scaling: GraspIt!'s, Ferrari–Canny's ε as most papers quote it.
pub const DEFAULT_TORQUE_SCALING: TorqueScaling = TorqueScaling::GraspIt;

impl TorqueScaling {
    /// Every scaling, in the order of the documentation.
    pub const ALL: [TorqueScaling; 3] = [
        TorqueScaling::GraspIt,
        TorqueScaling::DexNet,
        TorqueScaling::Q1,
    ];

    /// The scaling's name on the command line and in JSON (`graspit`, `dexnet`, `q1`).
    pub fn name(self) -> &'static str {
        match self {
            TorqueScaling::GraspIt => "graspit",
            TorqueScaling::DexNet => "dexnet",
            TorqueScaling::Q1 => "q1",
        }
    }

    /// The scaling of a name (see [`TorqueScaling::name`]).
    pub fn from_name(name: &str) -> Option<TorqueScaling> {
        TorqueScaling::ALL.into_iter().find(|s| s.name() == name)
    }

    /// The reference of the Q1 scaling for contacts at `points`: their mean and mean radius
    /// (`None` for no points or points that all coincide).
    pub fn q1_reference(points: &[Vector3<f64>]) -> Option<TorqueReference> {
        if points.is_empty() {
            return None;
        }
        let mean = points.iter().sum::<Vector3<f64>>() / points.len() as f64;
        let radius = points.iter().map(|p| (p - mean).norm()).sum::<f64>() / points.len() as f64;
        (radius > 0.0).then_some(TorqueReference {
            origin: mean,
            length: radius,
        })
    }
}

/// The primitive wrenches of each contact of `problem` (see the module's documentation), one
/// vector per contact: `sides` edges of each pyramid (the problem's pyramid sides, 8 for a cone
/// problem), one edge for a frictionless contact. Torsional friction is not used: these are
/// the point contacts of the classic metrics.
pub fn contact_wrenches(problem: &Problem, reference: &TorqueReference) -> Vec<Vec<Vector6<f64>>> {
    let sides = match problem.friction_model() {
        crate::metric::FrictionModel::Pyramid { sides } => sides,
        crate::metric::FrictionModel::Cone => 8,
    };
    problem
        .contacts()
        .iter()
        .map(|c| {
            let r = c.position - reference.origin;
            let edges = if c.friction == 0.0 {
                vec![c.normal]
            } else {
                pyramid_edges(&c.frame(), c.friction, sides)
            };
            edges
                .into_iter()
                .map(|e| {
                    let t = r.cross(&e) / reference.length;
                    Vector6::new(e.x, e.y, e.z, t.x, t.y, t.z)
                })
                .collect()
        })
        .collect()
}

/// The support function of a grasp wrench space along the unit direction `u`: for the L1
/// space `h(u) = max_jk u·w_jk`, for the L∞ space (the Minkowski sum of each contact's
/// `conv({0} ∪ {w_jk})`) `h(u) = Σ_j max(0, max_k u·w_jk)`. The largest ball about the origin
/// inside a space has radius `min_u h(u)`.
pub fn support_function(
    wrenches: &[Vec<Vector6<f64>>],
    norm: super::WrenchNorm,
    u: &Vector6<f64>,
) -> f64 {
    let per_contact = wrenches
        .iter()
        .map(|w| w.iter().map(|x| u.dot(x)).fold(f64::NEG_INFINITY, f64::max));
    match norm {
        super::WrenchNorm::L1 => per_contact.fold(f64::NEG_INFINITY, f64::max),
        super::WrenchNorm::LInf => per_contact.map(|h| h.max(0.0)).sum(),
    }
}
