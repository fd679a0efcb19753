//! The kinematic part of MJCF (MuJoCo's XML): `<include>`, `<compiler angle eulerseq>`,
//! `<default>` classes (nested, with `class` and `childclass`), bodies with `pos` and one of
//! `quat`, `axisangle`, `euler`, `xyaxes`, `zaxis`, joints (`hinge`, `slide`, `ball`, `free`,
//! `<freejoint>`) and sites.
//!
//! MuJoCo's conventions, followed here: angles are in degrees unless `<compiler angle="radian">`
//! (which may sit in an included file); `euler` uses `eulerseq` (default `xyz`; lowercase axes
//! rotate with the frame, uppercase are fixed); quaternions are `[w, x, y, z]` and normalised,
//! as are joint axes; a body's joints apply in document order; attributes an element does not
//! give come from its class, else from the nearest enclosing body's `childclass`, else from the
//! top-level default class. Visual and physical elements that do not move frames (geoms,
//! inertials, cameras, lights) are read past.

use super::model::{
    Actuator, ActuatorTarget, Body, FixedTendon, Geom, GeomShape, HandModel, Joint, JointKind,
    PathElement, Site, SpatialTendon,
};
use super::HandError;
use nalgebra::{Matrix3, Rotation3, Unit, UnitQuaternion, Vector3};
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// Largest accepted MJCF file.
const MAX_MJCF_BYTES: u64 = 64 * 1024 * 1024;
/// Deepest `<include>` nesting.
const MAX_INCLUDE_DEPTH: usize = 16;

/// An XML element with `<include>` expanded, remembering where it came from.
#[derive(Debug, Clone)]
struct Node {
    tag: String,
    attributes: Vec<(String, String)>,
    children: Vec<Node>,
    file: PathBuf,
    line: u32,
}

impl Node {
    fn attribute(&self, name: &str) -> Option<&str> {
        self.attributes
            .iter()
            .find(|(k, _)| k == name)
            .map(|(_, v)| v.as_str())
    }

    fn error(&self, message: impl Into<String>) -> HandError {
        HandError::Element {
            path: self.file.display().to_string(),
            line: self.line,
            element: self.tag.clone(),
            message: message.into(),
        }
    }
}

fn read_xml(path: &Path, depth: usize) -> Result<Vec<Node>, HandError> {
    let name = path.display().to_string();
    let io = |cause| HandError::Io {
        path: name.clone(),
        cause,
    };
    if std::fs::metadata(path).map_err(io)?.len() > MAX_MJCF_BYTES {
        return Err(HandError::Xml {
            path: name,
            message: format!("larger than {MAX_MJCF_BYTES} bytes"),
        });
    }
    let text = std::fs::read_to_string(path).map_err(io)?;
    let doc = roxmltree::Document::parse(&text).map_err(|e| HandError::Xml {
        path: name.clone(),
        message: e.to_string(),
    })?;
    let root = doc.root_element();
    convert(&doc, root, path, depth).map(|n| n.children)
}

fn convert(
    doc: &roxmltree::Document,
    element: roxmltree::Node,
    path: &Path,
    depth: usize,
) -> Result<Node, HandError> {
    let line = doc.text_pos_at(element.range().start).row;
    let mut node = Node {
        tag: element.tag_name().name().to_string(),
        attributes: element
            .attributes()
            .map(|a| (a.name().to_string(), a.value().to_string()))
            .collect(),
        children: Vec::new(),
        file: path.to_path_buf(),
        line,
    };
    for child in element.children().filter(|c| c.is_element()) {
        if child.tag_name().name() == "include" {
            let include = convert(doc, child, path, depth)?;
            let file = include
                .attribute("file")
                .ok_or_else(|| include.error("needs a `file` attribute"))?;
            if depth >= MAX_INCLUDE_DEPTH {
                return Err(include.error("includes nest too deeply (a cycle?)"));
            }
            let target = path.parent().unwrap_or(Path::new(".")).join(file);
            let included = read_xml(&target, depth + 1).map_err(|e| match e {
                HandError::Io { cause, .. } => {
                    include.error(format!("cannot read {}: {cause}", target.display()))
                }
                other => other,
            })?;
            node.children.extend(included);
        } else {
            node.children.push(convert(doc, child, path, depth)?);
        }
    }
    Ok(node)
}

