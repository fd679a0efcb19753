//! The body tree of `<worldbody>`, walked with an explicit stack (a body nested 20,000 deep
//! costs memory, not stack), and the joints, sites, geoms and mesh assets on its bodies.

use super::super::model::{Body, Geom, GeomShape, Joint, JointKind, Site};
use super::super::xml::Node;
use super::super::HandError;
use super::attributes::Resolved;
use super::frames::z_to;
use super::{Builder, MeshAsset};
use crate::numbers::{check_positive, check_range, Quantity};
use nalgebra::Vector3;
use std::path::Path;
use std::sync::Arc;

impl<'t> Builder<'t> {
    /// Adds the bodies under `worldbody` (and what they hold), in document order: every body
    /// after its parent, a body's joints in order.
    pub(super) fn bodies(&mut self, worldbody: &'t Node) -> Result<(), HandError> {
        let tree = self.tree;
        // (element, the body it belongs to, the childclass in force).
        let mut stack: Vec<(&'t Node, usize, Arc<str>)> = Vec::new();
        let main: Arc<str> = Arc::from("main");
        let push = |stack: &mut Vec<_>, node: &'t Node, body: usize, class: &Arc<str>| {
            let start = stack.len();
            stack.extend(tree.children(node).map(|c| (c, body, class.clone())));
            stack[start..].reverse();
        };
        push(&mut stack, worldbody, 0, &main);
        while let Some((child, body, childclass)) = stack.pop() {
            match child.tag.as_str() {
                "body" => {
                    let id = self.body(child, body)?;
                    let inner: Arc<str> = match child.attribute("childclass") {
                        Some(c) if !self.classes.contains_key(c) => {
                            return Err(child.error(format!("unknown childclass `{c}`")))
                        }
                        Some(c) => Arc::from(c),
                        None => childclass,
                    };
                    push(&mut stack, child, id, &inner);
                }
                "joint" | "freejoint" => self.joint(child, body, &childclass)?,
                "site" => {
                    let r = self.resolve(child, &childclass)?;
                    let pos =
                        Vector3::from(r.vector::<3>("pos", Quantity::Length)?.unwrap_or_default());
                    let quat = self.compiler.orientation(&r)?;
                    self.names
                        .sites
                        .add(child, self.model.sites.len(), "site")?;
                    self.model.sites.push(Site {
                        name: child.attribute("name").map(str::to_string),
                        body,
                        pos,
                        quat,
                    });
                }
                "geom" => {
                    let geom = self.geom(child, body, &childclass)?;
                    self.names.geoms.add(child, 0, "geom")?;
                    self.geoms[body].push(geom);
                }
                "frame" | "replicate" | "attach" => {
                    return Err(child.error("is not supported: write its bodies out explicitly"))
                }
                // Elements that do not move frames.
                _ => {}
            }
        }
        Ok(())
    }

    /// A `<body>` under `parent` (bodies take no defaults; their `childclass` applies to what
    /// they hold): its index.
    fn body(&mut self, node: &Node, parent: usize) -> Result<usize, HandError> {
        let r = Resolved { node, class: None };
        let pos = Vector3::from(r.vector::<3>("pos", Quantity::Length)?.unwrap_or_default());
        let quat = self.compiler.orientation(&r)?;
        let id = self.model.bodies.len();
        self.names.bodies.add(node, id, "body")?;
        self.geoms.push(Vec::new());
        self.model.bodies.push(Body {
            name: node.attribute("name").map(str::to_string),
            parent: Some(parent),
            pos,
            quat,
            joints: Vec::new(),
        });
        Ok(id)
    }

