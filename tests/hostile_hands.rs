//! Hostile hand files (MJCF and URDF): each class of bad input a probe of the command line
//! found is an error naming the file, the line and the field (or a warning), never a panic, a
//! stack overflow, a hang or a silent acceptance.

mod common;

use common::{tendongrasp, write_file as write};
use std::path::{Path, PathBuf};
use std::process::Output;
use tendongrasp::hand::{load_hand, HandState, MAX_MJCF_BYTES};

/// A fresh folder for one test's files.
fn folder(test: &str) -> PathBuf {
    common::scratch_folder(&format!("hostile-hands-{test}"))
}

/// The command fails with a message (exit 1, not a panic's 101 or an abort) containing every
/// one of `words`.
fn fails_with(out: &Output, words: &[&str]) {
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    for w in words {
        assert!(stderr.contains(w), "expected `{w}` in: {stderr}");
    }
    assert!(!stderr.contains("internal error"), "{stderr}");
}

/// Loading fails with an error containing the file's name and every one of `words`.
fn load_fails(path: &Path, words: &[&str]) {
    let name = path.file_name().unwrap().to_str().unwrap();
    load_fails_naming(path, name, words);
}

/// Loading `path` fails with an error naming `file` (the main file or one it includes) and
/// containing every one of `words`.
fn load_fails_naming(path: &Path, file: &str, words: &[&str]) {
    let e = load_hand(path).map(|_| ()).unwrap_err().to_string();
    assert!(e.contains(file), "expected `{file}` in: {e}");
    for w in words {
        assert!(e.contains(w), "expected `{w}` in: {e}");
    }
}

const URDF: &str = r#"<robot name="finger">
  <link name="base"/>
  <link name="proximal"><collision><origin xyz="0 0 0.02"/><geometry><box size="0.01 0.01 0.04"/></geometry></collision></link>
  <link name="distal"><collision><origin xyz="0 0 0.01"/><geometry><box size="0.016 0.016 0.02"/></geometry></collision></link>
  <joint name="mcp" type="revolute"><parent link="base"/><child link="proximal"/>
    <origin xyz="0 0.01 0.05" rpy="0.1 -0.2 0.3"/><axis xyz="1 0 0"/><limit lower="-0.3" upper="1.6" effort="2.0" velocity="1"/></joint>
  <joint name="pip" type="revolute"><parent link="proximal"/><child link="distal"/>
    <origin xyz="0 0 0.04"/><axis xyz="1 0 0"/><limit lower="0" upper="1.6" effort="1.0" velocity="1"/></joint>
</robot>"#;

/// A one-finger MJCF with a pad and a motor; `{range}` and `{forcerange}` are filled in.
const MJCF: &str = r#"<mujoco><worldbody>
  <body name="finger">
    <joint name="j" range="{range}"/>
    <geom type="capsule" size="0.01 0.02"/>
    <site name="finger_pad" pos="0.01 0 0"/>
  </body>
</worldbody>
<actuator><motor joint="j" forcerange="{forcerange}"/></actuator></mujoco>"#;

fn mjcf(range: &str, forcerange: &str) -> String {
    MJCF.replace("{range}", range)
        .replace("{forcerange}", forcerange)
}

