//! Task files and presets: the paper's tasks, the presets' geometry, and bad input.

mod common;

use common::{force, support_task};
use nalgebra::{Vector3, Vector6};
use std::path::PathBuf;
use tendongrasp::metric::{
    direction_solver, evaluate_quality, Backend, Contact, FrictionModel, Problem,
};
use tendongrasp::task::{Frame, Task, TaskError};

fn bundled(name: &str) -> Task {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tasks")
        .join(name);
    Task::read(&path).unwrap_or_else(|e| panic!("{e}"))
}

/// The paper's abstract two-contact bottle grasp (μ 0.8, N 13.94).
fn abstract_bottle() -> Problem {
    let (mu, n) = (0.8, 13.94);
    let contacts = vec![
        Contact::point(Vector3::new(0.0325, 0.0, 0.0), -Vector3::x(), mu).with_max_normal_force(n),
        Contact::point(Vector3::new(-0.0325, 0.0, 0.0), Vector3::x(), mu).with_max_normal_force(n),
    ];
    Problem::new(contacts, Vector3::zeros(), FrictionModel::default(), None).unwrap()
}

fn same_set(a: &[Vector6<f64>], b: &[Vector6<f64>]) -> bool {
    a.len() == b.len() && a.iter().all(|w| b.iter().any(|v| (w - v).norm() < 1e-12))
}

#[test]
fn the_papers_tasks_a_and_b_are_bundled_and_named() {
    let a = bundled("support.toml");
    let expected_a = support_task();
    assert!(same_set(&a.wrenches, &expected_a), "{:?}", a.wrenches);
    assert_eq!(a.frame, Frame::Object);
    assert_eq!(Task::load("support").unwrap(), a);
    let b = bundled("push_down.toml");
    let expected_b: Vec<_> = expected_a.iter().map(|w| -w).collect();
    assert!(same_set(&b.wrenches, &expected_b));
    assert_eq!(Task::load("push_down").unwrap(), b);
    // Table I, abstract contacts: 2.230 for both tasks.
    for task in [a, b] {
        let mut solver = direction_solver(&abstract_bottle(), Backend::Auto).unwrap();
        let q = evaluate_quality(solver.as_mut(), &task.wrenches)
            .unwrap()
            .quality
            .unwrap();
        assert!((q - 2.2304).abs() < 1e-9, "{q}");
    }
}

#[test]
fn presets_have_the_documented_geometry() {
    let axes = bundled("axes.toml");
    assert_eq!(axes.wrenches.len(), 12);
    assert!(axes
        .wrenches
        .iter()
        .all(|w| (w.fixed_rows::<3>(0).norm() - 5.0).abs() < 1e-12
            || (w.fixed_rows::<3>(3).norm() - 0.1).abs() < 1e-12));
    // Support by mass: m g along −gravity.
    let t = Task::parse(
        "preset = \"support\"\nmass = 2.0\ngravity = [0, 0, -2]\n",
        "mass",
    )
    .unwrap();
    assert!((t.wrenches[0] - force(0.0, 0.0, 2.0 * 9.81)).norm() < 1e-12);
    // 3-D sphere: unit directions, well spread (nearest neighbours far apart), deterministic.
    let s = Task::load("sphere").unwrap();
    assert_eq!(s.wrenches.len(), 64);
    let min_angle = |w: &[Vector6<f64>]| {
        let mut best = std::f64::consts::PI;
        for i in 0..w.len() {
            for j in i + 1..w.len() {
                best = best.min(
                    w[i].normalize()
                        .dot(&w[j].normalize())
                        .clamp(-1.0, 1.0)
                        .acos(),
                );
            }
        }
        best
    };
    // Ideal spacing for 64 points is about 26°; random points would have a closest pair of ~3°.
    assert!(
        min_angle(&s.wrenches) > 15f64.to_radians(),
        "{}",
        min_angle(&s.wrenches).to_degrees()
    );
    let s6 = bundled("sphere.toml");
    assert_eq!(s6.wrenches.len(), 100);
    for w in &s6.wrenches {
        let unscaled = Vector6::new(w[0], w[1], w[2], w[3] / 0.05, w[4] / 0.05, w[5] / 0.05);
        assert!((unscaled.norm() - 2.0).abs() < 1e-9);
    }
    let scaled: Vec<_> = s6
        .wrenches
        .iter()
        .map(|w| Vector6::new(w[0], w[1], w[2], w[3] / 0.05, w[4] / 0.05, w[5] / 0.05))
        .collect();
    assert!(
        min_angle(&scaled) > 30f64.to_radians(),
        "{}",
        min_angle(&scaled).to_degrees()
    );
    assert_eq!(bundled("sphere.toml"), s6);
    let lift = bundled("lift_mug.toml");
    assert_eq!(lift.wrenches.len(), 5);
    assert_eq!(
        lift.wrenches[1],
        Vector6::new(0.0, 3.24, 0.0, 0.0, 0.05, 0.0)
    );
    assert_eq!(
        Task::parse("frame = \"world\"\nwrenches = [[1, 0, 0]]\n", "w")
            .unwrap()
            .frame,
        Frame::World
    );
}

#[test]
fn bad_task_files_are_clear_errors() {
    let cases = [
        ("wrenches = [[0, 0, 0]]", "wrenches[0]"),
        ("wrenches = [[1, 0, 0, 0, 0]]", "wrenches[0]"),
        ("wrenches = [[nan, 0, 0]]", "wrenches[0]"),
        ("wrenches = []", "wrenches"),
        ("wrench = [[1, 0, 0]]", "wrenches"),
        ("wrenches = [[1, 0, 0]]\ntypo = 1", "typo"),
        ("preset = \"support\"\nforce = 10\nmass = 1", "mass"),
        ("preset = \"support\"\nforce = -1", "force"),
        (
            "preset = \"push\"\nforce = 10\ndirection = [0, 0, 0]",
            "direction",
        ),
        ("preset = \"sphere\"\ncount = 0\nmagnitude = 1", "count"),
        (
            "preset = \"sphere\"\ncount = 10\nmagnitude = 1\ndimension = 4",
            "dimension",
        ),
        ("preset = \"twist\"", "twist"),
        ("preset = \"axes\"\nforce = 1\nsides = 3", "sides"),
        ("frame = \"scene\"\nwrenches = [[1, 0, 0]]", "frame"),
        ("wrenches = [[1, 0, 0]", "line"),
        (
            "preset = \"support\"\nforce = 10\nwrenches = [[1, 0, 0]]",
            "wrenches",
        ),
    ];
    for (text, field) in cases {
        let e = Task::parse(text, "bad.toml").unwrap_err().to_string();
        assert!(e.contains("bad.toml") && e.contains(field), "`{text}`: {e}");
    }
    assert!(matches!(
        Task::load("no_such_preset"),
        Err(TaskError::Unknown(_))
    ));
    assert!(Task::load("missing.toml")
        .unwrap_err()
        .to_string()
        .contains("missing.toml"));
}
