//! Pictures and glTF of the bundled pinch (Shadow hand, bottle, contacts detected, contact
//! forces of the support task's limiting wrench): laying out the 2 × 2 sheet of 800 × 600, its
//! rasterisation (z-buffer, 3 × 3 samples per pixel), PNG encoding, the SVG document, and the
//! binary glTF file.

use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;
use std::path::PathBuf;
use tendongrasp::grasp::{detect_contacts, score, GraspFile, Scene};
use tendongrasp::report::{
    glb_bytes, grasp_picture, png_bytes, rasterise, svg_document, ContactForces, PosedGrasp, View,
};
use tendongrasp::task::Task;

fn pinch() -> PosedGrasp {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("grasps/shadow_pinch_bottle.json");
    let grasp = GraspFile::read(&path).unwrap();
    let scene = Scene::load(&path, &grasp, None, None).unwrap();
    let contacts = detect_contacts(&scene, 1e-3);
    let settings = grasp.metric.unwrap_or_default();
    let scored = score(&scene, contacts, &settings, &Task::load("support").unwrap()).unwrap();
    let forces = ContactForces::limiting(&scored.quality, settings.friction).unwrap();
    PosedGrasp::new(&scene, &scored.contacts).with_forces(forces)
}

fn pictures(c: &mut Criterion) {
    let grasp = pinch();
    let mut group = c.benchmark_group("render/shadow_pinch");
    group.bench_function("layout_all_views_800x600", |b| {
        b.iter(|| black_box(grasp_picture(&grasp, &View::ALL, 800, 600, true, "pinch")))
    });
    let picture = grasp_picture(&grasp, &View::ALL, 800, 600, true, "pinch");
    group.bench_function("rasterise_800x600", |b| {
        b.iter(|| black_box(rasterise(&picture)))
    });
    let image = rasterise(&picture);
    group.bench_function("png_800x600", |b| b.iter(|| black_box(png_bytes(&image))));
    group.bench_function("svg_800x600", |b| {
        b.iter(|| black_box(svg_document(&picture)))
    });
    group.bench_function("glb", |b| b.iter(|| black_box(glb_bytes(&grasp).unwrap())));
    group.finish();
}

criterion_group!(benches, pictures);
criterion_main!(benches);
