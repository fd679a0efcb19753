//! Hostile meshes, tasks, problem files and paths: endless files stop at a size limit, errors
//! never quote a file that is not of the expected kind, meaningless values are refused, and
//! messages name the file, the line and the field.

mod common;

use common::{tendongrasp, write_file as write};
use nalgebra::{Isometry3, Point3, Vector3};
use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use tendongrasp::object::{load_mesh, Collider, ObjectShape, TriangleMesh};
use tendongrasp::task::Task;

fn folder(test: &str) -> PathBuf {
    common::scratch_folder(&format!("hostile-files-{test}"))
}

/// The command fails with a message (exit 1, not a panic's 101) containing every one of
/// `words`; returns the message.
fn fails_with(out: &Output, words: &[&str]) -> String {
    let stderr = String::from_utf8_lossy(&out.stderr).to_string();
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    for w in words {
        assert!(stderr.contains(w), "expected `{w}` in: {stderr}");
    }
    assert!(!stderr.contains("internal error"), "{stderr}");
    stderr
}

/// Loading the mesh fails with an error naming the file and containing `words`.
fn mesh_fails(path: &Path, words: &[&str]) {
    let e = load_mesh(path, 1.0).map(|_| ()).unwrap_err().to_string();
    let name = path.file_name().unwrap().to_str().unwrap();
    assert!(e.contains(name), "expected the file name in: {e}");
    for w in words {
        assert!(e.contains(w), "expected `{w}` in: {e}");
    }
}

#[cfg(target_os = "linux")]
#[test]
fn endless_files_stop_at_the_size_limit() {
    let dir = folder("endless");
    let zero = |name: &str| {
        let link = dir.join(name);
        let _ = std::fs::remove_file(&link);
        std::os::unix::fs::symlink("/dev/zero", &link).unwrap();
        link
    };
    fails_with(
        &tendongrasp(&["hand", "info", "/dev/zero"]),
        &["/dev/zero", "larger than"],
    );
    let mesh = zero("zero.obj");
    fails_with(
        &tendongrasp(&["object", "info", mesh.to_str().unwrap()]),
        &["zero.obj", "larger than", "a mesh"],
    );
    let task = zero("zero.toml");
    fails_with(
        &tendongrasp(&[
            "score",
            "--grasp",
            "grasps/shadow_pinch_bottle.json",
            "--task",
            task.to_str().unwrap(),
        ]),
        &["zero.toml", "larger than", "a task file"],
    );
    fails_with(
        &tendongrasp(&["solve", "/dev/zero"]),
        &["/dev/zero", "larger than"],
    );
}

#[test]
fn sampling_counts_are_capped() {
    let out = tendongrasp(&[
        "object",
        "sample",
        "objects/sphere.obj",
        "--count",
        "20000",
        "--even",
    ]);
    fails_with(&out, &["--count", "5000", "--even"]);
    let out = tendongrasp(&[
        "object",
        "sample",
        "objects/sphere.obj",
        "--count",
        "2000000",
    ]);
    fails_with(&out, &["--count", "1000000"]);
    let out = tendongrasp(&[
        "object",
        "sample",
        "objects/sphere.obj",
        "--count",
        "3",
        "--json",
    ]);
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["samples"].as_array().unwrap().len(), 3);
}

#[test]
fn errors_never_quote_a_file_of_another_kind() {
    let dir = folder("leak");
    let secret = "AKIAIOSFODNN7EXAMPLESECRET";
    let credentials = write(
        &dir,
        "credentials",
        format!("[default]\naws_secret_access_key = {secret}\n"),
    );
    let quoted = write(
        &dir,
        "quoted",
        format!("[default]\naws_secret_access_key = \"{secret}\"\n"),
    );
    let grasp: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string("grasps/shadow_pinch_bottle.json").unwrap())
            .unwrap();
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    for (name, task, words) in [
        (
            "unquoted",
            &credentials,
            vec!["credentials", "line 2, column 25"],
        ),
        (
            "quoted",
            &quoted,
            vec!["quoted", "line 1", "unknown key `default`"],
        ),
    ] {
        let mut g = grasp.clone();
        g["task"] = task.to_str().unwrap().into();
        g["hand"] = root.join("hands/shadow_hand.xml").to_str().unwrap().into();
        g["object"] = root.join("objects/bottle.obj").to_str().unwrap().into();
        let path = write(&dir, &format!("{name}.json"), g.to_string());
        let stderr = fails_with(
            &tendongrasp(&["score", "--grasp", path.to_str().unwrap()]),
            &words,
        );
        assert!(
            !stderr.contains(secret) && !stderr.contains("aws_secret"),
            "{stderr}"
        );
    }
    // A problem file's wrong-typed value is named by its field, not quoted.
    let problem = write(
        &dir,
        "problem.json",
        format!("{{\"contacts\": \"{secret}\", \"task\": []}}"),
    );
    let stderr = fails_with(
        &tendongrasp(&["solve", problem.to_str().unwrap()]),
        &["contacts", "a string"],
    );
    assert!(!stderr.contains(secret), "{stderr}");
    // Neither does a hand file that is no XML, nor a mesh.
    let stderr = fails_with(
        &tendongrasp(&["hand", "info", credentials.to_str().unwrap()]),
        &["credentials"],
    );
    assert!(!stderr.contains(secret), "{stderr}");
    let obj = write(&dir, "secret.obj", format!("v {secret} 0 0\n"));
    let stderr = fails_with(
        &tendongrasp(&["object", "info", obj.to_str().unwrap()]),
        &["secret.obj", "line 1"],
    );
    assert!(!stderr.contains(secret), "{stderr}");
}

