//! Object queries on the bundled bottle (1248 triangles) and a 100k-triangle mesh (a 50 mm
//! sphere), at points within 2 cm inside to 5 cm outside the surface: closest points, signed
//! distances, and a hand capsule's penetration and deepest point near the surface (its axis
//! 5–15 mm off it) and far from it (25–45 mm), each with the distance grid and with the exact
//! BVH query at every core point (the baseline, as the queries were before the grid); the
//! object's build (BVH and grid) with the grid's memory; and surface sampling throughput.

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion, Vector3};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::hint::black_box;
use std::time::Instant;
use tendongrasp::object::shapes::{bottle, sphere};
use tendongrasp::object::{
    repair, sample_even, sample_surface, Collider, ObjectShape, TriangleMesh,
};

const RADIUS: f64 = 0.009;
const HALF_LENGTH: f64 = 0.02;

/// The capsule's depth `max_k (r − φ(x_k))` over its 9 core points, each from the exact BVH
/// query, after the bounding-box and origin tests: the query before the distance grid.
fn exact_depth(shape: &ObjectShape, pose: &Isometry3<f64>) -> f64 {
    let reach = HALF_LENGTH + RADIUS;
    let centre = Point3::from(pose.translation.vector);
    let [lo, hi] = shape.mesh().bounds();
    let outside = centre
        .coords
        .zip_zip_map(&lo.coords, &hi.coords, |c, l, h| {
            (l - c).max(c - h).max(0.0)
        });
    if outside.norm() > reach {
        return reach - outside.norm();
    }
    let d = shape.signed_distance(&centre).unwrap();
    if d > reach {
        return reach - d;
    }
    (0..9)
        .map(|k| {
            let x = pose * Point3::new(0.0, 0.0, HALF_LENGTH * (k as f64 / 4.0 - 1.0));
            RADIUS - shape.signed_distance(&x).unwrap()
        })
        .fold(f64::NEG_INFINITY, f64::max)
}

/// Capsule poses whose centre is `offset` along the outward normal of surface samples.
fn poses(mesh: &TriangleMesh, rng: &mut ChaCha8Rng, offset: (f64, f64)) -> Vec<Isometry3<f64>> {
    sample_surface(mesh, 256, 4)
        .iter()
        .map(|s| {
            let axis = Vector3::new(
                rng.random_range(-1.0..1.0),
                rng.random_range(-1.0..1.0),
                rng.random_range(-1.0..1.0),
            );
            Isometry3::from_parts(
                Translation3::from(
                    s.point.coords + s.normal * rng.random_range(offset.0..offset.1),
                ),
                UnitQuaternion::new(axis * 2.0),
            )
        })
        .collect()
}

fn queries(c: &mut Criterion, name: &str, mesh: TriangleMesh) {
    let (mesh, report) = repair(&mesh);
    let triangles = mesh.triangles.len();
    let start = Instant::now();
    let shape = ObjectShape::new(mesh.clone(), report.watertight()).unwrap();
    let grid = shape.distance_grid().unwrap();
    eprintln!(
        "{name} ({triangles} triangles): built in {:.3} s, grid of {} nodes at {:.2} mm, {:.2} MB",
        start.elapsed().as_secs_f64(),
        grid.nodes(),
        grid.spacing() * 1e3,
        grid.heap_bytes() as f64 / 1e6
    );
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    let points: Vec<Point3<f64>> = sample_surface(&mesh, 1024, 3)
        .iter()
        .map(|s| s.point + s.normal * rng.random_range(-0.02..0.05))
        .collect();
    let near = poses(&mesh, &mut rng, (0.005, 0.015));
    let far = poses(&mesh, &mut rng, (0.025, 0.045));
    let capsule = Collider::Capsule {
        half_length: HALF_LENGTH,
        radius: RADIUS,
    };
    let mut group = c.benchmark_group(format!("object/{name}"));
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
    for (label, poses) in [("near", &near), ("far", &far)] {
        group.bench_function(format!("capsule_penetration_{label}/grid"), |b| {
            b.iter(|| {
                i = (i + 1) % poses.len();
                black_box(shape.penetration(&capsule, &poses[i]))
            })
        });
        group.bench_function(format!("capsule_deepest_{label}/grid"), |b| {
            b.iter(|| {
                i = (i + 1) % poses.len();
                black_box(shape.deepest_point(&capsule, &poses[i]).unwrap().depth)
            })
        });
        group.bench_function(format!("capsule_deepest_{label}/exact"), |b| {
            b.iter(|| {
                i = (i + 1) % poses.len();
                black_box(exact_depth(&shape, &poses[i]))
            })
        });
    }
    group.finish();
    build(c, name, &mesh);
}

/// The build of an object's query structures (BVH and distance grid) from its repaired mesh.
fn build(c: &mut Criterion, name: &str, mesh: &TriangleMesh) {
    let mut group = c.benchmark_group(format!("object/{name}"));
    group.sample_size(10);
    group.bench_function("build", |b| {
        b.iter(|| {
            black_box(
                ObjectShape::new(mesh.clone(), true)
                    .unwrap()
                    .mesh()
                    .triangles
                    .len(),
            )
        })
    });
    group.finish();
}

fn objects(c: &mut Criterion) {
    queries(c, "bottle", bottle());
    queries(c, "100k_triangles", sphere(0.05, 158));
    // The build alone for a 25 cm object of 100k triangles.
    let (mesh, _) = repair(&sphere(0.125, 158));
    let shape = ObjectShape::new(mesh.clone(), true).unwrap();
    eprintln!(
        "25 cm sphere ({} triangles): grid of {:.2} MB",
        mesh.triangles.len(),
        shape.distance_grid().unwrap().heap_bytes() as f64 / 1e6
    );
    build(c, "25cm_100k_triangles", &mesh);
    let (mesh, _) = repair(&sphere(0.05, 158));
    let mesh = &mesh;
    let mut group = c.benchmark_group("object/sampling");
    group.throughput(Throughput::Elements(1000));
    group.bench_function("area_weighted_1000", |b| {
        b.iter(|| black_box(sample_surface(mesh, 1000, 7).len()))
    });
    group.bench_function("even_1000", |b| {
        b.iter(|| black_box(sample_even(mesh, 1000, 7).len()))
    });
    group.finish();
}

criterion_group!(benches, objects);
criterion_main!(benches);