/// Attributes by element tag, for one default class.
type ClassDefaults = HashMap<String, HashMap<String, String>>;

struct Compiler {
    degrees: bool,
    eulerseq: Vec<char>,
    /// Mesh files are relative to this folder.
    meshdir: PathBuf,
}

/// A mesh asset: its file, per-axis scale, and the mesh once loaded.
struct MeshAsset {
    file: PathBuf,
    scale: [f64; 3],
    node: Node,
    loaded: Option<Arc<crate::object::TriangleMesh>>,
}

struct Builder {
    compiler: Compiler,
    classes: HashMap<String, ClassDefaults>,
    meshes: HashMap<String, MeshAsset>,
    /// Geoms by body, flattened into the model at the end.
    geoms: Vec<Vec<Geom>>,
    model: HandModel,
}

/// Loads the kinematic tree of an MJCF file.
///
/// Errors name the file, line and element: XML syntax, missing includes, unknown classes,
/// malformed numbers, zero axes or quaternions, unsupported joint types or elements that move
/// frames (`<frame>`, `<replicate>`, `<attach>`).
pub fn load_mjcf(path: &Path) -> Result<HandModel, HandError> {
    let top = read_xml(path, 0)?;
    let model_dir = path.parent().unwrap_or(Path::new(".")).to_path_buf();
    let mut compiler = Compiler {
        degrees: true,
        eulerseq: vec!['x', 'y', 'z'],
        meshdir: model_dir.clone(),
    };
    let mut classes = HashMap::new();
    for node in &top {
        match node.tag.as_str() {
            "compiler" => {
                if let Some(a) = node.attribute("angle") {
                    compiler.degrees = match a {
                        "degree" => true,
                        "radian" => false,
                        _ => return Err(node.error("angle must be \"degree\" or \"radian\"")),
                    };
                }
                if let Some(s) = node.attribute("eulerseq") {
                    let seq: Vec<char> = s.chars().collect();
                    if seq.len() != 3 || !seq.iter().all(|c| "xyzXYZ".contains(*c)) {
                        return Err(node
                            .error("eulerseq must be three of x, y, z (lowercase: moving axes)"));
                    }
                    compiler.eulerseq = seq;
                }
                if let Some(d) = node.attribute("meshdir") {
                    compiler.meshdir = model_dir.join(d);
                }
            }
            "default" => collect_defaults(node, "main", &HashMap::new(), &mut classes)?,
            _ => {}
        }
    }
    classes.entry("main".to_string()).or_default();
    let mut builder = Builder {
        compiler,
        classes,
        meshes: HashMap::new(),
        geoms: vec![Vec::new()],
        model: HandModel::world_only(),
    };
    for node in top.iter().filter(|n| n.tag == "asset") {
        for mesh in node.children.iter().filter(|c| c.tag == "mesh") {
            builder.mesh_asset(mesh)?;
        }
    }
    for node in top.iter().filter(|n| n.tag == "worldbody") {
        builder.body_children(node, 0, "main")?;
    }
    builder.model.geoms = builder.geoms.drain(..).flatten().collect();
    for node in top.iter().filter(|n| n.tag == "tendon") {
        for t in &node.children {
            match t.tag.as_str() {
                "fixed" => builder.fixed_tendon(t)?,
                "spatial" => builder.spatial_tendon(t)?,
                _ => {}
            }
        }
    }
    for node in top.iter().filter(|n| n.tag == "actuator") {
        for a in &node.children {
            builder.actuator(a)?;
        }
    }
    for node in top.iter().filter(|n| n.tag == "contact") {
        for e in node.children.iter().filter(|c| c.tag == "exclude") {
            let body = |attr: &str| {
                let name = e
                    .attribute(attr)
                    .ok_or_else(|| e.error(format!("needs `{attr}`")))?;
                builder
                    .model
                    .body(name)
                    .ok_or_else(|| e.error(format!("{attr}: unknown body `{name}`")))
            };
            let pair = [body("body1")?, body("body2")?];
            builder.model.contact_exclusions.push(pair);
        }
    }
    for node in top.iter().filter(|n| n.tag == "custom") {
        for t in node.children.iter().filter(|c| c.tag == "text") {
            let name = t
                .attribute("name")
                .ok_or_else(|| t.error("needs a `name`"))?;
            let data = t.attribute("data").unwrap_or_default();
            if name == super::passive::INEQUALITY_NOTE {
                let declared = super::passive::parse_inequality_note(&builder.model, data)
                    .map_err(|m| t.error(format!("joint_inequalities: {m}")))?;
                builder.model.passive.inequalities.extend(declared);
            }
            builder
                .model
                .notes
                .push((name.to_string(), data.to_string()));
        }
    }
    super::finish_model(&mut builder.model, path)?;
    Ok(builder.model)
}

