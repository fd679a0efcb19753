//! Hand models: the kinematic tree of bodies and joints, forward kinematics and contact
//! Jacobians, loaded from MJCF.
//!
//! An immutable [`HandModel`] (shared by threads) and a per-thread [`HandState`] holding the
//! joint values and every body's and site's world pose, after MuJoCo's mjModel/mjData split.
//! This module covers the kinematics (bodies with their frames, hinge, slide, ball and free
//! joints, sites), the geoms (primitives and meshes, collision or visual) and the actuators on
//! joints and fixed tendons with their joint-space moment vectors, and the contact pads.
//! Loaded from MJCF or URDF ([`load_hand`]). Spatial tendons (sites, sphere and
//! cylinder wraps, pulleys) take their moment arms at the current pose, as MuJoCo does.

mod actuation;
mod collision;
pub mod digits;
mod kinematics;
mod mjcf;
mod model;
pub mod packages;
mod pads;
pub mod passive;
mod urdf;
pub mod wrap;
mod xml;

pub use actuation::constant_moment;
pub use kinematics::HandState;
pub use model::{
    Actuator, ActuatorTarget, Body, FixedTendon, Geom, GeomShape, HandModel, Joint, JointKind,
    PathElement, Site, SpatialTendon,
};
pub use packages::Packages;
pub use pads::{find_pads, Pad, PadSource};
pub use passive::{Inequality, PassiveConstraints, PassiveSpec, Reaction};
pub use urdf::MAX_URDF_DEPTH;
pub use xml::{MAX_ELEMENTS, MAX_INCLUDE_DEPTH, MAX_MJCF_BYTES};

use std::path::Path;

/// The two hand file formats, told apart by the root element as MuJoCo does.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum HandFormat {
    /// MJCF (root `<mujoco>`).
    Mjcf,
    /// URDF (root `<robot>`).
    Urdf,
}

/// The format of a hand file's text, by its root element (`<mujoco>` or `<robot>`), whatever
/// the file's extension.
fn format_of(path: &Path, text: &str) -> Result<HandFormat, HandError> {
    let root = roxmltree::Document::parse(text)
        .map(|d| d.root_element().tag_name().name().to_string())
        .map_err(|e| HandError::Xml {
            path: path.display().to_string(),
            message: e.to_string(),
        })?;
    match root.as_str() {
        "mujoco" => Ok(HandFormat::Mjcf),
        "robot" => Ok(HandFormat::Urdf),
        other => Err(HandError::Xml {
            path: path.display().to_string(),
            message: format!(
                "the root element is <{}>: a hand file is MJCF (root <mujoco>) or URDF (root <robot>)",
                other.chars().take(32).collect::<String>()
            ),
        }),
    }
}

/// The format of the hand file at `path` (see [`load_hand`]).
pub fn hand_format(path: &Path) -> Result<HandFormat, HandError> {
    let text = crate::format::read_text(path, MAX_MJCF_BYTES, "a hand file (MJCF or URDF)")?;
    format_of(path, &text)
}

/// Loads a hand from MJCF or URDF, told apart by the file's root element (`<mujoco>` or
/// `<robot>`), as MuJoCo does, whatever the file's extension. The file (and, for MJCF, the
/// files it includes) may hold at most [`MAX_MJCF_BYTES`] of text. A URDF's `package://` mesh
/// paths are resolved through `ROS_PACKAGE_PATH` ([`Packages::from_env`]); see
/// [`load_hand_with`] for more packages.
pub fn load_hand(path: &Path) -> Result<HandModel, HandError> {
    load_hand_with(path, &Packages::from_env())
}

/// Loads a hand as [`load_hand`] does, a URDF's `package://NAME/...` mesh paths resolved by
/// `packages`.
pub fn load_hand_with(path: &Path, packages: &Packages) -> Result<HandModel, HandError> {
    let text = crate::format::read_text(path, MAX_MJCF_BYTES, "a hand file (MJCF or URDF)")?;
    match format_of(path, &text)? {
        HandFormat::Mjcf => mjcf::from_text(path, &text),
        HandFormat::Urdf => urdf::from_text(path, &text, packages),
    }
}

