//! A posed grasp as one binary glTF 2.0 file (`.glb`), written with the `gltf` crate's JSON
//! types and GLB container.
//!
//! The file holds one scene whose nodes are, in order: the object, each hand collision geom
//! ([`PosedGrasp::parts`]), then one small sphere per contact. Each part is a mesh in its own
//! frame (positions as 32-bit floats, triangles as 32-bit indices, no normals: viewers shade
//! the facets flat) under a node that carries its scene pose (translation, rotation), so
//! the file's frame is the grasp's scene frame, in metres; glTF's `+y` is up, as in the
//! bundled objects. Three materials colour the object, the hand and the contacts.

use super::grasp_view::{CONTACT_COLOUR, HAND_COLOUR, OBJECT_COLOUR};
use super::picture::Colour;
use super::posed::{PartKind, PosedGrasp};
use crate::object::{Collider, TriangleMesh};
use gltf::json;
use json::validation::{Checked::Valid, USize64};
use nalgebra::Isometry3;
use std::borrow::Cow;
use std::collections::BTreeMap;

/// The contact spheres' radius, as a fraction of the object's bounding-box diagonal.
pub const CONTACT_SPHERE: f64 = 0.015;

/// Why a grasp cannot be written as glTF.
#[derive(Debug, thiserror::Error)]
pub enum GltfError {
    /// The binary data does not fit the 4 GiB a GLB file can hold.
    #[error("the scene's geometry takes {0} bytes, more than a binary glTF file can hold (4 GiB)")]
    TooLarge(usize),
    /// The glTF library refused the document.
    #[error("cannot encode the glTF file: {0}")]
    Encode(String),
}

/// The buffer being filled and the document that describes it.
struct Builder {
    root: json::Root,
    bin: Vec<u8>,
    buffer: json::Index<json::Buffer>,
}

impl Builder {
    /// A buffer view of `bytes` appended to the buffer (4-byte aligned).
    fn view(
        &mut self,
        bytes: &[u8],
        target: json::buffer::Target,
    ) -> json::Index<json::buffer::View> {
        let offset = self.bin.len();
        self.bin.extend_from_slice(bytes);
        while self.bin.len() % 4 != 0 {
            self.bin.push(0);
        }
        self.root.push(json::buffer::View {
            buffer: self.buffer,
            byte_length: USize64::from(bytes.len()),
            byte_offset: Some(USize64::from(offset)),
            byte_stride: None,
            extensions: None,
            extras: Default::default(),
            name: None,
            target: Some(Valid(target)),
        })
    }

    /// An accessor of `count` elements of `type_` over a whole view.
    fn accessor(
        &mut self,
        view: json::Index<json::buffer::View>,
        count: usize,
        component: json::accessor::ComponentType,
        type_: json::accessor::Type,
        bounds: Option<([f32; 3], [f32; 3])>,
    ) -> json::Index<json::Accessor> {
        self.root.push(json::Accessor {
            buffer_view: Some(view),
            byte_offset: Some(USize64(0)),
            count: USize64::from(count),
            component_type: Valid(json::accessor::GenericComponentType(component)),
            extensions: None,
            extras: Default::default(),
            type_: Valid(type_),
            min: bounds.map(|(lo, _)| json::Value::from(lo.to_vec())),
            max: bounds.map(|(_, hi)| json::Value::from(hi.to_vec())),
            name: None,
            normalized: false,
            sparse: None,
        })
    }

    /// A mesh of one triangle list.
    fn mesh(
        &mut self,
        name: &str,
        mesh: &TriangleMesh,
        material: json::Index<json::Material>,
    ) -> json::Index<json::Mesh> {
        let positions: Vec<f32> = mesh
            .vertices
            .iter()
            .flat_map(|p| [p.x as f32, p.y as f32, p.z as f32])
            .collect();
        let (mut lo, mut hi) = ([f32::INFINITY; 3], [f32::NEG_INFINITY; 3]);
        for p in positions.chunks(3) {
            for k in 0..3 {
                lo[k] = lo[k].min(p[k]);
                hi[k] = hi[k].max(p[k]);
            }
        }
        let indices: Vec<u32> = mesh.triangles.iter().flatten().copied().collect();
        let bytes: Vec<u8> = positions.iter().flat_map(|x| x.to_le_bytes()).collect();
        let view = self.view(&bytes, json::buffer::Target::ArrayBuffer);
        let position = self.accessor(
            view,
            mesh.vertices.len(),
            json::accessor::ComponentType::F32,
            json::accessor::Type::Vec3,
            Some((lo, hi)),
        );
        let bytes: Vec<u8> = indices.iter().flat_map(|i| i.to_le_bytes()).collect();
        let view = self.view(&bytes, json::buffer::Target::ElementArrayBuffer);
        let index = self.accessor(
            view,
            indices.len(),
            json::accessor::ComponentType::U32,
            json::accessor::Type::Scalar,
            None,
        );
        self.root.push(json::Mesh {
            extensions: None,
            extras: Default::default(),
            name: Some(name.to_string()),
            primitives: vec![json::mesh::Primitive {
                attributes: BTreeMap::from([(Valid(json::mesh::Semantic::Positions), position)]),
                extensions: None,
                extras: Default::default(),
                indices: Some(index),
                material: Some(material),
                mode: Valid(json::mesh::Mode::Triangles),
                targets: None,
            }],
            weights: None,
        })
    }

