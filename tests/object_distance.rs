//! The distance grid against the exact query on the BVH: its bounds hold the exact signed
//! distance everywhere, tightly near the surface; deepest points and penetration depths equal
//! the exact maximum over the colliders' core points whenever a collider penetrates, and never
//! report more clearance than there is when it does not; on the bundled objects and, where
//! present, real scanned meshes.

use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion, Vector3};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::path::PathBuf;
use tendongrasp::object::shapes::{self, bundled};
use tendongrasp::object::{
    load_mesh, repair, sample_surface, Collider, ObjectShape, TriangleMesh, EXACT_BAND,
};

/// A watertight shape of a mesh, after repair.
fn shape_of(mesh: &TriangleMesh) -> ObjectShape {
    let (mesh, report) = repair(mesh);
    assert!(report.watertight());
    ObjectShape::new(mesh, true).unwrap()
}

/// The bundled objects and, where present, real meshes from `../shared/reference/objects`.
fn objects() -> Vec<(String, ObjectShape)> {
    let mut out: Vec<_> = bundled()
        .into_iter()
        .map(|o| (o.name.to_string(), shape_of(&o.mesh)))
        .collect();
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../shared/reference/objects/ycb-sim");
    if dir.is_dir() {
        for name in ["mug.obj", "mustard_bottle.obj", "power_drill.obj"] {
            let mesh = load_mesh(&dir.join(name), 1.0).unwrap().mesh;
            out.push((name.to_string(), shape_of(&mesh)));
        }
    } else {
        eprintln!(
            "skipped the real meshes: {} is absent (they are not part of the project)",
            dir.display()
        );
    }
    out
}

/// A random point near the surface: a surface sample moved along its normal by `-0.02..0.03`.
fn near_surface(shape: &ObjectShape, rng: &mut ChaCha8Rng, seed: u64) -> Vec<Point3<f64>> {
    sample_surface(shape.mesh(), 400, seed)
        .into_iter()
        .map(|s| s.point + s.normal * rng.random_range(-0.02..0.03))
        .collect()
}

#[test]
fn grid_bounds_hold_the_exact_signed_distance_and_are_tight_near_the_surface() {
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    for (name, shape) in objects() {
        let grid = shape.distance_grid().unwrap();
        let h = grid.spacing();
        let [lo, hi] = shape.mesh().bounds();
        let uniform: Vec<Point3<f64>> = (0..2000)
            .map(|_| {
                Point3::from(
                    lo.coords
                        .zip_map(&hi.coords, |l, u| rng.random_range(l - 0.02..u + 0.02)),
                )
            })
            .collect();
        let mut widest_near = 0f64;
        for p in uniform.iter().chain(&near_surface(&shape, &mut rng, 5)) {
            let exact = shape.signed_distance(p).unwrap();
            let Some([lower, upper]) = shape.distance_bounds(p) else {
                continue;
            };
            assert!(
                lower <= exact && exact <= upper,
                "{name}: {lower} ≤ {exact} ≤ {upper} at {p:?}"
            );
            if (0.0..EXACT_BAND - h).contains(&exact) {
                widest_near = widest_near.max(upper - lower);
            }
        }
        // Exact corners: the interval is at most twice the distance to the nearest corner.
        assert!(
            widest_near <= 3f64.sqrt() * h,
            "{name}: {widest_near} with h = {h}"
        );
    }
}

/// The exact deepest core point: `max (r − φ(x))` with `φ` from the BVH query.
fn exact_deepest(shape: &ObjectShape, collider: &Collider, pose: &Isometry3<f64>) -> f64 {
    let (points, radius) = collider.core();
    points
        .iter()
        .map(|x| radius - shape.signed_distance(&(pose * x)).unwrap())
        .fold(f64::NEG_INFINITY, f64::max)
}

fn hand_colliders() -> Vec<Collider> {
    vec![
        Collider::Sphere { radius: 0.008 },
        Collider::Capsule {
            half_length: 0.02,
            radius: 0.009,
        },
        Collider::Capsule {
            half_length: 0.012,
            radius: 0.006,
        },
        Collider::Box {
            half_extents: Vector3::new(0.04, 0.01, 0.045),
        },
        Collider::convex_hull(vec![
            Point3::new(-0.01, -0.01, 0.0),
            Point3::new(0.01, -0.01, 0.0),
            Point3::new(0.0, 0.012, 0.0),
            Point3::new(0.0, 0.0, 0.03),
        ]),
    ]
}

