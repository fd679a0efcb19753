//! Ferrari–Canny ε evaluations per second: the L1 grasp wrench space's hull and its nearest
//! facet, for 2, 4 and 8 contacts with 8-sided pyramids (8 seeded random grasps each, cycled),
//! and the L∞ space for 2 and 3 contacts (its Minkowski sum is refused beyond).

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use nalgebra::Vector3;
use std::hint::black_box;
use tendongrasp::metric::classic::{epsilon, TorqueReference, WrenchNorm};
use tendongrasp::metric::instances::random_abstract_problem;
use tendongrasp::metric::FrictionModel;

fn bench_epsilon(c: &mut Criterion) {
    let reference = TorqueReference {
        origin: Vector3::zeros(),
        length: 0.04,
    };
    let mut group = c.benchmark_group("epsilon");
    group.throughput(Throughput::Elements(1));
    for (norm, name, sizes) in [
        (WrenchNorm::L1, "l1", &[2usize, 4, 8][..]),
        (WrenchNorm::LInf, "linf", &[2, 3][..]),
    ] {
        for &contacts in sizes {
            let problems: Vec<_> = (0..8)
                .map(|k| {
                    random_abstract_problem(contacts, FrictionModel::Pyramid { sides: 8 }, 16 + k)
                })
                .collect();
            let mut k = 0;
            group.bench_function(BenchmarkId::new(name, format!("{contacts}c")), |b| {
                b.iter(|| {
                    k = (k + 1) % problems.len();
                    black_box(epsilon(&problems[k], &reference, norm).expect("within the limits"))
                })
            });
        }
    }
    group.finish();
}

criterion_group!(benches, bench_epsilon);
criterion_main!(benches);