#[test]
fn inverted_ranges_and_non_finite_urdf_numbers_are_load_errors() {
    let dir = folder("numbers");
    load_fails(
        &write(&dir, "range.xml", mjcf("60 -60", "-1 1")),
        &[":3:", "<joint>", "range", "exceeds"],
    );
    load_fails(
        &write(&dir, "forcerange.xml", mjcf("-60 60", "1 -1")),
        &[":8:", "<motor>", "forcerange", "exceeds"],
    );
    let urdf_cases = [
        (
            "lower.urdf",
            r#"lower="0" upper="1.6""#,
            r#"lower="1.6" upper="0""#,
            "lower",
        ),
        (
            "xyz.urdf",
            r#"xyz="0 0 0.04""#,
            r#"xyz="0 nan 0.04""#,
            "origin xyz",
        ),
        (
            "rpy.urdf",
            r#"rpy="0.1 -0.2 0.3""#,
            r#"rpy="0.1 inf 0.3""#,
            "origin rpy",
        ),
        (
            "axis.urdf",
            r#"<axis xyz="1 0 0"/><limit lower="0""#,
            r#"<axis xyz="nan 0 0"/><limit lower="0""#,
            "axis",
        ),
        (
            "box.urdf",
            r#"size="0.016 0.016 0.02""#,
            r#"size="0.016 nan 0.02""#,
            "box size",
        ),
        (
            "far.urdf",
            r#"xyz="0 0 0.04""#,
            r#"xyz="0 0 1e200""#,
            "beyond",
        ),
        (
            "negative_box.urdf",
            r#"size="0.016 0.016 0.02""#,
            r#"size="0.016 -1 0.02""#,
            "> 0",
        ),
    ];
    for (name, from, to, word) in urdf_cases {
        assert!(URDF.contains(from), "{name}");
        load_fails(&write(&dir, name, URDF.replacen(from, to, 1)), &[word]);
    }
    // What panicked in `f64::clamp` and inside parry is now refused before it starts.
    let targets = write(
        &dir,
        "targets.json",
        r#"{"targets": [{"pad": "finger_pad", "point": [0.05, 0, 0]}]}"#,
    );
    let hand = dir.join("range.xml");
    let out = tendongrasp(&[
        "fit",
        "--hand",
        hand.to_str().unwrap(),
        "--object",
        "objects/sphere.obj",
        "--targets",
        targets.to_str().unwrap(),
        "--out",
        dir.join("out.json").to_str().unwrap(),
    ]);
    fails_with(&out, &["range.xml", "range"]);
}

#[test]
fn a_target_at_1e200_m_is_an_error_not_a_panic() {
    let dir = folder("far");
    let hand = write(&dir, "hand.xml", mjcf("-60 60", "-1 1"));
    let targets = write(
        &dir,
        "targets.json",
        r#"{"targets": [{"pad": "finger_pad", "point": [1e200, 0, 0]}]}"#,
    );
    let out = tendongrasp(&[
        "fit",
        "--hand",
        hand.to_str().unwrap(),
        "--object",
        "objects/sphere.obj",
        "--targets",
        targets.to_str().unwrap(),
        "--out",
        dir.join("out.json").to_str().unwrap(),
    ]);
    fails_with(&out, &["targets.json", "line 1", "beyond"]);
    assert!(!dir.join("out.json").exists());
}

