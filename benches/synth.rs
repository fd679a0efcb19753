//! Synthesis throughput: a seeded search of the bundled Shadow hand on the bundled bottle (the
//! `support` task, `synth`'s settings, 96 candidates over 4 chains) on 1 and 2 threads.
//! Criterion's throughput is candidates per second in `synth/candidates` and valid grasps
//! (fit, no penetration or self-collision past 1 mm, pads touching, Q > 0) per second in
//! `synth/valid`: the same runs, counted two ways (the counts are fixed by the seed).

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use std::path::PathBuf;
use std::sync::Arc;
use tendongrasp::grasp::{EvaluationSettings, MetricSettings, World};
use tendongrasp::search::{search, Diversity, SearchSettings, Silent};
use tendongrasp::task::Task;

fn project() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn settings(world: &World) -> SearchSettings {
    SearchSettings {
        budget: 96,
        chains: 4,
        top: 10,
        seed: 1,
        grasp_types: None,
        evaluation: EvaluationSettings::search(
            MetricSettings::default(),
            1e-3,
            world.hand.passive.inequalities.clone(),
        ),
        diversity: Diversity::default(),
        time_limit: None,
        patience: tendongrasp::search::DEFAULT_PATIENCE,
    }
}

fn synthesis(c: &mut Criterion) {
    let world = Arc::new(
        World::from_files(
            &project().join("hands/shadow_hand.xml"),
            &project().join("objects/bottle.obj"),
            1.0,
            nalgebra::Isometry3::identity(),
        )
        .unwrap(),
    );
    let task = Task::load("support").unwrap();
    let settings = settings(&world);
    let counts = search(Arc::clone(&world), &task, &settings, &Silent)
        .unwrap()
        .counts;
    for (name, elements) in [("candidates", counts.candidates), ("valid", counts.valid)] {
        let mut group = c.benchmark_group(format!("synth/{name}"));
        group.sample_size(10);
        group.throughput(Throughput::Elements(elements));
        for threads in [1, 2] {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap();
            group.bench_function(format!("bottle_{threads}_threads"), |b| {
                b.iter(|| {
                    pool.install(|| search(Arc::clone(&world), &task, &settings, &Silent))
                        .unwrap()
                })
            });
        }
        group.finish();
    }
}

criterion_group!(benches, synthesis);
criterion_main!(benches);
