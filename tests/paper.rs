//! `tendongrasp paper`: the paper's abstract column to its printed digits, the least-squares N
//! against its closed form, the paper's findings on our models (each holding or contradicted,
//! with the reason), and the committed report in `report/paper/` current.

mod common;

use common::{scratch_folder, tendongrasp};
use std::path::{Path, PathBuf};
use tendongrasp::paper::poses::PaperHand;
use tendongrasp::paper::report::findings;
use tendongrasp::paper::{least_squares_normal_force, run_hand, HandExperiments};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn experiments() -> (HandExperiments, HandExperiments) {
    let out = scratch_folder("paper-lib");
    (
        run_hand(PaperHand::Human, &root(), &out).unwrap(),
        run_hand(PaperHand::Shadow, &root(), &out).unwrap(),
    )
}

/// Table I's abstract column: 2μN/10 N for both tasks, printed by the paper as 2.23 (N = 13.94 N)
/// and 1.987 (N = 12.42 N).
#[test]
fn the_abstract_column_equals_the_papers_printed_digits() {
    let (human, shadow) = experiments();
    for (e, digits, printed) in [(&human, 2, "2.23"), (&shadow, 3, "1.987")] {
        for q in [e.abstract_paper.support, e.abstract_paper.push_down] {
            assert_eq!(format!("{:.*}", digits, q.unwrap()), printed);
        }
        // Its extreme forces are N, N, 2μN, 2μN, 2μN, 2μN.
        let n = e.hand.paper_normal_force();
        let want = [n, n, 1.6 * n, 1.6 * n, 1.6 * n, 1.6 * n];
        for (got, want) in e.abstract_paper.forces.iter().zip(want) {
            assert!((got.unwrap() - want).abs() < 1e-9, "{got:?} against {want}");
        }
    }
}

/// The least-squares N of forces that are exactly the abstract model's at N = 7 is 7, and for
/// two poses at 6 and 8 it is their mean; a pose with an unbounded force is left out.
#[test]
fn least_squares_normal_force_is_the_closed_form() {
    let unit = [
        Some(1.0),
        Some(1.0),
        Some(1.6),
        Some(1.6),
        Some(1.6),
        Some(1.6),
    ];
    let scaled = |n: f64| unit.map(|u| u.map(|u| u * n));
    let seven = least_squares_normal_force(&unit, &[scaled(7.0)]).unwrap();
    assert!((seven - 7.0).abs() < 1e-12);
    let mut unbounded = scaled(100.0);
    unbounded[0] = None;
    let mean = least_squares_normal_force(&unit, &[scaled(6.0), scaled(8.0), unbounded]).unwrap();
    assert!((mean - 7.0).abs() < 1e-12);
    assert_eq!(least_squares_normal_force(&unit, &[unbounded]), None);
}

/// The findings the paper explains, on our models. Each verdict is asserted, so that a change
/// of the models that flips one fails here and is documented anew (the report says the same):
///
/// - Shadow ±y and ±z nearly equal in poses A–C: contradicted on A and B (±z differ by 36 % and
///   23 %). Equal antagonists make each joint's torque range symmetric, but a force along ±z
///   is tangential at both contacts and needs a squeeze (normal force, for friction) that is
///   the same for +z and −z: its joint torques add to those of the +z force and subtract from
///   those of the −z force, so the extremes are equal only where the squeeze loads other
///   joints than the ±z force. Pose C cannot be fitted (our Shadow thumb cannot reach the
///   index's proximal pad across the 65 mm bottle within 1 mm and 30°).
/// - Shadow poses A–C close to each other: contradicted on A and B (Q (a) 40 % apart): the
///   index's middle pad is nearer its MCP than the distal pad, and with the URDF's equal 2 N·m
///   limits on every finger joint the shorter lever gives larger forces.
/// - Human +y much weaker than −y in poses A–C: contradicted, for the reason the report gives:
///   our human thumb cannot press its pad along its normal, so no force along +x, and with it
///   none along ±y or ±z, is possible; there is no asymmetry to speak of.
/// - Human pose D worst and Shadow pose D best for task (a): our hands cannot reach pose D (the
///   index's middle phalanx and the middle finger's distal phalanx 65 mm apart, facing each
///   other, needs more ab/adduction than either hand has), so neither is computable.
#[test]
fn the_papers_findings_on_our_models() {
    let (human, shadow) = experiments();
    let verdicts: Vec<Option<bool>> = findings(&human, &shadow).iter().map(|f| f.holds).collect();
    assert_eq!(
        verdicts,
        vec![Some(false), Some(false), Some(false), None, None]
    );
    for p in human.poses.iter().filter(|p| p.spec.key != "D") {
        let f = p.outcome.as_ref().expect("human poses A-C fit");
        assert!(
            f.forces[0].unwrap() < 1e-9,
            "pose {}: the thumb pushes along +x",
            p.spec.key
        );
    }
}

