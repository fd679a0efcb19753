//! Hand models: the kinematic tree of bodies and joints, forward kinematics and contact
//! Jacobians, loaded from MJCF.
//!
//! An immutable [`HandModel`] (shared by threads) and a per-thread [`HandState`] holding the
//! joint values and every body's and site's world pose, after MuJoCo's mjModel/mjData split.
//! This module covers the kinematics (bodies with their frames, hinge, slide, ball and free
//! joints, sites), the geoms (primitives and meshes, collision or visual) and the actuators on
//! joints and fixed tendons with their joint-space moment vectors, and the contact pads.
//! Loaded from MJCF ([`load_mjcf`]) or URDF ([`load_urdf`]). Spatial tendons (sites, sphere and
//! cylinder wraps, pulleys) take their moment arms at the current pose, as MuJoCo does.

mod actuation;
mod collision;
pub mod inequalities;
mod kinematics;
mod mjcf;
mod model;
mod pads;
mod urdf;
pub mod wrap;

pub use kinematics::HandState;
pub use mjcf::load_mjcf;
pub use model::{
    Actuator, ActuatorTarget, Body, FixedTendon, Geom, GeomShape, HandModel, Joint, JointKind,
    PathElement, Site, SpatialTendon,
};
pub use pads::{find_pads, Pad, PadSource};
pub use urdf::load_urdf;

/// Loads a hand from MJCF or, for a `.urdf` file, URDF.
pub fn load_hand(path: &std::path::Path) -> Result<HandModel, HandError> {
    match path.extension().and_then(|e| e.to_str()) {
        Some(e) if e.eq_ignore_ascii_case("urdf") => load_urdf(path),
        _ => load_mjcf(path),
    }
}

use thiserror::Error;

/// Why a hand file could not be loaded.
#[derive(Debug, Error)]
pub enum HandError {
    /// A file could not be read.
    #[error("{path}: cannot read the file: {cause}")]
    Io {
        /// The file.
        path: String,
        /// The system's reason.
        cause: std::io::Error,
    },
    /// Malformed XML.
    #[error("{path}: XML error: {message}")]
    Xml {
        /// The file.
        path: String,
        /// The parser's message (with line and column).
        message: String,
    },
    /// An element or attribute the model cannot use, named with its file and line.
    #[error("{path}:{line}: <{element}>: {message}")]
    Element {
        /// The file.
        path: String,
        /// 1-based line.
        line: u32,
        /// The element's tag.
        element: String,
        /// What is wrong and what to do.
        message: String,
    },
    /// A joint name that the model does not have.
    #[error("unknown joint `{0}`")]
    UnknownJoint(String),
    /// A joint value that cannot be used.
    #[error("joint `{joint}` {reason}")]
    JointValue {
        /// The joint.
        joint: String,
        /// What is wrong.
        reason: &'static str,
    },
}
