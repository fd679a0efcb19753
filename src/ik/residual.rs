//! The fitting residual and its Jacobian, from the hand's analytic point and angular Jacobians.
//!
//! Variables `x`: with a free base, its translation `t` and a rotation vector `ω` (the base
//! rotation is `R = exp(ω) R₀`, `R₀` the starting rotation), then one value per hinge and slide
//! joint that is not locked. For target `k` on pad `k` (point `p` and outward normal `n` fixed to body `b`, in the
//! hand's frame after forward kinematics), with target point `T` and inward normal `N`:
//!
//! ```text
//! r_pos = w_p (t + R p − T)            ∂/∂t = w_p I,  ∂/∂ω = −w_p [R p]× J_l(ω),  ∂/∂q = w_p R J_p
//! r_nrm = w_n (R n − N)                ∂/∂ω = −w_n [R n]× J_l(ω),  ∂/∂q = w_n (R J_ω) × (R n)
//! r_pen = w_d max(0, d_g − s)          ∂/∂x = −w_d n_oᵀ ∂x*/∂x   (d_g > s)
//! r_self = w_d max(0, d_ab − s)        ∂/∂q = −w_d n_abᵀ (J_b(p_b) − J_a(p_a))   (d_ab > s)
//! ```
//!
//! `J_l(ω) = I + (1 − cos θ)/θ² [ω]× + (θ − sin θ)/θ³ [ω]×²` is SO(3)'s left Jacobian
//! (`θ = ‖ω‖`), `J_p` and `J_ω` the hand's point and angular Jacobians, `d_g` the depth of
//! collision geom `g` in the object at its deepest core point `x*` with the nearest face's
//! outward normal `n_o` (both in the scene), `s` a slack below which a depth costs nothing (half
//! the accepted penetration: a pad resting on its target touches the object, and a cost that
//! starts exactly at contact would make the residual non-smooth at the solution), and `d_ab`
//! the overlap of a pair of the hand's own collision geoms kept apart (the options'
//! `separated_pairs`), at their nearest points `p_a`, `p_b` with the unit normal `n_ab` from
//! `a` to `b` (both points held on their bodies; the base moves both alike). Weights: `w_p = 1000` (residuals in millimetres), `w_d = 4 w_p`,
//! `w_n = 10` (a unit of normal mismatch counts as 10 mm).

use super::clearance::ClearanceMemo;
use super::levenberg_marquardt::LeastSquares;
use super::{FitOptions, Obstacle};
use crate::hand::{HandModel, HandState, Inequality, JointKind};
use crate::object::Collider;
use nalgebra::{
    DMatrix, DVector, Isometry3, Matrix3, Point3, Translation3, UnitQuaternion, Vector3,
};
use std::cell::RefCell;

/// Position weight (1/m): residuals in millimetres.
pub const POSITION_WEIGHT: f64 = 1000.0;
/// Normal weight: a unit of normal mismatch counts as 10 mm.
pub const NORMAL_WEIGHT: f64 = 10.0;
/// Penetration weight (1/m): a millimetre of penetration counts as 4 mm of a pad's distance
/// from its target (so that a fit trades target accuracy for a pose clear of the object).
pub const PENETRATION_WEIGHT: f64 = 4.0 * POSITION_WEIGHT;

/// A pad's target in the scene.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Target {
    /// The pad (index into the model's pads).
    pub pad: usize,
    /// The point (m).
    pub point: Vector3<f64>,
    /// The object's inward unit normal there: the pad's outward normal should equal it.
    pub normal: Vector3<f64>,
}

fn skew(v: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -v.z, v.y, v.z, 0.0, -v.x, -v.y, v.x, 0.0)
}

/// SO(3)'s left Jacobian at `ω`.
fn left_jacobian(w: &Vector3<f64>) -> Matrix3<f64> {
    let theta = w.norm();
    let k = skew(w);
    let (a, b) = if theta < 1e-6 {
        (0.5, 1.0 / 6.0)
    } else {
        (
            (1.0 - theta.cos()) / (theta * theta),
            (theta - theta.sin()) / (theta * theta * theta),
        )
    };
    Matrix3::identity() + k * a + k * k * b
}

