//! `import` of DexGraspNet, BODex and DexGraspBench files and their export: fixtures written
//! here, round trips import → export → import equal to 1e-12, malformed files are errors naming
//! the file and the place; NumPy (where Python has it) reads what is written and writes what
//! is read.

mod common;

use common::{scratch_folder, tendongrasp, write_file};
use nalgebra::Isometry3;
use serde_json::Value;
use std::path::{Path, PathBuf};
use tendongrasp::dataset::npy::{npy_bytes, read_npy, read_npy_item};
use tendongrasp::dataset::pickle::{ArrayData, NdArray, PyValue};
use tendongrasp::dataset::shadow::{ShadowMapping, DEXGRASPNET_JOINTS};
use tendongrasp::dataset::{bodex, dexgraspnet, pose_vector_joints, DatasetGrasp};
use tendongrasp::grasp::GraspFile;
use tendongrasp::hand::{load_hand, HandModel};

fn project() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn bundled() -> PathBuf {
    project().join("hands/shadow_hand.xml")
}

fn bottle() -> PathBuf {
    project().join("objects/bottle.obj")
}

fn key(k: &str) -> PyValue {
    PyValue::Str(k.into())
}

fn array(shape: Vec<usize>, v: Vec<f64>) -> PyValue {
    PyValue::Array(NdArray {
        shape,
        dtype: "<f8".into(),
        data: ArrayData::Numbers(v),
    })
}

/// A deterministic number in [lo, hi] for index k.
fn spread(k: usize, lo: f64, hi: f64) -> f64 {
    let t = ((k as f64 + 0.5) * 0.618_033_988_749_895).fract();
    lo + t * (hi - lo)
}

/// A DexGraspNet grasp `k`: its qpos dict (within DexGraspNet's joint ranges) and scale.
fn dexgraspnet_grasp(k: usize) -> Vec<(String, f64)> {
    let mut q = vec![
        ("WRJTx".to_string(), spread(k, -0.1, 0.1)),
        ("WRJTy".into(), spread(k + 1, -0.1, 0.1)),
        ("WRJTz".into(), spread(k + 2, -0.1, 0.1)),
        ("WRJRx".into(), spread(k + 3, -3.0, 3.0)),
        ("WRJRy".into(), spread(k + 4, -1.5, 1.5)),
        ("WRJRz".into(), spread(k + 5, -3.0, 3.0)),
    ];
    for (i, (name, _)) in DEXGRASPNET_JOINTS.iter().enumerate() {
        let (lo, hi) = match &name[7..] {
            n if n.ends_with('3') && !n.starts_with("TH") => (-0.349, 0.349),
            "LFJ4" => (0.0, 0.785),
            "THJ4" => (-1.047, 1.047),
            "THJ3" => (0.0, 1.222),
            "THJ2" => (-0.209, 0.209),
            "THJ1" => (-0.524, 0.524),
            "THJ0" => (-1.571, 0.0),
            _ => (0.0, 1.571),
        };
        q.push((name.to_string(), spread(7 * k + i, lo, hi)));
    }
    q
}

fn dexgraspnet_file(grasps: &[Vec<(String, f64)>], scale: f64) -> Vec<u8> {
    let items = grasps
        .iter()
        .map(|q| {
            PyValue::Dict(vec![
                (key("scale"), PyValue::Float(scale)),
                (
                    key("qpos"),
                    PyValue::Dict(
                        q.iter()
                            .map(|(n, v)| (key(n), PyValue::Float(*v)))
                            .collect(),
                    ),
                ),
                (key("energy"), PyValue::Float(1.5)),
            ])
        })
        .collect();
    npy_bytes(&[grasps.len()], items)
}

/// `tendongrasp import --from FORMAT FILE --hand HAND --object bottle --out OUT` and `extra`.
fn run_import(
    format: &str,
    file: &Path,
    hand: &Path,
    out: &Path,
    extra: &[&str],
) -> std::process::Output {
    let object = bottle();
    let mut args = vec![
        "import",
        "--from",
        format,
        file.to_str().unwrap(),
        "--hand",
        hand.to_str().unwrap(),
        "--object",
        object.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ];
    args.extend_from_slice(extra);
    tendongrasp(&args)
}

