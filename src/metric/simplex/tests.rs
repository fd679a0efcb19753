//! Activation columns with infinite bounds: a free reaction column (a locked joint,
//! `−∞ < a < ∞`) and one-sided ones (a joint stop, `0 ≤ a < ∞` or `−∞ < a ≤ 0`).
//!
//! [`Problem`] holds finite bounds, so the infinite ones are written into the solver's LP here.
//! The reference is the same problem with those bounds at `±B`: where the LP with infinite bounds
//! has an optimum whose activations stay inside `±B`, both have the same α (the finite LP is the
//! smaller one and contains that optimum); where it is unbounded, α of the finite one grows in
//! proportion to `B`.

use super::engine::Engine;
use super::SimplexSolver;
use crate::metric::instances::{random_hand_problem, random_task, InstanceSize};
use crate::metric::{
    Actuation, ClarabelSolver, DirectionSolution, DirectionSolver, DirectionStatus, FrictionModel,
    Problem, PyramidForm, Transmission,
};
use nalgebra::{DMatrix, Vector6};

/// `problem` with one extra actuation column per entry of `joints`: a unit torque on that
/// joint, with the given bounds (finite here; see [`with_infinite_bounds`]).
fn with_reactions(problem: &Problem, joints: &[(usize, f64, f64)]) -> Problem {
    let t = problem.transmission().unwrap();
    let m = &t.actuation.matrix;
    let n = m.ncols();
    let mut matrix = DMatrix::zeros(m.nrows(), n + joints.len());
    matrix.columns_mut(0, n).copy_from(m);
    let mut lower = t
        .actuation
        .lower
        .clone()
        .resize_vertically(n + joints.len(), 0.0);
    let mut upper = t
        .actuation
        .upper
        .clone()
        .resize_vertically(n + joints.len(), 0.0);
    for (k, &(joint, l, u)) in joints.iter().enumerate() {
        matrix[(joint, n + k)] = 1.0;
        lower[n + k] = l;
        upper[n + k] = u;
    }
    let transmission = Transmission {
        jacobian: t.jacobian.clone(),
        actuation: Actuation {
            matrix,
            lower,
            upper,
        },
    };
    Problem::new(
        problem.contacts().to_vec(),
        problem.wrench_origin(),
        problem.friction_model(),
        Some(transmission),
    )
    .unwrap()
}

/// A simplex for `problem` whose activation bounds of magnitude at least `big` are made
/// infinite (with their sign) in its LP.
fn with_infinite_bounds(problem: &Problem, big: f64) -> SimplexSolver {
    let mut solver = SimplexSolver::new(problem).unwrap();
    let layout = &solver.lp.layout;
    for j in layout.activation_offset..layout.len {
        for bound in [&mut solver.lp.lower[j], &mut solver.lp.upper[j]] {
            if bound.abs() >= big {
                *bound = bound.signum() * f64::INFINITY;
            }
        }
    }
    solver.engine = Engine::new(&solver.lp);
    solver
}

