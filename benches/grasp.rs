//! One IK fit (thumb + 2 fingers of the bundled Shadow hand, and all five digits' distal pads,
//! from a sampled start, against the bundled bottle, in a workspace reused from fit to fit as a
//! search chain's; the 5-digit fit also as a search runs it, with its tolerances, its limit of
//! 100 iterations and the hand's self-collision pairs kept apart) and one full
//! `score` of the bundled pinch (contact detection from the geometry + Q over 12 task
//! wrenches), per call. The baseline in the same run is the metric
//! alone on the same grasp's problem (contacts given), so the ratio shows what detection and
//! assembly add.

use criterion::{criterion_group, criterion_main, Criterion};
use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::hint::black_box;
use std::path::PathBuf;
use tendongrasp::grasp::{
    detect_contacts, metric_problem, score, EvaluationSettings, GraspFile, MetricSettings, Scene,
};
use tendongrasp::ik::{fit, fit_in, FitOptions, FitWorkspace, Target};
use tendongrasp::metric::{direction_solver, evaluate_quality, Backend};
use tendongrasp::task::{Preset, Task};

fn project() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn pinch() -> (GraspFile, Scene) {
    let path = project().join("grasps/shadow_pinch_bottle.json");
    let mut grasp = GraspFile::read(&path).unwrap();
    grasp.contacts = None;
    let scene = Scene::load(&path, &grasp, None, None).unwrap();
    (grasp, scene)
}

/// ±10 N along the force axes and ±0.5 N·m about the torque axes: 12 directions.
fn twelve() -> Task {
    Preset::Axes {
        force: 10.0,
        torque: Some(0.5),
    }
    .task("axes")
    .unwrap()
}

fn scoring(c: &mut Criterion) {
    let (grasp, scene) = pinch();
    let settings = grasp.metric.unwrap_or_default();
    let task = twelve();
    assert_eq!(task.wrenches.len(), 12);
    let mut group = c.benchmark_group("grasp/shadow_pinch");
    group.bench_function("score_detect_and_12_directions", |b| {
        b.iter(|| {
            let contacts = detect_contacts(&scene, 1e-3);
            black_box(
                score(&scene, contacts, &settings, &task)
                    .unwrap()
                    .quality
                    .quality,
            )
        })
    });
    let contacts = detect_contacts(&scene, 1e-3);
    let (problem, _) = metric_problem(&scene, &contacts, &settings).unwrap();
    let wrenches = tendongrasp::grasp::task_in_scene(&scene, &task);
    group.bench_function("metric_only_12_directions", |b| {
        b.iter(|| {
            let mut solver = direction_solver(&problem, Backend::Auto).unwrap();
            black_box(
                evaluate_quality(solver.as_mut(), &wrenches)
                    .unwrap()
                    .quality,
            )
        })
    });
    group.finish();
}

/// A fit's start: the base pose and the joint positions.
type Start = (Isometry3<f64>, Vec<f64>);

/// Targets for `names`' pads where the pinch's pose holds them (reachable; the thumb's and two
/// fingers' touch the bottle), and 16 starts sampled around that pose.
fn pinch_targets_and_starts(scene: &Scene, names: &[&str]) -> (Vec<Target>, Vec<Start>) {
    let model = &scene.world.hand;
    let state = &scene.state;
    let targets: Vec<Target> = names
        .iter()
        .map(|n| {
            let p = model.pads.iter().position(|p| &p.name == n).unwrap();
            let pad = &model.pads[p];
            let b = pad.body;
            Target {
                pad: p,
                point: (scene.base_pose
                    * Point3::from(state.body_pos[b] + state.body_quat[b] * pad.position))
                .coords,
                normal: scene.base_pose.rotation * (state.body_quat[b] * pad.normal),
            }
        })
        .collect();
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    let starts = (0..16)
        .map(|_| {
            let mut q = state.qpos.clone();
            for j in &model.joints {
                if let Some([lo, hi]) = j.range {
                    q[j.qpos_address] =
                        (q[j.qpos_address] + rng.random_range(-0.2..0.2)).clamp(lo, hi);
                }
            }
            let nudge = Isometry3::from_parts(
                Translation3::new(
                    rng.random_range(-0.005..0.005),
                    rng.random_range(-0.005..0.005),
                    rng.random_range(-0.005..0.005),
                ),
                UnitQuaternion::from_euler_angles(
                    rng.random_range(-0.05..0.05),
                    rng.random_range(-0.05..0.05),
                    rng.random_range(-0.05..0.05),
                ),
            );
            (nudge * scene.base_pose, q)
        })
        .collect();
    (targets, starts)
}

fn fitting(c: &mut Criterion) {
    let (_, scene) = pinch();
    let model = &scene.world.hand;
    let obstacle = scene.world.obstacle();
    let options = FitOptions::default();
    let three = ["th_distal_pad", "ff_distal_pad", "mf_distal_pad"];
    let five = [
        "th_distal_pad",
        "ff_distal_pad",
        "mf_distal_pad",
        "rf_distal_pad",
        "lf_distal_pad",
    ];
    // The fit as a search runs it: its tolerances and iteration limit, the hand's own
    // inequalities and its self-collision pairs kept apart.
    let search = FitOptions {
        separated_pairs: model.self_collision_pairs(),
        ..EvaluationSettings::search(
            MetricSettings::default(),
            1e-3,
            model.passive.inequalities.clone(),
        )
        .fit
    };
    for (name, pads, options) in [
        (
            "grasp/shadow_ik_fit_thumb_and_2_fingers",
            &three[..],
            &options,
        ),
        ("grasp/shadow_ik_fit_5_digits", &five[..], &options),
        (
            "grasp/shadow_ik_fit_5_digits_as_searched",
            &five[..],
            &search,
        ),
    ] {
        let (targets, starts) = pinch_targets_and_starts(&scene, pads);
        let met = starts
            .iter()
            .filter(|(b, q)| fit(model, &targets, *b, q, Some(obstacle), options).is_ok())
            .count();
        eprintln!(
            "IK, {} pads: {met} of {} sampled starts meet the targets",
            pads.len(),
            starts.len()
        );
        // A search chain's fits reuse one workspace.
        let mut workspace = FitWorkspace::default();
        let mut k = 0;
        c.bench_function(name, |b| {
            b.iter(|| {
                k = (k + 1) % starts.len();
                let (base, q) = &starts[k];
                let fitted = fit_in(
                    &mut workspace,
                    model,
                    &targets,
                    *base,
                    q,
                    Some(obstacle),
                    options,
                );
                black_box(fitted.is_ok())
            })
        });
    }
}

criterion_group!(benches, scoring, fitting);
criterion_main!(benches);