fn import(format: &str, file: &Path, hand: &Path, out: &Path) -> Value {
    let result = run_import(format, file, hand, out, &["--force"]);
    assert!(
        result.status.success(),
        "import failed: {}",
        String::from_utf8_lossy(&result.stderr)
    );
    serde_json::from_str(&std::fs::read_to_string(out).unwrap()).unwrap()
}

/// The imported grasps as (hand qpos vector, base pose, scale, object pose).
fn imported(doc: &Value, out: &Path, hand: &HandModel) -> Vec<Imported> {
    doc["grasps"]
        .as_array()
        .unwrap()
        .iter()
        .map(|g| {
            let grasp = GraspFile::parse(&g.to_string()).unwrap();
            // Paths are relative to the output file.
            let hand_path = tendongrasp::grasp::resolve(out, &grasp.hand);
            assert!(hand_path.is_file(), "{}", hand_path.display());
            let mut qpos = hand.reference_qpos();
            for (name, v) in &grasp.joints {
                qpos[hand.joints[hand.joint(name).unwrap()].qpos_address] = *v;
            }
            (
                qpos,
                grasp.base_pose.isometry("base_pose").unwrap(),
                grasp.object_scale,
                grasp.object_pose.isometry("object_pose").unwrap(),
            )
        })
        .collect()
}

/// An imported grasp: hand qpos vector, base pose, object scale, object pose.
type Imported = (Vec<f64>, Isometry3<f64>, f64, Isometry3<f64>);

/// The imported grasps as dataset grasps, to write again.
fn as_dataset(grasps: &[Imported], hand: &HandModel) -> Vec<DatasetGrasp> {
    grasps
        .iter()
        .map(|(qpos, base, scale, object)| DatasetGrasp {
            base_pose: *base,
            joints: hand
                .joints
                .iter()
                .filter_map(|j| Some((j.name.clone()?, qpos[j.qpos_address])))
                .collect(),
            object_scale: *scale,
            object_pose: *object,
        })
        .collect()
}

fn dict_numbers(v: &PyValue) -> Vec<(String, f64)> {
    match v {
        PyValue::Dict(items) => items
            .iter()
            .map(|(k, v)| match (k, v) {
                (PyValue::Str(k), PyValue::Float(x)) => (k.clone(), *x),
                other => panic!("{other:?}"),
            })
            .collect(),
        other => panic!("{other:?}"),
    }
}

fn hands() -> Vec<PathBuf> {
    let mut hands = vec![bundled()];
    let menagerie =
        project().join("../shared/reference/mujoco_menagerie/shadow_hand/right_hand.xml");
    if menagerie.is_file() {
        hands.push(menagerie);
    } else {
        eprintln!("the Menagerie Shadow hand is absent: its round trip is skipped");
    }
    hands
}

#[test]
fn the_shadow_mapping_follows_the_axes() {
    let hand = load_hand(&bundled()).unwrap();
    let mapping = ShadowMapping::new(&hand).unwrap();
    let sign = |dataset: &str| {
        let k = DEXGRASPNET_JOINTS
            .iter()
            .position(|(n, _)| *n == dataset)
            .unwrap();
        let (j, s) = mapping.joints[k];
        (hand.joints[j].name.clone().unwrap(), s)
    };
    // The OpenAI model turns every knuckle about +y; Shadow's FF and MF knuckles turn about −y.
    assert_eq!(sign("robot0:FFJ3"), ("rh_FFJ4".into(), -1.0));
    assert_eq!(sign("robot0:RFJ3"), ("rh_RFJ4".into(), 1.0));
    assert_eq!(sign("robot0:LFJ4"), ("rh_LFJ5".into(), 1.0));
    assert_eq!(sign("robot0:THJ0").0, "rh_THJ1");
    assert_eq!(mapping.root, hand.body("rh_palm").unwrap());
}

