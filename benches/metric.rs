//! Metric throughput, the simplex and clarabel back ends side by side in one run, for the three
//! benchmark sizes (8 seeded random grasps each, cycled):
//! - `direction/cold`: one direction solved from scratch on a prebuilt solver;
//! - `direction/warm`: one direction solved on a prebuilt solver that has solved the directions
//!   before it (a sequence of 1021 random ones, so none repeats within a solver's memory): the
//!   simplex starts from its earlier optimal bases;
//! - `quality12/solve`: the 12 task wrenches of a full Q on a prebuilt solver, the simplex
//!   warm-starting each direction from the previous one's basis (the first is cold); divide by
//!   12 for the time per direction;
//! - `quality12/build`: a whole grasp evaluation: the solver built from the problem, then
//!   `evaluate_quality` over the 12 wrenches with its full result;
//! - `quality12/candidate`: the simplex in a search: the solver moved to a neighbouring grasp
//!   (`update_problem`: the LP rebuilt, each task wrench's basis kept) and the 12 wrenches
//!   re-solved, each from its own basis for the previous grasp.
//!
//! Pyramid m = 8 for both back ends; the exact cone for clarabel only.

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use nalgebra::Vector6;
use std::hint::black_box;
use tendongrasp::metric::instances::{random_hand_problem, random_task, InstanceSize};
use tendongrasp::metric::{
    evaluate_quality, ClarabelSolver, DirectionSolution, DirectionSolver, FrictionModel, Problem,
    PyramidForm, SimplexSolver,
};

const SEED: u64 = 2006;
const TASK_WRENCHES: usize = 12;
const PYRAMID: FrictionModel = FrictionModel::Pyramid { sides: 8 };

fn label(size: InstanceSize) -> String {
    format!("{}c{}j{}t", size.contacts, size.joints, size.tendons)
}

fn grasps(size: InstanceSize, model: FrictionModel) -> Vec<Problem> {
    (0..8)
        .map(|k| random_hand_problem(size, model, SEED + k))
        .collect()
}

fn unit(task: &[Vector6<f64>]) -> Vec<Vector6<f64>> {
    task.iter().map(|t| t.normalize()).collect()
}

/// A solver that can forget its basis (the simplex) or has none to forget (clarabel).
trait Bench: DirectionSolver {
    fn reset(&mut self) {}
}
impl Bench for SimplexSolver {
    fn reset(&mut self) {
        SimplexSolver::reset(self)
    }
}
impl Bench for ClarabelSolver {}

fn backends(size: InstanceSize) -> Vec<(&'static str, Vec<Box<dyn Bench>>)> {
    let simplex = grasps(size, PYRAMID)
        .iter()
        .map(|p| Box::new(SimplexSolver::new(p).unwrap()) as Box<dyn Bench>)
        .collect();
    let clarabel = |model| {
        grasps(size, model)
            .iter()
            .map(|p| {
                Box::new(ClarabelSolver::new(p, PyramidForm::Facets).unwrap()) as Box<dyn Bench>
            })
            .collect()
    };
    vec![
        ("simplex/pyramid8", simplex),
        ("clarabel/pyramid8", clarabel(PYRAMID)),
        ("clarabel/cone", clarabel(FrictionModel::Cone)),
    ]
}

/// Benchmarks `run(solver, out)` for every back end and size, cycling over the 8 grasps, each
/// solver reset (its bases forgotten) first if `reset`.
fn per_backend(
    c: &mut Criterion,
    group: &str,
    reset: bool,
    mut run: impl FnMut(usize, &mut dyn Bench, &mut DirectionSolution) -> f64,
) {
    let mut group = c.benchmark_group(group);
    for size in InstanceSize::BENCHMARKS {
        for (name, mut solvers) in backends(size) {
            let mut out = DirectionSolution::default();
            let mut i = 0;
            group.bench_function(BenchmarkId::new(name, label(size)), |b| {
                b.iter(|| {
                    i += 1;
                    let n = solvers.len();
                    let solver = solvers[i % n].as_mut();
                    if reset {
                        solver.reset();
                    }
                    black_box(run(i, solver, &mut out))
                })
            });
        }
    }
    group.finish();
}

