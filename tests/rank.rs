//! Rankings: Kendall's τ_b against a direct count, ranks with ties, and `rank` on grasp sets.

mod common;

use common::{scratch_folder, tendongrasp, write_file};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use tendongrasp::rank::{kendall_tau, largest_moves, ranks};

/// τ_b by counting every pair.
fn direct_tau(x: &[f64], y: &[f64]) -> Option<f64> {
    let n = x.len();
    let (mut s, mut tx, mut ty, mut pairs) = (0i64, 0i64, 0i64, 0i64);
    for i in 0..n {
        for j in i + 1..n {
            pairs += 1;
            let (dx, dy) = (x[i] - x[j], y[i] - y[j]);
            if dx == 0.0 {
                tx += 1;
            }
            if dy == 0.0 {
                ty += 1;
            }
            s += (dx.signum() * dy.signum()) as i64 * i64::from(dx != 0.0 && dy != 0.0);
        }
    }
    let d = (((pairs - tx) * (pairs - ty)) as f64).sqrt();
    (d > 0.0).then(|| s as f64 / d)
}

#[test]
fn kendall_tau_equals_a_direct_count_on_random_rankings_with_ties() {
    let mut rng = ChaCha8Rng::seed_from_u64(15);
    for trial in 0..300 {
        let n = rng.random_range(2..60);
        let levels = rng.random_range(1..8);
        let x: Vec<f64> = (0..n).map(|_| rng.random_range(0..levels) as f64).collect();
        let y: Vec<f64> = (0..n)
            .map(|_| rng.random_range(0..levels + 3) as f64)
            .collect();
        match (kendall_tau(&x, &y), direct_tau(&x, &y)) {
            (Some(a), Some(b)) => assert!((a - b).abs() < 1e-12, "trial {trial}: {a} vs {b}"),
            (a, b) => assert_eq!(a, b, "trial {trial}"),
        }
    }
    // Identical and reversed orders.
    let x = [1.0, 2.0, 3.0, 4.0];
    assert_eq!(kendall_tau(&x, &x), Some(1.0));
    assert_eq!(kendall_tau(&x, &[4.0, 3.0, 2.0, 1.0]), Some(-1.0));
}

#[test]
fn ties_share_their_mean_rank_and_missing_values_rank_last() {
    let r = ranks(&[Some(1.0), Some(3.0), None, Some(3.0), Some(0.5), None]);
    assert_eq!(r, vec![3.0, 1.5, 5.5, 1.5, 4.0, 5.5]);
    let moves = largest_moves(&[1.0, 2.0, 3.0], &[3.0, 2.0, 1.0], 5);
    assert_eq!(moves.len(), 2);
    assert_eq!((moves[0].index, moves[0].from, moves[0].to), (0, 1.0, 3.0));
}

/// The bundled pinch with absolute hand and object paths and the support task, to stand in a
/// grasp list anywhere.
fn standalone_pinch() -> serde_json::Value {
    let root = env!("CARGO_MANIFEST_DIR");
    let grasp = std::fs::read_to_string(format!("{root}/grasps/shadow_pinch_bottle.json")).unwrap();
    let mut v: serde_json::Value = serde_json::from_str(&grasp).unwrap();
    v["hand"] = serde_json::json!(format!("{root}/hands/shadow_hand.xml"));
    v["object"] = serde_json::json!(format!("{root}/objects/bottle.obj"));
    v["task"] = serde_json::json!("support");
    v
}

#[test]
fn rank_orders_a_list_of_grasp_files_and_reports_kendall_tau() {
    let dir = scratch_folder("rank");
    let v = standalone_pinch();
    let mut other = v.clone();
    other["metric"]["friction"] = serde_json::json!(0.5);
    let list = serde_json::json!([v, other, "missing.json"]);
    let path = write_file(&dir, "set.json", list.to_string());
    let out = tendongrasp(&[
        "rank",
        path.to_str().unwrap(),
        "--by",
        "tendon",
        "--also",
        "abstract",
        "--also",
        "ellipsoid",
        "--json",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let r: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let grasps = r["grasps"].as_array().unwrap();
    assert_eq!(grasps.len(), 3);
    // μ = 0.8 beats μ = 0.5 under Q; the missing file ranks last with its error.
    assert_eq!(grasps[0]["index"], 0);
    assert_eq!(grasps[2]["index"], 2);
    assert!(grasps[2]["error"]
        .as_str()
        .unwrap()
        .contains("missing.json"));
    let pairs = r["agreement"].as_array().unwrap();
    assert_eq!(pairs.len(), 3);
    assert_eq!(
        pairs[0]["metrics"],
        serde_json::json!(["tendon", "abstract"])
    );
    assert!(pairs[0]["kendall_tau"].as_f64().is_some());
    let bad = tendongrasp(&["rank", path.to_str().unwrap(), "--by", "epsilon"]);
    assert!(!bad.status.success());
    assert!(String::from_utf8_lossy(&bad.stderr).contains("unknown metric `epsilon`"));
}

#[test]
fn batch_scoring_writes_one_line_per_grasp_in_order_and_reports_failures_on_their_line() {
    let dir = scratch_folder("batch");
    let v = standalone_pinch();
    let mut weaker = v.clone();
    weaker["metric"]["friction"] = serde_json::json!(0.5);
    let lines = format!("{v}\n{{\"hand\": 3}}\n\n{weaker}\n");
    let set = write_file(&dir, "set.jsonl", lines);
    let out = dir.join("scores.jsonl");
    let run = |extra: &[&str]| {
        let mut args = vec![
            "score",
            "--batch",
            set.to_str().unwrap(),
            "--metrics",
            "tendon,abstract,epsilon-l1",
            "--out",
            out.to_str().unwrap(),
        ];
        args.extend_from_slice(extra);
        tendongrasp(&args)
    };
    let first = run(&[]);
    assert!(
        first.status.success(),
        "{}",
        String::from_utf8_lossy(&first.stderr)
    );
    let text = std::fs::read_to_string(&out).unwrap();
    let rows: Vec<serde_json::Value> = text
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(rows.len(), 3);
    assert_eq!(rows[0]["index"], 0);
    assert!(rows[1]["error"].as_str().unwrap().contains("hand"));
    assert!(rows[1]["grasp"].as_str().unwrap().ends_with("set.jsonl:2"));
    assert!(rows[2]["grasp"].as_str().unwrap().ends_with("set.jsonl:4"));
    // The same numbers as `score --json` on the single grasp file.
    let single = tendongrasp(&[
        "score",
        "--grasp",
        &format!(
            "{}/grasps/shadow_pinch_bottle.json",
            env!("CARGO_MANIFEST_DIR")
        ),
        "--task",
        "support",
        "--json",
    ]);
    let single: serde_json::Value = serde_json::from_slice(&single.stdout).unwrap();
    let q = rows[0]["metrics"]["tendon"]["value"].as_f64().unwrap();
    assert!((q - single["quality"].as_f64().unwrap()).abs() < 1e-9);
    assert_eq!(rows[0]["metrics"]["epsilon-l1"]["value"], 0.0);
    assert!(rows[2]["metrics"]["tendon"]["value"].as_f64().unwrap() < q);
    // An existing output is kept without --force.
    let again = run(&[]);
    assert!(!again.status.success());
    assert!(run(&["--force"]).status.success());
}
