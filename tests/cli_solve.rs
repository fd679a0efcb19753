//! `tendongrasp solve` end to end: the bundled example, JSON output, and bad input.

mod common;

use common::tendongrasp;
use std::path::PathBuf;

/// Writes `text` to a fresh file in the test's temporary folder.
fn write(name: &str, text: &str) -> PathBuf {
    common::write_file(&common::scratch_folder("cli"), name, text)
}

const VALID: &str = r#"{
  "wrench_origin": [0, 0, 0],
  "friction_model": "pyramid",
  "pyramid_sides": 8,
  "contacts": [
    { "position": [0.03, 0, 0], "normal": [-1, 0, 0], "friction": 0.8,
      "tangent": [0, 0, 1], "torsional_friction": 0.0, "max_normal_force": 13.94 }
  ],
  "jacobian": [[0.0, 0.0], [0.0, 0.0], [0.0, 0.0]],
  "actuation": { "matrix": [[1.0], [0.5]], "lower": [0], "upper": [1] },
  "task": [[0, 10, 0], [1, 0, 0, 0, 0, 0]]
}"#;

#[test]
fn bundled_bottle_example_gives_table_one_quality() {
    let out = tendongrasp(&["solve", "problems/bottle_abstract.json", "--json"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let q = v["quality"].as_f64().unwrap();
    assert!((q - 2.2304).abs() < 1e-6, "{q}");
    assert_eq!(v["limiting_task"], 0);
    let d = &v["directions"][0];
    assert_eq!(d["status"], "optimal");
    assert_eq!(d["task"].as_array().unwrap().len(), 6);
    assert_eq!(d["contact_forces"].as_array().unwrap().len(), 2);
    assert!((d["alpha"].as_f64().unwrap() - 22.304).abs() < 1e-5);
    assert!((d["ratio"].as_f64().unwrap() - 2.2304).abs() < 1e-6);

    let table = tendongrasp(&["solve", "problems/bottle_abstract.json"]);
    assert!(table.status.success());
    let text = String::from_utf8(table.stdout).unwrap();
    assert!(text.contains("Q = 2.2304"), "{text}");
}

#[test]
fn the_format_example_solves_with_unbounded_directions_as_values() {
    // A contact on a link whose Jacobian is zero: every direction is unbounded or zero, never an
    // error; Q is then the minimum over the optimal directions only.
    let path = write("valid.json", VALID);
    let out = tendongrasp(&["solve", path.to_str().unwrap(), "--json"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    for d in v["directions"].as_array().unwrap() {
        let status = d["status"].as_str().unwrap();
        assert!(status == "optimal" || status == "unbounded", "{status}");
        if status == "unbounded" {
            assert!(d["alpha"].is_null() && d["ratio"].is_null());
            assert!(d["message"].as_str().unwrap().contains("contact 0"));
        }
    }
}

/// Each bad input must exit non-zero with a message naming what to fix, and never panic.
#[test]
fn bad_input_is_a_clear_error_not_a_panic() {
    let cases: Vec<(&str, String, &str)> = vec![
        (
            "wrong jacobian rows",
            VALID.replace(
                r#"[[0.0, 0.0], [0.0, 0.0], [0.0, 0.0]]"#,
                "[[0.0, 0.0], [0.0, 0.0]]",
            ),
            "jacobian",
        ),
        (
            "ragged jacobian",
            VALID.replace(
                r#"[[0.0, 0.0], [0.0, 0.0], [0.0, 0.0]]"#,
                "[[0.0, 0.0], [0.0], [0.0, 0.0]]",
            ),
            "jacobian[1]",
        ),
        (
            "actuation rows",
            VALID.replace(r#"[[1.0], [0.5]]"#, "[[1.0]]"),
            "actuation.matrix",
        ),
        (
            "non-unit normal",
            VALID.replace(r#""normal": [-1, 0, 0]"#, r#""normal": [-1, 0.1, 0]"#),
            "contacts[0].normal",
        ),
        (
            "negative friction",
            VALID.replace(r#""friction": 0.8"#, r#""friction": -0.1"#),
            "contacts[0].friction",
        ),
        (
            "NaN",
            VALID.replace(r#""friction": 0.8"#, r#""friction": NaN"#),
            "line",
        ),
        (
            "NaN string",
            VALID.replace(r#""friction": 0.8"#, r#""friction": "NaN""#),
            "contacts[0].friction",
        ),
        (
            "non-number",
            VALID.replace(
                r#""position": [0.03, 0, 0]"#,
                r#""position": [0.03, "x", 0]"#,
            ),
            "contacts[0].position",
        ),
        (
            "overflowing number",
            VALID.replace(r#""friction": 0.8"#, r#""friction": 1e999"#),
            "contacts[0].friction",
        ),
        (
            "zero task wrench",
            VALID.replace(r#"[0, 10, 0], [1, 0, 0, 0, 0, 0]"#, "[0, 0, 0]"),
            "task[0]",
        ),
        (
            "5-number task wrench",
            VALID.replace(r#"[0, 10, 0], [1, 0, 0, 0, 0, 0]"#, "[1, 0, 0, 0, 0]"),
            "task[0]",
        ),
        (
            "empty task",
            VALID.replace(r#"[[0, 10, 0], [1, 0, 0, 0, 0, 0]]"#, "[]"),
            "task",
        ),
        (
            "unknown field",
            VALID.replace("max_normal_force", "max_normal_forse"),
            "max_normal_forse",
        ),
        (
            "jacobian without actuation",
            VALID.replace(
                r#"  "actuation": { "matrix": [[1.0], [0.5]], "lower": [0], "upper": [1] },"#,
                "",
            ),
            "actuation",
        ),
        (
            "lower above upper",
            VALID.replace(
                r#""lower": [0], "upper": [1]"#,
                r#""lower": [1], "upper": [0.5]"#,
            ),
            "actuation.lower[0]",
        ),
        (
            "bounds length",
            VALID.replace(r#""lower": [0]"#, r#""lower": [0, 0]"#),
            "actuation.lower",
        ),
        (
            "truncated JSON",
            VALID[..VALID.len() / 2].to_string(),
            "line",
        ),
        (
            "absurd pyramid",
            VALID.replace(r#""pyramid_sides": 8"#, r#""pyramid_sides": 1000000000000"#),
            "pyramid_sides",
        ),
        (
            "two-sided pyramid",
            VALID.replace(r#""pyramid_sides": 8"#, r#""pyramid_sides": 2"#),
            "pyramid_sides",
        ),
        (
            "unknown friction model",
            VALID.replace(r#""pyramid""#, r#""cones""#),
            "friction_model",
        ),
        (
            "no contacts",
            r#"{"contacts": [], "task": [[1, 0, 0]]}"#.to_string(),
            "contacts",
        ),
        (
            "tangent along the normal",
            VALID.replace(r#""tangent": [0, 0, 1]"#, r#""tangent": [2, 0, 0]"#),
            "contacts[0].tangent",
        ),
        (
            "zero cap",
            VALID.replace(r#""max_normal_force": 13.94"#, r#""max_normal_force": 0"#),
            "contacts[0].max_normal_force",
        ),
        (
            "wrong origin length",
            VALID.replace(
                r#""wrench_origin": [0, 0, 0]"#,
                r#""wrench_origin": [0, 0]"#,
            ),
            "wrench_origin",
        ),
        ("trailing garbage", format!("{VALID} }}"), "trailing"),
    ];
    for (what, text, field) in cases {
        let path = write(&format!("{}.json", what.replace(' ', "_")), &text);
        let out = tendongrasp(&["solve", path.to_str().unwrap()]);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(!out.status.success(), "{what}: expected failure");
        assert!(
            !stderr.contains("panicked") && !stderr.contains("internal error"),
            "{what}: {stderr}"
        );
        assert!(
            stderr.contains(field),
            "{what}: message should name {field}: {stderr}"
        );
        assert!(
            stderr.contains(path.file_name().unwrap().to_str().unwrap()),
            "{what}: names the file: {stderr}"
        );
    }
}

#[test]
fn missing_and_oversized_files_are_refused() {
    let out = tendongrasp(&["solve", "no/such/problem.json"]);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("no/such/problem.json"));

    let big = write("big.json", &" ".repeat(17 * 1024 * 1024));
    let out = tendongrasp(&["solve", big.to_str().unwrap()]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success());
    assert!(stderr.contains("limit"), "{stderr}");
}

#[test]
fn both_backends_give_the_same_quality_and_the_simplex_refuses_cones() {
    let mut q = Vec::new();
    for backend in ["simplex", "clarabel"] {
        let out = tendongrasp(&[
            "solve",
            "problems/bottle_abstract.json",
            "--json",
            "--backend",
            backend,
        ]);
        assert!(
            out.status.success(),
            "{backend}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        q.push(v["quality"].as_f64().unwrap());
    }
    assert!((q[0] - q[1]).abs() < 1e-8, "{q:?}");

    let cone = write(
        "cone.json",
        &std::fs::read_to_string(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/problems/bottle_abstract.json"
        ))
        .unwrap()
        .replace("\"pyramid\"", "\"cone\""),
    );
    let out = tendongrasp(&["solve", cone.to_str().unwrap(), "--backend", "simplex"]);
    assert!(!out.status.success());
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains("friction_model") && stderr.contains("clarabel"),
        "{stderr}"
    );
    let out = tendongrasp(&["solve", cone.to_str().unwrap()]);
    assert!(out.status.success(), "the default picks clarabel for cones");

    let out = tendongrasp(&[
        "solve",
        "problems/bottle_abstract.json",
        "--backend",
        "highs",
    ]);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("simplex"));
}

/// The bundled tendon example: the planar two-link finger of the closed-form tests, its tip on a
/// wall (l1 = 50 mm, l2 = 30 mm), a flexor (1 N·m) and extensor (0.6 N·m) on joint 1, an
/// antagonistic pair (0.3 N·m) on joint 2. Pushing at φ from the wall normal needs
/// τ1 = α (l1 cos φ − l2 sin φ) ≤ 1 and |τ2| = α l2 |sin φ| ≤ 0.3.
#[test]
fn bundled_finger_example_gives_the_hand_derived_forces() {
    let out = tendongrasp(&["solve", "problems/two_link_finger.json", "--json"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let alpha = |i: usize| v["directions"][i]["alpha"].as_f64().unwrap();
    let (l1, l2) = (0.05f64, 0.03f64);
    let (p20, m15) = (20f64.to_radians(), (-15f64).to_radians());
    let expected = [
        1.0 / l1,
        (1.0 / (l1 * p20.cos() - l2 * p20.sin())).min(0.3 / (l2 * p20.sin())),
        (1.0 / (l1 * m15.cos() - l2 * m15.sin())).min(0.3 / (l2 * m15.sin().abs())),
        0.0,
    ];
    for (i, want) in expected.iter().enumerate() {
        assert!(
            (alpha(i) - want).abs() < 1e-5 * want.max(1.0),
            "direction {i}: {} vs {want}",
            alpha(i)
        );
    }
    assert_eq!(v["limiting_task"], 3);
    assert_eq!(
        v["directions"][0]["activations"].as_array().unwrap().len(),
        4
    );
}
