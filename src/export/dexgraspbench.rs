//! A grasp as DexGraspBench's input ([`crate::dataset::dexgraspbench`]): the grasp, the hand
//! opened before it and the grasp squeezed, from moving the grasp's contacts along their normals
//! ([`super::squeezed_qpos`]): `pregrasp` metres away from the object, `squeeze` metres into it.
//! DexGraspBench's own converter squeezes by half the pregrasp opening, hence the defaults.

use super::{squeezed_qpos, ExportError};
use crate::dataset::dexgraspbench::{write, BenchPoses};
use crate::grasp::{Scene, SceneContact};

/// The default pregrasp opening (m).
pub const DEFAULT_PREGRASP: f64 = 0.01;

/// The default squeeze (m).
pub const DEFAULT_BENCH_SQUEEZE: f64 = 0.005;

/// The `.npy` bytes of the scene's grasp for DexGraspBench.
pub fn dexgraspbench_npy(
    scene: &Scene,
    contacts: &[SceneContact],
    pregrasp: f64,
    squeeze: f64,
) -> Result<Vec<u8>, ExportError> {
    let world = &scene.world;
    let opened = squeezed_qpos(scene, contacts, -pregrasp);
    let squeezed = squeezed_qpos(scene, contacts, squeeze);
    let object = world
        .object_path
        .canonicalize()
        .unwrap_or_else(|_| world.object_path.clone());
    write(
        &world.hand,
        &BenchPoses {
            pregrasp: &opened,
            grasp: &scene.state.qpos,
            squeeze: &squeezed,
        },
        &scene.base_pose,
        &object.display().to_string(),
        world.object_scale,
        &world.object_pose,
    )
    .map_err(|e| ExportError::Unsupported(format!("{}: {e}", world.hand_path.display())))
}