#[test]
fn dexgraspnet_round_trips_to_1e_12() {
    let dir = scratch_folder("dgn-round-trip");
    let originals: Vec<Vec<(String, f64)>> = (0..5).map(dexgraspnet_grasp).collect();
    let file = write_file(&dir, "core-bottle.npy", dexgraspnet_file(&originals, 0.08));
    for (h, hand_path) in hands().iter().enumerate() {
        let hand = load_hand(hand_path).unwrap();
        let out = dir.join(format!("imported{h}.json"));
        let doc = import("dexgraspnet", &file, hand_path, &out);
        assert_eq!(doc["imported_from"]["format"], "dexgraspnet");
        let grasps = imported(&doc, &out, &hand);
        assert_eq!(grasps.len(), 5);
        assert_eq!(grasps[0].2, 0.08);
        let again = write_file(
            &dir,
            &format!("again{h}.npy"),
            dexgraspnet::write(&hand, &as_dataset(&grasps, &hand)).unwrap(),
        );
        let back = read_npy(&again).unwrap();
        let ArrayData::Objects(items) = back.data else {
            panic!()
        };
        for (item, original) in items.iter().zip(&originals) {
            let q = dict_numbers(item.get("qpos").unwrap());
            assert_eq!(q.len(), original.len());
            for (name, v) in original {
                let w = q.iter().find(|(n, _)| n == name).unwrap().1;
                assert!((v - w).abs() < 1e-12, "{name}: {v} then {w}");
            }
        }
        // And a second import gives the same grasps.
        let doc2 = import("dexgraspnet", &again, hand_path, &dir.join("again.json"));
        let second = imported(&doc2, &out, &hand);
        for (a, b) in grasps.iter().zip(&second) {
            for (x, y) in a.0.iter().zip(&b.0) {
                assert!((x - y).abs() < 1e-12);
            }
            assert!((a.1.translation.vector - b.1.translation.vector).norm() < 1e-12);
            assert!(a.1.rotation.angle_to(&b.1.rotation) < 1e-12);
        }
    }
}

/// A BODex file for `hand`: `robot_pose` [1, 2, 3, 7 + n] (pregrasp, grasp, squeeze).
fn bodex_file(hand: &HandModel) -> (Vec<u8>, Vec<Vec<f64>>) {
    let n = pose_vector_joints(hand).unwrap().len();
    let mut values = Vec::new();
    let mut grasps = Vec::new();
    for g in 0..2 {
        for stage in 0..3 {
            let (a, b, c, d) = (
                spread(g + stage, -1.0, 1.0),
                spread(g + 5, -1.0, 1.0),
                spread(g + 7, -1.0, 1.0),
                spread(g + 9, 0.1, 1.0),
            );
            let norm = (a * a + b * b + c * c + d * d).sqrt();
            let mut row = vec![
                0.01 * g as f64,
                -0.02,
                0.3,
                d / norm,
                a / norm,
                b / norm,
                c / norm,
            ];
            row.extend((0..n).map(|j| spread(31 * g + 7 * stage + j, -0.2, 0.5)));
            if stage == 1 {
                grasps.push(row.clone());
            }
            values.extend(row);
        }
    }
    let item = PyValue::Dict(vec![
        (key("robot_pose"), array(vec![1, 2, 3, 7 + n], values)),
        (key("obj_scale"), array(vec![1], vec![0.12])),
        (
            key("obj_pose"),
            array(vec![1, 7], vec![0.0, 0.0, 0.05, 1.0, 0.0, 0.0, 0.0]),
        ),
        (key("world_cfg"), PyValue::List(vec![PyValue::None])),
    ]);
    (npy_bytes(&[], vec![item]), grasps)
}

