//! Hand mechanics as declared: `score` on the Menagerie Shadow hand equals the LP built from
//! MuJoCo's own Jacobians and actuator moments (the file's actuators alone, J1 > J2 poses
//! included); passive constraints (rigid joints, stops, joint limits) act as declared, are named
//! in the results, and bad declarations are errors naming the field.

mod common;

use nalgebra::{DMatrix, DVector, Isometry3, Vector3, Vector6};
use serde_json::{json, Value};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;
use tendongrasp::grasp::{
    explicit_contacts, metric_problem, score, ContactSpec, GraspError, MetricSettings, Scene,
};
use tendongrasp::hand::{load_hand, PassiveSpec};
use tendongrasp::metric::{
    direction_solver, Actuation, Backend, Contact, FrictionModel, Problem, Transmission,
};
use tendongrasp::task::{Frame, Task};

fn project() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn menagerie() -> Option<PathBuf> {
    let path = project().join("../shared/reference/mujoco_menagerie/shadow_hand/right_hand.xml");
    if path.is_file() {
        Some(path)
    } else {
        eprintln!(
            "skipped: {} is absent (the reference folder is not part of the project)",
            path.display()
        );
        None
    }
}

fn run(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_tendongrasp"))
        .args(args)
        .output()
        .unwrap()
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join(format!("tendongrasp-passive-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

/// Unit task wrenches in many directions: the 12 signed axes and 40 seeded random 6-vectors.
fn directions() -> Vec<Vector6<f64>> {
    use rand::{RngExt, SeedableRng};
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
    let mut out: Vec<Vector6<f64>> = (0..12)
        .map(|k| {
            let mut v = Vector6::zeros();
            v[k / 2] = if k % 2 == 0 { 1.0 } else { -1.0 };
            v
        })
        .collect();
    for _ in 0..40 {
        let v = Vector6::from_fn(|_, _| rng.random_range(-1.0..1.0));
        // Torques of centimetre moment arms: forces and torques of one order.
        let v = Vector6::new(v[0], v[1], v[2], 0.03 * v[3], 0.03 * v[4], 0.03 * v[5]);
        out.push(v.normalize());
    }
    out
}

fn scene_of(hand: &Path) -> Scene {
    Scene::new(std::sync::Arc::new(
        tendongrasp::grasp::World::from_hand(
            load_hand(hand).unwrap(),
            hand.to_path_buf(),
            &project().join("objects/bottle.obj"),
            1.0,
            Isometry3::identity(),
        )
        .unwrap(),
    ))
}

#[test]
fn menagerie_shadow_scores_as_the_lp_of_mujocos_jacobians_and_actuators() {
    let Some(hand) = menagerie() else { return };
    let reference: Value = serde_json::from_str(
        &std::fs::read_to_string(project().join("tests/data/mujoco_metric_reference.json"))
            .unwrap(),
    )
    .unwrap();
    let mut scene = scene_of(&hand);
    let model = scene.world.hand.clone();
    assert!(
        model.passive.is_empty(),
        "nothing is inferred from the Menagerie file"
    );
    let nv = model.nv;
    let dof_of: Vec<usize> = reference["dof_joints"]
        .as_array()
        .unwrap()
        .iter()
        .map(|n| model.joints[model.joint(n.as_str().unwrap()).unwrap()].dof_address)
        .collect();
    let task = Task {
        wrenches: directions(),
        frame: Frame::World,
    };
    let settings = MetricSettings::default();
    let (mut compared, mut largest, mut largest_entry) = (0, 0.0f64, 0.0f64);
    for pose in reference["poses"].as_array().unwrap() {
        let joints: BTreeMap<String, f64> = serde_json::from_value(pose["joints"].clone()).unwrap();
        scene.set_joints(&joints).unwrap();
        let contacts: Vec<&Value> = pose["contacts"].as_array().unwrap().iter().collect();
        let specs: Vec<ContactSpec> = contacts
            .iter()
            .map(|c| ContactSpec {
                body: c["body"].as_str().unwrap().into(),
                pad: None,
                point: serde_json::from_value(c["point"].clone()).unwrap(),
                normal: serde_json::from_value(c["normal"].clone()).unwrap(),
            })
            .collect();
        let scored = score(
            &scene,
            explicit_contacts(&scene, &specs).unwrap(),
            &settings,
            &task,
        )
        .unwrap();
        assert!(scored.reactions.is_empty(), "no passive constraint acts");
        // The same LP from MuJoCo's numbers: J rows from mj_jac, M columns s F m_a from
        // actuator_moment and forcerange (MuJoCo's dof order mapped onto ours).
        let mut jacobian = DMatrix::zeros(3 * contacts.len(), nv);
        for (k, c) in contacts.iter().enumerate() {
            for (r, row) in c["jacobian"].as_array().unwrap().iter().enumerate() {
                for (d, v) in row.as_array().unwrap().iter().enumerate() {
                    jacobian[(3 * k + r, dof_of[d])] = v.as_f64().unwrap();
                }
            }
        }
        let actuators = reference["actuators"].as_array().unwrap();
        let mut matrix = DMatrix::zeros(nv, actuators.len());
        let (mut lower, mut upper) = (
            DVector::zeros(actuators.len()),
            DVector::zeros(actuators.len()),
        );
        for (a, (actuator, moment)) in actuators
            .iter()
            .zip(pose["actuator_moment"].as_array().unwrap())
            .enumerate()
        {
            let range: [f64; 2] = serde_json::from_value(actuator["forcerange"].clone()).unwrap();
            let f = range[0].abs().max(range[1].abs());
            let s = if range[1] <= 0.0 { -1.0 } else { 1.0 };
            for (d, m) in moment.as_array().unwrap().iter().enumerate() {
                matrix[(dof_of[d], a)] = s * f * m.as_f64().unwrap();
            }
            lower[a] = (s * range[0] / f).min(s * range[1] / f);
            upper[a] = (s * range[0] / f).max(s * range[1] / f);
        }
        let problem = Problem::new(
            contacts
                .iter()
                .map(|c| {
                    let v =
                        |f: &str| Vector3::from_vec(serde_json::from_value(c[f].clone()).unwrap());
                    Contact::point(v("point"), v("normal"), settings.friction)
                })
                .collect(),
            scene.center_of_mass_in_scene(),
            FrictionModel::Pyramid { sides: 8 },
            Some(Transmission {
                jacobian,
                actuation: Actuation {
                    matrix,
                    lower,
                    upper,
                },
            }),
        )
        .unwrap();
        // The same matrices, entry by entry (our J and M against MuJoCo's).
        let ours = scored.problem.transmission().unwrap();
        let theirs = problem.transmission().unwrap();
        let jacobian_gap = (&ours.jacobian - &theirs.jacobian).amax();
        let actuation_gap = (&ours.actuation.matrix - &theirs.actuation.matrix).amax();
        assert!(
            jacobian_gap < 1e-9 && actuation_gap < 1e-9,
            "{jacobian_gap} {actuation_gap}"
        );
        largest_entry = largest_entry.max(jacobian_gap).max(actuation_gap);
        let mut solver = direction_solver(&problem, Backend::Auto).unwrap();
        for (d, s) in scored.quality.directions.iter().zip(&task.wrenches) {
            let reference = solver.solve_direction(s);
            assert_eq!(d.solution.status, reference.status, "{s:?}");
            if let (Some(a), Some(b)) = (d.solution.alpha, reference.alpha) {
                let difference = (a - b).abs() / b.abs().max(1.0);
                assert!(difference <= 1e-7, "{s:?}: {a} against {b}");
                largest = largest.max(difference);
                compared += 1;
            }
        }
    }
    assert!(compared > 100, "{compared} directions compared");
    eprintln!(
        "{compared} directions agree, largest relative difference {largest:.1e}; J and M entries within {largest_entry:.1e}"
    );
}

/// The bundled pinch's scene and its explicit contacts.
fn bundled_pinch() -> (Scene, Vec<ContactSpec>) {
    let path = project().join("grasps/shadow_pinch_bottle.json");
    let grasp = tendongrasp::grasp::GraspFile::read(&path).unwrap();
    let scene = Scene::load(&path, &grasp, None, None).unwrap();
    (scene, grasp.contacts.unwrap())
}

fn alpha(scene: &Scene, specs: &[ContactSpec], passive: PassiveSpec, s: &Vector6<f64>) -> f64 {
    let settings = MetricSettings {
        passive,
        ..MetricSettings::default()
    };
    let contacts = explicit_contacts(scene, specs).unwrap();
    let (problem, _) = metric_problem(scene, &contacts, &settings).unwrap();
    direction_solver(&problem, Backend::Auto)
        .unwrap()
        .solve_direction(s)
        .alpha
        .unwrap()
}

#[test]
fn a_rigid_joint_is_the_joint_without_its_equilibrium_row() {
    let (scene, specs) = bundled_pinch();
    let settings = MetricSettings::default();
    let contacts = explicit_contacts(&scene, &specs).unwrap();
    let rigid = PassiveSpec {
        rigid: vec!["rh_FFJ1".into(), "rh_FFJ3".into()],
        ..Default::default()
    };
    let with_rigid = MetricSettings {
        passive: rigid.clone(),
        ..settings.clone()
    };
    let (problem, reactions) = metric_problem(&scene, &contacts, &with_rigid).unwrap();
    assert_eq!(
        reactions
            .iter()
            .map(|r| r.describe(&scene.world.hand))
            .collect::<Vec<_>>()[..2],
        ["rigid rh_FFJ1", "rigid rh_FFJ3"]
    );
    // The same problem with the two joints' rows of Jᵀ f = M a deleted.
    let (plain, stops) = metric_problem(&scene, &contacts, &settings).unwrap();
    let t = plain.transmission().unwrap();
    let drop: Vec<usize> = ["rh_FFJ1", "rh_FFJ3"]
        .iter()
        .map(|n| scene.world.hand.joints[scene.world.hand.joint(n).unwrap()].dof_address)
        .collect();
    let keep: Vec<usize> = (0..plain.dof()).filter(|d| !drop.contains(d)).collect();
    let jacobian = t.jacobian.select_columns(&keep);
    let matrix = t.actuation.matrix.select_rows(&keep);
    let reduced = Problem::new(
        plain.contacts().to_vec(),
        plain.wrench_origin(),
        plain.friction_model(),
        Some(Transmission {
            jacobian,
            actuation: Actuation {
                matrix,
                lower: t.actuation.lower.clone(),
                upper: t.actuation.upper.clone(),
            },
        }),
    )
    .unwrap();
    assert_eq!(
        stops.len(),
        4,
        "the bundled hand's J1 <= J2 stops, all at J1 = J2"
    );
    let mut a = direction_solver(&problem, Backend::Auto).unwrap();
    let mut b = direction_solver(&reduced, Backend::Auto).unwrap();
    let mut c = direction_solver(&problem, Backend::Clarabel).unwrap();
    for s in directions() {
        let (x, y, z) = (
            a.solve_direction(&s),
            b.solve_direction(&s),
            c.solve_direction(&s),
        );
        assert_eq!(x.status, y.status, "{s:?}");
        if let (Some(x), Some(y), Some(z)) = (x.alpha, y.alpha, z.alpha) {
            assert!(
                (x - y).abs() <= 1e-7 * y.abs().max(1.0),
                "{s:?}: {x} against {y}"
            );
            assert!(
                (x - z).abs() <= 1e-5 * z.abs().max(1.0),
                "clarabel {z} against {x}"
            );
        }
    }
}

#[test]
fn stops_act_only_where_the_pose_is_on_them_and_a_pose_past_one_is_an_error() {
    let (mut scene, specs) = bundled_pinch();
    let plus_z = Vector6::new(0.0, 0.0, 1.0, 0.0, 0.0, 0.0);
    // The bundled hand declares J1 <= J2; the pinch is at J1 = J2 = 0.5.
    let on_stop = alpha(&scene, &specs, PassiveSpec::default(), &plus_z);
    // Below the stop (J1 < J2), the J0 tendon's equal torques on J1 and J2 are all there is.
    let mut joints = BTreeMap::new();
    joints.insert("rh_FFJ1".to_string(), 0.5 - 2e-4);
    let mut q = scene.joint_values();
    q.extend(joints);
    scene.set_joints(&q).unwrap();
    let below = alpha(&scene, &specs, PassiveSpec::default(), &plus_z);
    let rigid = PassiveSpec {
        rigid: vec!["rh_FFJ1".into()],
        ..Default::default()
    };
    let below_rigid = alpha(&scene, &specs, rigid, &plus_z);
    assert!(
        on_stop > 10.0 && below < 1e-9 && below_rigid > 10.0,
        "on the stop {on_stop}, below it {below}, below it with J1 rigid {below_rigid}"
    );
    // Past the stop (J1 > J2): an error naming both joints and their values.
    q.insert("rh_FFJ1".into(), 0.6);
    scene.set_joints(&q).unwrap();
    let contacts = explicit_contacts(&scene, &specs).unwrap();
    let e = metric_problem(&scene, &contacts, &MetricSettings::default()).unwrap_err();
    let text = e.to_string();
    assert!(
        matches!(e, GraspError::Invalid { .. })
            && text.contains("rh_FFJ1 = 0.6")
            && text.contains("rh_FFJ2 = 0.5")
            && text.contains("rh_FFJ1 <= rh_FFJ2"),
        "{text}"
    );
}

#[test]
fn a_joint_at_its_limit_reacts_only_with_joint_limits() {
    // A one-link finger flexing about x (+x flexes), at its lower limit 0, with a motor of
    // ±0.1 N·m and a contact at its tip, z = 0.04.
    let hand = scratch("limit.xml");
    std::fs::write(
        &hand,
        r#"<mujoco><worldbody><body name="link"><joint name="flex" axis="1 0 0" range="0 1.5"/>
           <geom type="capsule" size="0.01 0.02" pos="0 0 0.02"/></body></worldbody>
           <actuator><motor name="m" joint="flex" forcerange="-0.1 0.1"/></actuator></mujoco>"#,
    )
    .unwrap();
    let scene = scene_of(&hand);
    let o = scene.center_of_mass_in_scene();
    let tip = Vector3::new(0.0, 0.0, 0.04);
    // The contact pushing along `n` with force F, as a wrench about the object's centre of mass
    // o: [F n; (p − o) × F n] = F w. Its α along w/‖w‖ with and without joint limits.
    let solve = |n: Vector3<f64>, joint_limits: bool| {
        let specs = vec![ContactSpec {
            body: "link".into(),
            pad: None,
            point: tip.into(),
            normal: n.into(),
        }];
        let contacts = explicit_contacts(&scene, &specs).unwrap();
        let settings = MetricSettings {
            passive: PassiveSpec {
                joint_limits,
                ..Default::default()
            },
            ..MetricSettings::default()
        };
        let (problem, reactions) = metric_problem(&scene, &contacts, &settings).unwrap();
        let arm = (tip - o).cross(&n);
        let w = Vector6::new(n.x, n.y, n.z, arm.x, arm.y, arm.z);
        let mut solver = direction_solver(&problem, Backend::Auto).unwrap();
        (solver.solve_direction(&w.normalize()), w.norm(), reactions)
    };
    // Pushing along −y, the object pushes the tip along +y and the joint down (−0.04 F about
    // x), into its limit: the motor alone holds F = 0.1 / 0.04 = 2.5 N; the limit, pushing the
    // joint up, holds any force.
    let (motor, w, none) = solve(-Vector3::y(), false);
    assert!(none.is_empty());
    assert!(
        (motor.alpha.unwrap() - 2.5 * w).abs() < 1e-9,
        "{:?}",
        motor.alpha
    );
    let (limited, _, reactions) = solve(-Vector3::y(), true);
    assert_eq!(reactions.len(), 1);
    assert_eq!(reactions[0].describe(&scene.world.hand), "flex lower limit");
    assert_eq!(
        limited.status,
        tendongrasp::metric::DirectionStatus::Unbounded
    );
    // Pushing along +y flexes the joint, away from its limit: the limit cannot help.
    for joint_limits in [false, true] {
        let (away, w, _) = solve(Vector3::y(), joint_limits);
        assert!(
            (away.alpha.unwrap() - 2.5 * w).abs() < 1e-9,
            "{:?}",
            away.alpha
        );
    }
}

fn write_grasp(name: &str, change: impl FnOnce(&mut Value)) -> PathBuf {
    let mut v: Value = serde_json::from_str(
        &std::fs::read_to_string(project().join("grasps/shadow_pinch_bottle.json")).unwrap(),
    )
    .unwrap();
    v["hand"] = json!(project().join("hands/shadow_hand.xml"));
    v["object"] = json!(project().join("objects/bottle.obj"));
    change(&mut v);
    let path = scratch(name);
    std::fs::write(&path, v.to_string()).unwrap();
    path
}

fn score_json(grasp: &Path, extra: &[&str]) -> Value {
    let mut args = vec![
        "score",
        "--grasp",
        grasp.to_str().unwrap(),
        "--task",
        "support",
        "--json",
    ];
    args.extend(extra);
    let out = run(&args);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

#[test]
fn results_name_actuators_and_passive_reactions() {
    let grasp = write_grasp("named.json", |_| {});
    let v = score_json(&grasp, &["--rigid", "rh_FFJ1"]);
    let hand = load_hand(&project().join("hands/shadow_hand.xml")).unwrap();
    let actuators: Vec<String> = serde_json::from_value(v["actuators"].clone()).unwrap();
    let names: Vec<String> = hand
        .actuators
        .iter()
        .map(|a| a.name.clone().unwrap())
        .collect();
    assert_eq!(actuators, names, "the hand file's actuators, in file order");
    let passive: Vec<String> = serde_json::from_value(v["passive"].clone()).unwrap();
    assert_eq!(passive[0], "rigid rh_FFJ1");
    assert!(passive.contains(&"rh_FFJ1 <= rh_FFJ2".to_string()));
    for d in v["directions"].as_array().unwrap() {
        assert_eq!(d["activations"].as_array().unwrap().len(), names.len());
        let reactions = d["passive_reactions"].as_array().unwrap();
        assert_eq!(reactions.len(), passive.len());
        assert_eq!(reactions[0]["constraint"], "rigid rh_FFJ1");
    }
    // The same flags as the file's metric.passive give the same scores.
    let declared = write_grasp("declared.json", |v| {
        v["metric"]["passive"] = json!({ "rigid": ["rh_FFJ1"] })
    });
    assert_eq!(score_json(&declared, &[])["quality"], v["quality"]);
}

#[test]
fn bad_passive_declarations_are_errors_naming_the_field() {
    let cases: Vec<(PathBuf, Vec<&str>, Vec<&str>)> = vec![
        (
            write_grasp("unknown_rigid.json", |v| {
                v["metric"] = json!({ "passive": { "rigid": ["rh_FFJ9"] } })
            }),
            vec![],
            vec!["metric.passive.rigid[0]", "rh_FFJ9"],
        ),
        (
            write_grasp("bad_inequality.json", |v| {
                v["metric"] = json!({ "passive": { "inequalities": ["rh_FFJ1 < rh_FFJ2"] } })
            }),
            vec![],
            vec!["metric.passive.inequalities[0]", "JOINT_A <= JOINT_B"],
        ),
        (
            write_grasp("typo.json", |v| {
                v["metric"] = json!({ "passive": { "rigd": ["rh_FFJ1"] } })
            }),
            vec![],
            vec!["metric.passive", "rigd"],
        ),
        (
            write_grasp("flag.json", |_| {}),
            vec!["--rigid", "nope"],
            vec!["--rigid", "nope"],
        ),
        (
            write_grasp("flag2.json", |_| {}),
            vec!["--inequality", "rh_FFJ1 <= nope"],
            vec!["--inequality", "nope"],
        ),
        (
            write_grasp("violated.json", |v| v["joints"]["rh_FFJ1"] = json!(0.9)),
            vec![],
            vec!["joints", "rh_FFJ1 = 0.9", "rh_FFJ1 <= rh_FFJ2"],
        ),
    ];
    for (grasp, extra, words) in cases {
        let mut args = vec![
            "score",
            "--grasp",
            grasp.to_str().unwrap(),
            "--task",
            "support",
        ];
        args.extend(extra);
        let out = run(&args);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{stderr}");
        for w in words {
            assert!(stderr.contains(w), "{w} not in {stderr}");
        }
    }
}

#[test]
fn a_sidecar_declares_passive_constraints_for_a_third_party_file() {
    let dir = scratch("sidecar");
    std::fs::create_dir_all(&dir).unwrap();
    let hand = dir.join("finger.xml");
    std::fs::write(
        &hand,
        r#"<mujoco><worldbody><body name="a"><joint name="j2" axis="1 0 0" range="0 1.5"/>
           <geom type="capsule" size="0.01 0.02" pos="0 0 0.02"/>
           <body name="b" pos="0 0 0.04"><joint name="j1" axis="1 0 0" range="0 1.5"/>
           <geom type="capsule" size="0.01 0.02" pos="0 0 0.02"/></body></body></worldbody></mujoco>"#,
    )
    .unwrap();
    assert!(load_hand(&hand).unwrap().passive.is_empty());
    std::fs::write(
        dir.join("finger.passive.json"),
        r#"{"inequalities": ["j1 <= j2"], "rigid": ["j1"]}"#,
    )
    .unwrap();
    let model = load_hand(&hand).unwrap();
    assert_eq!(
        model.passive.spec(&model),
        PassiveSpec {
            rigid: vec!["j1".into()],
            inequalities: vec!["j1 <= j2".into()],
            joint_limits: false
        }
    );
    std::fs::write(dir.join("finger.passive.json"), r#"{"rigid": ["j7"]}"#).unwrap();
    let e = load_hand(&hand).unwrap_err().to_string();
    assert!(
        e.contains("finger.passive.json") && e.contains("rigid[0]") && e.contains("j7"),
        "{e}"
    );
}