/// Loads an MJCF hand: the same as [`load_hand`], which also reads a URDF given here.
pub fn load_mjcf(path: &Path) -> Result<HandModel, HandError> {
    load_hand(path)
}

/// Loads a URDF hand: the same as [`load_hand`], which also reads an MJCF given here.
pub fn load_urdf(path: &Path) -> Result<HandModel, HandError> {
    load_hand(path)
}

/// Largest accepted sidecar file (`NAME.pads.json`, `NAME.passive.json`).
pub const MAX_SIDECAR_BYTES: u64 = 1024 * 1024;

/// The most collision geoms a hand may have: the self-collision pairs (and the IK's rows for
/// them) grow with their square. Joints and actuators are bounded by the metric's
/// [`crate::metric::MAX_JOINTS`] and [`crate::metric::MAX_ACTUATORS`].
pub const MAX_COLLISION_GEOMS: usize = 512;

/// Reads a JSON sidecar of a hand file; errors name the sidecar and the field.
pub(crate) fn read_sidecar<T: serde::de::DeserializeOwned>(path: &Path) -> Result<T, HandError> {
    let sidecar = |message: String| HandError::Sidecar {
        path: path.display().to_string(),
        message,
    };
    let text = crate::format::read_text(path, MAX_SIDECAR_BYTES, "a sidecar file")?;
    crate::format::deserialize_json(&text).map_err(|e| sidecar(e.to_string()))
}

/// What every loader does once the tree is built: the geoms' colliders, the pads
/// ([`find_pads`]) and the passive
/// constraints of a sidecar `NAME.passive.json` ([`passive`]), added to the file's own.
pub(crate) fn finish_model(model: &mut HandModel, path: &Path) -> Result<(), HandError> {
    let collision_geoms = model.geoms.iter().filter(|g| g.collision).count();
    for (what, count, limit) in [
        ("joints", model.joints.len(), crate::metric::MAX_JOINTS),
        (
            "actuators",
            model.actuators.len(),
            crate::metric::MAX_ACTUATORS,
        ),
        ("collision geoms", collision_geoms, MAX_COLLISION_GEOMS),
    ] {
        if count > limit {
            return Err(HandError::TooLarge {
                path: path.display().to_string(),
                what,
                count,
                limit,
            });
        }
    }
    model.colliders = model
        .geoms
        .iter()
        .map(|g| g.collision.then(|| g.shape.collider()).flatten())
        .collect();
    model.pads = find_pads(model, path)?;
    let sidecar = path.with_extension("passive.json");
    if sidecar.is_file() {
        let spec: PassiveSpec = read_sidecar(&sidecar)?;
        let declared = spec.resolve(model).map_err(|e| HandError::Sidecar {
            path: sidecar.display().to_string(),
            message: format!("{}: {}", e.field, e.reason),
        })?;
        model.passive = model.passive.union(&declared);
    }
    Ok(())
}

use thiserror::Error;

/// Why a hand file could not be loaded.
#[derive(Debug, Error)]
pub enum HandError {
    /// A file could not be read, is larger than the limit, or is not text.
    #[error(transparent)]
    Read(#[from] crate::format::ReadError),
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
    /// More joints, actuators or collision geoms than a hand may have.
    #[error("{path}: {count} {what}, more than the {limit} a hand may have")]
    TooLarge {
        /// The hand file.
        path: String,
        /// What there are too many of.
        what: &'static str,
        /// How many the file has.
        count: usize,
        /// The limit.
        limit: usize,
    },
    /// A sidecar file (pads, passive constraints) that cannot be used.
    #[error("{path}: {message}")]
    Sidecar {
        /// The sidecar file.
        path: String,
        /// What is wrong (the field, and what to fix).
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
