//! Forward kinematics of all bodies plus five fingertip Jacobians for the bundled Shadow Hand and
//! MuJoCo Menagerie's (read from ../shared where present), per call;
//! `tools/mujoco_kinematics_timing.py` times MuJoCo's `mj_kinematics` + 5 × `mj_jac` on the same
//! models for comparison.

use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;
use std::path::PathBuf;
use tendongrasp::hand::{load_mjcf, HandState};

fn shadow(c: &mut Criterion) {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    for (label, file) in [
        ("bundled", root.join("hands/shadow_hand.xml")),
        (
            "menagerie",
            root.join("../shared/reference/mujoco_menagerie/shadow_hand/right_hand.xml"),
        ),
    ] {
        if !file.is_file() {
            eprintln!("skipped: {} is absent", file.display());
            continue;
        }
        fk_and_jacobians(c, label, &file);
    }
}

fn fk_and_jacobians(c: &mut Criterion, label: &str, file: &std::path::Path) {
    let model = load_mjcf(file).unwrap();
    let mut state = HandState::new(&model);
    let tips: Vec<usize> = [
        "rh_ffdistal",
        "rh_mfdistal",
        "rh_rfdistal",
        "rh_lfdistal",
        "rh_thdistal",
    ]
    .iter()
    .map(|n| model.body(n).unwrap())
    .collect();
    let mut jac = [Vec::new(), Vec::new(), Vec::new()];
    let mut k = 0;
    c.bench_function(&format!("hand/shadow_{label}/fk_and_5_jacobians"), |b| {
        b.iter(|| {
            k += 1;
            for (j, joint) in model.joints.iter().enumerate() {
                if let Some([lo, hi]) = joint.range {
                    state.qpos[joint.qpos_address] =
                        lo + (hi - lo) * (((j + k) % 10) as f64 / 10.0);
                }
            }
            state.forward(&model);
            for &t in &tips {
                let p = state.body_pos[t];
                state.point_jacobian(&model, t, &p, &mut jac);
            }
            black_box(jac[0][0])
        })
    });
}

criterion_group!(benches, shadow);
criterion_main!(benches);
