//! Helpers shared by the integration tests.
#![allow(dead_code)]

use nalgebra::Vector6;
use tendongrasp::metric::{
    evaluate_quality, ClarabelSolver, DirectionSolution, Problem, PyramidForm, Quality,
};

/// A pure force as a 6-D wrench.
pub fn force(x: f64, y: f64, z: f64) -> Vector6<f64> {
    Vector6::new(x, y, z, 0.0, 0.0, 0.0)
}

/// The paper's task (a): support 10 N along +y with 1 N disturbances along ±x, −y, ±z.
pub fn support_task() -> Vec<Vector6<f64>> {
    vec![
        force(0.0, 10.0, 0.0),
        force(1.0, 0.0, 0.0),
        force(-1.0, 0.0, 0.0),
        force(0.0, -1.0, 0.0),
        force(0.0, 0.0, 1.0),
        force(0.0, 0.0, -1.0),
    ]
}

/// Solves one direction (normalised here) with clarabel in the given pyramid form.
pub fn solve(problem: &Problem, direction: &Vector6<f64>, form: PyramidForm) -> DirectionSolution {
    use tendongrasp::metric::DirectionSolver;
    let mut solver = ClarabelSolver::new(problem, form).expect("solver setup");
    solver.solve_direction(&direction.normalize())
}

/// The maximal α along a direction (panics unless optimal).
pub fn alpha(problem: &Problem, direction: &Vector6<f64>) -> f64 {
    let s = solve(problem, direction, PyramidForm::Facets);
    s.alpha
        .unwrap_or_else(|| panic!("expected an optimal direction, got {:?}", s))
}

/// Q of a task with clarabel.
pub fn quality(problem: &Problem, task: &[Vector6<f64>]) -> Quality {
    let mut solver = ClarabelSolver::new(problem, PyramidForm::Facets).expect("solver setup");
    evaluate_quality(&mut solver, task).expect("valid task")
}

/// `|a − b| ≤ tol · max(1, |a|, |b|)`.
pub fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * 1f64.max(a.abs()).max(b.abs())
}

use nalgebra::DMatrix;
use proptest::test_runner::{Config, RngSeed};
use tendongrasp::metric::{
    Contact, DirectionSolver, DirectionStatus, FrictionModel, SimplexSolver, Transmission,
};

/// Both back ends' outcomes along a direction (normalised here): clarabel first, then the
/// simplex for pyramid problems.
pub fn solve_all(
    problem: &Problem,
    direction: &Vector6<f64>,
) -> Vec<(&'static str, DirectionSolution)> {
    let s = direction.normalize();
    let mut out = vec![("clarabel", solve(problem, &s, PyramidForm::Facets))];
    if problem.friction_model() != FrictionModel::Cone {
        let mut simplex = SimplexSolver::new(problem).expect("simplex setup");
        out.push(("simplex", simplex.solve_direction(&s)));
    }
    out
}

/// The maximal α along a direction, after checking that every back end finds the same optimum
/// (panics unless optimal).
pub fn alpha_all(problem: &Problem, direction: &Vector6<f64>) -> f64 {
    let all = solve_all(problem, direction);
    let reference = all[0]
        .1
        .alpha
        .unwrap_or_else(|| panic!("expected an optimum: {:?}", all[0]));
    for (name, s) in &all {
        assert_eq!(s.status, DirectionStatus::Optimal, "{name}: {s:?}");
        let a = s.alpha.unwrap();
        assert!(
            close(a, reference, 1e-7),
            "{name}: {a} vs clarabel {reference}"
        );
    }
    reference
}

/// Variants of a hand problem that exercise every status and degenerate structure:
/// 0 as given; 1 contact 0 on the palm (zero Jacobian rows: unbounded directions);
/// 2 activation lower bounds of 0.3 on every third tendon (infeasible directions possible);
/// 3 normal-force caps of 30 N; 4 frictionless contacts; 5 every other actuator a bidirectional
/// motor (−1 ≤ a ≤ 1); 6 duplicated, scaled and zero tendon columns and a zero joint column;
/// 7 soft contacts (γ = 5 mm) with a torsion row per contact.
pub fn variant(problem: &Problem, kind: usize) -> Problem {
    let mut contacts: Vec<Contact> = problem.contacts().to_vec();
    let mut t: Transmission = problem.transmission().cloned().expect("a hand problem");
    let n = t.actuation.matrix.ncols();
    match kind {
        1 => t.jacobian.rows_mut(0, 3).fill(0.0),
        2 => (0..n).step_by(3).for_each(|i| t.actuation.lower[i] = 0.3),
        3 => contacts
            .iter_mut()
            .for_each(|c| c.max_normal_force = Some(30.0)),
        4 => contacts.iter_mut().for_each(|c| c.friction = 0.0),
        5 => (0..n).step_by(2).for_each(|i| t.actuation.lower[i] = -1.0),
        6 => {
            let m = &t.actuation.matrix;
            let mut wide = DMatrix::zeros(m.nrows(), n + 3);
            wide.columns_mut(0, n).copy_from(m);
            wide.set_column(n, &m.column(0));
            wide.set_column(n + 1, &(m.column(1) * 0.5));
            t.actuation = tendongrasp::metric::Actuation::pulling(wide);
            t.jacobian.column_mut(0).fill(0.0);
        }
        7 => {
            let rows = t.jacobian.nrows();
            let mut j = DMatrix::zeros(rows + contacts.len(), t.jacobian.ncols());
            for (k, c) in contacts.iter_mut().enumerate() {
                c.torsional_friction = 0.005;
                j.rows_mut(4 * k, 3).copy_from(&t.jacobian.rows(3 * k, 3));
                // The finger's angular velocity along n: nonzero on the joints that move it.
                for col in 0..t.jacobian.ncols() {
                    if t.jacobian.rows(3 * k, 3).column(col).norm() > 0.0 {
                        j[(4 * k + 3, col)] = 0.3 + 0.1 * (col % 3) as f64;
                    }
                }
            }
            t.jacobian = j;
        }
        _ => {}
    }
    Problem::new(
        contacts,
        problem.wrench_origin(),
        problem.friction_model(),
        Some(t),
    )
    .expect("variants are valid")
}

/// Number of variants of [`variant`].
pub const VARIANTS: usize = 8;

/// A seeded proptest configuration with `cases` cases and no failure files.
pub fn proptest_config(cases: u32) -> Config {
    Config {
        cases,
        rng_seed: RngSeed::Fixed(2006),
        failure_persistence: None,
        ..Config::default()
    }
}

/// `tendongrasp hand info FILE --json`, which must succeed.
pub fn hand_info_json(file: &std::path::Path) -> serde_json::Value {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_tendongrasp"))
        .args(["hand", "info", file.to_str().unwrap(), "--json"])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

/// Runs the command-line tool with `args` in the project's folder.
pub fn tendongrasp(args: &[&str]) -> std::process::Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_tendongrasp"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("run tendongrasp")
}

/// A folder for a test's files under cargo's temporary folder, `tendongrasp-TAG-PID`, created.
pub fn scratch_folder(tag: &str) -> std::path::PathBuf {
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join(format!("tendongrasp-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Writes `bytes` to `dir/name` and returns the path.
pub fn write_file(
    dir: &std::path::Path,
    name: &str,
    bytes: impl AsRef<[u8]>,
) -> std::path::PathBuf {
    let path = dir.join(name);
    std::fs::write(&path, bytes).unwrap();
    path
}