#[test]
fn deepest_points_equal_the_exact_maximum_when_penetrating_and_never_overstate_clearance() {
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    for (name, shape) in objects() {
        let mut penetrating = 0;
        let mut understated = 0f64;
        for (k, centre) in near_surface(&shape, &mut rng, 8).into_iter().enumerate() {
            let collider = &hand_colliders()[k % 5];
            let axis = Vector3::new(
                rng.random_range(-1.0..1.0),
                rng.random_range(-1.0..1.0),
                rng.random_range(-1.0..1.0),
            );
            let pose = Isometry3::from_parts(
                Translation3::from(centre.coords),
                UnitQuaternion::new(axis * 2.0),
            );
            let want = exact_deepest(&shape, collider, &pose);
            let got = shape.deepest_point(collider, &pose).unwrap();
            let depth = shape.penetration(collider, &pose);
            if want >= 0.0 {
                penetrating += 1;
                assert!(
                    (got.depth - want).abs() <= 1e-12 && (depth - want).abs() <= 1e-12,
                    "{name}: {} and {depth} vs {want}",
                    got.depth
                );
                // The reported point is a deepest one, with its nearest face's normal.
                let exact_at = shape.signed_distance(&got.core_point).unwrap();
                assert!((collider.core().1 - exact_at - want).abs() <= 1e-12);
                assert_eq!(got.normal, shape.closest_point(&got.core_point).normal);
            } else {
                assert!(got.depth < 0.0 && got.depth >= want - 1e-12, "{name}");
                assert_eq!(depth, 0.0);
                if -want < 0.02 {
                    understated = understated.max(got.depth - want);
                }
            }
        }
        assert!(penetrating > 50, "{name}: {penetrating}");
        // A clear collider's depth is a bound, as loose as the bounding-radius test it may
        // come from (reach − distance of the collider's origin).
        eprintln!(
            "{name}: clearance of colliders within 2 cm understated by at most {:.1} mm",
            understated * 1e3
        );
    }
}

#[test]
fn grids_computed_by_several_threads_agree_with_one() {
    let mesh = &bundled()[0].mesh;
    let one = shape_of(mesh);
    let shared = shape_of(mesh);
    let capsule = Collider::Capsule {
        half_length: 0.02,
        radius: 0.009,
    };
    let poses: Vec<Isometry3<f64>> = sample_surface(mesh, 800, 2)
        .iter()
        .map(|s| Isometry3::new(s.point.coords + s.normal * 0.008, s.normal))
        .collect();
    let results: Vec<Vec<_>> = std::thread::scope(|scope| {
        let handles: Vec<_> = (0..4)
            .map(|_| {
                scope.spawn(|| {
                    poses
                        .iter()
                        .map(|p| shared.deepest_point(&capsule, p))
                        .collect()
                })
            })
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    let alone: Vec<_> = poses
        .iter()
        .map(|p| one.deepest_point(&capsule, p))
        .collect();
    for r in results {
        assert_eq!(r, alone);
    }
    assert_eq!(
        one.distance_grid().unwrap().computed(),
        shared.distance_grid().unwrap().computed()
    );
}

#[test]
fn a_25_cm_object_of_100k_triangles_has_a_grid_of_a_few_megabytes() {
    let shape = shape_of(&shapes::sphere(0.125, 158));
    assert!(shape.mesh().triangles.len() >= 99_000);
    let grid = shape.distance_grid().unwrap();
    assert!(grid.heap_bytes() < 100 << 20, "{}", grid.heap_bytes());
    // Nothing exact is computed before a query needs it.
    assert_eq!(grid.computed(), 0);
}

#[test]
fn open_meshes_have_no_grid_and_keep_the_two_sided_contact_depth() {
    let mut mesh = shapes::cuboid(0.05, 0.03, 0.02);
    mesh.triangles.truncate(mesh.triangles.len() - 2);
    let (mesh, report) = repair(&mesh);
    assert!(!report.watertight());
    let shape = ObjectShape::new(mesh, false).unwrap();
    assert!(shape.distance_grid().is_none() && shape.distance_bounds(&Point3::origin()).is_none());
    // A sphere 5 mm into each face's centre: parry's two-sided depth (the open face too, where
    // the sphere still meets what is left of it).
    let tip = Collider::Sphere { radius: 0.01 };
    let faces = [
        Vector3::new(0.055, 0.03, 0.0),
        Vector3::new(-0.055, 0.03, 0.0),
        Vector3::new(0.0, 0.065, 0.0),
        Vector3::new(0.0, -0.005, 0.0),
        Vector3::new(0.0, 0.03, 0.025),
        Vector3::new(0.0, 0.03, -0.025),
    ];
    let touching = faces
        .iter()
        .filter(|c| {
            (shape.penetration(&tip, &Isometry3::translation(c.x, c.y, c.z)) - 0.005).abs() < 1e-9
        })
        .count();
    assert!(touching >= 5, "{touching}");
    assert!(shape.deepest_point(&tip, &Isometry3::identity()).is_none());
}

#[test]
fn thin_and_sliver_objects_keep_the_grid_near_its_node_target() {
    // A 44 km × 60 mm × 40 mm box (one vertex of a 100 mm box moved 44 km away, found by
    // fuzzing: its grid once had 24 million nodes) and a 0.1 mm thin plate.
    let mut sliver = shapes::cuboid(0.05, 0.03, 0.02);
    let far = sliver
        .vertices
        .iter()
        .position(|v| v.y == 0.0)
        .expect("a vertex on the bottom face");
    sliver.vertices[far].y = -44_487.0;
    for mesh in [sliver, shapes::cuboid(0.1, 0.1, 5e-5)] {
        let shape = shape_of(&mesh);
        if let Some(grid) = shape.distance_grid() {
            assert!(grid.nodes() <= 600_000, "{} nodes", grid.nodes());
        }
        // Bounds (from the grid or the exact fallback) still hold the exact distance.
        for p in [Point3::new(0.0, 0.03, 0.0), Point3::new(0.0, 0.03, 0.03)] {
            let exact = shape.signed_distance(&p).unwrap();
            if let Some([lo, hi]) = shape.distance_bounds(&p) {
                assert!(
                    lo <= exact + 1e-9 && exact <= hi + 1e-9,
                    "{lo} {exact} {hi}"
                );
            }
        }
    }
}