    /// A material of a colour, matte, double-sided if `double_sided`.
    fn material(
        &mut self,
        name: &str,
        colour: Colour,
        double_sided: bool,
    ) -> json::Index<json::Material> {
        let [r, g, b] = colour.0.map(|c| srgb_to_linear(f32::from(c) / 255.0));
        self.root.push(json::Material {
            name: Some(name.to_string()),
            double_sided,
            pbr_metallic_roughness: json::material::PbrMetallicRoughness {
                base_color_factor: json::material::PbrBaseColorFactor([r, g, b, 1.0]),
                metallic_factor: json::material::StrengthFactor(0.0),
                roughness_factor: json::material::StrengthFactor(0.8),
                ..Default::default()
            },
            ..Default::default()
        })
    }

    /// A node of a mesh at a pose.
    fn node(
        &mut self,
        name: &str,
        mesh: json::Index<json::Mesh>,
        pose: &Isometry3<f64>,
    ) -> json::Index<json::Node> {
        let t = pose.translation.vector;
        let q = pose.rotation.coords; // x, y, z, w: glTF's order
        self.root.push(json::Node {
            mesh: Some(mesh),
            name: Some(name.to_string()),
            translation: Some([t.x as f32, t.y as f32, t.z as f32]),
            rotation: Some(json::scene::UnitQuaternion([
                q.x as f32, q.y as f32, q.z as f32, q.w as f32,
            ])),
            ..Default::default()
        })
    }
}

/// glTF's base colours are linear: the sRGB transfer function undone.
fn srgb_to_linear(c: f32) -> f32 {
    if c <= 0.04045 {
        c / 12.92
    } else {
        ((c + 0.055) / 1.055).powf(2.4)
    }
}

/// The binary glTF file of `grasp` (see the module's documentation). Contact forces are not
/// written.
pub fn glb_bytes(grasp: &PosedGrasp) -> Result<Vec<u8>, GltfError> {
    let mut root = json::Root {
        asset: json::Asset {
            generator: Some(format!("tendongrasp {}", env!("CARGO_PKG_VERSION"))),
            ..Default::default()
        },
        ..Default::default()
    };
    let buffer = root.push(json::Buffer {
        byte_length: USize64(0),
        extensions: None,
        extras: Default::default(),
        name: None,
        uri: None,
    });
    let mut b = Builder {
        root,
        bin: Vec::new(),
        buffer,
    };
    let object = b.material("object", OBJECT_COLOUR, !grasp.object().closed);
    let hand = b.material("hand", HAND_COLOUR, false);
    let contact = b.material("contact", CONTACT_COLOUR, false);
    let mut nodes = Vec::new();
    for part in &grasp.parts {
        let material = match part.kind {
            PartKind::Object => object,
            PartKind::Hand => hand,
        };
        let mesh = b.mesh(&part.name, &part.mesh, material);
        nodes.push(b.node(&part.name, mesh, &part.pose));
    }
    let sphere = Collider::Sphere {
        radius: CONTACT_SPHERE * grasp.object_size(),
    }
    .surface()
    .filter(|_| !grasp.contacts.is_empty());
    if let Some(sphere) = sphere {
        let mesh = b.mesh("contact", &sphere, contact);
        for (k, c) in grasp.contacts.iter().enumerate() {
            let pose = Isometry3::translation(c.point.x, c.point.y, c.point.z);
            nodes.push(b.node(&format!("contact {k} ({})", c.name), mesh, &pose));
        }
    }
    let scene = b.root.push(json::Scene {
        extensions: None,
        extras: Default::default(),
        name: Some("grasp".into()),
        nodes,
    });
    b.root.scene = Some(scene);
    let Builder { mut root, bin, .. } = b;
    root.buffers[0].byte_length = USize64::from(bin.len());
    let json = json::serialize::to_vec(&root).map_err(|e| GltfError::Encode(e.to_string()))?;
    let length = 12 + 8 + json.len().next_multiple_of(4) + 8 + bin.len();
    let length = u32::try_from(length).map_err(|_| GltfError::TooLarge(length))?;
    gltf::binary::Glb {
        header: gltf::binary::Header {
            magic: *b"glTF",
            version: 2,
            length,
        },
        json: Cow::Owned(json),
        bin: Some(Cow::Owned(bin)),
    }
    .to_vec()
    .map_err(|e| GltfError::Encode(e.to_string()))
}