/// Resolves a `<default>` element (class `name`, inheriting `inherited`) and its nested
/// classes into `classes`.
fn collect_defaults(
    node: &Node,
    name: &str,
    inherited: &ClassDefaults,
    classes: &mut HashMap<String, ClassDefaults>,
) -> Result<(), HandError> {
    let mut own = inherited.clone();
    for child in node.children.iter().filter(|c| c.tag != "default") {
        let entry = own.entry(child.tag.clone()).or_default();
        for (k, v) in &child.attributes {
            entry.insert(k.clone(), v.clone());
        }
    }
    for child in node.children.iter().filter(|c| c.tag == "default") {
        let class = child
            .attribute("class")
            .ok_or_else(|| child.error("a nested default needs a `class`"))?;
        collect_defaults(child, class, &own, classes)?;
    }
    classes.insert(name.to_string(), own);
    Ok(())
}

fn numbers(node: &Node, name: &str, value: &str) -> Result<Vec<f64>, HandError> {
    value
        .split_whitespace()
        .map(|w| {
            w.parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
                .ok_or_else(|| {
                    node.error(format!("{name}=\"{value}\": `{w}` is not a finite number"))
                })
        })
        .collect()
}

/// The attributes of an element after its class defaults.
struct Resolved<'a> {
    node: &'a Node,
    defaults: Option<&'a HashMap<String, String>>,
}

impl Resolved<'_> {
    fn get(&self, name: &str) -> Option<&str> {
        self.node
            .attribute(name)
            .or_else(|| self.defaults.and_then(|d| d.get(name)).map(String::as_str))
    }

    fn vector<const N: usize>(&self, name: &str) -> Result<Option<[f64; N]>, HandError> {
        let Some(v) = self.get(name) else {
            return Ok(None);
        };
        let x = numbers(self.node, name, v)?;
        x.try_into().map(Some).map_err(|x: Vec<f64>| {
            self.node
                .error(format!("{name} needs {N} numbers, got {}", x.len()))
        })
    }
}

impl Builder {
    fn resolve<'a>(&'a self, node: &'a Node, childclass: &str) -> Result<Resolved<'a>, HandError> {
        let class = node.attribute("class").unwrap_or(childclass);
        let defaults = self
            .classes
            .get(class)
            .ok_or_else(|| node.error(format!("unknown class `{class}`")))?;
        Ok(Resolved {
            node,
            defaults: defaults.get(&node.tag),
        })
    }

    fn angle(&self, a: f64) -> f64 {
        if self.compiler.degrees {
            a.to_radians()
        } else {
            a
        }
    }

