//! The explanation of a direction's α: sensitivities from the LP duals against finite
//! differences of α when a bound or an actuator's maximum force is raised by 1 %.

mod common;

use common::{scratch_folder, tendongrasp, write_file};
use nalgebra::Vector6;
use tendongrasp::metric::instances::{random_hand_problem, random_task, InstanceSize};
use tendongrasp::metric::{
    ClarabelSolver, DirectionSolver, DirectionStatus, FrictionModel, Problem, PyramidForm,
};

fn alpha(problem: &Problem, s: &Vector6<f64>) -> Option<f64> {
    let mut solver = ClarabelSolver::new(problem, PyramidForm::Facets).unwrap();
    let out = solver.solve_direction(s);
    (out.status == DirectionStatus::Optimal).then_some(out.alpha.unwrap())
}

/// `problem` with activation `a`'s upper bound raised by the fraction `raise`.
fn raised(problem: &Problem, a: usize, raise: f64) -> Problem {
    let mut t = problem.transmission().unwrap().clone();
    t.actuation.upper[a] *= 1.0 + raise;
    Problem::new(
        problem.contacts().to_vec(),
        problem.wrench_origin(),
        problem.friction_model(),
        Some(t),
    )
    .unwrap()
}

/// α is concave and piecewise linear in a bound: the dual is its derivative (a step of 1e-5
/// agrees), a 1 % raise gives at most the dual's gain, and exactly it wherever α is linear over
/// the raise (the 0.5 % and 1 % differences agree: no basis change within it).
#[test]
fn bound_sensitivities_equal_finite_differences_of_a_one_percent_raise() {
    let (mut binding, mut linear) = (0, 0);
    for seed in 0..4 {
        let problem =
            random_hand_problem(InstanceSize::FOUR_FINGERS, FrictionModel::default(), seed);
        for t in random_task(3, seed) {
            let s = t.normalize();
            let mut solver = ClarabelSolver::new(&problem, PyramidForm::Facets).unwrap();
            let out = solver.solve_direction(&s);
            if out.status != DirectionStatus::Optimal {
                continue;
            }
            let base = out.alpha.unwrap();
            let duals = solver.activation_bound_sensitivities();
            for (a, [_, du]) in duals.iter().enumerate() {
                let upper = problem.transmission().unwrap().actuation.upper[a];
                let fd = |raise: f64| {
                    (alpha(&raised(&problem, a, raise), &s).unwrap() - base) / (raise * upper)
                };
                let tol = 1e-6 * base.max(1.0);
                let (tiny, half, one) = (fd(1e-5), fd(0.005), fd(0.01));
                assert!(
                    (tiny - du).abs() <= 1e-4 * du.abs().max(1.0),
                    "seed {seed} actuator {a}: dual {du} vs derivative {tiny}"
                );
                assert!(
                    one <= du + tol,
                    "seed {seed} actuator {a}: {one} > dual {du}"
                );
                if *du > tol {
                    binding += 1;
                    if (half - one).abs() <= 1e-6 * du {
                        linear += 1;
                        assert!(
                            (one - du).abs() <= 1e-5 * du.max(1.0),
                            "seed {seed} actuator {a}: dual {du} vs 1 % raise {one}"
                        );
                    }
                }
            }
        }
    }
    assert!(
        binding >= 8 && linear >= binding / 2,
        "{binding} binding, {linear} linear"
    );
}

fn limits(args: &[&str]) -> serde_json::Value {
    let out = tendongrasp(args);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    v["limits"].clone()
}

#[test]
fn an_actuators_sensitivity_equals_the_change_of_alpha_when_its_forcerange_grows_one_percent() {
    let dir = scratch_folder("explain");
    let hand = std::fs::read_to_string("hands/shadow_hand.xml").unwrap();
    let grasp =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("grasps/shadow_pinch_bottle.json");
    let grasp = grasp.to_str().unwrap();
    let base = limits(&["forces", "--grasp", grasp, "--explain", "--json"]);
    let mut checked = 0;
    for l in base.as_array().unwrap() {
        let alpha = l["alpha"].as_f64().unwrap();
        for s in l["sensitivities"].as_array().unwrap() {
            let name = s["actuator"].as_str().unwrap();
            let f = s["max_force"].as_f64().unwrap();
            let gain = s["alpha_per_newton"].as_f64().unwrap();
            // The actuator's forcerange scaled by 1.01 in a copy of the hand file.
            let start = hand.find(&format!("name=\"{name}\"")).unwrap();
            let range = start + hand[start..].find("forcerange=\"").unwrap() + 12;
            let end = range + hand[range..].find('"').unwrap();
            let scaled: Vec<String> = hand[range..end]
                .split_whitespace()
                .map(|x| format!("{}", x.parse::<f64>().unwrap() * 1.01))
                .collect();
            let edited = format!("{}{}{}", &hand[..range], scaled.join(" "), &hand[end..]);
            let path = write_file(&dir, &format!("{name}.xml"), edited);
            let raised = limits(&[
                "forces",
                "--grasp",
                grasp,
                "--hand",
                path.to_str().unwrap(),
                "--explain",
                "--json",
            ]);
            let same = raised
                .as_array()
                .unwrap()
                .iter()
                .find(|r| r["direction"] == l["direction"])
                .unwrap();
            let fd = (same["alpha"].as_f64().unwrap() - alpha) / (0.01 * f);
            assert!(
                (fd - gain).abs() <= 1e-4 * gain.abs().max(1.0),
                "{} {name}: dα/dF {gain} vs finite difference {fd}",
                l["direction"]
            );
            checked += 1;
        }
    }
    assert!(checked >= 2);
}
