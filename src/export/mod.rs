//! Grasps for other tools: a MuJoCo scene ready to simulate ([`mjcf_scene`]) and the input of
//! the DexGraspBench evaluator ([`dexgraspbench_npy`]).

mod dexgraspbench;
mod mjcf_scene;
mod squeeze;
mod xml;

pub use dexgraspbench::{dexgraspbench_npy, DEFAULT_BENCH_SQUEEZE, DEFAULT_PREGRASP};
pub use mjcf_scene::{
    mjcf_scene, MjcfScene, ObjectMass, SceneOptions, ServoGains, DEFAULT_DENSITY, DEFAULT_SERVO_KP,
    DEFAULT_SERVO_KV, DEFAULT_SQUEEZE, OBJECT_NAME,
};
pub use squeeze::{squeeze_step, squeezed_qpos, SQUEEZE_DAMPING};

use thiserror::Error;

/// Why a grasp cannot be exported.
#[derive(Debug, Error)]
pub enum ExportError {
    /// The grasp's hand or object cannot be written in the target format.
    #[error("{0}")]
    Unsupported(String),
    /// The object's mass properties are undefined.
    #[error(transparent)]
    Object(#[from] crate::object::ObjectError),
    /// The hand file could not be read again.
    #[error(transparent)]
    Hand(#[from] crate::hand::HandError),
}
