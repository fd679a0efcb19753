//! Fixed tendons (linear couplings of joints) and spatial tendons (paths through sites,
//! wrapping spheres and cylinders, with pulleys).

use super::super::model::{FixedTendon, GeomShape, PathElement, SpatialTendon};
use super::super::xml::Node;
use super::super::HandError;
use super::attributes::Resolved;
use super::Builder;
use crate::numbers::{check_positive, Quantity};
use std::collections::HashMap;

impl Builder<'_> {
    pub(super) fn fixed_tendon(&mut self, node: &Node) -> Result<(), HandError> {
        let mut coefficients = Vec::new();
        for c in self.tree.children(node).filter(|c| c.tag == "joint") {
            let name = c
                .attribute("joint")
                .ok_or_else(|| c.error("needs a `joint`"))?;
            let j = self
                .names
                .joints
                .get(name)
                .ok_or_else(|| c.error(format!("unknown joint `{name}`")))?;
            let r = Resolved {
                node: c,
                class: None,
            };
            let coef = r.first("coef", Quantity::Factor)?.unwrap_or(1.0);
            coefficients.push((j, coef));
        }
        self.add_tendon(node, false)?;
        self.model.tendons.push(FixedTendon {
            name: node.attribute("name").map(str::to_string),
            coefficients,
        });
        Ok(())
    }

    /// Records a tendon's name: fixed and spatial tendons share one namespace.
    fn add_tendon(&mut self, node: &Node, spatial: bool) -> Result<(), HandError> {
        let names = &mut self.names;
        let (own, other, index) = if spatial {
            (
                &mut names.spatial_tendons,
                &names.tendons,
                self.model.spatial_tendons.len(),
            )
        } else {
            (
                &mut names.tendons,
                &names.spatial_tendons,
                self.model.tendons.len(),
            )
        };
        if let Some(name) = node.attribute("name").filter(|n| other.get(n).is_some()) {
            return Err(node.error(format!(
                "repeated tendon name `{name}`: names must be unique"
            )));
        }
        own.add(node, index, "tendon")
    }

    /// A `<spatial>` tendon: `<site>`, `<geom geom sidesite>` (a sphere or cylinder between two
    /// sites) and `<pulley divisor>` elements, starting and ending with a site, as MuJoCo
    /// requires. `geoms` gives the model's geoms by name.
    pub(super) fn spatial_tendon(
        &mut self,
        node: &Node,
        geoms: &HashMap<String, usize>,
    ) -> Result<(), HandError> {
        let site = |c: &Node, name: &str| {
            self.names
                .sites
                .get(name)
                .ok_or_else(|| c.error(format!("unknown site `{name}`")))
        };
        let mut path = Vec::new();
        for c in self.tree.children(node) {
            let element = match c.tag.as_str() {
                "site" => {
                    let name = c
                        .attribute("site")
                        .ok_or_else(|| c.error("needs a `site`"))?;
                    PathElement::Site(site(c, name)?)
                }
                "geom" => {
                    let name = c
                        .attribute("geom")
                        .ok_or_else(|| c.error("needs a `geom`"))?;
                    let geom = *geoms
                        .get(name)
                        .ok_or_else(|| c.error(format!("unknown geom `{name}`")))?;
                    if !matches!(
                        self.model.geoms[geom].shape,
                        GeomShape::Sphere { .. } | GeomShape::Cylinder { .. }
                    ) {
                        return Err(c.error(format!(
                            "geom `{name}` cannot be wrapped: tendons wrap spheres and cylinders only"
                        )));
                    }
                    let side = c.attribute("sidesite").map(|s| site(c, s)).transpose()?;
                    PathElement::Wrap { geom, side }
                }
                "pulley" => {
                    let r = Resolved {
                        node: c,
                        class: None,
                    };
                    let divisor = r.first("divisor", Quantity::Factor)?.unwrap_or(0.0);
                    let divisor = check_positive(divisor, Quantity::Factor)
                        .map_err(|_| c.error("needs a positive `divisor`"))?;
                    PathElement::Pulley { divisor }
                }
                other => {
                    return Err(c.error(format!(
                        "<{other}> is not part of a spatial tendon's path (site, geom, pulley)"
                    )))
                }
            };
            if !matches!(element, PathElement::Site(_))
                && !matches!(path.last(), Some(PathElement::Site(_)))
            {
                return Err(c.error(
                    "must follow a site: a tendon path is sites with wraps and pulleys between them",
                ));
            }
            path.push(element);
        }
        if !matches!(path.first(), Some(PathElement::Site(_)))
            || !matches!(path.last(), Some(PathElement::Site(_)))
        {
            return Err(node.error("a spatial tendon's path must start and end with a site"));
        }
        self.add_tendon(node, true)?;
        self.model.spatial_tendons.push(SpatialTendon {
            name: node.attribute("name").map(str::to_string),
            path,
        });
        Ok(())
    }
}
