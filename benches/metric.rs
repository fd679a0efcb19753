//! Metric throughput: one direction solve on a prebuilt solver, and a full Q (solver built for the
//! grasp, then 12 task wrenches), for the three benchmark sizes, pyramid m = 8 and exact cone.

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use std::hint::black_box;
use tendongrasp::metric::instances::{random_hand_problem, random_task, InstanceSize};
use tendongrasp::metric::{
    evaluate_quality, ClarabelSolver, DirectionSolver, FrictionModel, PyramidForm,
};

const SEED: u64 = 2006;
const TASK_WRENCHES: usize = 12;

fn label(size: InstanceSize) -> String {
    format!("{}c{}j{}t", size.contacts, size.joints, size.tendons)
}

fn models() -> [(&'static str, FrictionModel); 2] {
    [
        ("pyramid8", FrictionModel::Pyramid { sides: 8 }),
        ("cone", FrictionModel::Cone),
    ]
}

fn direction(c: &mut Criterion) {
    let mut group = c.benchmark_group("direction");
    for size in InstanceSize::BENCHMARKS {
        for (name, model) in models() {
            let problem = random_hand_problem(size, model, SEED);
            let task: Vec<_> = random_task(64, SEED)
                .iter()
                .map(|t| t.normalize())
                .collect();
            let mut solver = ClarabelSolver::new(&problem, PyramidForm::Facets).unwrap();
            let mut i = 0;
            group.bench_function(
                BenchmarkId::new(format!("clarabel/{name}"), label(size)),
                |b| {
                    b.iter(|| {
                        i = (i + 1) % task.len();
                        black_box(solver.solve_direction(&task[i]).alpha)
                    })
                },
            );
        }
    }
    group.finish();
}

fn quality(c: &mut Criterion) {
    let mut group = c.benchmark_group("quality12");
    for size in InstanceSize::BENCHMARKS {
        for (name, model) in models() {
            let problem = random_hand_problem(size, model, SEED);
            let task = random_task(TASK_WRENCHES, SEED);
            group.bench_function(
                BenchmarkId::new(format!("clarabel/{name}"), label(size)),
                |b| {
                    b.iter(|| {
                        let mut solver =
                            ClarabelSolver::new(&problem, PyramidForm::Facets).unwrap();
                        black_box(evaluate_quality(&mut solver, &task).unwrap().quality)
                    })
                },
            );
        }
    }
    group.finish();
}

criterion_group!(benches, direction, quality);
criterion_main!(benches);