#[test]
fn bodex_round_trips_to_1e_12() {
    let dir = scratch_folder("bodex-round-trip");
    for (h, hand_path) in hands().iter().enumerate() {
        let hand = load_hand(hand_path).unwrap();
        let (bytes, rows) = bodex_file(&hand);
        let file = write_file(&dir, &format!("obj{h}_grasp.npy"), bytes);
        let out = dir.join(format!("imported{h}.json"));
        let grasps = imported(&import("bodex", &file, hand_path, &out), &out, &hand);
        assert_eq!(grasps.len(), 2);
        assert_eq!(grasps[0].2, 0.12);
        let again = write_file(
            &dir,
            &format!("again{h}.npy"),
            bodex::write(&hand, &as_dataset(&grasps, &hand)).unwrap(),
        );
        let back = read_npy_item(&again).unwrap();
        let PyValue::Array(robot_pose) = back.get("robot_pose").unwrap() else {
            panic!()
        };
        let ArrayData::Numbers(values) = &robot_pose.data else {
            panic!()
        };
        let width = rows[0].len();
        for (r, row) in rows.iter().enumerate() {
            for (a, b) in row.iter().zip(&values[r * width..]) {
                assert!((a - b).abs() < 1e-12, "row {r}: {a} then {b}");
            }
        }
        let second = imported(&import("bodex", &again, hand_path, &out), &out, &hand);
        assert_eq!(second.len(), 2);
    }
}

#[test]
fn dexgraspbench_round_trips_through_export() {
    let dir = scratch_folder("bench-round-trip");
    let hand = load_hand(&bundled()).unwrap();
    let n = pose_vector_joints(&hand).unwrap().len();
    let mut qpos = vec![0.01, -0.09, 0.02, 0.5, 0.5, 0.5, 0.5];
    qpos.extend((0..n).map(|j| spread(j, 0.0, 0.3)));
    let item = PyValue::Dict(vec![
        (key("obj_path"), PyValue::Str("assets/object/bottle".into())),
        (key("obj_scale"), PyValue::Float(1.0)),
        (
            key("obj_pose"),
            array(vec![7], vec![0.0, 0.01, 0.0, 1.0, 0.0, 0.0, 0.0]),
        ),
        (key("pregrasp_qpos"), array(vec![7 + n], qpos.clone())),
        (key("grasp_qpos"), array(vec![7 + n], qpos.clone())),
        (key("squeeze_qpos"), array(vec![7 + n], qpos.clone())),
    ]);
    let file = write_file(&dir, "0.npy", npy_bytes(&[], vec![item]));
    let out = dir.join("imported.json");
    let doc = import("dexgraspbench", &file, &bundled(), &out);
    // One grasp file, extracted, exported again.
    let grasp = write_file(&dir, "grasp.json", doc["grasps"][0].to_string());
    let again = dir.join("again.npy");
    let result = tendongrasp(&[
        "export",
        "--grasp",
        grasp.to_str().unwrap(),
        "--dexgraspbench",
        again.to_str().unwrap(),
    ]);
    assert!(
        result.status.success(),
        "{}",
        String::from_utf8_lossy(&result.stderr)
    );
    let back = read_npy_item(&again).unwrap();
    for field in [
        "obj_path",
        "obj_scale",
        "obj_pose",
        "pregrasp_qpos",
        "squeeze_qpos",
    ] {
        assert!(back.get(field).is_some(), "{field}");
    }
    let PyValue::Array(a) = back.get("grasp_qpos").unwrap() else {
        panic!()
    };
    let ArrayData::Numbers(v) = &a.data else {
        panic!()
    };
    for (k, (x, y)) in qpos.iter().zip(v).enumerate() {
        assert!((x - y).abs() < 1e-12, "grasp_qpos[{k}]: {x} then {y}");
    }
    // The grasp has no contacts with the bottle: no squeeze, no pregrasp opening.
    let second = imported(
        &import("dexgraspbench", &again, &bundled(), &out),
        &out,
        &hand,
    );
    assert_eq!(second.len(), 1);
}

