use tendongrasp::metric::instances::*;
use tendongrasp::metric::*;
fn main() {
    for size in InstanceSize::BENCHMARKS {
        let (mut cold, mut warm, mut n) = (0, 0, 0);
        let mut zeros = 0;
        for seed in 0..50u64 {
            let p = random_hand_problem(size, FrictionModel::default(), seed);
            let mut b = SimplexSolver::new(&p).unwrap();
            for s in random_task(12, seed ^ 77) {
                let s = s.normalize();
                let mut c = SimplexSolver::new(&p).unwrap();
                let r = c.solve_direction(&s);
                cold += c.stats().pivots + c.stats().flips;
                b.solve_direction(&s);
                if r.alpha.map_or(false, |a| a.abs() < 1e-9) {
                    zeros += 1;
                }
                n += 1;
            }
            warm += b.stats().pivots + b.stats().flips;
        }
        println!(
            "{size:?}: cold {:.1} warm {:.1} pivots/direction, alpha=0 fraction {:.2}",
            cold as f64 / n as f64,
            warm as f64 / n as f64,
            zeros as f64 / n as f64
        );
    }
}
