//! Posed grasps: the bundled Shadow pinch scored end to end against the same problem written as
//! a raw `solve` file, its extreme forces against the abstract model's closed forms, contact
//! detection and penetration, and bad grasp files.

mod common;

use nalgebra::{Isometry3, Translation3, Vector3};
use serde_json::{json, Value};
use std::path::{Path, PathBuf};
use std::process::Command;
use tendongrasp::grasp::{detect_contacts, max_penetration, GraspFile, Scene};

fn project() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn pinch() -> PathBuf {
    project().join("grasps/shadow_pinch_bottle.json")
}

fn run(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_tendongrasp"))
        .args(args)
        .output()
        .unwrap()
}

fn json_of(out: &std::process::Output) -> Value {
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join(format!("tendongrasp-grasp-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

/// The raw `solve` problem of a posed grasp, built from the hand module's primitives only:
/// `J` rows `R_base J_p(p)` per contact (and `nᵀ R_base J_ω` for a soft one), `M` columns `s F m_a` from the actuators' moments and
/// force limits (activations in [0, 1] for pulling tendons, [−1, 1] for motors), and the
/// reaction of the J1 ≤ J2 stop the bundled hand declares, for every finger at J1 = J2 (a stop
/// has no limit; the raw format's bounds are finite, so 1000 N·m, far above any reaction here).
fn raw_problem(
    scene: &Scene,
    contacts: &[(String, [f64; 3], [f64; 3])],
    torsional_friction: f64,
    task: &[[f64; 6]],
) -> Value {
    let model = &scene.world.hand;
    let r = scene.base_pose.rotation;
    let mut jacobian: Vec<Vec<f64>> = Vec::new();
    let mut rows = [Vec::new(), Vec::new(), Vec::new()];
    for (body, point, normal) in contacts {
        let b = model.body(body).unwrap();
        let p = scene
            .base_pose
            .inverse_transform_point(&(*point).into())
            .coords;
        scene.state.point_jacobian(model, b, &p, &mut rows);
        for k in 0..3 {
            jacobian.push(
                (0..model.nv)
                    .map(|d| (r * Vector3::new(rows[0][d], rows[1][d], rows[2][d]))[k])
                    .collect(),
            );
        }
        if torsional_friction > 0.0 {
            // A soft contact's row: the body's angular velocity along the normal.
            let mut row = vec![0.0; model.nv];
            scene.state.for_each_angular_column(model, b, |d, w| {
                row[d] = Vector3::from(*normal).dot(&(r * w));
            });
            jacobian.push(row);
        }
    }
    let mut columns: Vec<Vec<f64>> = Vec::new();
    let (mut lower, mut upper) = (Vec::new(), Vec::new());
    let mut moment = vec![0.0; model.nv];
    for (a, actuator) in model.actuators.iter().enumerate() {
        let [lo, hi] = actuator.force_limits().unwrap();
        let f = lo.abs().max(hi.abs());
        let s = if hi <= 0.0 { -1.0 } else { 1.0 };
        scene.state.actuator_moment(model, a, &mut moment);
        columns.push(moment.iter().map(|m| s * f * m).collect());
        let (x, y) = (s * lo / f, s * hi / f);
        lower.push(x.min(y));
        upper.push(x.max(y));
    }
    for finger in ["FF", "MF", "RF", "LF"] {
        let j = |n: usize| model.joint(&format!("rh_{finger}J{n}")).unwrap();
        let (q1, q2) = (
            scene.state.qpos[model.joints[j(1)].qpos_address],
            scene.state.qpos[model.joints[j(2)].qpos_address],
        );
        if q2 - q1 <= 1e-4 {
            let mut c = vec![0.0; model.nv];
            c[model.joints[j(1)].dof_address] = -1000.0;
            c[model.joints[j(2)].dof_address] = 1000.0;
            columns.push(c);
            lower.push(0.0);
            upper.push(1.0);
        }
    }
    let matrix: Vec<Vec<f64>> = (0..model.nv)
        .map(|d| columns.iter().map(|c| c[d]).collect())
        .collect();
    json!({
        "wrench_origin": scene.center_of_mass_in_scene().as_slice(),
        "friction_model": "pyramid",
        "pyramid_sides": 8,
        "contacts": contacts.iter().map(|(_, p, n)| json!({"position": p, "normal": n, "friction": 0.8, "torsional_friction": torsional_friction})).collect::<Vec<_>>(),
        "jacobian": jacobian,
        "actuation": {"matrix": matrix, "lower": lower, "upper": upper},
        "task": task,
    })
}

fn pinch_contacts(grasp: &GraspFile) -> Vec<(String, [f64; 3], [f64; 3])> {
    grasp
        .contacts
        .as_ref()
        .unwrap()
        .iter()
        .map(|c| (c.body.clone(), c.point, c.normal))
        .collect()
}

#[test]
fn shadow_pinch_scores_the_same_end_to_end_and_as_a_raw_problem() {
    let grasp = GraspFile::read(&pinch()).unwrap();
    let scene = Scene::load(&pinch(), &grasp, None, None).unwrap();
    // The paper's task (a): 10 N along +y, 1 N disturbances.
    let task: Vec<[f64; 6]> = common::support_task()
        .iter()
        .map(|w| [w[0], w[1], w[2], w[3], w[4], w[5]])
        .collect();
    // Point contacts, then soft contacts with γ = 5 mm (the file's metric).
    for gamma in [0.0, 0.005] {
        let grasp_path = if gamma == 0.005 {
            pinch()
        } else {
            altered("point.json", |v| {
                v["metric"]["torsional_friction"] = json!(gamma)
            })
        };
        let raw = scratch("pinch_raw.json");
        let problem = raw_problem(&scene, &pinch_contacts(&grasp), gamma, &task);
        std::fs::write(&raw, problem.to_string()).unwrap();
        let solved = json_of(&run(&["solve", raw.to_str().unwrap(), "--json"]));
        let scored = json_of(&run(&[
            "score",
            "--grasp",
            grasp_path.to_str().unwrap(),
            "--task",
            project().join("tasks/support.toml").to_str().unwrap(),
            "--json",
        ]));
        same_scores(&solved, &scored);
        assert_eq!(scored["contacts"].as_array().unwrap().len(), 2);
        assert!(scored["penetration"].as_f64().unwrap() < 1e-6);
    }
}

/// `solve`'s and `score`'s results agree: Q, and α for every task wrench (matched by value:
/// tasks/support.toml lists the wrenches in another order).
fn same_scores(solved: &Value, scored: &Value) {
    let (q1, q2) = (
        solved["quality"].as_f64().unwrap(),
        scored["quality"].as_f64().unwrap(),
    );
    assert!(q1 > 1.0, "the pinch holds the bottle: Q = {q1}");
    assert!(
        (q1 - q2).abs() <= 1e-9 * q1,
        "solve {q1} against score {q2}"
    );
    let directions = |v: &Value| -> Vec<(Vec<f64>, f64)> {
        v["directions"]
            .as_array()
            .unwrap()
            .iter()
            .map(|d| {
                let t: Vec<f64> = serde_json::from_value(d["task"].clone()).unwrap();
                (t, d["alpha"].as_f64().unwrap())
            })
            .collect()
    };
    let scored_directions = directions(scored);
    for (task, a) in directions(solved) {
        let (_, b) = scored_directions
            .iter()
            .find(|(t, _)| t.iter().zip(&task).all(|(x, y)| (x - y).abs() < 1e-12))
            .unwrap_or_else(|| panic!("{task:?} is not in the scored task"));
        assert!(
            (a - b).abs() <= 1e-9 * a.max(1.0),
            "{task:?}: {a} against {b}"
        );
    }
}

#[test]
fn bundled_grasp_scores_are_what_score_computes() {
    let grasp: Value = serde_json::from_str(&std::fs::read_to_string(pinch()).unwrap()).unwrap();
    let scored = json_of(&run(&[
        "score",
        "--grasp",
        pinch().to_str().unwrap(),
        "--json",
    ]));
    let recorded = &grasp["scores"];
    for field in ["quality", "penetration"] {
        let (a, b) = (
            recorded[field].as_f64().unwrap(),
            scored[field].as_f64().unwrap(),
        );
        assert!(
            (a - b).abs() <= 1e-9 * a.abs().max(1e-3),
            "{field}: {a} recorded, {b} now"
        );
    }
    assert_eq!(recorded["limiting_task"], scored["limiting_task"]);
    assert_eq!(
        recorded["directions"].as_array().unwrap().len(),
        scored["directions"].as_array().unwrap().len()
    );
}

#[test]
fn shadow_pinch_extreme_forces_against_the_abstract_closed_forms() {
    let out = json_of(&run(&[
        "forces",
        "--grasp",
        pinch().to_str().unwrap(),
        "--json",
    ]));
    let force = |model: &str, dir: &str| {
        out["forces"]
            .as_array()
            .unwrap()
            .iter()
            .find(|r| r["direction"] == dir)
            .unwrap()[model]
            .as_f64()
            .unwrap()
    };
    // Abstract contacts across the bottle (normals ±x, μ = 0.8, N = 13.94 N): N along ±x,
    // 2μN along ±y and ±z, the paper's symmetric values.
    let n = 13.94;
    for (dir, want) in [
        ("+x", n),
        ("-x", n),
        ("+y", 2.0 * 0.8 * n),
        ("-y", 2.0 * 0.8 * n),
        ("+z", 2.0 * 0.8 * n),
        ("-z", 2.0 * 0.8 * n),
    ] {
        let got = force("abstract", dir);
        assert!(
            (got - want).abs() < 1e-6 * want,
            "abstract {dir}: {got} against {want}"
        );
    }
    // The Shadow hand (antagonistic pairs with equal limits) pushes every way, and each pair of
    // opposite directions is within a factor of two; it is not exactly symmetric, because the
    // squeeze that friction needs loads the same joints in both directions (measured: ±y 50.8
    // and 53.7 N, ±z 55.7 and 33.5 N).
    for axis in ["x", "y", "z"] {
        let (p, m) = (
            force("hand", &format!("+{axis}")),
            force("hand", &format!("-{axis}")),
        );
        assert!(p > 10.0 && m > 10.0, "{axis}: {p} {m}");
        assert!(p.max(m) / p.min(m) < 2.0, "{axis}: {p} {m}");
    }
    // The plot is an SVG with one bar per direction and model.
    let plot = scratch("forces.svg");
    let _ = std::fs::remove_file(&plot);
    let out = run(&[
        "forces",
        "--grasp",
        pinch().to_str().unwrap(),
        "--plot",
        plot.to_str().unwrap(),
    ]);
    assert!(out.status.success());
    let svg = std::fs::read_to_string(&plot).unwrap();
    assert!(svg.starts_with("<svg") && svg.matches("<rect x=").count() >= 12 + 2);
    roxmltree::Document::parse(&svg).expect("the plot is well-formed XML");
    // An existing plot is not overwritten without --force.
    let again = run(&[
        "forces",
        "--grasp",
        pinch().to_str().unwrap(),
        "--plot",
        plot.to_str().unwrap(),
    ]);
    assert!(!again.status.success() && String::from_utf8_lossy(&again.stderr).contains("--force"));
}

#[test]
fn contacts_are_detected_at_the_fitted_pads_and_penetration_is_measured() {
    let mut grasp = GraspFile::read(&pinch()).unwrap();
    grasp.contacts = None;
    let mut scene = Scene::load(&pinch(), &grasp, None, None).unwrap();
    let found = detect_contacts(&scene, 1e-3);
    let pads: Vec<&str> = found.iter().filter_map(|c| c.pad.as_deref()).collect();
    assert_eq!(found.len(), 2, "{found:?}");
    assert!(pads.contains(&"ff_distal_pad") && pads.contains(&"th_distal_pad"));
    for c in &found {
        // On the bottle's surface (radius 32.5 mm at its vertices) with a face normal into it.
        assert!((c.point.x.abs() - 0.0325).abs() < 1e-4, "{:?}", c.point);
        assert!(c.normal.x * c.point.x < 0.0 && (c.normal.norm() - 1.0).abs() < 1e-12);
        assert!(c.depth.abs() < 1e-6, "{}", c.depth);
    }
    assert!(max_penetration(&scene) < 1e-6);
    // Pushing the whole hand 2 mm along the finger's contact normal sinks its pad 2 mm in.
    let push = found
        .iter()
        .find(|c| c.pad.as_deref() == Some("ff_distal_pad"))
        .unwrap()
        .normal
        * 0.002;
    scene.base_pose =
        Isometry3::from_parts(Translation3::from(push), Default::default()) * scene.base_pose;
    let depth = max_penetration(&scene);
    assert!((depth - 0.002).abs() < 2e-4, "{depth}");
    let deeper = detect_contacts(&scene, 1e-3);
    assert!(
        deeper.iter().any(|c| (c.depth - 0.002).abs() < 2e-4),
        "{deeper:?}"
    );
}

/// A copy of the bundled pinch with one change, written next to the original's folder so that
/// its relative paths still resolve.
fn altered(name: &str, change: impl FnOnce(&mut Value)) -> PathBuf {
    let mut v: Value = serde_json::from_str(&std::fs::read_to_string(pinch()).unwrap()).unwrap();
    let project = project();
    v["hand"] = json!(project.join("hands/shadow_hand.xml"));
    v["object"] = json!(project.join("objects/bottle.obj"));
    v["task"] = json!(project.join("tasks/support.toml"));
    change(&mut v);
    let path = scratch(name);
    std::fs::write(&path, v.to_string()).unwrap();
    path
}

fn fails_naming(args: &[&str], words: &[&str]) {
    let out = run(args);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success(), "{args:?} succeeded");
    assert!(
        !stderr.contains("panicked") && !stderr.contains("internal error"),
        "{stderr}"
    );
    for w in words {
        assert!(stderr.contains(w), "{args:?}: `{w}` not in {stderr}");
    }
}

fn score_args(path: &Path) -> Vec<String> {
    vec!["score".into(), "--grasp".into(), path.display().to_string()]
}

#[test]
fn bad_grasps_are_clear_errors() {
    let check = |path: PathBuf, words: &[&str]| {
        let args = score_args(&path);
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        fails_naming(&args, words);
    };
    check(
        altered("unknown_joint.json", |v| {
            v["joints"]["rh_FFJ9"] = json!(0.1)
        }),
        &["joints.rh_FFJ9", "no joint"],
    );
    check(
        altered("unknown_body.json", |v| {
            v["contacts"][0]["body"] = json!("rh_nowhere")
        }),
        &["contacts[0].body", "rh_nowhere"],
    );
    check(
        altered("quaternion.json", |v| {
            v["object_pose"]["quaternion"] = json!([1.0, 0.1, 0.0, 0.0])
        }),
        &["object_pose.quaternion", "unit quaternion"],
    );
    check(
        altered("nan.json", |v| v["base_pose"]["position"][0] = json!("NaN")),
        &["base_pose.position"],
    );
    check(
        altered("no_hand.json", |v| {
            v["hand"] = json!("/nonexistent/hand.xml")
        }),
        &["/nonexistent/hand.xml"],
    );
    check(
        altered("no_object.json", |v| {
            v["object"] = json!("/nonexistent/bottle.obj")
        }),
        &["/nonexistent/bottle.obj"],
    );
    check(
        altered("extra.json", |v| v["colour"] = json!("red")),
        &["colour"],
    );
    check(scratch("missing.json"), &["missing.json"]);
    let zero = scratch("zero.toml");
    std::fs::write(&zero, "wrenches = [[0, 10, 0], [0, 0, 0]]\n").unwrap();
    let args = score_args(&pinch());
    let mut args: Vec<&str> = args.iter().map(String::as_str).collect();
    args.extend(["--task", zero.to_str().unwrap()]);
    fails_naming(&args, &["wrenches[1]", "zero"]);
    let args = score_args(&pinch());
    let mut args: Vec<&str> = args.iter().map(String::as_str).collect();
    args.extend(["--task", "/nonexistent/task.toml"]);
    fails_naming(&args, &["/nonexistent/task.toml"]);
}

/// The README's grasp-file and targets-file examples are valid files.
#[test]
fn readme_examples_parse() {
    let readme = std::fs::read_to_string(project().join("README.md")).unwrap();
    let block_after = |marker: &str| {
        let start = readme.find(marker).unwrap();
        let open = start + readme[start..].find("```json\n").unwrap() + 8;
        let close = open + readme[open..].find("```").unwrap();
        readme[open..close].to_string()
    };
    GraspFile::parse(&block_after("A **grasp file** (JSON)")).unwrap();
    let targets = scratch("readme_targets.json");
    std::fs::write(&targets, block_after("The targets file:")).unwrap();
    tendongrasp::grasp::TargetsFile::read(&targets).unwrap();
}