#[test]
fn malformed_dataset_files_are_errors_naming_file_and_place() {
    let dir = scratch_folder("dataset-malformed");
    let hand = bundled();
    let fails = |format: &str, file: &Path, words: &[&str]| {
        let out = dir.join("out.json");
        let result = run_import(format, file, &hand, &out, &[]);
        let err = String::from_utf8_lossy(&result.stderr);
        assert_eq!(result.status.code(), Some(1), "{err}");
        assert!(
            err.contains(file.file_name().unwrap().to_str().unwrap()),
            "{err}"
        );
        for w in words {
            assert!(err.contains(w), "{w}: {err}");
        }
        assert!(!err.contains("panicked"), "{err}");
        assert!(!out.exists());
    };
    // NaN in grasp 2's qpos.
    let mut grasps: Vec<Vec<(String, f64)>> = (0..3).map(dexgraspnet_grasp).collect();
    grasps[2][9].1 = f64::NAN;
    let nan = write_file(&dir, "nan.npy", dexgraspnet_file(&grasps, 0.1));
    fails(
        "dexgraspnet",
        &nan,
        &["grasp 2", "qpos.robot0:FFJ0", "NaN", "finite"],
    );
    // A joint missing from grasp 1.
    let mut grasps: Vec<Vec<(String, f64)>> = (0..2).map(dexgraspnet_grasp).collect();
    grasps[1].retain(|(n, _)| n != "robot0:THJ2");
    let missing = write_file(&dir, "missing.npy", dexgraspnet_file(&grasps, 0.1));
    fails("dexgraspnet", &missing, &["grasp 1", "robot0:THJ2"]);
    // A wrong shape: robot_pose one column short.
    let model = load_hand(&hand).unwrap();
    let n = pose_vector_joints(&model).unwrap().len();
    let short = PyValue::Dict(vec![
        (
            key("robot_pose"),
            array(vec![2, 6 + n], vec![0.0; 2 * (6 + n)]),
        ),
        (key("obj_scale"), PyValue::Float(1.0)),
        (
            key("obj_pose"),
            array(vec![7], vec![0., 0., 0., 1., 0., 0., 0.]),
        ),
    ]);
    let shape = write_file(&dir, "shape.npy", npy_bytes(&[], vec![short]));
    fails(
        "bodex",
        &shape,
        &["robot_pose", "shape", &format!("{}", 7 + n)],
    );
    // A wrong dtype: the pose vector as a string; a numeric .npy instead of pickled objects.
    let text = PyValue::Dict(vec![
        (key("grasp_qpos"), PyValue::Str("0 0 0".into())),
        (key("obj_scale"), PyValue::Float(1.0)),
        (
            key("obj_pose"),
            array(vec![7], vec![0., 0., 0., 1., 0., 0., 0.]),
        ),
    ]);
    let dtype = write_file(&dir, "dtype.npy", npy_bytes(&[], vec![text]));
    fails(
        "dexgraspbench",
        &dtype,
        &["grasp_qpos", "a str, not numbers"],
    );
    let mut numeric = b"\x93NUMPY\x01\x00".to_vec();
    let header = "{'descr': '<f8', 'fortran_order': False, 'shape': (2,), }";
    let padded = format!("{header:<117}\n");
    numeric.extend((padded.len() as u16).to_le_bytes());
    numeric.extend(padded.as_bytes());
    numeric.extend([0u8; 16]);
    let numeric = write_file(&dir, "numeric.npy", numeric);
    fails("bodex", &numeric, &["<f8", "not the pickled objects"]);
    // A NaN inside an array names its index; a non-unit quaternion is refused.
    let mut values = vec![0.0; 7 + n];
    values[3] = 1.0;
    values[9] = f64::NAN;
    let nan_array = PyValue::Dict(vec![
        (key("grasp_qpos"), array(vec![7 + n], values)),
        (key("obj_scale"), PyValue::Float(1.0)),
        (
            key("obj_pose"),
            array(vec![7], vec![0., 0., 0., 2., 0., 0., 0.]),
        ),
    ]);
    let nan2 = write_file(&dir, "nan2.npy", npy_bytes(&[], vec![nan_array]));
    fails(
        "dexgraspbench",
        &nan2,
        &["grasp_qpos", "element [9]", "NaN"],
    );
    // Truncated files and files that are not .npy.
    let good = dexgraspnet_file(&[dexgraspnet_grasp(0)], 0.1);
    let cut = write_file(&dir, "cut.npy", &good[..good.len() - 9]);
    fails("dexgraspnet", &cut, &["pickle"]);
    let json = write_file(&dir, "json.npy", "{\"grasps\": []}");
    fails("dexgraspnet", &json, &["not a NumPy .npy file"]);
}