/// The fitting problem (see the module's documentation).
pub struct FitProblem<'a> {
    pub(super) model: &'a HandModel,
    pub(super) targets: &'a [Target],
    pub(super) obstacle: Option<Obstacle<'a>>,
    /// Colliders of the collision geoms, for the penetration rows.
    colliders: Vec<(usize, &'a Collider)>,
    /// Depth below which penetration costs nothing (m).
    penetration_slack: f64,
    /// Whether the base moves.
    pub(super) free_base: bool,
    pub(super) start_base: Isometry3<f64>,
    pub(super) start_qpos: Vec<f64>,
    /// The joints that are variables (hinges and slides), in order.
    pub(super) joints: Vec<usize>,
    /// Variable index of each degree of freedom, if it is one.
    dof_variable: Vec<Option<usize>>,
    /// Joint inequalities kept as hard constraints.
    inequalities: Vec<Inequality>,
    /// Pairs of collision geoms kept apart.
    separated: Vec<[usize; 2]>,
    /// The variables' box: joint ranges, unbounded elsewhere.
    lower: DVector<f64>,
    upper: DVector<f64>,
    state: RefCell<HandState>,
    /// The Jacobian's needs at the last point evaluated.
    linearisation: RefCell<Linearisation>,
    /// The colliders' last queries, to skip those that stay clear.
    clearances: RefCell<ClearanceMemo>,
    /// Each geom's pose (hand frame) at the last point evaluated, for the geoms of the
    /// penetration rows and of the separated pairs (the others keep the identity).
    geom_poses: RefCell<Vec<Isometry3<f64>>>,
    /// The centres of their colliders' bounding spheres (hand frame) at that point.
    sphere_centres: RefCell<Vec<Point3<f64>>>,
    /// The radii of the geoms' colliders' bounding spheres (0 without a collider).
    sphere_radii: Vec<f64>,
    /// The geoms whose poses are needed, once each.
    posed_geoms: Vec<usize>,
}

impl<'a> FitProblem<'a> {
    /// The problem of fitting `targets` from a start, with the options' free or fixed base,
    /// locked joints and penetration slack (half the accepted penetration).
    pub fn new(
        model: &'a HandModel,
        targets: &'a [Target],
        obstacle: Option<Obstacle<'a>>,
        start_base: Isometry3<f64>,
        start_qpos: Vec<f64>,
        options: &FitOptions,
    ) -> Self {
        let state = HandState::new(model);
        Self::with_state(
            model, targets, obstacle, start_base, start_qpos, options, state,
        )
    }

    /// [`FitProblem::new`] with a state of the model's to evaluate in (reused across fits).
    pub(super) fn with_state(
        model: &'a HandModel,
        targets: &'a [Target],
        obstacle: Option<Obstacle<'a>>,
        start_base: Isometry3<f64>,
        start_qpos: Vec<f64>,
        options: &FitOptions,
        state: HandState,
    ) -> Self {
        let free_base = !options.fixed_base;
        let locked = &options.locked;
        let penetration_slack = 0.5 * options.penetration_tolerance;
        let offset = if free_base { 6 } else { 0 };
        let joints: Vec<usize> = (0..model.joints.len())
            .filter(|&j| matches!(model.joints[j].kind, JointKind::Hinge | JointKind::Slide))
            .filter(|j| !locked.contains(j))
            .collect();
        let mut dof_variable = vec![None; model.nv];
        let n = offset + joints.len();
        let mut lower = DVector::from_element(n, f64::NEG_INFINITY);
        let mut upper = DVector::from_element(n, f64::INFINITY);
        for (i, &j) in joints.iter().enumerate() {
            dof_variable[model.joints[j].dof_address] = Some(offset + i);
            if let Some([lo, hi]) = model.joints[j].range {
                lower[offset + i] = lo;
                upper[offset + i] = hi;
            }
        }
        let colliders = if obstacle.is_some_and(|o| o.shape.is_watertight()) {
            (0..model.geoms.len())
                .filter(|&g| model.geoms[g].collision)
                .filter_map(|g| Some((g, model.colliders[g].as_ref()?)))
                .collect()
        } else {
            Vec::new()
        };
        let separated: Vec<[usize; 2]> = options
            .separated_pairs
            .iter()
            .copied()
            .filter(|&[a, b]| model.colliders[a].is_some() && model.colliders[b].is_some())
            .collect();
        let clearances = ClearanceMemo::new(colliders.len());
        let mut posed_geoms: Vec<usize> = colliders
            .iter()
            .map(|&(g, _)| g)
            .chain(separated.iter().flatten().copied())
            .collect();
        posed_geoms.sort_unstable();
        posed_geoms.dedup();
        let colliders_and_pairs = colliders.len() + separated.len();
        FitProblem {
            model,
            targets,
            obstacle,
            colliders,
            penetration_slack,
            free_base,
            start_base,
            start_qpos,
            joints,
            dof_variable,
            inequalities: options.inequalities.clone(),
            separated,
            lower,
            upper,
            state: RefCell::new(state),
            clearances: RefCell::new(clearances),
            geom_poses: RefCell::new(vec![Isometry3::identity(); model.geoms.len()]),
            sphere_centres: RefCell::new(vec![Point3::origin(); model.geoms.len()]),
            sphere_radii: model
                .colliders
                .iter()
                .map(|c| c.as_ref().map_or(0.0, |c| c.bounding_sphere().1))
                .collect(),
            posed_geoms,
            linearisation: RefCell::new(Linearisation {
                base: start_base,
                rows: Vec::with_capacity(colliders_and_pairs),
            }),
        }
    }

