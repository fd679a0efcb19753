//! Writes a seeded random hand problem of a benchmark size as a `solve` problem file, with as
//! many random task wrenches as asked, for timing the whole `solve` process of both back ends:
//!
//! ```sh
//! cargo run --release --example random_problem -- 8 2000 /tmp/hand8.json   # 2, 4 or 8 contacts
//! time target/release/tendongrasp solve /tmp/hand8.json --backend simplex
//! time target/release/tendongrasp solve /tmp/hand8.json --backend clarabel
//! ```

use serde_json::{json, Value};
use tendongrasp::metric::instances::{random_hand_problem, random_task, InstanceSize};
use tendongrasp::metric::FrictionModel;

fn rows(m: &nalgebra::DMatrix<f64>) -> Value {
    (0..m.nrows())
        .map(|r| m.row(r).iter().copied().collect::<Vec<f64>>())
        .collect()
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let [contacts, directions, path] = &args[..] else {
        panic!("usage: random_problem CONTACTS(2|4|8) DIRECTIONS OUT.json");
    };
    let size = InstanceSize::BENCHMARKS
        .into_iter()
        .find(|s| s.contacts.to_string() == *contacts)
        .expect("CONTACTS is 2, 4 or 8");
    let directions: usize = directions.parse().expect("DIRECTIONS");
    let problem = random_hand_problem(size, FrictionModel::default(), 2006);
    let t = problem.transmission().expect("a hand problem");
    let contacts: Vec<Value> = problem
        .contacts()
        .iter()
        .map(|c| {
            json!({
                "position": c.position.as_slice(),
                "normal": c.normal.as_slice(),
                "friction": c.friction,
            })
        })
        .collect();
    let task: Vec<Vec<f64>> = random_task(directions, 2006)
        .iter()
        .map(|w| w.as_slice().to_vec())
        .collect();
    let file = json!({
        "friction_model": "pyramid",
        "pyramid_sides": 8,
        "contacts": contacts,
        "jacobian": rows(&t.jacobian),
        "actuation": {
            "matrix": rows(&t.actuation.matrix),
            "lower": t.actuation.lower.as_slice(),
            "upper": t.actuation.upper.as_slice(),
        },
        "task": task,
    });
    std::fs::write(path, serde_json::to_string(&file).unwrap()).expect("write the file");
}