/// NumPy reads the files written here and writes files read here (skipped without NumPy).
#[test]
fn numpy_agrees() {
    let has_numpy = std::process::Command::new("python3")
        .args(["-c", "import numpy"])
        .output()
        .is_ok_and(|o| o.status.success());
    if !has_numpy {
        eprintln!("skipped: needs Python's numpy (pip install numpy)");
        return;
    }
    let dir = scratch_folder("dataset-numpy");
    let hand_model = load_hand(&bundled()).unwrap();
    let n = pose_vector_joints(&hand_model).unwrap().len();
    // NumPy writes a DexGraspNet list (np.float32 scale) and a BODex dict of float32 arrays.
    let script = format!(
        r#"
import json, numpy as np
names = {names}
rows = []
for k in range(3):
    q = {{'WRJTx': 0.01 * k, 'WRJTy': -0.02, 'WRJTz': 0.03, 'WRJRx': 0.1, 'WRJRy': -0.2, 'WRJRz': 0.3 * k}}
    for i, n in enumerate(names):
        q[n] = 0.1 + 0.01 * i - (0.2 if n.endswith('THJ0') else 0.0)
    rows.append(dict(scale=np.float32(0.06), qpos=q, energy=np.float64(1.0)))
np.save('{dir}/dgn.npy', rows, allow_pickle=True)
pose = np.zeros((1, 2, 3, {width}), dtype=np.float32)
pose[..., 3] = 1.0
pose[..., 7:] = np.linspace(-0.3, 0.3, {n}, dtype=np.float32)
pose[0, 1, 1, 0] = 0.125
np.save('{dir}/bodex.npy', dict(robot_pose=pose, obj_scale=np.array([0.1]), obj_pose=np.array([[0, 0, 0, 1, 0, 0, 0]], dtype=np.float64)), allow_pickle=True)
json.dump(dict(bodex=pose[0, :, 1].astype(np.float64).tolist()), open('{dir}/expected.json', 'w'))
"#,
        names = serde_json::to_string(
            &DEXGRASPNET_JOINTS
                .iter()
                .map(|(n, _)| *n)
                .collect::<Vec<_>>()
        )
        .unwrap(),
        dir = dir.display(),
        width = 7 + n,
    );
    let run = |script: &str| {
        let out = std::process::Command::new("python3")
            .args(["-c", script])
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        String::from_utf8_lossy(&out.stdout).into_owned()
    };
    run(&script);
    let out = dir.join("dgn.json");
    let dgn = import("dexgraspnet", &dir.join("dgn.npy"), &bundled(), &out);
    assert_eq!(dgn["grasps"].as_array().unwrap().len(), 3);
    assert_eq!(dgn["grasps"][0]["object_scale"], 0.06f32 as f64);
    let bodex = import("bodex", &dir.join("bodex.npy"), &bundled(), &out);
    let expected: Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("expected.json")).unwrap()).unwrap();
    let grasps = imported(&bodex, &out, &hand_model);
    for (g, row) in grasps.iter().zip(expected["bodex"].as_array().unwrap()) {
        let row: Vec<f64> = serde_json::from_value(row.clone()).unwrap();
        assert_eq!(g.1.translation.vector.x, row[0]);
        let names = pose_vector_joints(&hand_model).unwrap();
        for (name, v) in names.iter().zip(&row[7..]) {
            assert_eq!(
                g.0[hand_model.joints[hand_model.joint(name).unwrap()].qpos_address],
                *v
            );
        }
    }
    // NumPy reads what export writes.
    let bench = dir.join("bench.npy");
    let result = tendongrasp(&[
        "export",
        "--grasp",
        project()
            .join("grasps/shadow_pinch_bottle.json")
            .to_str()
            .unwrap(),
        "--dexgraspbench",
        bench.to_str().unwrap(),
    ]);
    assert!(result.status.success());
    let report = run(&format!(
        r#"
import numpy as np
d = np.load('{}', allow_pickle=True).item()
print(sorted(d), d['grasp_qpos'].dtype, d['grasp_qpos'].shape, type(d['obj_scale']).__name__, d['obj_pose'].shape)
"#,
        bench.display()
    ));
    assert_eq!(
        report.trim(),
        format!("['grasp_qpos', 'obj_path', 'obj_pose', 'obj_scale', 'pregrasp_qpos', 'squeeze_qpos'] float64 ({},) float (7,)", 7 + n)
    );
}