/// Compares the simplex with infinite bounds (warm from direction to direction, and cold)
/// against clarabel on the problem with bounds `±B` for `B = 1e3` and `1e5`, along 12 random
/// directions and contact 0's push. Returns how many directions were optimal and unbounded.
fn compare(base: &Problem, reactions: &[(usize, f64, f64)], seed: u64) -> (usize, usize) {
    let scaled = |b: f64| {
        let r: Vec<_> = reactions
            .iter()
            .map(|&(j, l, u)| (j, l * b, u * b))
            .collect();
        with_reactions(base, &r)
    };
    let (small, large) = (scaled(1e3), scaled(1e5));
    let mut warm = with_infinite_bounds(&small, 1e3);
    let mut cold = with_infinite_bounds(&small, 1e3);
    let mut reference = ClarabelSolver::new(&small, PyramidForm::Edges).unwrap();
    let mut wider = ClarabelSolver::new(&large, PyramidForm::Edges).unwrap();
    let (mut optimal, mut unbounded) = (0, 0);
    // Random directions, and the wrench of contact 0 pushing along its normal (unbounded when
    // nothing resists contact 0) and its opposite.
    let c = &base.contacts()[0];
    let torque = (c.position - base.wrench_origin()).cross(&c.normal);
    let push = Vector6::new(
        c.normal.x, c.normal.y, c.normal.z, torque.x, torque.y, torque.z,
    );
    for t in random_task(12, seed).into_iter().chain([push, -push]) {
        let s: Vector6<f64> = t.normalize();
        cold.reset();
        let (a, b) = (warm.solve_direction(&s), cold.solve_direction(&s));
        assert_eq!(a.status, b.status, "warm vs cold along {s:?}");
        let r = reference.solve_direction(&s);
        match a.status {
            DirectionStatus::Optimal => {
                let inside = a.activations.iter().all(|v| v.abs() < 1e3 * (1.0 - 1e-6));
                assert!(inside, "an optimum at the finite reference's bounds");
                let (x, y, z) = (a.alpha.unwrap(), b.alpha.unwrap(), r.alpha.unwrap());
                let scale = x.abs().max(1.0);
                assert!((x - y).abs() <= 1e-9 * scale, "warm {x} vs cold {y}");
                assert!((x - z).abs() <= 1e-7 * scale, "simplex {x} vs clarabel {z}");
                optimal += 1;
            }
            DirectionStatus::Unbounded => {
                let grown = growth(&r, &wider.solve_direction(&s));
                assert!(
                    grown > 10.0,
                    "unbounded, but α grows {grown}× from B = 1e3 to 1e5"
                );
                unbounded += 1;
            }
            other => panic!("{other:?} along {s:?}: {:?}", a.message),
        }
    }
    assert_eq!((warm.stats().fallbacks, cold.stats().fallbacks), (0, 0));
    (optimal, unbounded)
}

/// How many times larger α is in `wide` than in `narrow` (both must be optimal).
fn growth(narrow: &DirectionSolution, wide: &DirectionSolution) -> f64 {
    assert_eq!(narrow.status, DirectionStatus::Optimal);
    assert_eq!(wide.status, DirectionStatus::Optimal);
    wide.alpha.unwrap() / narrow.alpha.unwrap().abs().max(1e-12)
}

#[test]
fn free_and_one_sided_activation_columns_match_wide_finite_bounds() {
    let (mut optimal, mut unbounded) = (0, 0);
    for seed in 0..6 {
        for size in [InstanceSize::FOUR_FINGERS, InstanceSize::WHOLE_HAND] {
            let base = random_hand_problem(size, FrictionModel::default(), seed);
            let j = size.joints;
            // The first finger's joints (the generator gives it the first ⌈joints/fingers⌉).
            let fingers = size.contacts.min(5);
            let first_finger: Vec<_> = (0..j.div_ceil(fingers)).map(|k| (k, -1.0, 1.0)).collect();
            let cases: [&[(usize, f64, f64)]; 4] = [
                // A locked joint: a free reaction torque.
                &[(1, -1.0, 1.0)],
                // Stops: one-sided reactions of either sign.
                &[(2, 0.0, 1.0), (j - 1, -1.0, 0.0)],
                // A locked distal joint and a stop at the base of another finger.
                &[(j - 2, -1.0, 1.0), (0, 0.0, 1.0)],
                // A rigid finger: its contact forces are resisted by nothing.
                &first_finger,
            ];
            for reactions in cases {
                let (o, u) = compare(&base, reactions, seed);
                optimal += o;
                unbounded += u;
            }
        }
    }
    // Both outcomes must occur, or half of the comparison would be untested.
    println!("{optimal} optimal, {unbounded} unbounded");
    assert!(
        optimal > 50 && unbounded > 5,
        "{optimal} optimal, {unbounded} unbounded"
    );
}