#[test]
fn meshes_without_a_surface_and_overflowing_values_are_refused() {
    let dir = folder("meaningless");
    let cases: [(&str, &str, &[&str]); 4] = [
        (
            "same.obj",
            "v 1 1 1\nv 1 1 1\nv 1 1 1\nf 1 2 3\nf 3 2 1\n",
            &["no triangles left"],
        ),
        (
            "line.obj",
            "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n",
            &["no triangles left"],
        ),
        (
            "edges.obj",
            "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\nf 2 3\n",
            &["line 4", "at least 3 vertices"],
        ),
        (
            "huge.obj",
            "v 0 0 0\nv 1e200 0 0\nv 0 1 0\nf 1 2 3\n",
            &["line 2", "beyond", "scale"],
        ),
    ];
    for (name, text, words) in cases {
        let path = write(&dir, name, text);
        mesh_fails(&path, words);
        fails_with(
            &tendongrasp(&["object", "info", path.to_str().unwrap()]),
            words,
        );
    }
    // Queries never hand parry a point it cannot square, nor a collider that is no number.
    let mesh = load_mesh(&PathBuf::from("objects/sphere.obj"), 1.0)
        .unwrap()
        .mesh;
    let (mesh, report) = tendongrasp::object::repair(&mesh);
    let shape = ObjectShape::new(mesh, report.watertight()).unwrap();
    for p in [
        Point3::new(1e200, 0.0, 0.0),
        Point3::new(f64::NAN, 0.0, 0.0),
    ] {
        let _ = shape.closest_point(&p);
        let _ = shape.signed_distance(&p);
        let _ = shape.cast_ray(&p, &Vector3::x(), 1.0);
    }
    let far = Isometry3::translation(1e200, 0.0, 0.0);
    let sphere = Collider::Sphere { radius: 0.01 };
    assert!(shape.nearest_contact(&sphere, &far, 0.001).is_none());
    assert_eq!(
        shape.penetration(
            &Collider::Sphere { radius: f64::NAN },
            &Isometry3::identity()
        ),
        0.0
    );
    assert!(ObjectShape::new(
        TriangleMesh {
            vertices: vec![],
            triangles: vec![]
        },
        true
    )
    .is_err());

    // A task wrench whose norm overflows and a friction far beyond any material are errors,
    // not "unbounded: the contact has no max_normal_force cap".
    let bottle = std::fs::read_to_string("problems/bottle_abstract.json").unwrap();
    for (name, from, to, field) in [
        ("wrench.json", "[0, 10, 0]", "[0, 1e308, 0]", "line"),
        ("mu.json", "\"friction\": 0.8", "\"friction\": 1e13", "line"),
        (
            "mu3.json",
            "\"friction\": 0.8",
            "\"friction\": 5000",
            "contacts[0].friction",
        ),
        ("cap.json", "13.94", "2e12", "line"),
    ] {
        let path = write(&dir, name, bottle.replacen(from, to, 1));
        fails_with(
            &tendongrasp(&["solve", path.to_str().unwrap()]),
            &[name, field],
        );
    }
    let e = Task::parse("wrenches = [[1e300, 0, 0]]", "t.toml")
        .unwrap_err()
        .to_string();
    assert!(e.contains("wrenches[0]") && e.contains("beyond"), "{e}");
}

