//! Forward kinematics against MuJoCo's own (`tests/data/mujoco_fk_reference.json`, written by
//! `tools/mujoco_fk_reference.py` from MuJoCo 4.0.1) on the shared Menagerie and MyoHand files,
//! point Jacobians against finite differences, and bad MJCF input.

mod common;

use nalgebra::{Quaternion, UnitQuaternion, Vector3};
use std::path::PathBuf;
use tendongrasp::hand::{load_mjcf, HandState};

fn shared() -> Option<PathBuf> {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../shared/reference");
    if dir.is_dir() {
        Some(dir)
    } else {
        eprintln!(
            "skipped: {} is absent (the reference hand models are not part of the project)",
            dir.display()
        );
        None
    }
}

/// The MuJoCo reference records with their model files: the project's bundled hands always,
/// the shared reference models where `../shared` is present.
fn reference_models() -> Vec<(serde_json::Value, PathBuf)> {
    let reference: serde_json::Value =
        serde_json::from_str(include_str!("data/mujoco_fk_reference.json")).unwrap();
    let shared = shared();
    let project = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    reference["models"]
        .as_array()
        .unwrap()
        .iter()
        .filter_map(|m| {
            let file = m["file"].as_str().unwrap();
            let dir = if m["bundled"].as_bool().unwrap() {
                project.clone()
            } else {
                shared.clone()?
            };
            Some((m.clone(), dir.join(file)))
        })
        .collect()
}

fn vec3(v: &serde_json::Value) -> Vector3<f64> {
    Vector3::new(
        v[0].as_f64().unwrap(),
        v[1].as_f64().unwrap(),
        v[2].as_f64().unwrap(),
    )
}

fn quat(v: &serde_json::Value) -> UnitQuaternion<f64> {
    let c: Vec<f64> = (0..4).map(|k| v[k].as_f64().unwrap()).collect();
    UnitQuaternion::from_quaternion(Quaternion::new(c[0], c[1], c[2], c[3]))
}

#[test]
fn forward_kinematics_matches_mujoco_on_the_reference_hands() {
    let mut checked = 0;
    let models = reference_models();
    let expected: usize = models
        .iter()
        .flat_map(|(m, _)| m["configs"].as_array().unwrap().iter())
        .map(|c| c["bodies"].as_object().unwrap().len() + c["sites"].as_object().unwrap().len())
        .sum();
    for (m, path) in models {
        let file = m["file"].as_str().unwrap();
        let model = load_mjcf(&path).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(model.nq as u64, m["nq"].as_u64().unwrap(), "{file}: nq");
        assert_eq!(model.nv as u64, m["nv"].as_u64().unwrap(), "{file}: nv");
        let mut state = HandState::new(&model);
        for config in m["configs"].as_array().unwrap() {
            state.qpos = model.reference_qpos();
            for (name, value) in config["joints"].as_object().unwrap() {
                state
                    .set_joint(&model, name, value.as_f64().unwrap())
                    .unwrap();
            }
            state.forward(&model);
            for (name, pose) in config["bodies"].as_object().unwrap() {
                let b = model
                    .body(name)
                    .unwrap_or_else(|| panic!("{file}: no body {name}"));
                let dp = (state.body_pos[b] - vec3(&pose["pos"])).norm();
                let dr = state.body_quat[b].angle_to(&quat(&pose["quat"]));
                assert!(
                    dp < 1e-6 && dr < 1e-6,
                    "{file}: body {name}: {dp:e} m, {dr:e} rad"
                );
                checked += 1;
            }
            for (name, pose) in config["sites"].as_object().unwrap() {
                let s = model
                    .sites
                    .iter()
                    .position(|s| s.name.as_deref() == Some(name))
                    .unwrap();
                let dp = (state.site_pos[s] - vec3(&pose["pos"])).norm();
                let dr = state.site_quat[s].angle_to(&quat(&pose["quat"]));
                assert!(
                    dp < 1e-6 && dr < 1e-6,
                    "{file}: site {name}: {dp:e} m, {dr:e} rad"
                );
                checked += 1;
            }
        }
    }
    // Every recorded pose was compared (the bundled hands' alone are over a hundred).
    assert_eq!(checked, expected);
    assert!(checked > 100, "{checked}");
}

