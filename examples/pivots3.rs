use tendongrasp::metric::instances::*;
use tendongrasp::metric::*;
fn main() {
    for size in InstanceSize::BENCHMARKS {
        let task: Vec<_> = random_task(64, 2006)
            .iter()
            .map(|t| t.normalize())
            .collect();
        let mut total = 0;
        let mut n = 0;
        let mut refs = 0;
        for k in 0..8 {
            let p = random_hand_problem(size, FrictionModel::Pyramid { sides: 8 }, 2006 + k);
            for s in &task[..16] {
                let mut c = SimplexSolver::new(&p).unwrap();
                c.solve_direction(s);
                total += c.stats().pivots + c.stats().flips;
                n += 1;
                refs += c.stats().refactorizations;
            }
        }
        println!(
            "{size:?} cold pivots {:.1} refactors {:.2}",
            total as f64 / n as f64,
            refs as f64 / n as f64
        );
    }
}
