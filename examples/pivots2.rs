use tendongrasp::metric::instances::*;
use tendongrasp::metric::*;
fn main() {
    let size = InstanceSize::WHOLE_HAND;
    for seed in 0..3u64 {
        let p = random_hand_problem(size, FrictionModel::default(), seed);
        let mut b = SimplexSolver::new(&p).unwrap();
        let t = random_task(12, seed ^ 77);
        let s = t[0].normalize();
        b.solve_direction(&s);
        let p1 = b.stats().pivots;
        b.solve_direction(&s);
        let p2 = b.stats().pivots;
        // a nearby direction
        let s2 = (t[0] + t[1] * 0.02).normalize();
        b.solve_direction(&s2);
        let p3 = b.stats().pivots;
        println!("first {p1} same {} near {}", p2 - p1, p3 - p2);
    }
}
