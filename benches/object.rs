//! Object queries on a 100k-triangle mesh (a 50 mm sphere), at points within 1 cm inside to
//! 2 cm outside its surface, where a hand's colliders are during contact detection: closest
//! points, signed distances, capsule penetration; and surface sampling throughput.

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use nalgebra::{Isometry3, Point3, Vector3};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::hint::black_box;
use tendongrasp::object::shapes::sphere;
use tendongrasp::object::{repair, sample_even, sample_surface, Collider, ObjectShape};

fn queries(c: &mut Criterion) {
    let (mesh, report) = repair(&sphere(0.05, 158));
    let triangles = mesh.triangles.len();
    let shape = ObjectShape::new(mesh, report.watertight()).unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    let points: Vec<Point3<f64>> = (0..1024)
        .map(|_| {
            Point3::new(
                rng.random_range(-0.1..0.1),
                rng.random_range(-0.05..0.15),
                rng.random_range(-0.1..0.1),
            )
        })
        .collect();
    let mut group = c.benchmark_group(format!("object/{triangles}_triangles"));
    group.throughput(Throughput::Elements(1));
    let mut i = 0;
    group.bench_function("closest_point", |b| {
        b.iter(|| {
            i = (i + 1) % points.len();
            black_box(shape.closest_point(&points[i]).distance)
        })
    });
    group.bench_function("signed_distance", |b| {
        b.iter(|| {
            i = (i + 1) % points.len();
            black_box(shape.signed_distance(&points[i]).unwrap())
        })
    });
    let capsule = Collider::Capsule {
        half_length: 0.02,
        radius: 0.009,
    };
    let poses: Vec<_> = (0..256)
        .map(|_| {
            let axis = Vector3::new(
                rng.random_range(-1.0..1.0),
                rng.random_range(-1.0..1.0),
                rng.random_range(-1.0..1.0),
            );
            let at = Vector3::new(0.0, 0.05, 0.0) + axis.normalize() * rng.random_range(0.03..0.07);
            Isometry3::new(at, axis)
        })
        .collect();
    group.bench_function("capsule_penetration", |b| {
        b.iter(|| {
            i = (i + 1) % poses.len();
            black_box(shape.penetration(&capsule, &poses[i]))
        })
    });
    group.finish();
    let mut group = c.benchmark_group("object/sampling");
    group.throughput(Throughput::Elements(1000));
    group.bench_function("area_weighted_1000", |b| {
        b.iter(|| black_box(sample_surface(shape.mesh(), 1000, 7).len()))
    });
    group.bench_function("even_1000", |b| {
        b.iter(|| black_box(sample_even(shape.mesh(), 1000, 7).len()))
    });
    group.finish();
}

criterion_group!(benches, queries);
criterion_main!(benches);
