//! Times the two back ends on seeded random hands of growing size: a whole grasp evaluation
//! (the solver built, then `evaluate_quality` over 12 random task wrenches), the measurement
//! behind `Backend::Auto`'s size threshold (`tendongrasp::metric::SIMPLEX_MAX_COLUMNS`).
//!
//! ```sh
//! cargo run --release --example backend_sizes [JOINTS [SIDES [point|caps|soft]]]
//! ```
//!
//! `caps` gives every contact a normal-force cap (one row each), `soft` makes every contact a
//! soft finger (two rows each). Prints, per contact count, the LP's rows and columns in the
//! simplex's edge form, the time of each back end and their ratio (simplex / clarabel); the
//! simplex is skipped once one evaluation takes over 20 s.

use nalgebra::DMatrix;
use std::time::Instant;
use tendongrasp::metric::instances::{random_hand_problem, random_task, InstanceSize};
use tendongrasp::metric::{
    evaluate_quality, ClarabelSolver, DirectionSolver, FrictionModel, Problem, PyramidForm,
    SimplexSolver,
};

/// Seconds per call of `f`, repeated for at least 0.3 s (at least twice), best of three rounds.
fn seconds(mut f: impl FnMut()) -> f64 {
    let mut best = f64::INFINITY;
    for _ in 0..3 {
        let (start, mut calls) = (Instant::now(), 0u32);
        while calls < 2 || start.elapsed().as_secs_f64() < 0.3 {
            f();
            calls += 1;
        }
        best = best.min(start.elapsed().as_secs_f64() / f64::from(calls));
        if best > 5.0 {
            break;
        }
    }
    best
}

fn evaluate(solver: &mut dyn DirectionSolver) -> Option<f64> {
    let task = random_task(12, 7);
    evaluate_quality(solver, &task).ok()?.quality
}

/// `problem` with a normal-force cap of 30 N on every contact (`caps`), or every contact soft
/// with γ = 5 mm and its Jacobian's torsion row zero (`soft`).
fn with_contacts(problem: &Problem, kind: &str) -> Problem {
    let mut contacts = problem.contacts().to_vec();
    let mut transmission = problem.transmission().cloned().unwrap();
    match kind {
        "caps" => contacts
            .iter_mut()
            .for_each(|c| c.max_normal_force = Some(30.0)),
        "soft" => {
            contacts
                .iter_mut()
                .for_each(|c| c.torsional_friction = 0.005);
            let j = &transmission.jacobian;
            let mut rows = DMatrix::zeros(4 * contacts.len(), j.ncols());
            for k in 0..contacts.len() {
                rows.rows_mut(4 * k, 3).copy_from(&j.rows(3 * k, 3));
            }
            transmission.jacobian = rows;
        }
        _ => {}
    }
    Problem::new(
        contacts,
        problem.wrench_origin(),
        problem.friction_model(),
        Some(transmission),
    )
    .unwrap()
}

fn main() {
    let mut args = std::env::args().skip(1);
    let joints: usize = args.next().map_or(30, |a| a.parse().expect("JOINTS"));
    let sides: usize = args.next().map_or(8, |a| a.parse().expect("SIDES"));
    let kind = args.next().unwrap_or_else(|| "point".into());
    let model = FrictionModel::Pyramid { sides };
    println!(
        "joints {joints}, tendons {}, pyramid {sides}, {kind} contacts",
        2 * joints
    );
    println!("contacts  rows  cols   simplex (s)  clarabel (s)  ratio");
    let mut simplex_too_slow = false;
    for contacts in [
        2, 4, 8, 16, 24, 32, 48, 64, 96, 128, 192, 256, 384, 512, 768, 1000,
    ] {
        let size = InstanceSize {
            contacts,
            joints,
            tendons: 2 * joints,
        };
        let problem = with_contacts(&random_hand_problem(size, model, 11), &kind);
        let (rows, cols) = SimplexSolver::new(&problem).unwrap().lp_shape();
        let clarabel = seconds(|| {
            let mut solver = ClarabelSolver::new(&problem, PyramidForm::Facets).unwrap();
            std::hint::black_box(evaluate(&mut solver));
        });
        let simplex = (!simplex_too_slow).then(|| {
            seconds(|| {
                let mut solver = SimplexSolver::new(&problem).unwrap();
                std::hint::black_box(evaluate(&mut solver));
            })
        });
        simplex_too_slow |= simplex.is_some_and(|t| t > 20.0);
        let (s, ratio) = simplex.map_or(("-".into(), "-".into()), |t| {
            (format!("{t:.6}"), format!("{:.2}", t / clarabel))
        });
        println!("{contacts:>8}  {rows:>4}  {cols:>5}  {s:>11}  {clarabel:>12.6}  {ratio:>5}");
    }
}