/// Point Jacobians (of a point fixed to each body) and angular Jacobians (each body's angular
/// velocity) against finite differences of forward kinematics, `(p(q + h e_i) − p(q)) / h` and
/// `log(R(q + h e_i) R(q)ᵀ) / h`, on the bundled hands and, where the reference folder is
/// present, Menagerie's Shadow Hand and MyoHand.
#[test]
fn jacobians_match_finite_differences() {
    let project = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let mut files = vec![
        project.join("hands/shadow_hand.xml"),
        project.join("hands/human_hand.xml"),
    ];
    if let Some(dir) = shared() {
        files.push(dir.join("mujoco_menagerie/shadow_hand/right_hand.xml"));
        files.push(dir.join("myo_sim/hand/myohand.xml"));
    }
    for file in files {
        let model = load_mjcf(&file).unwrap();
        let mut state = HandState::new(&model);
        for (k, j) in model.joints.iter().enumerate() {
            if let Some([lo, hi]) = j.range {
                state.qpos[j.qpos_address] = lo + (hi - lo) * (0.3 + 0.05 * (k % 7) as f64);
            }
        }
        state.forward(&model);
        let base = state.clone();
        let mut jac = [Vec::new(), Vec::new(), Vec::new()];
        for body in 1..model.bodies.len() {
            let offset = base.body_quat[body] * Vector3::new(0.004, -0.002, 0.01);
            let p = base.body_pos[body] + offset;
            base.point_jacobian(&model, body, &p, &mut jac);
            let mut angular = vec![Vector3::zeros(); model.nv];
            base.for_each_angular_column(&model, body, |dof, w| angular[dof] = w);
            for joint in &model.joints {
                let dof = joint.dof_address;
                let h = 1e-7;
                let mut moved = base.clone();
                moved.qpos[joint.qpos_address] += h;
                moved.forward(&model);
                let turn = moved.body_quat[body] * base.body_quat[body].inverse();
                let fd = (moved.body_pos[body] + turn * offset - p) / h;
                for k in 0..3 {
                    assert!(
                        (fd[k] - jac[k][dof]).abs() < 1e-6,
                        "{}: body {body} dof {dof}: {} vs {}",
                        file.display(),
                        fd[k],
                        jac[k][dof]
                    );
                }
                let fd = turn.scaled_axis() / h;
                assert!(
                    (fd - angular[dof]).norm() < 1e-6,
                    "{}: body {body}, joint {:?}: {fd:?} against {:?}",
                    file.display(),
                    joint.name,
                    angular[dof]
                );
            }
        }
    }
}