    /// The state the problem evaluates in, at the last point evaluated.
    pub(super) fn into_state(self) -> HandState {
        self.state.into_inner()
    }

    /// The number of variables.
    pub fn variable_count(&self) -> usize {
        self.joints.len() + if self.free_base { 6 } else { 0 }
    }

    /// The starting point's variables.
    pub fn start(&self) -> DVector<f64> {
        let mut x = DVector::zeros(self.variable_count());
        self.write_start(&mut x);
        x
    }

    /// Writes the starting point's variables into `x` (of [`FitProblem::variable_count`]).
    pub fn write_start(&self, x: &mut DVector<f64>) {
        // The base's rotation vector is relative to the start's rotation: zero.
        x.fill(0.0);
        let offset = if self.free_base {
            x.fixed_rows_mut::<3>(0)
                .copy_from(&self.start_base.translation.vector);
            6
        } else {
            0
        };
        for (i, &j) in self.joints.iter().enumerate() {
            x[offset + i] = self.start_qpos[self.model.joints[j].qpos_address];
        }
    }

    /// The base pose and joint positions of variables `x`.
    pub fn pose(&self, x: &DVector<f64>) -> (Isometry3<f64>, Vec<f64>) {
        let mut qpos = self.start_qpos.clone();
        let base = self.place(x, &mut qpos);
        (base, qpos)
    }

    /// The base pose of variables `x`, with their joint positions written into `qpos` (whose
    /// other entries keep the start's values).
    fn place(&self, x: &DVector<f64>, qpos: &mut [f64]) -> Isometry3<f64> {
        let (base, offset) = if self.free_base {
            let w = Vector3::new(x[3], x[4], x[5]);
            let rotation = UnitQuaternion::from_scaled_axis(w) * self.start_base.rotation;
            (
                Isometry3::from_parts(Translation3::new(x[0], x[1], x[2]), rotation),
                6,
            )
        } else {
            (self.start_base, 0)
        };
        for (i, &j) in self.joints.iter().enumerate() {
            qpos[self.model.joints[j].qpos_address] = x[offset + i];
        }
        base
    }

    /// The number of residuals: 6 per target, then room for one per collision geom and one
    /// per separated pair (those that are not zero come first, in that order).
    pub fn residual_count(&self) -> usize {
        6 * self.targets.len() + self.colliders.len() + self.separated.len()
    }

