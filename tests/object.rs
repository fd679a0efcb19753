//! Objects: loaders, repair, mass properties against closed forms and an independent Monte Carlo
//! estimate, queries, sampling statistics, the bundled objects, and bad input.

use nalgebra::{Isometry3, Point3, Vector3};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::path::PathBuf;
use tendongrasp::object::shapes::{self, bundled};
use tendongrasp::object::{
    load_mesh, repair, sample_even, sample_surface, Collider, MassProperties, ObjectError,
    ObjectShape, TriangleMesh,
};

fn temp(name: &str) -> PathBuf {
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join(format!("tendongrasp-object-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

fn write(name: &str, bytes: &[u8]) -> PathBuf {
    let path = temp(name);
    std::fs::write(&path, bytes).unwrap();
    path
}

fn repaired(mesh: &TriangleMesh) -> (TriangleMesh, tendongrasp::object::RepairReport) {
    repair(mesh)
}

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * a.abs().max(b.abs())
}

/// The fraction of `n` seeded uniform points of the box `[lo, hi]` that `shape` puts inside, and
/// the fraction the exact `volume` predicts with its binomial standard deviation.
fn inside_fraction(
    shape: &ObjectShape,
    volume: f64,
    [lo, hi]: [Point3<f64>; 2],
    n: usize,
    seed: u64,
) -> (f64, f64, f64) {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let inside = (0..n)
        .filter(|_| {
            let p = Point3::new(
                rng.random_range(lo.x..hi.x),
                rng.random_range(lo.y..hi.y),
                rng.random_range(lo.z..hi.z),
            );
            shape.contains(&p).unwrap()
        })
        .count();
    let fraction = volume / (hi - lo).product();
    let sigma = (fraction * (1.0 - fraction) / n as f64).sqrt();
    (inside as f64 / n as f64, fraction, sigma)
}

#[test]
fn box_mass_properties_match_closed_forms() {
    let (hx, hy, hz) = (0.05, 0.03, 0.02);
    let (mesh, report) = repaired(&shapes::cuboid(hx, hy, hz));
    let m = MassProperties::with_mass(&mesh, &report, 2.0).unwrap();
    let (a, b, c) = (2.0 * hx, 2.0 * hy, 2.0 * hz);
    assert!(close(m.volume, a * b * c, 1e-12));
    assert!(close(
        mesh.surface_area(),
        2.0 * (a * b + b * c + a * c),
        1e-12
    ));
    assert!((m.center_of_mass - Point3::new(0.0, hy, 0.0)).norm() < 1e-15);
    // I_xx = m (b² + c²)/12, etc.; products of inertia vanish.
    let expected = [b * b + c * c, a * a + c * c, a * a + b * b].map(|s| 2.0 * s / 12.0);
    for (k, want) in expected.iter().enumerate() {
        assert!(
            close(m.inertia[(k, k)], *want, 1e-12),
            "{k}: {}",
            m.inertia[(k, k)]
        );
    }
    assert!(m.inertia[(0, 1)].abs() < 1e-15 && m.inertia[(1, 2)].abs() < 1e-15);
}

#[test]
fn cylinder_and_sphere_approach_their_closed_forms() {
    // A prism over a regular n-gon: V = (n/2) r² sin(2π/n) h exactly.
    let (r, h, n) = (0.015, 0.2, 256);
    let (mesh, report) = repaired(&shapes::cylinder(r, h, n));
    let m = MassProperties::with_density(&mesh, &report, 1000.0).unwrap();
    let polygon = n as f64 / 2.0 * r * r * (std::f64::consts::TAU / n as f64).sin();
    assert!(close(m.volume, polygon * h, 1e-12));
    assert!(close(m.volume, std::f64::consts::PI * r * r * h, 2e-4));
    assert!((m.center_of_mass - Point3::new(0.0, h / 2.0, 0.0)).norm() < 1e-12);
    // Solid cylinder about its axis: m r²/2; across: m (3r² + h²)/12.
    assert!(close(m.inertia[(1, 1)], m.mass * r * r / 2.0, 5e-4));
    assert!(close(
        m.inertia[(0, 0)],
        m.mass * (3.0 * r * r + h * h) / 12.0,
        5e-4
    ));
    let rs = 0.035;
    let (mesh, report) = repaired(&shapes::sphere(rs, 96));
    let m = MassProperties::with_mass(&mesh, &report, 1.0).unwrap();
    assert!(close(
        m.volume,
        4.0 / 3.0 * std::f64::consts::PI * rs.powi(3),
        2e-3
    ));
    assert!(close(
        mesh.surface_area(),
        4.0 * std::f64::consts::PI * rs * rs,
        2e-3
    ));
    assert!(close(m.inertia[(0, 0)], 0.4 * rs * rs, 3e-3));
}

#[test]
fn mug_volume_agrees_with_a_monte_carlo_estimate_from_inside_tests() {
    // An independent computation: the fraction of random points of the bounding box that the
    // pseudo-normal inside test puts in the solid.
    let (mesh, report) = repaired(&shapes::mug());
    let volume = MassProperties::with_mass(&mesh, &report, 1.0)
        .unwrap()
        .volume;
    let bounds = mesh.bounds();
    let shape = ObjectShape::new(mesh, true).unwrap();
    let (estimate, fraction, sigma) = inside_fraction(&shape, volume, bounds, 40_000, 5);
    assert!(
        (estimate - fraction).abs() < 4.0 * sigma,
        "{estimate} vs {fraction} ± {sigma}"
    );
}

#[test]
fn bundled_objects_are_watertight_need_no_repair_and_match_their_generator() {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("objects");
    for object in bundled() {
        let path = dir.join(format!("{}.obj", object.name));
        let (obj, json) = shapes::files(&object).unwrap();
        assert_eq!(
            std::fs::read_to_string(&path).unwrap(),
            obj,
            "{}: regenerate with `cargo run --release --example generate_objects`",
            object.name
        );
        assert_eq!(
            std::fs::read_to_string(dir.join(format!("{}.json", object.name))).unwrap(),
            json
        );
        let loaded = load_mesh(&path, 1.0).unwrap();
        assert!(loaded.warnings.is_empty());
        let (mesh, r) = repair(&loaded.mesh);
        assert!(r.watertight(), "{}: {r:?}", object.name);
        assert_eq!(
            (
                r.merged_vertices,
                r.degenerate_triangles,
                r.flipped_triangles,
                r.inverted_components,
                r.components
            ),
            (0, 0, 0, 0, 1),
            "{}: {r:?}",
            object.name
        );
        // Euler characteristic V − E + F = 2 − 2g: genus one for the mug, zero otherwise.
        let euler = mesh.vertices.len() as i64 - (3 * mesh.triangles.len() / 2) as i64
            + mesh.triangles.len() as i64;
        assert_eq!(
            euler,
            if object.name == "mug" { 0 } else { 2 },
            "{}",
            object.name
        );
        let m = MassProperties::with_mass(&mesh, &r, object.mass).unwrap();
        assert!(m.volume > 0.0);
    }
    // The paper's bottle is 65 mm across.
    let (lo, hi) = {
        let [lo, hi] = shapes::bottle().bounds();
        (lo, hi)
    };
    assert!(((hi.x - lo.x) - 0.065).abs() < 1e-9);
}

/// A unit-ish cube written in every supported format reads back as the same solid.
#[test]
fn obj_stl_ply_and_msh_in_every_encoding_load_the_same_solid() {
    let (cube, report) = repaired(&shapes::cuboid(0.01, 0.02, 0.03));
    let volume = MassProperties::with_mass(&cube, &report, 1.0)
        .unwrap()
        .volume;
    let mut files = vec![("cube.obj", shapes::obj_text(&cube, "cube").into_bytes())];
    // Binary STL: 80-byte header, count, then per triangle a normal, 3 vertices, 2 bytes.
    let mut stl = vec![0u8; 80];
    stl.extend((cube.triangles.len() as u32).to_le_bytes());
    let mut ascii = String::from("solid cube\n");
    for t in 0..cube.triangles.len() {
        stl.extend([0u8; 12]);
        ascii += "facet normal 0 0 0\nouter loop\n";
        for p in cube.corners(t) {
            for x in [p.x, p.y, p.z] {
                stl.extend((x as f32).to_le_bytes());
            }
            ascii += &format!("vertex {} {} {}\n", p.x, p.y, p.z);
        }
        stl.extend([0u8; 2]);
        ascii += "endloop\nendfacet\n";
    }
    ascii += "endsolid cube\n";
    files.push(("cube_binary.stl", stl));
    // MuJoCo's MSH: counts (vertices, normals, texture coordinates, faces), then the data.
    let mut msh = Vec::new();
    for c in [cube.vertices.len(), 0, 0, cube.triangles.len()] {
        msh.extend((c as i32).to_le_bytes());
    }
    for v in &cube.vertices {
        for x in [v.x, v.y, v.z] {
            msh.extend((x as f32).to_le_bytes());
        }
    }
    for t in &cube.triangles {
        for &i in t {
            msh.extend((i as i32).to_le_bytes());
        }
    }
    files.push(("cube.msh", msh));
    files.push(("cube_ascii.stl", ascii.into_bytes()));
    for (format, big) in [
        ("ascii", false),
        ("binary_little_endian", false),
        ("binary_big_endian", true),
    ] {
        let mut ply = format!(
            "ply\nformat {format} 1.0\ncomment a cube\nelement vertex {}\nproperty double x\nproperty double y\nproperty double z\nproperty uchar red\nelement face {}\nproperty list uchar int vertex_indices\nend_header\n",
            cube.vertices.len(),
            cube.triangles.len()
        )
        .into_bytes();
        for v in &cube.vertices {
            if format == "ascii" {
                ply.extend(format!("{} {} {} 255\n", v.x, v.y, v.z).bytes());
            } else {
                for x in [v.x, v.y, v.z] {
                    ply.extend(if big {
                        x.to_be_bytes()
                    } else {
                        x.to_le_bytes()
                    });
                }
                ply.push(255);
            }
        }
        for t in &cube.triangles {
            if format == "ascii" {
                ply.extend(format!("3 {} {} {}\n", t[0], t[1], t[2]).bytes());
            } else {
                ply.push(3);
                for &i in t {
                    ply.extend(if big {
                        (i as i32).to_be_bytes()
                    } else {
                        (i as i32).to_le_bytes()
                    });
                }
            }
        }
        files.push((
            Box::leak(format!("cube_{format}.ply").into_boxed_str()),
            ply,
        ));
    }
    for (name, bytes) in files {
        let loaded = load_mesh(&write(name, &bytes), 1.0).unwrap_or_else(|e| panic!("{name}: {e}"));
        let (mesh, r) = repair(&loaded.mesh);
        assert!(r.watertight(), "{name}: {r:?}");
        assert_eq!(mesh.triangles.len(), cube.triangles.len(), "{name}");
        let v = MassProperties::with_mass(&mesh, &r, 1.0).unwrap().volume;
        assert!(close(v, volume, 1e-6), "{name}: {v} vs {volume}");
    }
}

#[test]
fn flipped_and_inside_out_meshes_are_repaired_to_the_original() {
    let original = shapes::bottle();
    let mut damaged = original.clone();
    for t in (0..damaged.triangles.len()).step_by(7) {
        damaged.triangles[t].swap(1, 2);
    }
    let (fixed, r) = repair(&damaged);
    // The walk starts at a flipped triangle, so it flips the rest and turns the whole inside out.
    let damaged_count = damaged.triangles.len().div_ceil(7);
    assert_eq!(
        (r.flipped_triangles, r.inverted_components),
        (damaged.triangles.len() - damaged_count, 1)
    );
    assert_eq!(fixed.triangles.len(), original.triangles.len());
    let volume = |m: &TriangleMesh| {
        MassProperties::with_mass(m, &repair(m).1, 1.0)
            .unwrap()
            .volume
    };
    assert!(close(volume(&fixed), volume(&original), 1e-12));
    for t in 0..fixed.triangles.len() {
        assert!(fixed.face_normal(t).dot(&original.face_normal(t)) > 0.999);
    }
}

#[test]
fn open_meshes_still_answer_closest_points_but_not_volumes() {
    let mut open = shapes::cylinder(0.02, 0.1, 32);
    open.triangles.truncate(open.triangles.len() - 32); // no top cap
    let (mesh, r) = repair(&open);
    assert!(!r.watertight());
    assert_eq!(r.open_edges, 32);
    assert!(matches!(
        MassProperties::with_mass(&mesh, &r, 1.0),
        Err(ObjectError::NotWatertight(_))
    ));
    let shape = ObjectShape::new(mesh, false).unwrap();
    let p = shape.closest_point(&Point3::new(0.05, 0.05, 0.0));
    assert!((p.distance - 0.03).abs() < 1e-3);
    assert!(shape.contains(&Point3::new(0.0, 0.05, 0.0)).is_err());
}

#[test]
fn queries_on_a_sphere_match_geometry() {
    let r = 0.04;
    let (mesh, report) = repaired(&shapes::sphere(r, 64));
    let shape = ObjectShape::new(mesh, report.watertight()).unwrap();
    let centre = Point3::new(0.0, r, 0.0);
    let tessellation = 3e-4 * r * 10.0;
    for p in [
        Point3::new(0.1, 0.02, 0.03),
        Point3::new(0.0, r + 0.01, 0.005),
        Point3::new(-0.02, 0.1, 0.0),
    ] {
        let sd = shape.signed_distance(&p).unwrap();
        assert!(
            (sd - ((p - centre).norm() - r)).abs() < tessellation,
            "{sd}"
        );
        let c = shape.closest_point(&p);
        assert!(
            c.normal.dot(&(c.point - centre).normalize()) > 0.99,
            "outward face normal"
        );
    }
    assert!(shape.signed_distance(&centre).unwrap() < -0.99 * r);
    let hit = shape
        .cast_ray(&Point3::new(0.2, r, 0.0), &-Vector3::x(), 1.0)
        .unwrap();
    assert!((hit.point.x - r).abs() < tessellation && hit.normal.x > 0.99);
    assert!(shape
        .cast_ray(&Point3::new(0.2, r, 0.0), &Vector3::x(), 1.0)
        .is_none());
    // A fingertip sphere 5 mm into the surface, a capsule through it, and a box far away.
    let tip = Collider::Sphere { radius: 0.008 };
    let pose = Isometry3::translation(r + 0.008 - 0.005, r, 0.0);
    assert!((shape.penetration(&tip, &pose) - 0.005).abs() < tessellation);
    let capsule = Collider::Capsule {
        half_length: 0.02,
        radius: 0.005,
    };
    assert!(shape.penetration(&capsule, &Isometry3::translation(0.0, r, 0.0)) > r);
    let far = Collider::Box {
        half_extents: Vector3::new(0.01, 0.01, 0.01),
    };
    assert_eq!(
        shape.penetration(&far, &Isometry3::translation(0.5, 0.0, 0.0)),
        0.0
    );
}

#[test]
fn samples_are_area_uniform_and_deterministic() {
    // Chi-square over the box's six faces (areas 60×40, 60×40, 100×40, ... mm²): 5 degrees of
    // freedom, critical value 20.5 at p = 0.001.
    let (mesh, _) = repaired(&shapes::cuboid(0.05, 0.03, 0.02));
    let n = 60_000;
    let samples = sample_surface(&mesh, n, 42);
    let face = |v: &Vector3<f64>| {
        let k = v.iamax();
        2 * k + usize::from(v[k] > 0.0)
    };
    let mut counts = [0usize; 6];
    for s in &samples {
        counts[face(&s.normal)] += 1;
    }
    let (a, b, c) = (0.1, 0.06, 0.04);
    let areas = [b * c, b * c, a * c, a * c, a * b, a * b];
    let total: f64 = areas.iter().sum();
    let chi2: f64 = (0..6)
        .map(|k| {
            let expected = n as f64 * areas[k] / total;
            (counts[k] as f64 - expected).powi(2) / expected
        })
        .sum();
    assert!(chi2 < 20.5, "chi² = {chi2}, counts {counts:?}");
    assert_eq!(samples, sample_surface(&mesh, n, 42));
    assert_ne!(samples[..10], sample_surface(&mesh, 10, 43)[..]);
    // Every point lies on its triangle's plane.
    for s in samples.iter().take(1000) {
        let [p0, _, _] = mesh.corners(s.triangle);
        assert!((s.point - p0).dot(&s.normal).abs() < 1e-15);
    }
}

#[test]
fn even_samples_are_spread_further_apart_than_random_ones() {
    let mesh = shapes::bottle();
    let closest_pair = |points: &[tendongrasp::object::SurfaceSample]| {
        let mut best = f64::INFINITY;
        for i in 0..points.len() {
            for j in i + 1..points.len() {
                best = best.min((points[i].point - points[j].point).norm());
            }
        }
        best
    };
    let even = sample_even(&mesh, 100, 3);
    let random = sample_surface(&mesh, 100, 3);
    assert_eq!(even.len(), 100);
    assert!(closest_pair(&even) > 3.0 * closest_pair(&random));
    assert_eq!(even, sample_even(&mesh, 100, 3));
}

#[test]
fn bad_mesh_files_are_clear_errors() {
    let cases: Vec<(&str, Vec<u8>, &str)> = vec![
        ("nan.obj", b"v 0 0 0\nv 1 0 0\nv nan 1 0\nf 1 2 3\n".to_vec(), "line 3"),
        ("index.obj", b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n".to_vec(), "line 4"),
        ("empty.obj", b"# nothing\n".to_vec(), "no triangles left"),
        ("words.stl", b"hello world".to_vec(), "header"),
        ("short.stl", b"solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nendloop\nendfacet\n".to_vec(), "line 7"),
        ("inf.stl", b"solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 inf\n".to_vec(), "line 4"),
        ("noend.ply", b"ply\nformat ascii 1.0\nelement vertex 3\n".to_vec(), "end_header"),
        ("huge.ply", b"ply\nformat binary_little_endian 1.0\nelement vertex 99999999999\nproperty float x\nend_header\n".to_vec(), "line 3"),
        ("cut.ply", b"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n".to_vec(), "vertex 2"),
        ("range.ply", b"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 9\n".to_vec(), "triangle 0"),
        ("mesh.xyz", b"1 2 3".to_vec(), "unknown mesh format"),
    ];
    for (name, bytes, expected) in cases {
        let path = write(name, &bytes);
        let e = load_mesh(&path, 1.0).map(|_| ()).unwrap_err().to_string();
        assert!(e.contains(name), "{name}: {e}");
        assert!(
            e.contains(expected),
            "{name}: expected `{expected}` in: {e}"
        );
    }
    assert!(load_mesh(&temp("missing.obj"), 1.0)
        .unwrap_err()
        .to_string()
        .contains("missing.obj"));
    assert!(matches!(
        load_mesh(
            &write("ok.obj", b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"),
            -1.0
        ),
        Err(ObjectError::BadScale(_))
    ));
}

#[test]
fn millimetre_files_are_flagged_and_scaled() {
    let text = shapes::obj_text(&shapes::cuboid(50.0, 30.0, 20.0), "a box in millimetres");
    let path = write("mm.obj", text.as_bytes());
    let loaded = load_mesh(&path, 1.0).unwrap();
    assert!(
        loaded.warnings[0].contains("--scale 0.001"),
        "{:?}",
        loaded.warnings
    );
    let scaled = load_mesh(&path, 0.001).unwrap();
    assert!(scaled.warnings.is_empty());
    assert!((scaled.mesh.diagonal() - shapes::cuboid(0.05, 0.03, 0.02).diagonal()).abs() < 1e-9);
}

#[test]
fn object_commands_print_the_documented_json() {
    let run = |args: &[&str]| {
        std::process::Command::new(env!("CARGO_BIN_EXE_tendongrasp"))
            .args(args)
            .current_dir(env!("CARGO_MANIFEST_DIR"))
            .output()
            .unwrap()
    };
    let out = run(&["object", "info", "objects/box.obj", "--json"]);
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    for field in [
        "vertices",
        "triangles",
        "watertight",
        "surface_area",
        "volume",
        "center_of_mass",
        "bounds",
        "repairs",
    ] {
        assert!(v.get(field).is_some(), "{field}");
    }
    assert!((v["volume"].as_f64().unwrap() - 0.1 * 0.06 * 0.04).abs() < 1e-12);
    assert_eq!(v["watertight"], true);
    let out = run(&[
        "object",
        "sample",
        "objects/mug.obj",
        "--count",
        "5",
        "--seed",
        "2",
        "--json",
    ]);
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["samples"].as_array().unwrap().len(), 5);
    let out = run(&["object", "sample", "objects/mug.obj", "--count", "0"]);
    assert!(!out.status.success());
    let nan = write("cli_nan.obj", b"v 0 0 0\nv 1 0 0\nv nan 1 0\nf 1 2 3\n");
    let out = run(&["object", "info", nan.to_str().unwrap()]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        !out.status.success() && stderr.contains("line 3") && !stderr.contains("panicked"),
        "{stderr}"
    );
    // An open mesh: volume and centre of mass are null.
    let open = write("cli_open.obj", b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    let out = run(&["object", "info", open.to_str().unwrap(), "--json"]);
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!(v["volume"].is_null() && v["center_of_mass"].is_null() && v["watertight"] == false);
}

/// Real scanned meshes from `../shared/reference/objects` (YCB), where present: they load,
/// and the watertight ones give volumes that an independent Monte Carlo estimate confirms.
#[test]
fn ycb_meshes_load_and_their_volumes_check_out() {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../shared/reference/objects/ycb-sim");
    if !dir.is_dir() {
        eprintln!(
            "skipped: {} is absent (reference meshes are not part of the project)",
            dir.display()
        );
        return;
    }
    for name in ["mustard_bottle.obj", "tomato_soup_can.obj", "mug.obj"] {
        let loaded = load_mesh(&dir.join(name), 1.0).unwrap_or_else(|e| panic!("{e}"));
        let (mesh, r) = repair(&loaded.mesh);
        assert!(r.watertight(), "{name}: {r:?}");
        let volume = MassProperties::with_mass(&mesh, &r, 1.0).unwrap().volume;
        let bounds = mesh.bounds();
        let shape = ObjectShape::new(mesh, true).unwrap();
        let (estimate, fraction, sigma) = inside_fraction(&shape, volume, bounds, 20_000, 9);
        assert!(
            (estimate - fraction).abs() < 4.0 * sigma,
            "{name}: {estimate} vs {fraction}"
        );
    }
}

#[test]
fn sphere_and_capsule_contacts_in_closed_form_are_their_segments_nearest_points() {
    use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};
    use parry3d_f64::shape::{Ball, Capsule};
    use rand::{RngExt, SeedableRng};
    use tendongrasp::object::Collider;
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(11);
    let mut compared = 0;
    for _ in 0..600 {
        let mut make = || {
            let radius = rng.random_range(0.002..0.012);
            let half_length = if rng.random_range(0.0..1.0) < 0.3 {
                0.0
            } else {
                rng.random_range(0.005..0.03)
            };
            let pose = Isometry3::from_parts(
                Translation3::from(Vector3::from_fn(|_, _| rng.random_range(-0.03..0.03))),
                UnitQuaternion::from_scaled_axis(Vector3::from_fn(|_, _| {
                    rng.random_range(-3.0..3.0)
                })),
            );
            let collider = if half_length == 0.0 {
                Collider::Sphere { radius }
            } else {
                Collider::Capsule {
                    half_length,
                    radius,
                }
            };
            (collider, pose, radius, half_length)
        };
        let (a, pa, ra, ha) = make();
        let (b, pb, rb, hb) = make();
        let Some(c) = a.contact_with(&pa, &b, &pb, 0.01) else {
            continue;
        };
        let shape = |r: f64, h: f64| -> Box<dyn parry3d_f64::shape::Shape> {
            if h == 0.0 {
                Box::new(Ball::new(r))
            } else {
                Box::new(Capsule::new_z(h, r))
            }
        };
        let reference = parry3d_f64::query::contact(
            &pa,
            shape(ra, ha).as_ref(),
            &pb,
            shape(rb, hb).as_ref(),
            0.01,
        )
        .unwrap()
        .expect("parry finds the same contact");
        // Brute force: the segments sampled at 401 points each (the sampled distance is at
        // most 1e-4 m above the exact one).
        let segment = |pose: &Isometry3<f64>, h: f64| {
            let axis = pose.rotation * Vector3::z() * h;
            let c = pose.translation.vector;
            (0..=400)
                .map(move |k| c - axis + axis * (2.0 * k as f64 / 400.0))
                .collect::<Vec<_>>()
        };
        let (sa, sb) = (segment(&pa, ha), segment(&pb, hb));
        let brute = sa
            .iter()
            .flat_map(|x| sb.iter().map(move |y| (x - y).norm()))
            .fold(f64::INFINITY, f64::min)
            - ra
            - rb;
        assert!(
            c.distance <= brute + 1e-12 && brute - c.distance < 1e-4,
            "closed form {} against sampled {brute}",
            c.distance
        );
        // parry's GJK agrees to its own accuracy.
        assert!((c.distance - reference.dist).abs() < 2e-5);
        // The points are the distance apart along the normal (parallel segments have many
        // nearest pairs, so the points themselves need not be parry's).
        assert!((c.normal.norm() - 1.0).abs() < 1e-12);
        let apart = (c.other_point - c.point) - c.normal * c.distance;
        assert!(apart.norm() < 1e-9, "{apart:?}");
        compared += 1;
    }
    assert!(compared > 60, "{compared} pairs compared");
}
