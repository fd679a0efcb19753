use tendongrasp::metric::instances::*;
use tendongrasp::metric::*;
fn main() {
    let task: Vec<_> = random_task(64, 2006)
        .iter()
        .map(|t| t.normalize())
        .collect();
    let probs: Vec<_> = (0..8)
        .map(|k| {
            random_hand_problem(
                InstanceSize::THUMB_AND_FINGER,
                FrictionModel::Pyramid { sides: 8 },
                2006 + k,
            )
        })
        .collect();
    let mut solvers: Vec<_> = probs
        .iter()
        .map(|p| SimplexSolver::new(p).unwrap())
        .collect();
    let mut acc = 0.0;
    for i in 0..4000 {
        let s = &mut solvers[i % 8];
        s.reset();
        acc += s.solve_direction(&task[i % 64]).alpha.unwrap_or(0.0);
    }
    println!("{acc}");
}