#[test]
fn deep_nesting_costs_memory_not_stack() {
    let dir = folder("deep");
    // 20,000 nested bodies: loaded by an explicit stack, even on a test thread's small stack.
    let depth = 20_000;
    let text = format!(
        "<mujoco><worldbody>{}<joint/><geom size=\"0.01\"/>{}</worldbody></mujoco>",
        "<body pos=\"0 0 0.001\">".repeat(depth),
        "</body>".repeat(depth)
    );
    let model = load_hand(&write(&dir, "deep.xml", &text)).unwrap();
    assert_eq!(model.bodies.len(), depth + 1);
    let state = HandState::new(&model);
    assert!((state.body_pos[depth].z - 0.001 * depth as f64).abs() < 1e-9);
    drop(model);
    // Default classes nest at most 64 deep; a URDF's elements at most 32.
    let defaults = format!(
        "<mujoco><default>{}{}</default><worldbody><body><geom size=\"1\"/></body></worldbody></mujoco>",
        (0..100).map(|k| format!("<default class=\"c{k}\">")).collect::<String>(),
        "</default>".repeat(100)
    );
    load_fails(
        &write(&dir, "defaults.xml", &defaults),
        &["nest more than 64"],
    );
    let urdf = URDF.replace(
        "<link name=\"base\"/>",
        &format!(
            "<link name=\"base\">{}{}</link>",
            "<x>".repeat(5000),
            "</x>".repeat(5000)
        ),
    );
    load_fails(&write(&dir, "deep.urdf", &urdf), &["nest more than 32"]);
    // And the command line reads it without overflowing its stack.
    let out = tendongrasp(&["hand", "info", dir.join("deep.xml").to_str().unwrap()]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

#[test]
fn includes_are_read_once_each_and_within_the_budget() {
    let dir = folder("includes");
    // Nine files each including the next ten times: 10⁸ expansions before, one error now.
    for i in 1..=9 {
        let includes = if i < 9 {
            format!("<include file=\"f{}.xml\"/>", i + 1).repeat(10)
        } else {
            String::new()
        };
        write(
            &dir,
            &format!("f{i}.xml"),
            format!("<mujoco>{includes}<size njmax=\"1\"/></mujoco>"),
        );
    }
    let main = write(
        &dir,
        "fan.xml",
        "<mujoco><include file=\"f1.xml\"/><worldbody><body><geom size=\"1\"/></body></worldbody></mujoco>",
    );
    load_fails_naming(&main, "f8.xml", &["f9.xml is already included"]);
    // A cycle is an include of a file already included.
    write(&dir, "a.xml", "<mujoco><include file=\"b.xml\"/></mujoco>");
    write(&dir, "b.xml", "<mujoco><include file=\"a.xml\"/></mujoco>");
    load_fails_naming(&dir.join("a.xml"), "b.xml", &["a.xml is already included"]);
    // Distinct files that together exceed the budget of MJCF text.
    let part = (MAX_MJCF_BYTES / 3 + 1) as usize;
    let comment = format!("<mujoco><!--{}--></mujoco>", "x".repeat(part));
    let mut includes = String::new();
    for k in 0..3 {
        write(&dir, &format!("big{k}.xml"), &comment);
        includes += &format!("<include file=\"big{k}.xml\"/>");
    }
    let main = write(&dir, "big.xml", format!("<mujoco>{includes}</mujoco>"));
    load_fails_naming(
        &main,
        "big.xml",
        &["big2.xml", "larger than", "limit for one model"],
    );
}

#[test]
fn questionable_hand_files_are_errors_or_warnings() {
    let dir = folder("questionable");
    let body = |inner: &str| format!("<mujoco><worldbody>{inner}</worldbody></mujoco>");
    let cases = [
        (
            "names.xml",
            body("<body name=\"a\"><geom size=\"1\"/></body>\n<body name=\"a\"><geom size=\"1\"/></body>"),
            vec![":2:", "repeated body name `a`", ":1)"],
        ),
        (
            "size.xml",
            body("<body><geom type=\"box\" size=\"0.01 -0.02 0.03\"/></body>"),
            vec!["<geom>", "size 2", "> 0"],
        ),
        (
            "zero.xml",
            body("<body><geom type=\"sphere\"/></body>"),
            vec!["<geom>", "radius"],
        ),
        (
            "classes.xml",
            "<mujoco><default><default class=\"x\"/><default class=\"x\"/></default>\
             <worldbody><body><geom size=\"1\"/></body></worldbody></mujoco>"
                .to_string(),
            vec!["repeated default class `x`"],
        ),
        (
            "orientation.xml",
            body("<body quat=\"1 0 0 0\" euler=\"0 0 90\"><geom size=\"1\"/></body>"),
            vec!["<body>", "2 orientations", "quat, euler"],
        ),
        ("empty.xml", body(""), vec!["no bodies"]),
        (
            "root.xml",
            "<scene><worldbody/></scene>".to_string(),
            vec!["root element is <scene>"],
        ),
    ];
    for (name, text, words) in cases {
        load_fails(&write(&dir, name, &text), &words);
    }
    // A `<robot>` in a .xml file is a URDF, as MuJoCo reads it; a `<mujoco>` in a .urdf file
    // is MJCF (not "a cycle").
    let urdf_as_xml = load_hand(&write(&dir, "robot.xml", URDF)).unwrap();
    assert_eq!(urdf_as_xml.bodies.len(), 4);
    let mjcf_as_urdf = load_hand(&write(&dir, "mujoco.urdf", mjcf("-60 60", "-1 1"))).unwrap();
    assert_eq!(mjcf_as_urdf.actuators.len(), 1);

    let urdf_cases = [
        (
            "self.urdf",
            URDF.replace(
                "effort=\"1.0\" velocity=\"1\"/>",
                "effort=\"1.0\" velocity=\"1\"/><mimic joint=\"pip\"/>",
            ),
            vec!["<joint>", "mimics itself"],
        ),
        (
            "cycle.urdf",
            URDF.replace(
                "effort=\"2.0\" velocity=\"1\"/>",
                "effort=\"2.0\" velocity=\"1\"/><mimic joint=\"pip\"/>",
            )
            .replace(
                "effort=\"1.0\" velocity=\"1\"/>",
                "effort=\"1.0\" velocity=\"1\"/><mimic joint=\"mcp\"/>",
            ),
            vec!["itself mimics"],
        ),
        (
            "effort.urdf",
            URDF.replace("effort=\"1.0\"", "effort=\"-1.0\""),
            vec![":7:", "effort"],
        ),
        (
            "twice.urdf",
            URDF.replace("<link name=\"distal\">", "<link name=\"proximal\">"),
            vec!["repeated link name `proximal`"],
        ),
        (
            "nolinks.urdf",
            "<robot name=\"r\"/>".to_string(),
            vec!["no links"],
        ),
    ];
    for (name, text, words) in urdf_cases {
        load_fails(&write(&dir, name, &text), &words);
    }
    // A moving joint without an effort gets no motor, and a warning says so.
    let path = write(&dir, "no_effort.urdf", URDF.replace(" effort=\"1.0\"", ""));
    let model = load_hand(&path).unwrap();
    assert_eq!(model.actuators.len(), 1);
    assert!(
        model
            .warnings
            .iter()
            .any(|w| w.contains("`pip`") && w.contains("no_effort.urdf:7")),
        "{:?}",
        model.warnings
    );
    let out = tendongrasp(&["hand", "info", path.to_str().unwrap()]);
    assert!(String::from_utf8_lossy(&out.stdout).contains("warning: "));
}

#[test]
fn hands_beyond_the_joint_and_geom_limits_are_refused_at_load() {
    let dir = folder("counts");
    // 600 collision spheres on one body: their self-collision pairs once took gigabytes.
    let spheres: String = (0..600)
        .map(|k| {
            format!(
                "<geom type=\"sphere\" size=\"0.001\" pos=\"{} 0 0\"/>",
                k as f64 * 0.003
            )
        })
        .collect();
    let geoms = write(
        &dir,
        "geoms.xml",
        format!("<mujoco><worldbody><body name=\"b\"><joint name=\"j\" type=\"hinge\"/>{spheres}</body></worldbody></mujoco>"),
    );
    load_fails(&geoms, &["600 collision geoms", "512"]);
    // A chain of 1100 hinges, beyond the metric's 1024 joints.
    let mut chain = String::new();
    for k in 0..1100 {
        chain +=
            &format!("<body name=\"b{k}\" pos=\"0 0 0.01\"><joint name=\"j{k}\" type=\"hinge\"/>");
    }
    chain += &"</body>".repeat(1100);
    let joints = write(
        &dir,
        "joints.xml",
        format!("<mujoco><worldbody>{chain}</worldbody></mujoco>"),
    );
    load_fails(&joints, &["1100 joints", "1024"]);
}

/// Loading `path` succeeds with a warning containing every one of `words`.
fn warns(path: &Path, words: &[&str]) -> tendongrasp::hand::HandModel {
    let model = load_hand(path).unwrap();
    assert!(
        model
            .warnings
            .iter()
            .any(|w| words.iter().all(|word| w.contains(word))),
        "expected a warning with {words:?} in {:?}",
        model.warnings
    );
    model
}

#[test]
fn what_mujocos_schema_does_not_know_is_named_and_what_it_accepts_loads() {
    let dir = folder("schema");
    // A misspelt attribute: MuJoCo refuses it; read past, the joint has no range, and the
    // warning says so.
    let misspelt = mjcf("-60 60", "-1 1").replace("range=\"-60 60\"", "rnage=\"-20 20\"");
    let model = warns(
        &write(&dir, "misspelt.xml", &misspelt),
        &[
            "misspelt.xml:3:",
            "<joint>",
            "unknown attribute `rnage`",
            "did you mean `range`?",
        ],
    );
    assert_eq!(model.joints[0].range, None);
    // An unknown element inside a body; and one with no valid name near it.
    let unknown = mjcf("-60 60", "-1 1").replace("<joint name", "<bodyy/>\n    <joint name");
    warns(
        &write(&dir, "unknown.xml", &unknown),
        &[
            ":3:",
            "<bodyy>",
            "unknown element",
            "did you mean `body`?",
            "inside <body>",
        ],
    );
    let far = mjcf("-60 60", "-1 1").replace("<actuator>", "<muscles/><actuator>");
    let model = warns(
        &write(&dir, "far.xml", &far),
        &["<muscles>: unknown element"],
    );
    assert!(!model.warnings.iter().any(|w| w.contains("did you mean")));
    // In an included file, the warning names that file; a default's element takes the
    // attributes a default may set (a joint's `name` is not one of them).
    write(
        &dir,
        "defaults.xml",
        "<mujoco><default><joint name=\"j\" damping=\"1\"/></default></mujoco>",
    );
    let includes =
        mjcf("-60 60", "-1 1").replace("<mujoco>", "<mujoco><include file=\"defaults.xml\"/>");
    warns(
        &write(&dir, "includes.xml", &includes),
        &["defaults.xml:1:", "<joint>", "unknown attribute `name`"],
    );
    // Elements MuJoCo accepts and this loader does not use load, and change nothing.
    let unused = mjcf("-60 60", "-1 1").replace(
        "</mujoco>",
        "<sensor><jointpos joint=\"j\"/><touch site=\"finger_pad\"/></sensor>\
         <visual><global offwidth=\"640\"/></visual>\
         <option timestep=\"0.001\"><flag gravity=\"disable\"/></option>\
         <keyframe><key qpos=\"0.1\"/></keyframe>\
         <equality><joint joint1=\"j\"/></equality></mujoco>",
    );
    let plain = load_hand(&write(&dir, "plain.xml", mjcf("-60 60", "-1 1"))).unwrap();
    let model = load_hand(&write(&dir, "unused.xml", &unused)).unwrap();
    assert_eq!(model.joints.len(), plain.joints.len());
    assert_eq!(model.joints[0].range, plain.joints[0].range);
    assert_eq!(model.actuators.len(), plain.actuators.len());
    // MuJoCo allows one <inertial> in a body.
    let twice = mjcf("-60 60", "-1 1").replace(
        "<joint name",
        "<inertial mass=\"1\" pos=\"0 0 0\"/><inertial mass=\"1\" pos=\"0 0 0\"/><joint name",
    );
    load_fails(
        &write(&dir, "twice.xml", &twice),
        &["<body>", "2 <inertial> elements"],
    );
    // And the command line says so.
    let out = tendongrasp(&["hand", "info", dir.join("misspelt.xml").to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(0));
    let shown =
        String::from_utf8_lossy(&out.stdout).to_string() + &String::from_utf8_lossy(&out.stderr);
    assert!(
        shown.contains("warning: ") && shown.contains("rnage"),
        "{shown}"
    );
}