    /// The orientation an element gives by `quat`, `axisangle`, `euler`, `xyaxes` or `zaxis`.
    fn orientation(&self, r: &Resolved) -> Result<UnitQuaternion<f64>, HandError> {
        let node = r.node;
        if let Some([w, x, y, z]) = r.vector::<4>("quat")? {
            let q = nalgebra::Quaternion::new(w, x, y, z);
            if q.norm() == 0.0 {
                return Err(node.error("quat must not be zero"));
            }
            return Ok(UnitQuaternion::from_quaternion(q));
        }
        if let Some([x, y, z, a]) = r.vector::<4>("axisangle")? {
            let axis = Unit::try_new(Vector3::new(x, y, z), 0.0)
                .ok_or_else(|| node.error("axisangle needs a non-zero axis"))?;
            return Ok(UnitQuaternion::from_axis_angle(&axis, self.angle(a)));
        }
        if let Some(e) = r.vector::<3>("euler")? {
            let mut q = UnitQuaternion::identity();
            for (c, a) in self.compiler.eulerseq.iter().zip(e) {
                let axis = match c.to_ascii_lowercase() {
                    'x' => Vector3::x_axis(),
                    'y' => Vector3::y_axis(),
                    _ => Vector3::z_axis(),
                };
                let rot = UnitQuaternion::from_axis_angle(&axis, self.angle(a));
                q = if c.is_ascii_lowercase() {
                    q * rot
                } else {
                    rot * q
                };
            }
            return Ok(q);
        }
        if let Some(v) = r.vector::<6>("xyaxes")? {
            let x = Vector3::new(v[0], v[1], v[2]);
            let y = Vector3::new(v[3], v[4], v[5]);
            let x = x
                .try_normalize(0.0)
                .ok_or_else(|| node.error("xyaxes needs a non-zero x axis"))?;
            let y = (y - x * x.dot(&y))
                .try_normalize(1e-12)
                .ok_or_else(|| node.error("xyaxes needs a y axis not parallel to x"))?;
            let m = Matrix3::from_columns(&[x, y, x.cross(&y)]);
            return Ok(UnitQuaternion::from_rotation_matrix(
                &Rotation3::from_matrix_unchecked(m),
            ));
        }
        if let Some(v) = r.vector::<3>("zaxis")? {
            let z = Vector3::from(v)
                .try_normalize(0.0)
                .ok_or_else(|| node.error("zaxis must not be zero"))?;
            return Ok(
                UnitQuaternion::rotation_between(&Vector3::z(), &z).unwrap_or_else(|| {
                    UnitQuaternion::from_axis_angle(&Vector3::x_axis(), std::f64::consts::PI)
                }),
            );
        }
        Ok(UnitQuaternion::identity())
    }

