//! The kinematic part of MJCF (MuJoCo's XML): `<include>`, `<compiler angle eulerseq>`,
//! `<default>` classes (nested, with `class` and `childclass`), bodies with `pos` and one of
//! `quat`, `axisangle`, `euler`, `xyaxes`, `zaxis`, joints (`hinge`, `slide`, `ball`, `free`,
//! `<freejoint>`), sites, geoms, tendons and actuators.
//!
//! MuJoCo's conventions, followed here: angles are in degrees unless `<compiler angle="radian">`
//! (which may sit in an included file); `euler` uses `eulerseq` (default `xyz`; lowercase axes
//! rotate with the frame, uppercase are fixed); quaternions are `[w, x, y, z]` and normalised,
//! as are joint axes; a body's joints apply in document order; attributes an element does not
//! give come from its class, else from the nearest enclosing body's `childclass`, else from the
//! top-level default class. Visual and physical elements that do not move frames (inertials,
//! cameras, lights) are read past.
//!
//! As MuJoCo's compiler does, the loader refuses what it cannot give a meaning: repeated names,
//! repeated default classes, two orientations on one element, a joint range or force range
//! whose lower end exceeds its upper end, a geom size that is not positive, a number that is not
//! finite or is beyond [`crate::numbers`]' bounds, and a model without bodies. The format is
//! told by the root element, as MuJoCo does (see [`super::load_hand`]). Before anything is
//! read, the whole expanded tree is checked against MuJoCo's schema ([`schema`]): an element
//! or attribute MuJoCo does not know is a warning naming it (MuJoCo refuses it; newer MuJoCo
//! versions know more), while the ones it knows but this loader does not use (`<visual>`,
//! `<option>`, `<sensor>`, `<keyframe>`, ...) are accepted and read past.

mod actuators;
mod attributes;
mod bodies;
mod defaults;
mod frames;
mod names;
mod schema;
mod tendons;

use super::model::{Geom, HandModel};
use super::xml::{self, Node, Tree};
use super::HandError;
use attributes::Resolved;
use defaults::Classes;
use names::Names;
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// The `<compiler>` settings that matter here.
pub struct Compiler {
    degrees: bool,
    eulerseq: Vec<char>,
    /// Mesh files are relative to this folder.
    meshdir: PathBuf,
}

/// A mesh asset: its file, per-axis scale, its element, and the mesh once loaded.
struct MeshAsset<'t> {
    file: PathBuf,
    scale: [f64; 3],
    node: &'t Node,
    loaded: Option<Arc<crate::object::TriangleMesh>>,
}

/// The names of each kind of element.
#[derive(Default)]
struct ElementNames {
    bodies: Names,
    joints: Names,
    sites: Names,
    geoms: Names,
    tendons: Names,
    spatial_tendons: Names,
    actuators: Names,
}

struct Builder<'t> {
    tree: &'t Tree,
    compiler: Compiler,
    classes: Classes,
    meshes: HashMap<String, MeshAsset<'t>>,
    /// Geoms by body, flattened into the model at the end.
    geoms: Vec<Vec<Geom>>,
    names: ElementNames,
    model: HandModel,
}

/// Reads an MJCF file's text (`path` names it and locates its includes and meshes).
///
/// Errors name the file, line and element: XML syntax, missing includes, elements MuJoCo's
/// schema allows once repeated (attributes and elements it does not have are warnings, see
/// [`schema`]), unknown classes,
/// malformed or out-of-bound numbers, zero axes or quaternions, inverted ranges, sizes that
/// are not positive, repeated names, unsupported joint types or elements that move frames
/// (`<frame>`, `<replicate>`, `<attach>`), a model larger than the limits of [`super::xml`].
pub(super) fn from_text(path: &Path, text: &str) -> Result<HandModel, HandError> {
    let tree = xml::expand(path, text)?;
    let unknown = schema::check(&tree)?;
    let mut model = build(path, &tree)?;
    model.warnings.splice(0..0, unknown);
    Ok(model)
}

