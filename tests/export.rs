//! `export --mjcf`: the scene loads in MuJoCo, its keyframe reproduces the grasp's body poses,
//! and the bundled pinch holds. MuJoCo (Python, `pip install mujoco`) runs the checks through
//! `tools/mujoco_scene_check.py`; without it those tests say so and pass.

mod common;

use common::{scratch_folder, tendongrasp, write_file};
use nalgebra::{Isometry3, Quaternion, Translation3, UnitQuaternion};
use serde_json::Value;
use std::path::{Path, PathBuf};
use tendongrasp::grasp::{GraspFile, Scene};

fn project() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// Whether Python's `mujoco` can be imported; says how to get it when not.
fn mujoco_available() -> bool {
    let ok = std::process::Command::new("python3")
        .args(["-c", "import mujoco"])
        .output()
        .is_ok_and(|o| o.status.success());
    if !ok {
        eprintln!("skipped: the MuJoCo check needs Python's mujoco (pip install mujoco==3.3.3)");
    }
    ok
}

/// `tools/mujoco_scene_check.py` on a scene.
fn mujoco_check(scene: &Path) -> Value {
    let out = std::process::Command::new("python3")
        .arg(project().join("tools/mujoco_scene_check.py"))
        .arg(scene)
        .output()
        .expect("run python3");
    assert!(
        out.status.success(),
        "MuJoCo failed on {}: {}",
        scene.display(),
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

fn isometry(position: &Value, quaternion: &Value) -> Isometry3<f64> {
    let p: Vec<f64> = serde_json::from_value(position.clone()).unwrap();
    let q: Vec<f64> = serde_json::from_value(quaternion.clone()).unwrap();
    Isometry3::from_parts(
        Translation3::new(p[0], p[1], p[2]),
        UnitQuaternion::from_quaternion(Quaternion::new(q[0], q[1], q[2], q[3])),
    )
}

fn export(grasp: &Path, scene: &Path, extra: &[&str]) -> std::process::Output {
    let mut args = vec![
        "export",
        "--grasp",
        grasp.to_str().unwrap(),
        "--mjcf",
        scene.to_str().unwrap(),
    ];
    args.extend_from_slice(extra);
    let out = tendongrasp(&args);
    assert!(
        out.status.success(),
        "export failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

/// Every named hand body's pose in the scene frame, MuJoCo's (its world frame is the hand
/// file's, mapped by the scene's base pose) against tendongrasp's, within 1e-6 m and 1e-6 rad;
/// the object's against the grasp file's `object_pose`. Returns the number of bodies compared.
fn assert_poses_match(grasp_path: &Path, hand: Option<&Path>, mujoco: &Value) -> usize {
    let grasp = GraspFile::read(grasp_path).unwrap();
    let scene = Scene::load(grasp_path, &grasp, hand, None).unwrap();
    let base: Vec<f64> = serde_json::from_value(mujoco["base_pose"].clone()).unwrap();
    let base = isometry(&serde_json::json!(base[..3]), &serde_json::json!(base[3..]));
    assert!((base.translation.vector - scene.base_pose.translation.vector).norm() < 1e-12);
    let bodies = mujoco["bodies"].as_object().unwrap();
    let mut compared = 0;
    let mut expect = |name: &str, ours: Isometry3<f64>| {
        let theirs = &bodies[name];
        let theirs = base * isometry(&theirs["position"], &theirs["quaternion"]);
        let dp = (theirs.translation.vector - ours.translation.vector).norm();
        let dr = theirs.rotation.angle_to(&ours.rotation);
        assert!(dp < 1e-6 && dr < 1e-6, "{name}: {dp} m, {dr} rad apart");
        compared += 1;
    };
    let hand = &scene.world.hand;
    for (b, body) in hand.bodies.iter().enumerate().skip(1) {
        if let Some(name) = &body.name {
            let pose = Isometry3::from_parts(
                Translation3::from(scene.state.body_pos[b]),
                scene.state.body_quat[b],
            );
            expect(name, scene.base_pose * pose);
        }
    }
    expect("tendongrasp_object", scene.world.object_pose);
    compared
}

#[test]
fn the_bundled_pinch_loads_in_mujoco_and_holds() {
    let dir = scratch_folder("export-pinch");
    let grasp = project().join("grasps/shadow_pinch_bottle.json");
    let scene = dir.join("scene.xml");
    let out = export(&grasp, &scene, &["--force"]);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        stdout.contains("24 joint servos added (kp 5, kv 0.1)"),
        "{stdout}"
    );
    let text = std::fs::read_to_string(&scene).unwrap();
    // The hand by a relative path, no floor, the stated gains.
    assert!(text.contains("<include file=\"../"), "{text:.600}");
    assert!(!text.contains("plane"));
    assert!(text.contains("kp=\"5\" kv=\"0.1\""));
    if !mujoco_available() {
        return;
    }
    let m = mujoco_check(&scene);
    // 24 joints + the object's free joint; 40 motors + 24 servos.
    assert_eq!(m["nq"], 24 + 7);
    assert_eq!(m["nu"], 40 + 24);
    let compared = assert_poses_match(&grasp, None, &m);
    assert!(compared > 20);
    // With no external force the object stays put and is gripped.
    assert_eq!(m["finite"], true);
    let shift = m["object_shift"].as_f64().unwrap();
    assert!(shift < 2e-3, "the object moved {} mm", shift * 1e3);
    assert!(m["grip_force"].as_f64().unwrap() > 0.1, "{m}");
    let touching: Vec<&str> = m["object_contacts"]
        .as_array()
        .unwrap()
        .iter()
        .filter_map(Value::as_str)
        .collect();
    assert!(
        touching.contains(&"rh_ffdistal") && touching.contains(&"rh_thdistal"),
        "{touching:?}"
    );
}

/// The Menagerie Shadow hand (from the reference folder) has position servos of its own: the
/// scene adds none and sets theirs, and includes the hand's mesh folder.
#[test]
fn a_menagerie_hand_is_held_by_its_own_servos() {
    let hand = project().join("../shared/reference/mujoco_menagerie/shadow_hand/right_hand.xml");
    if !hand.is_file() {
        eprintln!("skipped: {} is absent", hand.display());
        return;
    }
    let dir = scratch_folder("export-menagerie");
    let mut grasp: Value = serde_json::from_str(
        &std::fs::read_to_string(project().join("grasps/shadow_pinch_bottle.json")).unwrap(),
    )
    .unwrap();
    let map = grasp.as_object_mut().unwrap();
    map.remove("contacts");
    map.insert("hand".into(), hand.display().to_string().into());
    map.insert(
        "object".into(),
        project()
            .join("objects/bottle.obj")
            .display()
            .to_string()
            .into(),
    );
    map.insert("task".into(), "support".into());
    let grasp_path = write_file(&dir, "menagerie.json", grasp.to_string());
    let scene = dir.join("sub").join("scene.xml");
    std::fs::create_dir_all(scene.parent().unwrap()).unwrap();
    let out = export(&grasp_path, &scene, &["--force"]);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        stdout.contains("held by the hand's 20 position servos"),
        "{stdout}"
    );
    let text = std::fs::read_to_string(&scene).unwrap();
    assert!(text.contains("<compiler meshdir="), "{text:.800}");
    assert!(!text.contains("tendongrasp_hold_"));
    if !mujoco_available() {
        return;
    }
    let m = mujoco_check(&scene);
    assert_eq!(m["nu"], 20);
    assert_poses_match(&grasp_path, None, &m);
    assert_eq!(m["finite"], true);
}

#[test]
fn export_refuses_bad_outputs_and_inputs() {
    let dir = scratch_folder("export-refusals");
    let grasp = project().join("grasps/shadow_pinch_bottle.json");
    let grasp_arg = grasp.to_str().unwrap();
    let scene = write_file(&dir, "exists.xml", "mine");
    let fails = |args: &[&str], words: &[&str]| {
        let out = tendongrasp(args);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{args:?}: {err}");
        for w in words {
            assert!(err.contains(w), "{args:?}: {err}");
        }
        assert!(!err.contains("panicked"));
    };
    let scene_arg = scene.to_str().unwrap();
    fails(
        &["export", "--grasp", grasp_arg, "--mjcf", scene_arg],
        &["exists", "--force"],
    );
    assert_eq!(std::fs::read_to_string(&scene).unwrap(), "mine");
    fails(
        &[
            "export", "--grasp", grasp_arg, "--mjcf", grasp_arg, "--force",
        ],
        &["also an input"],
    );
    let out_arg = dir.join("s.xml");
    let out_arg = out_arg.to_str().unwrap();
    // Two outputs on one file that does not exist yet: refused before either is written.
    let twice = dir.join("twice.glb");
    fails(
        &[
            "export",
            "--grasp",
            grasp_arg,
            "--dexgraspbench",
            twice.to_str().unwrap(),
            "--gltf",
            twice.to_str().unwrap(),
        ],
        &["twice.glb", "--dexgraspbench"],
    );
    assert!(!twice.exists());
    for (flag, value) in [
        ("--servo-kp", "0"),
        ("--servo-kv", "-1"),
        ("--squeeze", "nan"),
        ("--object-mass", "-2"),
    ] {
        let setting = format!("{flag}={value}");
        fails(
            &["export", "--grasp", grasp_arg, "--mjcf", out_arg, &setting],
            &[flag],
        );
    }
    // An object without a volume has no mass properties.
    let open = write_file(
        &dir,
        "open.obj",
        "v 0 0 0\nv 0.05 0 0\nv 0 0.05 0\nv 0 0 0.05\nf 1 2 3\nf 1 2 4\nf 2 3 4\n",
    );
    fails(
        &[
            "export",
            "--grasp",
            grasp_arg,
            "--object",
            open.to_str().unwrap(),
            "--mjcf",
            out_arg,
        ],
        &["open.obj", "not watertight"],
    );
    // No output asked for: a usage error.
    let out = tendongrasp(&["export", "--grasp", grasp_arg]);
    assert_eq!(out.status.code(), Some(2));
    assert!(!Path::new(out_arg).exists());
}

/// MyoHand (reference folder): muscles on spatial tendons get joint servos beside them, and the
/// `<compiler>` folders of its included files are restated once each.
#[test]
fn myohand_scenes_load_with_its_asset_folders() {
    let hand = project().join("../shared/reference/myo_sim/hand/myohand.xml");
    if !hand.is_file() {
        eprintln!("skipped: {} is absent", hand.display());
        return;
    }
    let dir = scratch_folder("export-myohand");
    let grasp = serde_json::json!({
        "hand": hand.display().to_string(),
        "object": project().join("objects/sphere.obj").display().to_string(),
        "object_pose": { "position": [0.0, -0.3, 1.0], "quaternion": [1.0, 0.0, 0.0, 0.0] },
        "joints": { "mcp2_flexion": 0.4 }
    });
    let grasp_path = write_file(&dir, "myohand.json", grasp.to_string());
    let scene = dir.join("deeper").join("scene.xml");
    std::fs::create_dir_all(scene.parent().unwrap()).unwrap();
    export(&grasp_path, &scene, &["--force"]);
    let text = std::fs::read_to_string(&scene).unwrap();
    let compiler = text.lines().find(|l| l.contains("<compiler")).unwrap();
    assert_eq!(compiler.matches("meshdir=").count(), 1, "{compiler}");
    if !mujoco_available() {
        return;
    }
    let m = mujoco_check(&scene);
    assert_poses_match(&grasp_path, None, &m);
    assert_eq!(m["finite"], true);
}
