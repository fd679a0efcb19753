//! Hostile command lines: counts and numbers far outside their limits are clear errors naming
//! the flag (never a panic, an abort or a hang), an error prints each of its causes once, the
//! large-mesh advice names the command's own scale setting, and a hand without grasp types is
//! named.

mod common;

use common::tendongrasp as run;
use std::path::PathBuf;
use std::process::Output;

fn project() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn scratch(name: &str) -> PathBuf {
    common::scratch_folder("hostile-cli").join(name)
}

fn stderr(output: &Output) -> String {
    String::from_utf8_lossy(&output.stderr).into_owned()
}

/// The command fails as a user error (not a panic, 101, nor an abort, 134) and its message
/// names `flag`.
fn rejected(args: &[&str], flag: &str) {
    let output = run(args);
    let message = stderr(&output);
    let code = output.status.code();
    assert!(
        !output.status.success() && code.is_some() && code != Some(101) && code != Some(134),
        "{args:?}: exit {code:?}: {message}"
    );
    assert!(
        message.starts_with(&format!("error: {flag}")),
        "{args:?}: the message names {flag}: {message}"
    );
    assert!(!message.contains("internal error"), "{args:?}: {message}");
}

/// A copy of the bundled grasp with its paths made absolute, `edit` applied to its text.
fn grasp_copy(name: &str, edit: impl Fn(String) -> String) -> PathBuf {
    let text = std::fs::read_to_string(project().join("grasps/shadow_pinch_bottle.json")).unwrap();
    let text = text.replace("\"../", &format!("\"{}/", project().display()));
    let path = scratch(name);
    std::fs::write(&path, edit(text)).unwrap();
    path
}

#[test]
fn counts_beyond_their_limits_are_errors_naming_the_flag() {
    let huge = u64::MAX.to_string();
    for (args, flag) in [
        (vec!["--top", huge.as_str()], "--top"),
        (vec!["--top", "10000000000"], "--top"),
        (vec!["--top", "0"], "--top"),
        (vec!["--budget", huge.as_str()], "--budget"),
        (
            vec!["--budget", "10000000000", "--time-limit", "2"],
            "--budget",
        ),
        (vec!["--chains", "100000"], "--chains"),
        (vec!["--threads", "100000"], "--threads"),
        (vec!["--threads", "1000"], "--threads"),
        (vec!["--time-limit", "1e300"], "--time-limit"),
        (vec!["--time-limit", "0"], "--time-limit"),
        (vec!["--time-limit", "inf"], "--time-limit"),
        (vec!["--time-limit", "NaN"], "--time-limit"),
    ] {
        let mut line = vec!["synth", "--quiet"];
        line.extend(args);
        rejected(&line, flag);
    }
}

#[test]
fn numbers_beyond_their_bounds_are_errors_naming_the_flag() {
    let grasp = project().join("grasps/shadow_pinch_bottle.json");
    let grasp = grasp.to_str().unwrap();
    let out = scratch("never_written.json");
    let out = out.to_str().unwrap();
    for (args, flag) in [
        (vec!["synth", "--friction", "1e12"], "--friction"),
        (vec!["synth", "--friction", "1e-9"], "--friction"),
        (
            vec!["synth", "--torsional-friction", "1e9"],
            "--torsional-friction",
        ),
        (vec!["synth", "--object-scale", "1e300"], "--object-scale"),
        (
            vec!["synth", "--max-penetration", "1e300"],
            "--max-penetration",
        ),
        (
            vec!["score", "--grasp", grasp, "--tolerance", "1e300"],
            "--tolerance",
        ),
        (
            vec!["forces", "--grasp", grasp, "--tolerance", "1e300"],
            "--tolerance",
        ),
        (
            vec!["forces", "--grasp", grasp, "--normal-force", "1e300"],
            "--normal-force",
        ),
        (
            vec![
                "fit",
                "--hand",
                "hands/shadow_hand.xml",
                "--object",
                "objects/bottle.obj",
                "--targets",
                "grasps/shadow_pinch_bottle.targets.json",
                "--out",
                out,
                "--tolerance",
                "1e300",
            ],
            "--tolerance",
        ),
        (
            vec!["object", "info", "objects/bottle.obj", "--scale", "1e300"],
            "--scale",
        ),
        (
            vec![
                "object",
                "sample",
                "objects/bottle.obj",
                "--count",
                "10",
                "--scale",
                "1e300",
            ],
            "--scale",
        ),
    ] {
        rejected(&args, flag);
    }
    assert!(!std::path::Path::new(out).exists());
}

#[test]
fn an_error_prints_each_cause_once() {
    // The metric problem's error quotes the field that its wrapper's source quotes again.
    let grasp = grasp_copy("torsion_1e9.json", |t| {
        t.replace(
            "\"torsional_friction\": 0.005",
            "\"torsional_friction\": 1e9",
        )
    });
    let output = run(&["score", "--grasp", grasp.to_str().unwrap()]);
    let message = stderr(&output);
    assert_eq!(output.status.code(), Some(1), "{message}");
    assert_eq!(
        message.matches("contacts[0].torsional_friction").count(),
        1,
        "{message}"
    );
    assert_eq!(message.lines().count(), 1, "{message}");
}

#[test]
fn the_large_mesh_advice_names_the_commands_scale_setting() {
    // `object info`: the advised scale is the one given, over 1000.
    let info = stderr(&run(&[
        "object",
        "info",
        "objects/bottle.obj",
        "--scale",
        "1000",
    ]));
    assert!(info.contains("pass --scale 1\n"), "{info}");
    // `synth`: its flag is --object-scale.
    let synth = stderr(&run(&[
        "synth",
        "--object-scale",
        "20",
        "--budget",
        "1",
        "--quiet",
    ]));
    assert!(synth.contains("pass --object-scale 0.02\n"), "{synth}");
    assert!(!synth.contains("--scale 0.001"), "{synth}");
    // `score`: the scale is the grasp file's.
    let grasp = grasp_copy("scaled_object.json", |t| {
        t.replace("\"object_scale\": 1.0", "\"object_scale\": 20.0")
    });
    let score = stderr(&run(&["score", "--grasp", grasp.to_str().unwrap()]));
    assert!(
        score.contains("set `object_scale` to 0.02 in the grasp file"),
        "{score}"
    );
}

#[test]
fn a_hand_without_grasp_types_is_named() {
    let hand = scratch("palm_only.xml");
    std::fs::write(
        &hand,
        r#"<mujoco><worldbody><body name="palm"><geom type="box" size="0.01 0.01 0.01"/></body></worldbody></mujoco>"#,
    )
    .unwrap();
    let output = run(&["synth", "--hand", hand.to_str().unwrap(), "--quiet"]);
    let message = stderr(&output);
    assert_eq!(output.status.code(), Some(1), "{message}");
    assert!(
        message.contains(&format!("{}: the hand has no grasp types", hand.display())),
        "{message}"
    );
}