    fn body_children(
        &mut self,
        node: &Node,
        body: usize,
        childclass: &str,
    ) -> Result<(), HandError> {
        for child in &node.children {
            match child.tag.as_str() {
                "body" => {
                    // Bodies take no defaults; their `childclass` applies to what they hold.
                    let r = Resolved {
                        node: child,
                        defaults: None,
                    };
                    let pos = Vector3::from(r.vector::<3>("pos")?.unwrap_or([0.0; 3]));
                    let quat = self.orientation(&r)?;
                    let id = self.model.bodies.len();
                    self.geoms.push(Vec::new());
                    self.model.bodies.push(Body {
                        name: child.attribute("name").map(str::to_string),
                        parent: Some(body),
                        pos,
                        quat,
                        joints: Vec::new(),
                    });
                    let inner = child
                        .attribute("childclass")
                        .unwrap_or(childclass)
                        .to_string();
                    if !self.classes.contains_key(&inner) {
                        return Err(child.error(format!("unknown childclass `{inner}`")));
                    }
                    self.body_children(child, id, &inner)?;
                }
                "joint" | "freejoint" => self.joint(child, body, childclass)?,
                "site" => {
                    let r = self.resolve(child, childclass)?;
                    let pos = Vector3::from(r.vector::<3>("pos")?.unwrap_or([0.0; 3]));
                    let quat = self.orientation(&r)?;
                    self.model.sites.push(Site {
                        name: child.attribute("name").map(str::to_string),
                        body,
                        pos,
                        quat,
                    });
                }
                "geom" => {
                    let geom = self.geom(child, body, childclass)?;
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

    /// A `<mesh>` asset; unnamed ones are named by their file's stem, as MuJoCo does.
    fn mesh_asset(&mut self, node: &Node) -> Result<(), HandError> {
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
        let scale = r.vector::<3>("scale")?.unwrap_or([1.0; 3]);
        if scale.contains(&0.0) {
            return Err(node.error("scale must not have a zero entry"));
        }
        let file = self.compiler.meshdir.join(file);
        self.meshes.insert(
            name,
            MeshAsset {
                file,
                scale,
                node: node.clone(),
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
        let loaded = crate::object::load_mesh(&asset.file, 1.0)
            .map_err(|e| asset.node.error(e.to_string()))?;
        let mut mesh = loaded.mesh;
        for v in &mut mesh.vertices {
            for k in 0..3 {
                v[k] *= asset.scale[k];
            }
        }
        let mesh = Arc::new(crate::object::repair(&mesh).0);
        asset.loaded = Some(mesh.clone());
        Ok(mesh)
    }

    /// A geom: `type` (default sphere) and `size`, or `fromto` for capsules, cylinders, boxes
    /// and ellipsoids (the segment's midpoint and direction give the frame, z along it, and its
    /// half-length the z size), `pos` and orientation otherwise; `contype`/`conaffinity`
    /// (default 1) tell collision geoms from visual ones.
    fn geom(&mut self, node: &Node, body: usize, childclass: &str) -> Result<Geom, HandError> {
        let r = self.resolve(node, childclass)?;
        let kind = r.get("type").unwrap_or("sphere").to_string();
        let size = match r.get("size") {
            Some(v) => numbers(node, "size", v)?,
            None => Vec::new(),
        };
        let size_at = |k: usize| size.get(k).copied().unwrap_or(0.0);
        let mut pos = Vector3::from(r.vector::<3>("pos")?.unwrap_or([0.0; 3]));
        let mut quat = self.orientation(&r)?;
        let mut half_length = size_at(1);
        if let Some(f) = r.vector::<6>("fromto")? {
            let (a, b) = (
                Vector3::new(f[0], f[1], f[2]),
                Vector3::new(f[3], f[4], f[5]),
            );
            let d = b - a;
            if d.norm() == 0.0 {
                return Err(node.error("fromto needs two different points"));
            }
            pos = (a + b) / 2.0;
            quat = UnitQuaternion::rotation_between(&Vector3::z(), &d).unwrap_or_else(|| {
                UnitQuaternion::from_axis_angle(&Vector3::x_axis(), std::f64::consts::PI)
            });
            half_length = d.norm() / 2.0;
        }
        let flag = |name: &str| -> Result<f64, HandError> {
            Ok(match r.get(name) {
                Some(v) => numbers(node, name, v)?.first().copied().unwrap_or(1.0),
                None => 1.0,
            })
        };
        let (contype, conaffinity) = (flag("contype")? as u32, flag("conaffinity")? as u32);
        let collision = contype != 0 || conaffinity != 0;
        let mesh_name = r.get("mesh").map(str::to_string);
        let shape = match kind.as_str() {
            "sphere" => GeomShape::Sphere { radius: size_at(0) },
            "capsule" => GeomShape::Capsule {
                radius: size_at(0),
                half_length,
            },
            "cylinder" => GeomShape::Cylinder {
                radius: size_at(0),
                half_length,
            },
            "ellipsoid" => GeomShape::Ellipsoid {
                radii: Vector3::new(size_at(0), size_at(1), size_at(2)),
            },
            "box" => GeomShape::Box {
                half_extents: Vector3::new(size_at(0), size_at(1), size_at(2)),
            },
            "plane" => GeomShape::Plane {
                half_extents: [size_at(0), size_at(1)],
            },
            "mesh" => {
                let name = mesh_name.ok_or_else(|| node.error("a mesh geom needs a `mesh`"))?;
                GeomShape::Mesh(self.mesh(node, &name)?)
            }
            other => return Err(node.error(format!("geom type `{other}` is not supported"))),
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

    fn fixed_tendon(&mut self, node: &Node) -> Result<(), HandError> {
        let mut coefficients = Vec::new();
        for c in node.children.iter().filter(|c| c.tag == "joint") {
            let name = c
                .attribute("joint")
                .ok_or_else(|| c.error("needs a `joint`"))?;
            let j = self
                .model
                .joint(name)
                .ok_or_else(|| c.error(format!("unknown joint `{name}`")))?;
            let coef = match c.attribute("coef") {
                Some(v) => numbers(c, "coef", v)?
                    .first()
                    .copied()
                    .ok_or_else(|| c.error("coef needs a number"))?,
                None => 1.0,
            };
            coefficients.push((j, coef));
        }
        self.model.tendons.push(FixedTendon {
            name: node.attribute("name").map(str::to_string),
            coefficients,
        });
        Ok(())
    }

    /// A `<spatial>` tendon: `<site>`, `<geom geom sidesite>` (a sphere or cylinder between two
    /// sites) and `<pulley divisor>` elements, starting and ending with a site, as MuJoCo
    /// requires.
    fn spatial_tendon(&mut self, node: &Node) -> Result<(), HandError> {
        let site = |c: &Node, name: &str| {
            self.model
                .sites
                .iter()
                .position(|s| s.name.as_deref() == Some(name))
                .ok_or_else(|| c.error(format!("unknown site `{name}`")))
        };
        let mut path = Vec::new();
        for c in &node.children {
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
                    let geom = self
                        .model
                        .geoms
                        .iter()
                        .position(|g| g.name.as_deref() == Some(name))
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
                    let divisor = match c.attribute("divisor") {
                        Some(v) => numbers(c, "divisor", v)?.first().copied().unwrap_or(0.0),
                        None => 0.0,
                    };
                    if divisor <= 0.0 {
                        return Err(c.error("needs a positive `divisor`"));
                    }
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
        self.model.spatial_tendons.push(SpatialTendon {
            name: node.attribute("name").map(str::to_string),
            path,
        });
        Ok(())
    }

    /// An actuator element (`motor`, `position`, `velocity`, `general`, `muscle`, ...) on a
    /// joint or tendon, with its class defaults; the force range counts when `forcelimited` is
    /// true or, by MuJoCo's `autolimits`, when a `forcerange` is given and `forcelimited` is not
    /// false.
    fn actuator(&mut self, node: &Node) -> Result<(), HandError> {
        let r = self.resolve(node, "main")?;
        let target = match (r.get("joint"), r.get("tendon")) {
            (Some(j), None) => ActuatorTarget::Joint(
                self.model
                    .joint(j)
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
                let named = |n: &Option<String>| n.as_deref() == Some(t);
                if let Some(i) = self.model.tendons.iter().position(|x| named(&x.name)) {
                    ActuatorTarget::FixedTendon(i)
                } else if let Some(i) = self
                    .model
                    .spatial_tendons
                    .iter()
                    .position(|x| named(&x.name))
                {
                    ActuatorTarget::SpatialTendon(i)
                } else {
                    return Err(node.error(format!("unknown tendon `{t}`")));
                }
            }
            _ => return Err(node.error(
                "needs exactly one of `joint` or `tendon` (other transmissions are not supported)",
            )),
        };
        let gear = match r.get("gear") {
            Some(v) => numbers(node, "gear", v)?.first().copied().unwrap_or(1.0),
            None => 1.0,
        };
        let range = r.vector::<2>("forcerange")?;
        let limited = match r.get("forcelimited") {
            Some("true") => true,
            Some("false") => false,
            _ => range.is_some(),
        };
        let muscle_force = match (node.tag.as_str(), r.get("force")) {
            ("muscle", Some(v)) => numbers(node, "force", v)?
                .first()
                .copied()
                .filter(|f| *f > 0.0),
            _ => None,
        };
        self.model.actuators.push(Actuator {
            name: node.attribute("name").map(str::to_string),
            target,
            gear,
            force_range: if limited { range } else { None },
            muscle_force,
        });
        Ok(())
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
                other => return Err(node.error(format!("unknown joint type `{other}`"))),
            }
        };
        let pos = Vector3::from(r.vector::<3>("pos")?.unwrap_or([0.0; 3]));
        let axis = Vector3::from(r.vector::<3>("axis")?.unwrap_or([0.0, 0.0, 1.0]));
        let axis = axis
            .try_normalize(0.0)
            .ok_or_else(|| node.error("axis must not be zero"))?;
        let angular = kind == JointKind::Hinge;
        let convert = |x: f64| if angular { self.angle(x) } else { x };
        let reference = convert(r.vector::<1>("ref")?.map_or(0.0, |[x]| x));
        let range = r
            .vector::<2>("range")?
            .map(|[a, b]| [convert(a), convert(b)]);
        let id = self.model.joints.len();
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
}