fn direction_cold(c: &mut Criterion) {
    let task = unit(&random_task(64, SEED));
    per_backend(c, "direction/cold", true, |i, solver, out| {
        solver.solve_direction_into(&task[i % task.len()], out);
        out.alpha.unwrap_or(f64::NAN)
    });
}

fn direction_warm(c: &mut Criterion) {
    let task = unit(&random_task(1021, SEED + 1));
    per_backend(c, "direction/warm", false, |i, solver, out| {
        solver.solve_direction_into(&task[i % task.len()], out);
        out.alpha.unwrap_or(f64::NAN)
    });
}

fn quality_solve(c: &mut Criterion) {
    let task = unit(&random_task(TASK_WRENCHES, SEED));
    per_backend(c, "quality12/solve", true, |_, solver, out| {
        let mut q = f64::INFINITY;
        for s in &task {
            solver.solve_direction_into(s, out);
            q = q.min(out.alpha.unwrap_or(f64::INFINITY));
        }
        q
    });
}

fn quality_build(c: &mut Criterion) {
    let mut group = c.benchmark_group("quality12/build");
    let task = random_task(TASK_WRENCHES, SEED);
    for size in InstanceSize::BENCHMARKS {
        let problems = grasps(size, PYRAMID);
        let mut i = 0;
        group.bench_function(BenchmarkId::new("simplex/pyramid8", label(size)), |b| {
            b.iter(|| {
                i += 1;
                let mut solver = SimplexSolver::new(&problems[i % problems.len()]).unwrap();
                black_box(evaluate_quality(&mut solver, &task).unwrap().quality)
            })
        });
        for (name, model) in [
            ("clarabel/pyramid8", PYRAMID),
            ("clarabel/cone", FrictionModel::Cone),
        ] {
            let problems = grasps(size, model);
            group.bench_function(BenchmarkId::new(name, label(size)), |b| {
                b.iter(|| {
                    i += 1;
                    let p = &problems[i % problems.len()];
                    let mut solver = ClarabelSolver::new(p, PyramidForm::Facets).unwrap();
                    black_box(evaluate_quality(&mut solver, &task).unwrap().quality)
                })
            });
        }
    }
    group.finish();
}

fn quality_candidate(c: &mut Criterion) {
    let mut group = c.benchmark_group("quality12/candidate");
    let task = unit(&random_task(TASK_WRENCHES, SEED));
    for size in InstanceSize::BENCHMARKS {
        let base = random_hand_problem(size, PYRAMID, SEED);
        // Two neighbouring grasps: every contact moved by 0.3 mm.
        let moved = |d: f64| {
            let contacts = base
                .contacts()
                .iter()
                .map(|c| tendongrasp::metric::Contact {
                    position: c.position + nalgebra::Vector3::new(d, -d, d),
                    ..c.clone()
                })
                .collect();
            Problem::new(
                contacts,
                base.wrench_origin(),
                PYRAMID,
                base.transmission().cloned(),
            )
            .unwrap()
        };
        let candidates = [moved(0.0), moved(3e-4)];
        let mut solver = SimplexSolver::new(&candidates[0]).unwrap();
        let mut out = DirectionSolution::default();
        for (k, s) in task.iter().enumerate() {
            solver.solve_task_direction(k, s, &mut out);
        }
        let mut i = 0;
        group.bench_function(BenchmarkId::new("simplex/pyramid8", label(size)), |b| {
            b.iter(|| {
                i += 1;
                solver.update_problem(&candidates[i % 2]).unwrap();
                let mut q = f64::INFINITY;
                for (k, s) in task.iter().enumerate() {
                    solver.solve_task_direction(k, s, &mut out);
                    q = q.min(out.alpha.unwrap_or(f64::INFINITY));
                }
                black_box(q)
            })
        });
    }
    group.finish();
}

criterion_group!(
    benches,
    direction_cold,
    direction_warm,
    quality_solve,
    quality_build,
    quality_candidate
);
criterion_main!(benches);