#[test]
fn bad_mjcf_is_a_clear_error() {
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join(format!("tendongrasp-mjcf-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let cases = [
        (
            "syntax.xml",
            "<mujoco><worldbody><body></worldbody></mujoco>",
            "XML error",
        ),
        (
            "class.xml",
            "<mujoco><worldbody><body><joint class=\"nope\"/></body></worldbody></mujoco>",
            "unknown class `nope`",
        ),
        (
            "axis.xml",
            "<mujoco><worldbody><body><joint axis=\"0 0 0\"/></body></worldbody></mujoco>",
            "axis must not be zero",
        ),
        (
            "number.xml",
            "<mujoco><worldbody>\n<body pos=\"0 x 0\"/></worldbody></mujoco>",
            ":2: <body>",
        ),
        (
            "include.xml",
            "<mujoco><include file=\"missing.xml\"/></mujoco>",
            "missing.xml",
        ),
        (
            "frame.xml",
            "<mujoco><worldbody><frame/></worldbody></mujoco>",
            "<frame>",
        ),
        (
            "type.xml",
            "<mujoco><worldbody><body><joint type=\"screw\"/></body></worldbody></mujoco>",
            "screw",
        ),
        (
            "tendon_site.xml",
            "<mujoco><worldbody><body><site name=\"a\"/></body></worldbody>\n<tendon><spatial><site site=\"a\"/><site site=\"b\"/></spatial></tendon></mujoco>",
            ":2: <site>: unknown site `b`",
        ),
        (
            "tendon_wrap.xml",
            "<mujoco><worldbody><body><site name=\"a\"/><geom name=\"g\" type=\"box\" size=\"1 1 1\"/></body></worldbody><tendon><spatial><site site=\"a\"/><geom geom=\"g\"/><site site=\"a\"/></spatial></tendon></mujoco>",
            "tendons wrap spheres and cylinders only",
        ),
        (
            "tendon_start.xml",
            "<mujoco><worldbody><body><site name=\"a\"/><geom name=\"g\" size=\"1\"/></body></worldbody><tendon><spatial><geom geom=\"g\"/><site site=\"a\"/></spatial></tendon></mujoco>",
            "must follow a site",
        ),
        (
            "inequality.xml",
            "<mujoco><custom><text name=\"joint_inequalities\" data=\"j1 &lt;= j9\"/></custom><worldbody><body><joint name=\"j1\"/></body></worldbody></mujoco>",
            "has no joint `j9`",
        ),
    ];
    for (name, text, expected) in cases {
        let path = dir.join(name);
        std::fs::write(&path, text).unwrap();
        let e = load_mjcf(&path).unwrap_err().to_string();
        assert!(
            e.contains(expected) && e.contains(name.split('.').next().unwrap()),
            "{name}: {e}"
        );
    }
    // Degrees by default: a 90° euler turn about z maps x to y.
    let path = dir.join("degrees.xml");
    std::fs::write(&path, "<mujoco><worldbody><body name=\"b\" euler=\"0 0 90\"><site name=\"s\" pos=\"1 0 0\"/></body></worldbody></mujoco>").unwrap();
    let model = load_mjcf(&path).unwrap();
    let state = HandState::new(&model);
    assert!((state.site_pos[0] - Vector3::new(0.0, 1.0, 0.0)).norm() < 1e-12);
}

#[test]
fn hand_fk_command_prints_mujocos_poses() {
    let Some(dir) = shared() else { return };
    let file = dir.join("mujoco_menagerie/shadow_hand/right_hand.xml");
    let reference: serde_json::Value =
        serde_json::from_str(include_str!("data/mujoco_fk_reference.json")).unwrap();
    let config = &reference["models"][0]["configs"][1];
    let joints = std::path::Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join(format!("tendongrasp-fk-{}.json", std::process::id()));
    std::fs::write(&joints, config["joints"].to_string()).unwrap();
    let fk = || {
        std::process::Command::new(env!("CARGO_BIN_EXE_tendongrasp"))
            .args([
                "hand",
                "fk",
                file.to_str().unwrap(),
                "--joints",
                joints.to_str().unwrap(),
                "--json",
            ])
            .output()
            .unwrap()
    };
    let out = fk();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let bodies = v["bodies"].as_array().unwrap();
    assert_eq!(bodies.len(), config["bodies"].as_object().unwrap().len());
    for b in bodies {
        let want = &config["bodies"][b["name"].as_str().unwrap()];
        assert!((vec3(&b["position"]) - vec3(&want["pos"])).norm() < 1e-6);
        assert!(b["quaternion"][0].as_f64().unwrap() >= 0.0);
        assert!(quat(&b["quaternion"]).angle_to(&quat(&want["quat"])) < 1e-6);
    }
    std::fs::write(&joints, r#"{"rh_FFJ9": 0.1}"#).unwrap();
    let out = fk();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        !out.status.success() && stderr.contains("rh_FFJ9"),
        "{stderr}"
    );
    std::fs::write(&joints, r#"{"rh_FFJ3": 5.0}"#).unwrap();
    let out = fk();
    assert!(
        out.status.success() && String::from_utf8_lossy(&out.stderr).contains("outside its range")
    );
}

/// Every actuator's moment vector equals MuJoCo's `actuator_moment`: gears and fixed tendons
/// exactly, and MyoHand's 39 muscles on spatial tendons (sites, sphere and cylinder wraps) at
/// each of the four random poses, with the force ranges and muscle forces.
#[test]
fn actuator_moments_and_force_ranges_match_mujoco() {
    let mut spatial_checked = 0;
    let mut worst = 0.0f64;
    let models = reference_models();
    let with_shared = models.iter().any(|(m, _)| !m["bundled"].as_bool().unwrap());
    for (m, path) in models {
        let file = m["file"].as_str().unwrap();
        let model = load_mjcf(&path).unwrap();
        let actuators = m["actuators"].as_array().unwrap();
        assert_eq!(model.actuators.len(), actuators.len(), "{file}");
        let mut state = HandState::new(&model);
        let mut moment = vec![0.0; model.nv];
        // The static moments were recorded at the last pose; spatial ones at every pose.
        let configs = m["configs"].as_array().unwrap();
        for (c, config) in configs.iter().enumerate() {
            let rows: Vec<Vec<f64>> = match config.get("actuator_moment") {
                Some(rows) => serde_json::from_value(rows.clone()).unwrap(),
                None if c + 1 == configs.len() => actuators
                    .iter()
                    .map(|a| serde_json::from_value(a["moment"].clone()).unwrap())
                    .collect(),
                None => continue,
            };
            state.qpos = model.reference_qpos();
            for (name, value) in config["joints"].as_object().unwrap() {
                state
                    .set_joint(&model, name, value.as_f64().unwrap())
                    .unwrap();
            }
            state.forward(&model);
            for (a, want) in rows.iter().enumerate() {
                state.actuator_moment(&model, a, &mut moment);
                let name = actuators[a]["name"].as_str().unwrap();
                let tolerance = if actuators[a]["spatial"].as_bool().unwrap() {
                    spatial_checked += 1;
                    1e-8
                } else {
                    1e-12
                };
                for (dof, w) in want.iter().enumerate() {
                    worst = worst.max((moment[dof] - w).abs());
                    assert!(
                        (moment[dof] - w).abs() < tolerance,
                        "{file}: {name} pose {c} dof {dof}: {} against MuJoCo's {w}",
                        moment[dof]
                    );
                }
            }
        }
        for (a, want) in actuators.iter().enumerate() {
            let name = want["name"].as_str().unwrap();
            assert_eq!(model.actuators[a].name.as_deref(), Some(name));
            let range = want["forcerange"]
                .as_array()
                .map(|r| [r[0].as_f64().unwrap(), r[1].as_f64().unwrap()]);
            assert_eq!(model.actuators[a].force_range, range, "{file}: {name}");
            assert_eq!(
                model.actuators[a].muscle_force,
                want["muscle_force"].as_f64(),
                "{file}: {name}"
            );
        }
    }
    if with_shared {
        assert_eq!(spatial_checked, 4 * 39, "MyoHand's muscles at four poses");
    }
    eprintln!("largest moment difference from MuJoCo: {worst:.2e} m");
}

#[test]
fn hand_info_lists_joints_actuators_and_torque_ranges() {
    let Some(dir) = shared() else { return };
    let file = dir.join("mujoco_menagerie/shadow_hand/right_hand.xml");
    let v = common::hand_info_json(&file);
    assert_eq!(v["dof"], 24);
    assert_eq!(v["joints"].as_array().unwrap().len(), 24);
    let j = &v["joints"][0];
    assert!(j["name"].is_string() && j["type"] == "hinge" && j["range"].is_array());
    let actuators = v["actuators"].as_array().unwrap();
    assert_eq!(actuators.len(), 20);
    // The coupled J1/J2 of each finger is driven through a fixed tendon, ±1 N·m on both.
    let ff0 = actuators.iter().find(|a| a["name"] == "rh_A_FFJ0").unwrap();
    assert_eq!(ff0["target"], "fixed tendon rh_FFJ0");
    assert_eq!(ff0["force_range"], serde_json::json!([-1.0, 1.0]));
    let torque = v["torque_ranges"].as_array().unwrap();
    let j1 = torque.iter().find(|t| t["joint"] == "rh_FFJ1").unwrap();
    assert_eq!(j1["torque_range"], serde_json::json!([-1.0, 1.0]));
    assert!(v["warnings"].as_array().unwrap().is_empty());
    let pads = v["pads"].as_array().unwrap();
    assert!(pads
        .iter()
        .any(|p| p["name"] == "rh_ffdistal_pad" && p["source"] == "derived"));
}

#[test]
fn geoms_match_mujoco_in_shape_pose_and_mesh_extent() {
    use tendongrasp::hand::GeomShape;
    for (m, path) in reference_models() {
        let file = m["file"].as_str().unwrap();
        let model = load_mjcf(&path).unwrap_or_else(|e| panic!("{e}"));
        let config = &m["configs"][0];
        let mut state = HandState::new(&model);
        for (name, value) in config["joints"].as_object().unwrap() {
            state
                .set_joint(&model, name, value.as_f64().unwrap())
                .unwrap();
        }
        state.forward(&model);
        let geoms = config["geoms"].as_array().unwrap();
        assert_eq!(model.geoms.len(), geoms.len(), "{file}");
        for want in geoms {
            let body = model.body(want["body"].as_str().unwrap()).unwrap();
            let rank = want["rank"].as_u64().unwrap() as usize;
            let g = model
                .geoms
                .iter()
                .filter(|g| g.body == body)
                .nth(rank)
                .unwrap();
            let at = format!("{file}: geom {rank} of {}", want["body"]);
            assert_eq!(g.collision, want["collision"].as_bool().unwrap(), "{at}");
            let pos = state.body_pos[body] + state.body_quat[body] * g.pos;
            let quat_w = state.body_quat[body] * g.quat;
            let size: Vec<f64> = (0..3).map(|k| want["size"][k].as_f64().unwrap()).collect();
            let ty = want["type"].as_u64().unwrap();
            let z = |q: &UnitQuaternion<f64>| q * Vector3::z();
            let close = |a: f64, b: f64| (a - b).abs() < 1e-9;
            match &g.shape {
                GeomShape::Mesh(mesh) => {
                    assert_eq!(ty, 7, "{at}");
                    let (lo, hi) = (vec3(&want["aabb"][0]), vec3(&want["aabb"][1]));
                    let world: Vec<Vector3<f64>> = mesh
                        .vertices
                        .iter()
                        .map(|v| pos + quat_w * v.coords)
                        .collect();
                    let min = world
                        .iter()
                        .fold(Vector3::repeat(f64::INFINITY), |a, v| a.inf(v));
                    let max = world
                        .iter()
                        .fold(Vector3::repeat(f64::NEG_INFINITY), |a, v| a.sup(v));
                    assert!(
                        (min - lo).norm() < 1e-6 && (max - hi).norm() < 1e-6,
                        "{at}: {min:?} {lo:?}"
                    );
                    continue;
                }
                GeomShape::Sphere { radius } => assert!(ty == 2 && close(*radius, size[0]), "{at}"),
                GeomShape::Capsule {
                    radius,
                    half_length,
                } => assert!(
                    ty == 3 && close(*radius, size[0]) && close(*half_length, size[1]),
                    "{at}"
                ),
                GeomShape::Cylinder {
                    radius,
                    half_length,
                } => assert!(
                    ty == 5 && close(*radius, size[0]) && close(*half_length, size[1]),
                    "{at}"
                ),
                GeomShape::Ellipsoid { radii } => {
                    assert!(ty == 4 && (0..3).all(|k| close(radii[k], size[k])), "{at}")
                }
                GeomShape::Box { half_extents } => assert!(
                    ty == 6 && (0..3).all(|k| close(half_extents[k], size[k])),
                    "{at}"
                ),
                GeomShape::Plane { .. } => assert_eq!(ty, 0, "{at}"),
            }
            assert!((pos - vec3(&want["pos"])).norm() < 1e-6, "{at}: position");
            let mujoco = quat(&want["quat"]);
            match &g.shape {
                // Symmetric about their axis and mid-plane: only the axis line is fixed.
                GeomShape::Capsule { .. } | GeomShape::Cylinder { .. } => {
                    assert!(z(&quat_w).cross(&z(&mujoco)).norm() < 1e-6, "{at}: axis")
                }
                GeomShape::Sphere { .. } => {}
                _ => assert!(quat_w.angle_to(&mujoco) < 1e-6, "{at}: orientation"),
            }
        }
    }
}

#[test]
fn pads_come_from_sites_a_sidecar_or_the_collision_geometry() {
    use tendongrasp::hand::{GeomShape, PadSource};
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join(format!("tendongrasp-pads-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    // A one-link finger: a capsule along z, flexing about x.
    let finger = r#"<mujoco><compiler angle="radian"/><worldbody><body name="link">
        <joint name="flex" axis="1 0 0"/>
        <geom type="capsule" size="0.01 0.02" pos="0 0 0.02"/>
        SITE
    </body></worldbody></mujoco>"#;
    // Derived: the capsule's side the link moves to when `flex` turns positively, −y.
    let path = dir.join("derived.xml");
    std::fs::write(&path, finger.replace("SITE", "")).unwrap();
    let model = load_mjcf(&path).unwrap();
    assert_eq!(model.pads.len(), 1);
    let pad = &model.pads[0];
    assert_eq!(
        (pad.name.as_str(), pad.source),
        ("link_pad", PadSource::Derived)
    );
    assert!((pad.normal - Vector3::new(0.0, -1.0, 0.0)).norm() < 1e-12);
    assert!((pad.position - Vector3::new(0.0, -0.01, 0.02)).norm() < 1e-12);
    // A site named *_pad wins, its z axis the normal.
    let path = dir.join("site.xml");
    std::fs::write(
        &path,
        finger.replace(
            "SITE",
            r#"<site name="tip_pad" pos="0 -0.01 0.03" zaxis="0 -1 0"/>"#,
        ),
    )
    .unwrap();
    let model = load_mjcf(&path).unwrap();
    assert_eq!(model.pads[0].source, PadSource::Site);
    assert!((model.pads[0].normal - Vector3::new(0.0, -1.0, 0.0)).norm() < 1e-12);
    // A sidecar next to the model wins over the derived rule.
    let path = dir.join("sidecar.xml");
    std::fs::write(&path, finger.replace("SITE", "")).unwrap();
    std::fs::write(dir.join("sidecar.pads.json"), r#"{"pads": [{"name": "side_pad", "body": "link", "position": [0.01, 0, 0.02], "normal": [1, 0, 0]}]}"#).unwrap();
    let model = load_mjcf(&path).unwrap();
    assert_eq!(
        (model.pads[0].name.as_str(), model.pads[0].source),
        ("side_pad", PadSource::Sidecar)
    );
    // ... and over pad sites.
    let with_site = dir.join("sidecar_site.xml");
    std::fs::write(
        &with_site,
        finger.replace(
            "SITE",
            r#"<site name="tip_pad" pos="0 -0.01 0.03" zaxis="0 -1 0"/>"#,
        ),
    )
    .unwrap();
    std::fs::copy(
        dir.join("sidecar.pads.json"),
        dir.join("sidecar_site.pads.json"),
    )
    .unwrap();
    let model = load_mjcf(&with_site).unwrap();
    assert_eq!(model.pads.len(), 1);
    assert_eq!(model.pads[0].source, PadSource::Sidecar);
    std::fs::write(
        dir.join("sidecar.pads.json"),
        r#"{"pads": [{"name": "p", "body": "nope", "position": [0, 0, 0], "normal": [1, 0, 0]}]}"#,
    )
    .unwrap();
    let e = load_mjcf(&path).unwrap_err().to_string();
    assert!(
        e.contains("unknown body `nope`")
            && e.contains("sidecar.pads.json")
            && e.contains("pads[0]"),
        "{e}"
    );

    // MyoHand: no tendon-routing `*_side` site is a pad; every phalanx and fingertip of the
    // thumb and fingers has a derived pad facing the palm (flexion, the side each finger's
    // widest-ranged hinge turns to).
    let Some(shared) = shared() else { return };
    let myo = load_mjcf(&shared.join("myo_sim/hand/myohand.xml")).unwrap();
    assert!(
        myo.pads.iter().all(|p| !p.name.ends_with("_side")),
        "{:?}",
        myo.pads.iter().map(|p| &p.name).collect::<Vec<_>>()
    );
    for tip in [
        "distal_thumb",
        "distph2",
        "distph3",
        "distph4",
        "distph5",
        "midph2",
        "proxph5",
    ] {
        assert!(
            myo.pads.iter().any(|p| p.name == format!("{tip}_pad")),
            "{tip} has no pad"
        );
    }
    assert!(myo
        .pads
        .iter()
        .all(|p| !["humerus", "lunate", "radius", "ulna", "scaphoid"]
            .contains(&myo.bodies[p.body].name.as_deref().unwrap_or(""))));

    // On the Shadow hand every derived pad lies on its body's collision surface, and the distal
    // pads face the palm (−y of the finger frames, the side flexion moves them to; the
    // fingertip meshes curve, so within 25°).
    let model = load_mjcf(&shared.join("mujoco_menagerie/shadow_hand/right_hand.xml")).unwrap();
    // Every link with a flexion or ab/adduction hinge away from its geom: palm, 4 × (proximal,
    // middle, distal), the little finger's metacarpal, 3 thumb links.
    assert!(model.pads.len() >= 16, "{}", model.pads.len());
    for pad in &model.pads {
        let on_surface = model
            .geoms
            .iter()
            .filter(|g| g.body == pad.body && g.collision)
            .any(|g| match &g.shape {
                GeomShape::Capsule {
                    radius,
                    half_length,
                }
                | GeomShape::Cylinder {
                    radius,
                    half_length,
                } => {
                    let local = g.quat.inverse() * (pad.position - g.pos);
                    let axial = local.z.clamp(-half_length, *half_length);
                    ((local - Vector3::new(0.0, 0.0, axial)).norm() - radius).abs() < 1e-9
                }
                GeomShape::Box { half_extents } => {
                    let local = g.quat.inverse() * (pad.position - g.pos);
                    (0..3).any(|k| (local[k].abs() - half_extents[k]).abs() < 1e-9)
                }
                GeomShape::Sphere { radius } => {
                    ((pad.position - g.pos).norm() - radius).abs() < 1e-9
                }
                GeomShape::Mesh(mesh) => {
                    // On one of the mesh's triangles (its plane, within the triangle's bounds).
                    let local = g.quat.inverse() * (pad.position - g.pos);
                    (0..mesh.triangles.len()).any(|t| {
                        let [a, b, c] = mesh.corners(t);
                        let n = mesh.face_normal(t);
                        let p = nalgebra::Point3::from(local);
                        let inside = [(a, b), (b, c), (c, a)]
                            .iter()
                            .all(|(u, v)| (v - u).cross(&(p - u)).dot(&n) >= -1e-12);
                        (p - a).dot(&n).abs() < 1e-9 && inside
                    })
                }
                _ => false,
            });
        assert!(on_surface, "{} is not on a collision surface", pad.name);
        assert!((pad.normal.norm() - 1.0).abs() < 1e-12);
    }
    for finger in ["ff", "mf", "rf", "lf"] {
        let pad = model
            .pads
            .iter()
            .find(|p| p.name == format!("rh_{finger}distal_pad"))
            .unwrap();
        assert!(pad.normal.y < -0.9, "{}: {:?}", pad.name, pad.normal);
    }
}
