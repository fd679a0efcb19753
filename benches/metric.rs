//! Metric throughput, the simplex and clarabel back ends side by side, for the three benchmark
//! sizes:
//! - `direction/cold`: one direction solved from scratch on a prebuilt solver;
//! - `quality12`: a full Q over 12 task wrenches (solver built for the grasp, then each direction
//!   warm-started from the previous one's basis for the simplex); divide by 12 for the time per
//!   direction.
//!
//! Pyramid m = 8 for both back ends; the exact cone for clarabel only.

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use nalgebra::Vector6;
use std::hint::black_box;
use tendongrasp::metric::instances::{random_hand_problem, random_task, InstanceSize};
use tendongrasp::metric::{
    evaluate_quality, ClarabelSolver, DirectionSolver, FrictionModel, Problem, PyramidForm,
    SimplexSolver,
};

const SEED: u64 = 2006;
const TASK_WRENCHES: usize = 12;
const PYRAMID: FrictionModel = FrictionModel::Pyramid { sides: 8 };

fn label(size: InstanceSize) -> String {
    format!("{}c{}j{}t", size.contacts, size.joints, size.tendons)
}

/// Several grasps of one size, so that medians do not hang on one instance.
fn grasps(size: InstanceSize, model: FrictionModel) -> Vec<Problem> {
    (0..8)
        .map(|k| random_hand_problem(size, model, SEED + k))
        .collect()
}

fn directions() -> Vec<Vector6<f64>> {
    random_task(64, SEED)
        .iter()
        .map(|t| t.normalize())
        .collect()
}

fn direction_cold(c: &mut Criterion) {
    let mut group = c.benchmark_group("direction/cold");
    for size in InstanceSize::BENCHMARKS {
        let task = directions();
        let problems = grasps(size, PYRAMID);
        let mut simplex: Vec<_> = problems
            .iter()
            .map(|p| SimplexSolver::new(p).unwrap())
            .collect();
        let mut i = 0;
        group.bench_function(BenchmarkId::new("simplex/pyramid8", label(size)), |b| {
            b.iter(|| {
                i += 1;
                let solver = &mut simplex[i % problems.len()];
                solver.reset();
                black_box(solver.solve_direction(&task[i % task.len()]).alpha)
            })
        });
        for (name, model) in [
            ("clarabel/pyramid8", PYRAMID),
            ("clarabel/cone", FrictionModel::Cone),
        ] {
            let mut solvers: Vec<_> = grasps(size, model)
                .iter()
                .map(|p| ClarabelSolver::new(p, PyramidForm::Facets).unwrap())
                .collect();
            group.bench_function(BenchmarkId::new(name, label(size)), |b| {
                b.iter(|| {
                    i += 1;
                    let n = solvers.len();
                    black_box(solvers[i % n].solve_direction(&task[i % task.len()]).alpha)
                })
            });
        }
    }
    group.finish();
}

fn quality(c: &mut Criterion) {
    let mut group = c.benchmark_group("quality12");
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

criterion_group!(benches, direction_cold, quality);
criterion_main!(benches);