#[test]
fn a_subnormal_coordinate_does_not_break_the_bvh() {
    // Found by fuzzing: a vertex at y = 1e-320 beside vertices at y = 0 made parry's BVH build
    // index out of bounds (it bins by 8 / the extent of the triangles' centres).
    let path = PathBuf::from("tests/data/fuzz/found/subnormal_coordinate.obj");
    let mesh = load_mesh(&path, 1.0).unwrap().mesh;
    let (mesh, report) = tendongrasp::object::repair(&mesh);
    let shape = ObjectShape::new(mesh, report.watertight()).unwrap();
    let p = shape.closest_point(&Point3::new(0.0, 0.1, 0.0));
    assert!(p.distance.is_finite());
    // A mesh smaller than a micrometre is refused, at load and as an object.
    let dir = folder("tiny");
    let tiny = write(
        &dir,
        "tiny.obj",
        "v 0 0 0\nv 1e-9 0 0\nv 0 1e-9 0\nf 1 2 3\n",
    );
    mesh_fails(&tiny, &["bounds", "across", "scale"]);
}

/// `solve PATH --json --backend BACKEND`, which must succeed: its JSON result.
fn solve_json(path: &Path, backend: &str) -> serde_json::Value {
    let out = tendongrasp(&[
        "solve",
        path.to_str().unwrap(),
        "--json",
        "--backend",
        backend,
    ]);
    assert!(
        out.status.success(),
        "{backend}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

#[test]
fn clarabel_is_right_for_caps_of_a_billion_newtons() {
    let dir = folder("clarabel");
    let bottle = std::fs::read_to_string("problems/bottle_abstract.json").unwrap();
    let path = write(&dir, "big.json", bottle.replace("13.94", "1e9"));
    for backend in ["simplex", "clarabel"] {
        let v = solve_json(&path, backend);
        // Along ±x one contact pushes with its full cap: α = 1e9.
        for d in [1, 2] {
            let alpha = v["directions"][d]["alpha"].as_f64().unwrap();
            assert!((alpha - 1e9).abs() <= 1e-5 * 1e9, "{backend}: α = {alpha}");
        }
        let q = v["quality"].as_f64().unwrap();
        assert!(
            (q - 2.0 * 0.8 * 1e9 / 10.0).abs() <= 1e-5 * q,
            "{backend}: Q = {q}"
        );
    }
    // Caps nine orders of magnitude apart (found by fuzzing: clarabel said α = 23.5 along +x,
    // where only the 13.94 N contact pushes).
    let path = write(
        &dir,
        "mixed.json",
        bottle.replacen("13.94", "4294967296", 1),
    );
    for backend in ["simplex", "clarabel"] {
        let v = solve_json(&path, backend);
        let alpha = v["directions"][1]["alpha"].as_f64().unwrap();
        assert!((alpha - 13.94).abs() <= 1e-6, "{backend}: α = {alpha}");
    }
}

#[test]
fn messages_name_the_line_and_the_field() {
    let dir = folder("messages");
    let cases: [(&str, &[u8], &[&str]); 5] = [
        ("latin1.obj", b"# caf\xe9\nv 0 0 0\nv 1 0 0\nv 0 1 \xe9\nf 1 2 3\n", &["line 4", "not UTF-8"]),
        ("face.obj", b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 9\n", &["line 5", "corner 3"]),
        (
            "noz.ply",
            b"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0\n1 0\n0 1\n3 0 1 2\n",
            &["header", "no `z` property"],
        ),
        ("nan.stl", b"solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 nan\n", &["line 4", "coordinate 3"]),
        ("count.msh", &[0xff, 0xff, 0xff, 0xff, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0], &["header", "non-negative"]),
    ];
    for (name, bytes, words) in cases {
        mesh_fails(&write(&dir, name, bytes), words);
    }
    // The millimetre warning prints a short number.
    let mm = write(
        &dir,
        "mm.obj",
        "v 0 0 0\nv 1234.56789 0 0\nv 0 1 0\nf 1 2 3\n",
    );
    let out = tendongrasp(&["object", "info", mm.to_str().unwrap()]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.contains("1234.6 m across"), "{stderr}");
    // A misspelt task key is named, at its line.
    let e = Task::parse("frame = \"object\"\nwrenchs = [[1, 0, 0]]", "typo.toml")
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("typo.toml: line 2") && e.contains("`wrenchs`"),
        "{e}"
    );
    // An error's text is printed once.
    let bad = write(
        &dir,
        "bad.xml",
        "<mujoco><worldbody><body><joint range=\"2 1\"/></body></worldbody></mujoco>",
    );
    let stderr = fails_with(
        &tendongrasp(&["hand", "info", bad.to_str().unwrap()]),
        &["range"],
    );
    assert_eq!(stderr.matches("exceeds").count(), 1, "{stderr}");
}

/// Copies the bundled Shadow hand, bottle, support task and pinch grasp (with its targets) into `dir`, laid
/// out as in the project, and returns the grasp's path.
fn pinch_copy(dir: &Path) -> PathBuf {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    for (folder, name) in [
        ("hands", "shadow_hand.xml"),
        ("objects", "bottle.obj"),
        ("objects", "bottle.json"),
        ("grasps", "shadow_pinch_bottle.json"),
        ("grasps", "shadow_pinch_bottle.targets.json"),
        ("tasks", "support.toml"),
    ] {
        std::fs::create_dir_all(dir.join(folder)).unwrap();
        std::fs::copy(root.join(folder).join(name), dir.join(folder).join(name)).unwrap();
    }
    dir.join("grasps/shadow_pinch_bottle.json")
}

#[test]
fn no_output_is_written_over_a_file_the_command_read() {
    let dir = folder("read-inputs");
    let grasp = pinch_copy(&dir);
    let hand = dir.join("hands/shadow_hand.xml");
    let sidecar = write(
        &dir.join("hands"),
        "shadow_hand.passive.json",
        "{\"rigid\": []}",
    );
    let object = dir.join("objects/bottle.obj");
    let before: Vec<Vec<u8>> = [&hand, &sidecar, &object]
        .iter()
        .map(|p| std::fs::read(p).unwrap())
        .collect();
    let s = |p: &Path| p.to_str().unwrap().to_string();
    // Files no flag names: the hand's sidecar, the grasp file's hand and object.
    let fit = |out: &Path| {
        tendongrasp(&[
            "fit",
            "--hand",
            &s(&hand),
            "--object",
            &s(&object),
            "--targets",
            &s(&dir.join("grasps/shadow_pinch_bottle.targets.json")),
            "--out",
            &s(out),
            "--force",
        ])
    };
    fails_with(&fit(&sidecar), &["shadow_hand.passive.json", "an input"]);
    for target in [&hand, &object] {
        let plot = tendongrasp(&[
            "forces",
            "--grasp",
            &s(&grasp),
            "--plot",
            &s(target),
            "--force",
        ]);
        fails_with(&plot, &["an input"]);
    }
    let after: Vec<Vec<u8>> = [&hand, &sidecar, &object]
        .iter()
        .map(|p| std::fs::read(p).unwrap())
        .collect();
    assert!(before == after, "an input was overwritten");
}

#[cfg(target_os = "linux")]
#[test]
fn pipes_and_devices_are_neither_read_nor_replaced() {
    let dir = folder("special");
    let fifo = dir.join("fifo");
    let made = Command::new("mkfifo").arg(&fifo).status();
    if !made.is_ok_and(|s| s.success()) {
        eprintln!("skipped: mkfifo is not available");
        return;
    }
    // A pipe with no writer: refused at once, not waited on.
    let out = tendongrasp(&["hand", "info", fifo.to_str().unwrap()]);
    fails_with(&out, &["fifo", "named pipe"]);
    // Output over a pipe: refused, and the pipe stays a pipe.
    let grasp = pinch_copy(&dir);
    let out = tendongrasp(&[
        "forces",
        "--grasp",
        grasp.to_str().unwrap(),
        "--plot",
        fifo.to_str().unwrap(),
        "--force",
    ]);
    fails_with(&out, &["not a regular file"]);
    use std::os::unix::fs::FileTypeExt;
    assert!(std::fs::metadata(&fifo).unwrap().file_type().is_fifo());
}

#[test]
fn grasp_files_name_the_field_that_is_wrong() {
    let dir = folder("grasp-fields");
    let grasp = pinch_copy(&dir);
    let original: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&grasp).unwrap()).unwrap();
    let variant = |name: &str, edit: &dyn Fn(&mut serde_json::Value)| {
        let mut g = original.clone();
        edit(&mut g);
        write(&dir.join("grasps"), name, g.to_string())
    };
    let score = |path: &Path| tendongrasp(&["score", "--grasp", path.to_str().unwrap()]);
    // Paths the grasp file names: the file and the field.
    for (field, value) in [
        ("hand", "../hands/nosuch.xml"),
        ("object", ""),
        ("task", "nosuch.toml"),
    ] {
        let g = variant(&format!("missing-{field}.json"), &|g| {
            g[field] = value.into()
        });
        fails_with(&score(&g), &[&format!("missing-{field}.json"), field]);
    }
    // A pad of another body, and scores that are not scores.
    let g = variant("pad.json", &|g| {
        g["contacts"][0]["pad"] = "th_distal_pad".into()
    });
    fails_with(
        &score(&g),
        &["contacts[0].pad", "th_distal_pad", "rh_thdistal"],
    );
    for (name, scores) in [
        ("scores-text.json", serde_json::json!("bad")),
        ("scores-list.json", serde_json::json!([])),
        ("scores-quality.json", serde_json::json!({"quality": "x"})),
    ] {
        let g = variant(name, &|g| g["scores"] = scores.clone());
        fails_with(&score(&g), &[name, "scores"]);
    }
    let g = variant("friction.json", &|g| g["metric"]["friction"] = 1e12.into());
    fails_with(&score(&g), &["friction.json", "metric.friction", "1e3"]);
    // A contact 10 m away: scored, with warnings naming the contact.
    let g = variant("far.json", &|g| g["contacts"][0]["point"][0] = 10.0.into());
    let out = score(&g);
    assert_eq!(out.status.code(), Some(0));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains("contacts[0]: the point is")
            && stderr.contains("from the object's surface"),
        "{stderr}"
    );
    // The bundled grasp itself draws no warning.
    assert!(score(&grasp).stderr.is_empty());
}

