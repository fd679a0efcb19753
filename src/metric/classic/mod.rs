//! Classic grasp metrics beside the tendon-aware one: the grasp wrench spaces of identical,
//! independent contacts (Ferrari & Canny 1992), their largest inscribed ball ε and volume, and
//! the hand's force manipulability ellipsoid.
//!
//! Every metric here takes torques about a [`TorqueReference`] (an origin and a length that
//! divides torques, so that forces and torques mix in one norm); how the tools that rank grasps
//! choose it is [`TorqueScaling`].

mod ellipsoid;
mod epsilon;
pub mod hull;
mod volume;
mod wrench_space;

pub use ellipsoid::{force_ellipsoid, ForceEllipsoid};
pub use epsilon::{epsilon, Epsilon, WrenchNorm, MAX_LINF_CANDIDATES, MAX_LINF_COMBINATIONS};
pub use volume::{gws_volume, GwsVolume};
pub use wrench_space::{
    contact_wrenches, support_function, TorqueReference, TorqueScaling, DEFAULT_TORQUE_SCALING,
};