    fn joint(&mut self, node: &Node, body: usize, childclass: &str) -> Result<(), HandError> {
        let r = self.resolve(node, childclass)?;
        let kind = if node.tag == "freejoint" {
            JointKind::Free
        } else {
            match r.get("type").unwrap_or("hinge") {
                "hinge" => JointKind::Hinge,
                "slide" => JointKind::Slide,
                "ball" => JointKind::Ball,
                "free" => JointKind::Free,
                other => {
                    let other: String = other.chars().take(32).collect();
                    return Err(node.error(format!("unknown joint type `{other}`")));
                }
            }
        };
        let pos = Vector3::from(r.vector::<3>("pos", Quantity::Length)?.unwrap_or_default());
        let axis = Vector3::from(
            r.vector::<3>("axis", Quantity::Factor)?
                .unwrap_or([0.0, 0.0, 1.0]),
        );
        let axis = axis
            .try_normalize(0.0)
            .ok_or_else(|| node.error("axis must not be zero"))?;
        let angular = kind == JointKind::Hinge;
        let quantity = if angular {
            Quantity::Angle
        } else {
            Quantity::Length
        };
        let convert = |x: f64| if angular { self.compiler.angle(x) } else { x };
        let reference = convert(r.vector::<1>("ref", quantity)?.map_or(0.0, |[x]| x));
        let range = match r.vector::<2>("range", quantity)? {
            Some([a, b]) => Some(
                check_range(convert(a), convert(b), quantity)
                    .map_err(|m| node.error(format!("range: {m}")))?,
            ),
            None => None,
        };
        let id = self.model.joints.len();
        self.names.joints.add(node, id, "joint")?;
        self.model.joints.push(Joint {
            name: node.attribute("name").map(str::to_string),
            kind,
            body,
            pos,
            axis,
            reference,
            range,
            qpos_address: self.model.nq,
            dof_address: self.model.nv,
        });
        self.model.nq += kind.nq();
        self.model.nv += kind.nv();
        self.model.bodies[body].joints.push(id);
        Ok(())
    }

    /// A `<mesh>` asset; unnamed ones are named by their file's stem, as MuJoCo does.
    pub(super) fn mesh_asset(&mut self, node: &'t Node) -> Result<(), HandError> {
        let r = self.resolve(node, "main")?;
        let file = r.get("file").ok_or_else(|| node.error("needs a `file`"))?;
        let name = match node.attribute("name") {
            Some(n) => n.to_string(),
            None => Path::new(file)
                .file_stem()
                .and_then(|s| s.to_str())
                .unwrap_or(file)
                .to_string(),
        };
        let scale = r
            .vector::<3>("scale", Quantity::Factor)?
            .unwrap_or([1.0; 3]);
        if scale.contains(&0.0) {
            return Err(node.error("scale must not have a zero entry"));
        }
        if let Some(first) = self.meshes.get(&name) {
            return Err(node.error(format!(
                "repeated mesh name `{name}` (the first is at {}:{}): names must be unique",
                first.node.file.display(),
                first.node.line
            )));
        }
        let file = self.compiler.meshdir.join(file);
        self.meshes.insert(
            name,
            MeshAsset {
                file,
                scale,
                node,
                loaded: None,
            },
        );
        Ok(())
    }

    /// The mesh of an asset name, loaded (and scaled; a negative scale mirrors it, and the
    /// repair turns its winding back outward) on first use.
    fn mesh(
        &mut self,
        node: &Node,
        name: &str,
    ) -> Result<Arc<crate::object::TriangleMesh>, HandError> {
        let asset = self
            .meshes
            .get_mut(name)
            .ok_or_else(|| node.error(format!("unknown mesh `{name}`")))?;
        if let Some(m) = &asset.loaded {
            return Ok(m.clone());
        }
        let loaded = crate::object::load_mesh_scaled(&asset.file, asset.scale)
            .map_err(|e| asset.node.error(e.to_string()))?;
        let mesh = Arc::new(crate::object::repair(&loaded.mesh).0);
        asset.loaded = Some(mesh.clone());
        Ok(mesh)
    }

