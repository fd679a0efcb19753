use tendongrasp::metric::instances::*;
use tendongrasp::metric::*;
fn main() {
    let n: u64 = std::env::args()
        .nth(1)
        .map(|s| s.parse().unwrap())
        .unwrap_or(200);
    let mut worst = 0.0f64;
    let mut mism = 0;
    for seed in 0..n {
        for size in InstanceSize::BENCHMARKS {
            let p = random_hand_problem(size, FrictionModel::default(), seed);
            let mut a = ClarabelSolver::new(&p, PyramidForm::Facets).unwrap();
            let mut b = SimplexSolver::new(&p).unwrap();
            for s in random_task(12, seed ^ 77) {
                let s = s.normalize();
                let ra = a.solve_direction(&s);
                if std::env::var("COLD").is_ok() {
                    b.reset();
                }
                let rb = b.solve_direction(&s);
                if ra.status != rb.status {
                    mism += 1;
                    println!(
                        "seed {seed} {size:?} status {:?} vs {:?} {:?} {:?}",
                        ra.status, rb.status, ra.alpha, rb.alpha
                    );
                    continue;
                }
                if let (Some(x), Some(y)) = (ra.alpha, rb.alpha) {
                    let e = (x - y).abs() / x.abs().max(1.0);
                    if e > worst {
                        worst = e;
                        println!("seed {seed} {size:?} {x} {y} rel {e:e}");
                    }
                    let v = constraint_violation(&p, &s, &rb);
                    if v > 1e-7 {
                        println!("violation {v}");
                    }
                }
            }
            if seed < 2 {
                println!("{:?}", b.stats());
            }
        }
    }
    println!("worst {worst:e} mismatches {mism}");
}