fn build(path: &Path, tree: &Tree) -> Result<HandModel, HandError> {
    let top: Vec<&Node> = tree.children(tree.root()).collect();
    let model_dir = path.parent().unwrap_or(Path::new(".")).to_path_buf();
    let mut compiler = Compiler {
        degrees: true,
        eulerseq: vec!['x', 'y', 'z'],
        meshdir: model_dir.clone(),
    };
    for node in top.iter().filter(|n| n.tag == "compiler") {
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
                return Err(
                    node.error("eulerseq must be three of x, y, z (lowercase: moving axes)")
                );
            }
            compiler.eulerseq = seq;
        }
        if let Some(d) = node.attribute("meshdir") {
            compiler.meshdir = model_dir.join(d);
        }
    }
    let asset_dirs = top
        .iter()
        .filter(|n| n.tag == "compiler")
        .flat_map(|n| {
            ["assetdir", "meshdir", "texturedir"]
                .into_iter()
                .filter_map(|a| Some((a.to_string(), model_dir.join(n.attribute(a)?))))
        })
        .collect();
    let mut builder = Builder {
        tree,
        compiler,
        classes: defaults::collect(tree, &top)?,
        meshes: HashMap::new(),
        geoms: vec![Vec::new()],
        names: ElementNames::default(),
        model: HandModel {
            asset_dirs,
            ..HandModel::world_only()
        },
    };
    for node in top.iter().filter(|n| n.tag == "asset") {
        for mesh in tree.children(node).filter(|c| c.tag == "mesh") {
            builder.mesh_asset(mesh)?;
        }
    }
    for node in top.iter().filter(|n| n.tag == "worldbody") {
        builder.bodies(node)?;
    }
    if builder.model.bodies.len() == 1 {
        return Err(tree.root().error(
            "the model has no bodies: a hand is bodies in <worldbody> (is this the file that includes them?)",
        ));
    }
    builder.model.geoms = builder.geoms.drain(..).flatten().collect();
    let geom_index: HashMap<String, usize> = builder
        .model
        .geoms
        .iter()
        .enumerate()
        .filter_map(|(i, g)| Some((g.name.clone()?, i)))
        .collect();
    for node in top.iter().filter(|n| n.tag == "tendon") {
        for t in tree.children(node) {
            match t.tag.as_str() {
                "fixed" => builder.fixed_tendon(t)?,
                "spatial" => builder.spatial_tendon(t, &geom_index)?,
                _ => {}
            }
        }
    }
    for node in top.iter().filter(|n| n.tag == "actuator") {
        for a in tree.children(node) {
            builder.actuator(a)?;
        }
    }
    builder.contact_exclusions(&top)?;
    builder.notes(&top)?;
    let mut model = builder.model;
    super::finish_model(&mut model, path)?;
    Ok(model)
}

impl<'t> Builder<'t> {
    /// An element's attributes with its class (its own `class`, else `childclass`).
    fn resolve<'a>(&'a self, node: &'a Node, childclass: &str) -> Result<Resolved<'a>, HandError> {
        let class = node.attribute("class").unwrap_or(childclass);
        let class = self
            .classes
            .get(class)
            .ok_or_else(|| node.error(format!("unknown class `{class}`")))?;
        Ok(Resolved {
            node,
            class: Some(class),
        })
    }

    /// `<custom><text name data>` notes, and the joint inequalities one of them may declare.
    fn notes(&mut self, top: &[&Node]) -> Result<(), HandError> {
        for node in top.iter().filter(|n| n.tag == "custom") {
            for t in self.tree.children(node).filter(|c| c.tag == "text") {
                let name = t
                    .attribute("name")
                    .ok_or_else(|| t.error("needs a `name`"))?;
                let data = t.attribute("data").unwrap_or_default();
                if name == super::passive::INEQUALITY_NOTE {
                    let declared = super::passive::parse_inequality_note(&self.model, data)
                        .map_err(|m| t.error(format!("joint_inequalities: {m}")))?;
                    self.model.passive.inequalities.extend(declared);
                }
                self.model.notes.push((name.to_string(), data.to_string()));
            }
        }
        Ok(())
    }

    /// `<contact><exclude body1 body2>`: body pairs whose geoms never collide.
    fn contact_exclusions(&mut self, top: &[&Node]) -> Result<(), HandError> {
        for node in top.iter().filter(|n| n.tag == "contact") {
            for e in self.tree.children(node).filter(|c| c.tag == "exclude") {
                let body = |attr: &str| {
                    let name = e
                        .attribute(attr)
                        .ok_or_else(|| e.error(format!("needs `{attr}`")))?;
                    self.names
                        .bodies
                        .get(name)
                        .ok_or_else(|| e.error(format!("{attr}: unknown body `{name}`")))
                };
                let pair = [body("body1")?, body("body2")?];
                self.model.contact_exclusions.push(pair);
            }
        }
        Ok(())
    }
}
