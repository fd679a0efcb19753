use nalgebra::Isometry3;
use rand::{RngExt, SeedableRng};
use tendongrasp::grasp::{Scene, TargetsFile};
use tendongrasp::hand::load_hand;
use tendongrasp::ik::{fit, Obstacle};
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let spec = TargetsFile::read(std::path::Path::new(&args[1])).unwrap();
    let hand = &args[2];
    let model = load_hand(std::path::Path::new(hand)).unwrap();
    let mut scene = Scene::from_parts(
        model,
        hand.into(),
        std::path::Path::new(&args[3]),
        1.0,
        Isometry3::identity(),
        Isometry3::identity(),
    )
    .unwrap();
    let targets = spec.scene_targets(&scene).unwrap();
    let (base, qpos0) = spec.start(&mut scene, &targets).unwrap();
    let opts = spec.options(&scene).unwrap();
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
    for trial in 0..20 {
        let mut qpos = qpos0.clone();
        if trial > 0 {
            for (j, joint) in scene.hand.joints.iter().enumerate() {
                if opts.locked.contains(&j) {
                    continue;
                }
                if let Some([lo, hi]) = joint.range {
                    qpos[joint.qpos_address] = rng.random_range(lo..hi);
                }
            }
        }
        let obstacle = Some(Obstacle {
            shape: &scene.object,
            pose: scene.object_pose,
        });
        match fit(&scene.hand, &targets, base, &qpos, obstacle, &opts) {
            Ok(f) => {
                println!(
                    "{trial} ok iters {} pen {:.2e}",
                    f.iterations, f.penetration
                );
                break;
            }
            Err(e) => println!("{trial}: {e}"),
        }
    }
}