#[test]
fn transmissions_beyond_the_solvers_force_scale_are_refused() {
    // The two-link finger with its torques (or lever arms) scaled until forces of 2e9 N: the
    // simplex once called directions unbounded there and clarabel failed.
    let dir = folder("force-scale");
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let original: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(root.join("problems/two_link_finger.json")).unwrap(),
    )
    .unwrap();
    let scaled = |field: &str, factor: f64| {
        let mut p = original.clone();
        let m = if field == "jacobian" {
            &mut p["jacobian"]
        } else {
            &mut p["actuation"]["matrix"]
        };
        for row in m.as_array_mut().unwrap() {
            for x in row.as_array_mut().unwrap() {
                *x = (x.as_f64().unwrap() * factor).into();
            }
        }
        p.to_string()
    };
    for (name, text) in [
        ("torques.json", scaled("matrix", 1e8)),
        ("levers.json", scaled("jacobian", 1e-8)),
    ] {
        let path = write(&dir, name, text);
        for backend in ["simplex", "clarabel"] {
            let out = tendongrasp(&["solve", path.to_str().unwrap(), "--backend", backend]);
            fails_with(&out, &[name, "actuation.matrix", "N·m and m"]);
        }
    }
    // At forces of 2e6 N both back ends agree.
    let path = write(&dir, "1e5.json", scaled("matrix", 1e5));
    let q = |backend: &str| {
        solve_json(&path, backend)["directions"]
            .as_array()
            .unwrap()
            .iter()
            .map(|d| d["alpha"].as_f64().unwrap_or(f64::NAN))
            .collect::<Vec<_>>()
    };
    let (s, c) = (q("simplex"), q("clarabel"));
    // Within 1e-6 of the problem's force scale (the largest α).
    let scale = s.iter().fold(0.0f64, |m, a| m.max(a.abs()));
    assert!(scale > 1e6, "{s:?}");
    for (a, b) in s.iter().zip(&c) {
        assert!((a - b).abs() <= 1e-6 * scale, "{s:?} {c:?}");
    }
}

#[test]
fn clarabel_never_reports_an_optimum_past_a_strong_actuators_bound() {
    // Found by fuzzing: a fourth actuator of 56,388 N·m per unit with bounds [0, 73,295]. Along
    // the third direction the exact α is 17.84 (the simplex; a closed form holds a3 = 0);
    // clarabel reported 38.64 as optimal with a3 = −2e-5, a violation of a millionth of its
    // bound and of a newton-metre in torque.
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data/fuzz/found/knife_edge_activation.json");
    let alpha = |backend: &str| solve_json(&path, backend)["directions"][2]["alpha"].as_f64();
    let exact = alpha("simplex").unwrap();
    assert!((exact - 17.837756).abs() < 1e-5, "{exact}");
    if let Some(a) = alpha("clarabel") {
        assert!(
            (a - exact).abs() <= 1e-4 * exact,
            "clarabel: {a}, exact {exact}"
        );
    }
}