    /// Residuals at `x`, written into `r` (of [`FitProblem::residual_count`] rows), with what
    /// their Jacobian needs kept in the linearisation (the base pose, and the penetration and
    /// overlap rows that are not zero).
    fn write_residuals(&self, x: &DVector<f64>, r: &mut DVector<f64>) {
        let mut state = self.state.borrow_mut();
        let mut linearisation = self.linearisation.borrow_mut();
        state.qpos.copy_from_slice(&self.start_qpos);
        let base = self.place(x, &mut state.qpos);
        state.forward(self.model);
        linearisation.base = base;
        linearisation.rows.clear();
        r.fill(0.0);
        let rotation = base.rotation;
        for (k, t) in self.targets.iter().enumerate() {
            let pad = &self.model.pads[t.pad];
            let b = pad.body;
            let p = state.body_pos[b] + state.body_quat[b] * pad.position;
            let n = rotation * (state.body_quat[b] * pad.normal);
            let world = base * nalgebra::Point3::from(p);
            let row = 6 * k;
            r.fixed_rows_mut::<3>(row)
                .copy_from(&((world.coords - t.point) * POSITION_WEIGHT));
            r.fixed_rows_mut::<3>(row + 3)
                .copy_from(&((n - t.normal) * NORMAL_WEIGHT));
        }
        // The penetration and overlap rows that are not zero, packed after the targets' (the
        // rest stay zero: the cost and the normal equations do not depend on the rows' order,
        // and the solver's work on the Jacobian shrinks to the rows in use).
        let mut next_row = 6 * self.targets.len();
        let mut geom_poses = self.geom_poses.borrow_mut();
        let mut sphere_centres = self.sphere_centres.borrow_mut();
        for &g in &self.posed_geoms {
            geom_poses[g] = state.geom_pose(self.model, g);
            if let Some(collider) = &self.model.colliders[g] {
                sphere_centres[g] = geom_poses[g] * collider.bounding_sphere().0;
            }
        }
        if let Some(obstacle) = &self.obstacle {
            let to_object = obstacle.pose.inverse() * base;
            let mut clearances = self.clearances.borrow_mut();
            for (k, (g, collider)) in self.colliders.iter().enumerate() {
                let geom = &self.model.geoms[*g];
                let pose = to_object * geom_poses[*g];
                // Exact from the slack on: a shallower depth costs nothing.
                let floor = self.penetration_slack;
                let Some(deepest) = clearances.deepest(k, obstacle.shape, collider, &pose, floor)
                else {
                    continue;
                };
                let excess = deepest.depth - self.penetration_slack;
                if excess <= 0.0 {
                    continue;
                }
                r[next_row] = PENETRATION_WEIGHT * excess;
                next_row += 1;
                linearisation.rows.push(ActiveRow::Penetration {
                    body: geom.body,
                    point: (base.inverse() * (obstacle.pose * deepest.core_point)).coords,
                    normal: obstacle.pose.rotation * deepest.normal,
                });
            }
        }
        for &[a, b] in &self.separated {
            let (Some(ca), Some(cb)) = (&self.model.colliders[a], &self.model.colliders[b]) else {
                continue;
            };
            // Apart by their bounding spheres (the test `contact_with` starts with, on the
            // same numbers): no query.
            let gap = (sphere_centres[a] - sphere_centres[b]).norm()
                - (self.sphere_radii[a] + self.sphere_radii[b]);
            if gap > 0.0 || gap.is_nan() {
                continue;
            }
            let Some(c) = ca.contact_with(&geom_poses[a], cb, &geom_poses[b], 0.0) else {
                continue;
            };
            let excess = -c.distance - self.penetration_slack;
            if excess <= 0.0 {
                continue;
            }
            r[next_row] = PENETRATION_WEIGHT * excess;
            next_row += 1;
            linearisation.rows.push(ActiveRow::Overlap {
                bodies: [self.model.geoms[a].body, self.model.geoms[b].body],
                points: [c.point.coords, c.other_point.coords],
                normal: c.normal,
            });
        }
    }

    /// The rows the last [`FitProblem::write_residuals`] may have made non-zero: the targets',
    /// then the penetration and overlap rows of `linearisation`.
    fn rows_written(&self, linearisation: &Linearisation) -> usize {
        6 * self.targets.len() + linearisation.rows.len()
    }