/// DexGraspNet's own kinematics (its model's tree, `tests/data/dexgraspnet_shadow_kinematics.xml`)
/// against an imported grasp's on the bundled and Menagerie hands: the fingers' bodies land on
/// DexGraspNet's, the first, middle and ring fingers exactly, the thumb within 0.5 mm and the
/// little finger within 2 mm (the models place the thumb's base and the little finger's
/// metacarpal slightly differently).
#[test]
fn imported_dexgraspnet_grasps_put_the_fingers_where_dexgraspnet_does() {
    use tendongrasp::hand::HandState;
    let dir = scratch_folder("dgn-kinematics");
    let theirs =
        load_hand(&project().join("tests/data/dexgraspnet_shadow_kinematics.xml")).unwrap();
    for k in 0..3 {
        let grasp = dexgraspnet_grasp(k);
        let file = write_file(
            &dir,
            &format!("g{k}.npy"),
            dexgraspnet_file(std::slice::from_ref(&grasp), 1.0),
        );
        // DexGraspNet's palm pose, then its bodies' scene poses.
        let value = |n: &str| grasp.iter().find(|(m, _)| m == n).unwrap().1;
        let root = Isometry3::from_parts(
            nalgebra::Translation3::new(value("WRJTx"), value("WRJTy"), value("WRJTz")),
            tendongrasp::dataset::shadow::euler_xyz(value("WRJRx"), value("WRJRy"), value("WRJRz")),
        );
        let mut state = HandState::new(&theirs);
        for (name, v) in &grasp {
            if let Some(j) = theirs.joint(name) {
                state.qpos[theirs.joints[j].qpos_address] = *v;
            }
        }
        state.forward(&theirs);
        for hand_path in hands() {
            let hand = load_hand(&hand_path).unwrap();
            let out = dir.join(format!("g{k}.json"));
            let g = &imported(&import("dexgraspnet", &file, &hand_path, &out), &out, &hand)[0];
            let mut ours = HandState::new(&hand);
            ours.qpos.copy_from_slice(&g.0);
            ours.forward(&hand);
            for (body, tolerance) in [
                ("ffmiddle", 1e-9),
                ("ffdistal", 1e-9),
                ("mfdistal", 1e-9),
                ("rfdistal", 1e-9),
                ("thmiddle", 5e-4),
                ("thdistal", 5e-4),
                ("lfdistal", 2e-3),
            ] {
                let b = theirs.body(body).unwrap();
                let expected = root * nalgebra::Point3::from(state.body_pos[b]);
                let ob = hand.body(&format!("rh_{body}")).unwrap();
                let got = g.1 * nalgebra::Point3::from(ours.body_pos[ob]);
                let d = (expected - got).norm();
                assert!(d < tolerance, "{}: {body} {d} m off", hand_path.display());
            }
        }
    }
}