/// Where the human thumb is held: fitted to the bottle it rests on the upper limits of its CMC
/// abduction, MP abduction and MP flexion in poses A–C, and with the opt-in joint-limit
/// reactions those stops carry the torques no muscle combination balances: Q > 0 for both
/// tasks, where the hand's own model gives 0. Reactions only add to what the hand can do: with
/// them no pose of either hand has a lower Q.
#[test]
fn the_human_thumb_is_held_by_its_stops() {
    let (human, shadow) = experiments();
    for p in human.poses.iter().filter(|p| p.spec.key != "D") {
        let f = p.outcome.as_ref().expect("human poses A-C fit");
        let q = &f.grasp.joints;
        for (joint, limit) in [
            ("thumb_cmc_abduction", 44.7),
            ("thumb_mp_abduction", 15.0),
            ("thumb_mp_flexion", 45.0),
        ] {
            let degrees = q[joint].to_degrees();
            assert!(
                (degrees - limit).abs() < 1e-3,
                "pose {}: {joint} at {degrees}°",
                p.spec.key
            );
        }
        for q in [f.support, f.push_down] {
            assert!(q.unwrap().abs() < 1e-9, "pose {}: Q {q:?}", p.spec.key);
        }
        for (task, q) in f.with_joint_limits.iter().enumerate() {
            assert!(q.unwrap() > 0.5, "pose {} task {task}: Q {q:?}", p.spec.key);
        }
    }
    for p in human.poses.iter().chain(&shadow.poses) {
        if let Ok(f) = &p.outcome {
            for (with, without) in f.with_joint_limits.iter().zip([f.support, f.push_down]) {
                let (with, without) = (with.unwrap(), without.unwrap());
                assert!(
                    with >= without - 1e-9 * without.max(1.0),
                    "pose {}",
                    p.spec.key
                );
            }
        }
    }
}

fn files(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().to_string())
        .collect();
    names.sort();
    names
}

/// A grasp file without its paths (relative to where it was written).
fn without_paths(text: &str) -> serde_json::Value {
    let mut v: serde_json::Value = serde_json::from_str(text).unwrap();
    let object = v.as_object_mut().unwrap();
    object.remove("hand");
    object.remove("object");
    v
}

/// `report/paper/` is what `tendongrasp paper` writes now: the same files, the README and the
/// figures byte for byte, the grasp files equal but for their paths.
#[test]
fn the_committed_report_is_current() {
    let out = scratch_folder("paper-report");
    let dir = out.join("paper");
    let run = tendongrasp(&["paper", "--out", dir.to_str().unwrap()]);
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let committed = root().join("report/paper");
    assert_eq!(files(&dir), files(&committed));
    for name in files(&dir) {
        let (new, old) = (
            std::fs::read_to_string(dir.join(&name)).unwrap(),
            std::fs::read_to_string(committed.join(&name)).unwrap(),
        );
        if name.ends_with(".json") {
            assert_eq!(without_paths(&new), without_paths(&old), "{name}");
        } else {
            assert!(
                new == old,
                "{name} is out of date: run `cargo run --release -- paper --force`"
            );
        }
    }
    // The second run refuses to overwrite without --force.
    let again = tendongrasp(&["paper", "--out", dir.to_str().unwrap()]);
    assert!(!again.status.success());
    assert!(String::from_utf8_lossy(&again.stderr).contains("--force"));
}

/// `--out` naming a file is refused before anything runs, naming the flag.
#[test]
fn an_out_that_is_a_file_is_refused() {
    let dir = scratch_folder("paper-file");
    let file = common::write_file(&dir, "not_a_folder", "x");
    let run = tendongrasp(&["paper", "--out", file.to_str().unwrap()]);
    assert!(!run.status.success());
    let stderr = String::from_utf8_lossy(&run.stderr);
    assert!(
        stderr.contains("--out") && stderr.contains("is not a folder"),
        "{stderr}"
    );
    assert_eq!(std::fs::read_to_string(&file).unwrap(), "x");
}

/// The committed pose files score, through `score`, to the Q they record for task (a): the
/// pose, its explicit contacts and its passive constraints (the Shadow hand's rigid J1) are all
/// in the file.
#[test]
fn the_pose_files_score_to_their_recorded_quality() {
    for name in [
        "shadow_pose_a.json",
        "shadow_pose_b.json",
        "human_pose_a.json",
    ] {
        let path = root().join("report/paper").join(name);
        let recorded: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
        let run = tendongrasp(&["score", "--grasp", path.to_str().unwrap(), "--json"]);
        assert!(
            run.status.success(),
            "{}",
            String::from_utf8_lossy(&run.stderr)
        );
        let scored: serde_json::Value = serde_json::from_slice(&run.stdout).unwrap();
        let (got, want) = (
            scored["quality"].as_f64().unwrap_or(0.0),
            recorded["scores"]["quality"].as_f64().unwrap_or(0.0),
        );
        assert!((got - want).abs() < 1e-9, "{name}: {got} against {want}");
    }
}

/// Figure 9's thumbless grasp may touch the Shadow thumb's base: a sphere about the THJ5 axis,
/// so a normal force on it loads no joint (nor does one on a finger's knuckle sphere, about its
/// J4 axis). The thumb's phalanges (capsules off their joints' axes) and the palm (a box) do
/// load theirs.
#[test]
fn only_the_shadow_thumb_base_is_borne_by_the_palm() {
    use tendongrasp::paper::synthesis::loads_its_joints;
    let hand = tendongrasp::hand::load_mjcf(&root().join("hands/shadow_hand.xml")).unwrap();
    let body = |name: &str| {
        hand.bodies
            .iter()
            .position(|b| b.name.as_deref() == Some(name))
            .unwrap()
    };
    assert!(!loads_its_joints(&hand, body("rh_thbase")));
    assert!(!loads_its_joints(&hand, body("rh_ffknuckle")));
    for name in ["rh_thproximal", "rh_thmiddle", "rh_thdistal", "rh_palm"] {
        assert!(loads_its_joints(&hand, body(name)), "{name}");
    }
}

/// Fig. 9's findings on the synthesised spray-bottle grasps: the grasp without thumb contacts
/// is the weakest, and with the thumb the palm-up grasp beats the palm-down one.
#[test]
fn the_figure_9_findings_hold() {
    let out = scratch_folder("paper-fig9");
    let figure = tendongrasp::paper::synthesis::figure9(&root(), &out).unwrap();
    for f in figure.findings() {
        assert_eq!(f.holds, Some(true), "{}: {}", f.claim, f.detail);
    }
}
