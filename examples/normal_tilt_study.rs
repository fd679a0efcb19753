//! Q of the bundled Shadow pinch as its contact normals tilt: set by hand (the exact contact
//! points, both normals turned about y by θ), and detected after fitting the same targets on
//! bottles of 384 down to 18 segments (a facet normal is up to 180°/n off the smooth surface's).
//! For each: Q for the paper's task (a) and α along ±z, with point contacts and with soft
//! contacts (γ = 5 mm), with the hand's own mechanics (its J1 ≤ J2 stop) and with J1 rigid.
//!
//! `cargo run --release --example normal_tilt_study` (prints a Markdown table).

use nalgebra::{Isometry3, Vector6};
use std::path::{Path, PathBuf};
use tendongrasp::grasp::{
    detect_contacts, explicit_contacts, score, ContactSpec, GraspFile, MetricSettings, Scene,
    SceneContact, TargetsFile, World,
};
use tendongrasp::hand::{load_hand, PassiveSpec};
use tendongrasp::ik::{fit, Obstacle};
use tendongrasp::task::Task;

fn project() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// Q, α along +z and −z.
fn scores(scene: &Scene, contacts: &[SceneContact], gamma: f64, rigid: bool) -> [f64; 3] {
    let task = Task::load("support").expect("the preset exists");
    let settings = MetricSettings {
        torsional_friction: gamma,
        passive: PassiveSpec {
            rigid: if rigid {
                vec!["rh_FFJ1".into()]
            } else {
                vec![]
            },
            ..Default::default()
        },
        ..MetricSettings::default()
    };
    let s = score(scene, contacts.to_vec(), &settings, &task).expect("the pinch scores");
    let along = |z: f64| {
        s.quality
            .directions
            .iter()
            .find(|d| d.task == Vector6::new(0.0, 0.0, z, 0.0, 0.0, 0.0))
            .and_then(|d| d.solution.alpha)
            .unwrap_or(f64::NAN)
    };
    [
        s.quality.quality.unwrap_or(f64::NAN),
        along(1.0),
        along(-1.0),
    ]
}

fn row(label: &str, tilt: f64, offset: f64, scene: &Scene, contacts: &[SceneContact]) {
    let cells: Vec<String> = [(0.0, false), (0.005, false), (0.0, true), (0.005, true)]
        .iter()
        .map(|&(g, r)| {
            let [q, up, down] = scores(scene, contacts, g, r);
            format!("{q:.3} ({up:.1} / {down:.1})")
        })
        .collect();
    println!(
        "| {label} | {tilt:.2} | {offset:.2e} | {} |",
        cells.join(" | ")
    );
}

/// The distance of the centre of mass from the line through the two contacts (m).
fn line_offset(scene: &Scene, contacts: &[SceneContact]) -> f64 {
    let (p, q) = (contacts[0].point, contacts[1].point);
    let e = (q - p).normalize();
    (scene.center_of_mass_in_scene() - p).cross(&e).norm()
}

fn main() -> anyhow::Result<()> {
    let grasp_path = project().join("grasps/shadow_pinch_bottle.json");
    let grasp = GraspFile::read(&grasp_path)?;
    let scene = Scene::load(&grasp_path, &grasp, None, None)?;
    let specs = grasp
        .contacts
        .clone()
        .expect("the bundled pinch has contacts");
    println!("| contacts | tilt (°) | COM off the contact line (m) | Q (+z / −z N), point | soft γ = 5 mm | point, J1 rigid | soft, J1 rigid |");
    println!("|---|---|---|---|---|---|---|");
    for tilt in [0.0, 1.0, 2.0, 3.75, 5.0, 7.5, 10.0] {
        let t: f64 = f64::to_radians(tilt);
        let tilted: Vec<ContactSpec> = specs
            .iter()
            .map(|c| {
                let sign = c.normal[0].signum();
                ContactSpec {
                    normal: [sign * t.cos(), 0.0, -sign * t.sin()],
                    ..c.clone()
                }
            })
            .collect();
        let contacts = explicit_contacts(&scene, &tilted)?;
        row(
            "by hand",
            tilt,
            line_offset(&scene, &contacts),
            &scene,
            &contacts,
        );
    }
    let targets = TargetsFile::read(&project().join("grasps/shadow_pinch_bottle.targets.json"))?;
    let dir = std::env::temp_dir().join(format!("tendongrasp-tilt-{}", std::process::id()));
    std::fs::create_dir_all(&dir)?;
    for n in [384usize, 192, 96, 48, 36, 24, 18] {
        let mesh = tendongrasp::object::shapes::bottle_with_segments(n);
        let path = dir.join(format!("bottle{n}.obj"));
        std::fs::write(
            &path,
            tendongrasp::object::shapes::obj_text(&mesh, "bottle"),
        )?;
        let hand = project().join("hands/shadow_hand.xml");
        let world = World::from_hand(
            load_hand(&hand)?,
            hand,
            Path::new(&path),
            1.0,
            Isometry3::identity(),
        )?;
        let mut scene = Scene::new(std::sync::Arc::new(world));
        let points = targets.scene_targets(&scene)?;
        let (base, qpos) = targets.start(&mut scene, &points)?;
        let options = targets.options(&scene, &MetricSettings::default())?;
        let obstacle = Obstacle {
            shape: &scene.world.object,
            pose: scene.world.object_pose,
        };
        let fitted = fit(
            &scene.world.hand,
            &points,
            base,
            &qpos,
            Some(obstacle),
            &options,
        )?;
        scene.set_pose(fitted.base_pose, &fitted.qpos);
        let contacts = detect_contacts(&scene, 1e-3);
        let tilt = contacts[0]
            .normal
            .angle(&-nalgebra::Vector3::x())
            .to_degrees();
        row(
            &format!("detected, {n} segments"),
            tilt,
            line_offset(&scene, &contacts),
            &scene,
            &contacts,
        );
    }
    Ok(())
}
