//! Actuators on joints or tendons, with their gears and force limits.

use super::super::model::{Actuator, ActuatorTarget, JointKind};
use super::super::xml::Node;
use super::super::HandError;
use super::Builder;
use crate::numbers::{check_positive, check_range, Quantity};

impl Builder<'_> {
    /// An actuator element (`motor`, `position`, `velocity`, `general`, `muscle`, ...) on a
    /// joint or tendon, with its class defaults; the force range counts when `forcelimited` is
    /// true or, by MuJoCo's `autolimits`, when a `forcerange` is given and `forcelimited` is not
    /// false. A force range whose lower end exceeds its upper end is an error.
    pub(super) fn actuator(&mut self, node: &Node) -> Result<(), HandError> {
        let r = self.resolve(node, "main")?;
        let target = match (r.get("joint"), r.get("tendon")) {
            (Some(j), None) => ActuatorTarget::Joint(
                self.names
                    .joints
                    .get(j)
                    .filter(|&i| {
                        matches!(
                            self.model.joints[i].kind,
                            JointKind::Hinge | JointKind::Slide
                        )
                    })
                    .ok_or_else(|| {
                        node.error(format!("`{j}` is not a hinge or slide joint of the model"))
                    })?,
            ),
            (None, Some(t)) => {
                if let Some(i) = self.names.tendons.get(t) {
                    ActuatorTarget::FixedTendon(i)
                } else if let Some(i) = self.names.spatial_tendons.get(t) {
                    ActuatorTarget::SpatialTendon(i)
                } else {
                    return Err(node.error(format!("unknown tendon `{t}`")));
                }
            }
            _ => return Err(node.error(
                "needs exactly one of `joint` or `tendon` (other transmissions are not supported)",
            )),
        };
        let gear = r.first("gear", Quantity::Factor)?.unwrap_or(1.0);
        let range = match r.vector::<2>("forcerange", Quantity::Force)? {
            Some([lo, hi]) => Some(
                check_range(lo, hi, Quantity::Force)
                    .map_err(|m| node.error(format!("forcerange: {m}")))?,
            ),
            None => None,
        };
        let limited = match r.get("forcelimited") {
            Some("true") => true,
            Some("false") => false,
            _ => range.is_some(),
        };
        // MuJoCo's default force of −1 means "scale from the muscle's size": no force given.
        let muscle_force = match node.tag.as_str() {
            "muscle" => r
                .first("force", Quantity::Force)?
                .and_then(|f| check_positive(f, Quantity::Force).ok()),
            _ => None,
        };
        let position_servo = match node.tag.as_str() {
            "position" => true,
            "general" => {
                r.get("biastype") == Some("affine")
                    && r.get("biasprm")
                        .and_then(|p| p.split_whitespace().nth(1)?.parse::<f64>().ok())
                        .is_some_and(|kp| kp < 0.0)
            }
            _ => false,
        };
        self.names
            .actuators
            .add(node, self.model.actuators.len(), "actuator")?;
        self.model.actuators.push(Actuator {
            name: node.attribute("name").map(str::to_string),
            target,
            gear,
            force_range: if limited { range } else { None },
            muscle_force,
            position_servo,
        });
        Ok(())
    }
}