    /// The Jacobian at `x`, the point of the last [`FitProblem::write_residuals`], written
    /// into `j` (of [`FitProblem::residual_count`] rows).
    fn write_jacobian(&self, x: &DVector<f64>, j: &mut DMatrix<f64>) {
        let state = self.state.borrow();
        let linearisation = self.linearisation.borrow();
        // Only the rows in use are read (`LeastSquares::jacobian`).
        let (rows, in_use) = (j.nrows(), self.rows_written(&linearisation));
        for column in j.as_mut_slice().chunks_exact_mut(rows) {
            column[..in_use].fill(0.0);
        }
        let rotation = linearisation.base.rotation;
        let lj = if self.free_base {
            left_jacobian(&Vector3::new(x[3], x[4], x[5]))
        } else {
            Matrix3::identity()
        };
        let dof_variable = &self.dof_variable;
        // Adds `weight · ∂X/∂x` of the scene point X (fixed to `body`, hand-frame point `p`)
        // projected by `project` (a 3×3 map applied to the point's derivative) into `rows`.
        let add_point = |j: &mut DMatrix<f64>,
                         row: usize,
                         count: usize,
                         body: usize,
                         p: &Vector3<f64>,
                         project: &dyn Fn(Vector3<f64>) -> Vector3<f64>| {
            let lever = rotation * p;
            if self.free_base {
                for c in 0..3 {
                    let e = project(Vector3::ith(c, 1.0));
                    let w = project(-skew(&lever) * lj.column(c));
                    for k in 0..count {
                        j[(row + k, c)] = e[k];
                        j[(row + k, 3 + c)] = w[k];
                    }
                }
            }
            state.for_each_jacobian_column(self.model, body, p, |dof, v| {
                if let Some(var) = dof_variable[dof] {
                    let d = project(rotation * v);
                    for k in 0..count {
                        j[(row + k, var)] = d[k];
                    }
                }
            });
        };
        for (k, t) in self.targets.iter().enumerate() {
            let pad = &self.model.pads[t.pad];
            let b = pad.body;
            let p = state.body_pos[b] + state.body_quat[b] * pad.position;
            let n = rotation * (state.body_quat[b] * pad.normal);
            let row = 6 * k;
            add_point(j, row, 3, b, &p, &|v| v * POSITION_WEIGHT);
            if self.free_base {
                let d = -skew(&n) * lj * NORMAL_WEIGHT;
                for c in 0..3 {
                    for i in 0..3 {
                        j[(row + 3 + i, 3 + c)] = d[(i, c)];
                    }
                }
            }
            state.for_each_angular_column(self.model, b, |dof, v| {
                if let Some(var) = dof_variable[dof] {
                    let d = (rotation * v).cross(&n) * NORMAL_WEIGHT;
                    for i in 0..3 {
                        j[(row + 3 + i, var)] = d[i];
                    }
                }
            });
        }
        for (k, active) in linearisation.rows.iter().enumerate() {
            let row = 6 * self.targets.len() + k;
            match *active {
                ActiveRow::Penetration {
                    body,
                    point,
                    normal,
                } => add_point(j, row, 1, body, &point, &|v| {
                    Vector3::new(-PENETRATION_WEIGHT * normal.dot(&v), 0.0, 0.0)
                }),
                ActiveRow::Overlap {
                    bodies,
                    points,
                    normal,
                } => {
                    let n = normal * PENETRATION_WEIGHT;
                    for (body, point, sign) in
                        [(bodies[1], points[1], -1.0), (bodies[0], points[0], 1.0)]
                    {
                        state.for_each_jacobian_column(self.model, body, &point, |dof, v| {
                            if let Some(var) = dof_variable[dof] {
                                j[(row, var)] += sign * n.dot(&v);
                            }
                        });
                    }
                }
            }
        }
    }
}

/// A penetration or overlap row that is not zero, with what its Jacobian row needs.
#[derive(Debug, Clone, Copy)]
enum ActiveRow {
    /// A collision geom's penetration of the object: the geom's body, its deepest core point
    /// (hand frame) and the nearest face's outward normal (scene).
    Penetration {
        body: usize,
        point: Vector3<f64>,
        normal: Vector3<f64>,
    },
    /// The overlap of a separated pair `a`, `b`: their bodies, nearest points (hand frame) and
    /// the unit normal from `a` to `b`.
    Overlap {
        bodies: [usize; 2],
        points: [Vector3<f64>; 2],
        normal: Vector3<f64>,
    },
}

/// What the Jacobian at the last point evaluated needs from its residuals.
struct Linearisation {
    /// The base pose (the hand file's world frame → scene).
    base: Isometry3<f64>,
    /// The penetration and overlap rows that are not zero, in their rows' order.
    rows: Vec<ActiveRow>,
}

impl LeastSquares for FitProblem<'_> {
    fn size(&self) -> (usize, usize) {
        (self.residual_count(), self.variable_count())
    }

    fn residuals(&self, x: &DVector<f64>, r: &mut DVector<f64>) {
        self.write_residuals(x, r);
    }

    fn jacobian(&self, x: &DVector<f64>, j: &mut DMatrix<f64>) {
        self.write_jacobian(x, j);
    }

    fn rows_in_use(&self) -> usize {
        self.rows_written(&self.linearisation.borrow())
    }

    fn bounds(&self, lower: &mut DVector<f64>, upper: &mut DVector<f64>) {
        lower.copy_from(&self.lower);
        upper.copy_from(&self.upper);
    }

    /// Joint ranges as hard bounds, then each inequality `q_a ≤ q_b` of the options: a
    /// violating pair moves to its mean (clamped into both ranges).
    fn project(&self, x: &mut DVector<f64>) {
        for i in 0..x.len() {
            x[i] = x[i].clamp(self.lower[i], self.upper[i]);
        }
        let variable = |j: usize| self.dof_variable[self.model.joints[j].dof_address];
        for &Inequality {
            lesser: a,
            greater: b,
        } in &self.inequalities
        {
            let (Some(ia), Some(ib)) = (variable(a), variable(b)) else {
                continue;
            };
            if x[ia] > x[ib] {
                let mean = 0.5 * (x[ia] + x[ib]);
                x[ia] = mean.clamp(self.lower[ia], self.upper[ia]);
                x[ib] = mean.clamp(self.lower[ib], self.upper[ib]).max(x[ia]);
            }
        }
    }
}