    /// A geom: `type` (default sphere) and `size`, or `fromto` for capsules, cylinders, boxes
    /// and ellipsoids (the segment's midpoint and direction give the frame, z along it, and its
    /// half-length the z size), `pos` and orientation otherwise; `contype`/`conaffinity`
    /// (default 1) tell collision geoms from visual ones. The sizes a type uses must be
    /// positive (a plane's may be 0: infinite).
    fn geom(&mut self, node: &Node, body: usize, childclass: &str) -> Result<Geom, HandError> {
        let r = self.resolve(node, childclass)?;
        let kind = r.get("type").unwrap_or("sphere").to_string();
        let size = r.numbers("size", Quantity::Length)?.unwrap_or_default();
        let mut pos = Vector3::from(r.vector::<3>("pos", Quantity::Length)?.unwrap_or_default());
        let mut quat = self.compiler.orientation(&r)?;
        let mut half_length = None;
        if let Some(f) = r.vector::<6>("fromto", Quantity::Length)? {
            let (a, b) = (
                Vector3::new(f[0], f[1], f[2]),
                Vector3::new(f[3], f[4], f[5]),
            );
            let d = b - a;
            if d.norm() == 0.0 {
                return Err(node.error("fromto needs two different points"));
            }
            pos = (a + b) / 2.0;
            quat = z_to(&d.normalize());
            half_length = Some(d.norm() / 2.0);
        }
        // Size k, which this geom type needs positive.
        let positive = |k: usize, what: &str| {
            let x = size.get(k).copied().unwrap_or(0.0);
            check_positive(x, Quantity::Length)
                .map_err(|m| node.error(format!("a {kind} geom's size {} ({what}): {m}", k + 1)))
        };
        // MuJoCo's collision bits: integers from 0 to 2³² − 1.
        let flag = |name: &str| -> Result<u32, HandError> {
            let x = r.first(name, Quantity::Force)?.unwrap_or(1.0);
            if x < 0.0 || x.fract() != 0.0 || x > f64::from(u32::MAX) {
                return Err(node.error(format!(
                    "{name} must be a whole number of collision bits ≥ 0, got {x}"
                )));
            }
            Ok(x as u32)
        };
        let (contype, conaffinity) = (flag("contype")?, flag("conaffinity")?);
        let collision = contype != 0 || conaffinity != 0;
        let mesh_name = r.get("mesh").map(str::to_string);
        let shape = match kind.as_str() {
            "sphere" => GeomShape::Sphere {
                radius: positive(0, "radius")?,
            },
            "capsule" | "cylinder" => {
                let radius = positive(0, "radius")?;
                let half_length = match half_length {
                    Some(h) => h,
                    None => positive(1, "half-length")?,
                };
                if kind == "capsule" {
                    GeomShape::Capsule {
                        radius,
                        half_length,
                    }
                } else {
                    GeomShape::Cylinder {
                        radius,
                        half_length,
                    }
                }
            }
            "ellipsoid" => GeomShape::Ellipsoid {
                radii: Vector3::new(
                    positive(0, "x radius")?,
                    positive(1, "y radius")?,
                    positive(2, "z radius")?,
                ),
            },
            "box" => GeomShape::Box {
                half_extents: Vector3::new(
                    positive(0, "x half-size")?,
                    positive(1, "y half-size")?,
                    positive(2, "z half-size")?,
                ),
            },
            "plane" => {
                let half = [0, 1].map(|k| size.get(k).copied().unwrap_or(0.0));
                if half.iter().any(|&h| h < 0.0) {
                    return Err(node.error("a plane's sizes are half extents ≥ 0 (0: infinite)"));
                }
                GeomShape::Plane { half_extents: half }
            }
            "mesh" => {
                let name = mesh_name.ok_or_else(|| node.error("a mesh geom needs a `mesh`"))?;
                GeomShape::Mesh(self.mesh(node, &name)?)
            }
            other => {
                let other: String = other.chars().take(32).collect();
                return Err(node.error(format!("geom type `{other}` is not supported")));
            }
        };
        Ok(Geom {
            name: node.attribute("name").map(str::to_string),
            body,
            shape,
            pos,
            quat,
            collision,
            contype,
            conaffinity,
        })
    }
}
