//! Pictures and glTF files of posed grasps: deterministic, the object's silhouette where its
//! projection says, depth shading, the glTF read back by the `gltf` crate's reader, and the
//! command line's errors.

mod common;

use common::{scratch_folder, tendongrasp, write_file};
use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion, Vector3};
use std::path::{Path, PathBuf};
use std::sync::Arc;
use tendongrasp::grasp::{detect_contacts, GraspFile, Scene, World, DEFAULT_CONTACT_TOLERANCE};
use tendongrasp::hand::HandModel;
use tendongrasp::object::{Collider, TriangleMesh};
use tendongrasp::report::{
    draw_view, glb_bytes, rasterise, Colour, PartKind, Picture, PosedGrasp, Rect, View,
};

const PINCH: &str = "grasps/shadow_pinch_bottle.json";

/// The boxes `[lo, hi]` as one mesh (12 triangles each; the world repairs the winding).
fn boxes(boxes: &[([f64; 3], [f64; 3])]) -> TriangleMesh {
    let mut mesh = TriangleMesh {
        vertices: Vec::new(),
        triangles: Vec::new(),
    };
    for (lo, hi) in boxes {
        let base = mesh.vertices.len() as u32;
        for k in 0..8 {
            let pick = |axis: usize| {
                if k >> axis & 1 == 1 {
                    hi[axis]
                } else {
                    lo[axis]
                }
            };
            mesh.vertices.push(Point3::new(pick(0), pick(1), pick(2)));
        }
        // Corner k has bit 0 for x, 1 for y, 2 for z; each face as two triangles.
        for [a, b, c, d] in [
            [0, 2, 3, 1],
            [4, 5, 7, 6],
            [0, 1, 5, 4],
            [2, 6, 7, 3],
            [0, 4, 6, 2],
            [1, 3, 7, 5],
        ] {
            mesh.triangles.push([base + a, base + b, base + c]);
            mesh.triangles.push([base + a, base + c, base + d]);
        }
    }
    mesh
}

/// A scene of only an object (a hand with no geoms), its frame turned by `pose`.
fn object_scene(mesh: &TriangleMesh, pose: Isometry3<f64>) -> Scene {
    let world = World::new(
        HandModel::world_only(),
        PathBuf::from("none.xml"),
        mesh,
        PathBuf::from("boxes.obj"),
        1.0,
        pose,
    )
    .expect("a valid world");
    Scene::new(Arc::new(world))
}

fn viewport() -> Rect {
    Rect {
        x: 0.0,
        y: 0.0,
        width: 400.0,
        height: 300.0,
    }
}

#[test]
fn the_silhouette_covers_the_projected_box_and_nothing_else() {
    let (lo, hi) = ([0.01, 0.02, -0.03], [0.09, 0.08, 0.01]);
    // The object's frame turned and moved in the scene: the front view follows its frame.
    let pose = Isometry3::from_parts(
        Translation3::new(0.3, -0.2, 0.1),
        UnitQuaternion::from_axis_angle(&Vector3::y_axis(), 0.7),
    );
    let scene = object_scene(&boxes(&[(lo, hi)]), pose);
    let grasp = PosedGrasp::new(&scene, &[]);
    let mut picture = Picture::new(400, 300, Colour::WHITE);
    let camera = draw_view(&mut picture, &grasp, View::Front, viewport(), false);
    let image = rasterise(&picture);
    let (mut min, mut max) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for k in 0..8 {
        let corner = Point3::new(
            if k & 1 == 1 { hi[0] } else { lo[0] },
            if k & 2 == 2 { hi[1] } else { lo[1] },
            if k & 4 == 4 { hi[2] } else { lo[2] },
        );
        let [x, y, _] = camera.project(&(pose * corner));
        min = [min[0].min(x), min[1].min(y)];
        max = [max[0].max(x), max[1].max(y)];
    }
    // Fitted to the viewport with its margin: the box's height fills 300 − 2 · 12 pixels.
    assert!(((max[1] - min[1]) - 276.0).abs() < 1e-6, "{min:?} {max:?}");
    let (mut inside, mut outside) = (0, 0);
    for y in 0..300 {
        for x in 0..400 {
            let (cx, cy) = (x as f64 + 0.5, y as f64 + 0.5);
            let within = |grow: f64| {
                cx >= min[0] - grow
                    && cx <= max[0] + grow
                    && cy >= min[1] - grow
                    && cy <= max[1] + grow
            };
            let colour = image.at(x, y);
            if within(-1.0) {
                assert_ne!(
                    colour,
                    Colour::WHITE,
                    "a hole in the silhouette at ({x}, {y})"
                );
                inside += 1;
            } else if !within(1.0) {
                assert_eq!(
                    colour,
                    Colour::WHITE,
                    "paint outside the silhouette at ({x}, {y})"
                );
                outside += 1;
            }
        }
    }
    assert!(inside > 20_000 && outside > 10_000, "{inside} {outside}");
}

#[test]
fn farther_surfaces_fade_towards_the_background() {
    // Two boxes side by side, the right one 5 cm farther back: their front faces face the
    // viewer alike, so only depth makes them differ.
    let mesh = boxes(&[
        ([0.0, 0.0, 0.0], [0.04, 0.04, 0.04]),
        ([0.06, 0.0, -0.09], [0.10, 0.04, -0.05]),
    ]);
    let scene = object_scene(&mesh, Isometry3::identity());
    let mut picture = Picture::new(400, 300, Colour::WHITE);
    let camera = draw_view(
        &mut picture,
        &PosedGrasp::new(&scene, &[]),
        View::Front,
        viewport(),
        false,
    );
    let image = rasterise(&picture);
    let pixel = |p: Point3<f64>| {
        let [x, y, _] = camera.project(&p);
        image.at(x as u32, y as u32)
    };
    let near = pixel(Point3::new(0.02, 0.02, 0.04));
    let far = pixel(Point3::new(0.08, 0.02, -0.05));
    assert_ne!(near, Colour::WHITE);
    for k in 0..3 {
        assert!(far.0[k] > near.0[k], "near {near:?}, far {far:?}");
    }
}

#[test]
fn the_gltf_file_reads_back_with_its_nodes_triangles_and_poses() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(PINCH);
    let file = GraspFile::read(&path).unwrap();
    let scene = Scene::load(&path, &file, None, None).unwrap();
    let contacts = detect_contacts(&scene, DEFAULT_CONTACT_TOLERANCE);
    assert!(!contacts.is_empty());
    let grasp = PosedGrasp::new(&scene, &contacts);
    let bytes = glb_bytes(&grasp).unwrap();
    assert_eq!(bytes, glb_bytes(&grasp).unwrap(), "the same bytes twice");
    let gltf = gltf::Gltf::from_slice(&bytes).expect("a valid binary glTF file");
    let blob = gltf.blob.as_deref().expect("a binary chunk");
    // The hand's geoms that collide, counted from the hand model itself.
    let hand = &scene.world.hand;
    let colliding = (0..hand.geoms.len())
        .filter(|&g| hand.geoms[g].collision && hand.colliders[g].is_some())
        .count();
    assert!(colliding > 10, "{colliding}");
    let nodes: Vec<gltf::Node> = gltf.nodes().collect();
    assert_eq!(nodes.len(), 1 + colliding + contacts.len());
    assert_eq!(gltf.scenes().count(), 1);
    assert_eq!(gltf.default_scene().unwrap().nodes().count(), nodes.len());
    let sphere = Collider::Sphere { radius: 1.0 }.surface().unwrap();
    let mut expected =
        scene.world.object.mesh().triangles.len() + contacts.len() * sphere.triangles.len();
    expected += grasp
        .parts
        .iter()
        .filter(|p| p.kind == PartKind::Hand)
        .map(|p| p.mesh.triangles.len())
        .sum::<usize>();
    let mut triangles = 0;
    for node in &nodes {
        for primitive in node.mesh().unwrap().primitives() {
            assert_eq!(primitive.mode(), gltf::mesh::Mode::Triangles);
            let reader = primitive.reader(|_| Some(blob));
            let indices: Vec<u32> = reader.read_indices().unwrap().into_u32().collect();
            let positions: Vec<[f32; 3]> = reader.read_positions().unwrap().collect();
            assert!(indices.iter().all(|&i| (i as usize) < positions.len()));
            triangles += indices.len() / 3;
        }
    }
    assert_eq!(triangles, expected);
    // The object's node: its mesh's vertices, at the object's pose.
    let object = &nodes[0];
    assert_eq!(object.name(), Some("bottle"));
    let primitive = object.mesh().unwrap().primitives().next().unwrap();
    let reader = primitive.reader(|_| Some(blob));
    let positions: Vec<[f32; 3]> = reader.read_positions().unwrap().collect();
    let mesh = scene.world.object.mesh();
    assert_eq!(positions.len(), mesh.vertices.len());
    for (p, v) in positions.iter().zip(&mesh.vertices) {
        assert!((Vector3::new(p[0] as f64, p[1] as f64, p[2] as f64) - v.coords).norm() < 1e-6);
    }
    // Each hand node at its geom's scene pose: a point of its mesh lands where the grasp's
    // part puts it.
    for (node, part) in nodes[1..].iter().zip(&grasp.parts[1..]) {
        let (t, r, s) = node.transform().decomposed();
        assert_eq!(s, [1.0; 3]);
        let rotation = UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(
            r[3] as f64,
            r[0] as f64,
            r[1] as f64,
            r[2] as f64,
        ));
        let v = part.mesh.vertices[0];
        let placed = rotation * v + Vector3::new(t[0] as f64, t[1] as f64, t[2] as f64);
        assert!((placed - part.pose * v).norm() < 1e-5, "{}", part.name);
    }
    // The contact spheres sit on the contacts.
    for (node, c) in nodes[1 + colliding..].iter().zip(&contacts) {
        let (t, _, _) = node.transform().decomposed();
        let t = Vector3::new(t[0] as f64, t[1] as f64, t[2] as f64);
        assert!((t - c.point).norm() < 1e-6);
        assert!(node.name().unwrap().starts_with("contact"));
    }
}

/// A picture's width, height and pixels.
fn decode(path: &Path) -> (u32, u32, Vec<u8>) {
    let file = std::io::BufReader::new(std::fs::File::open(path).unwrap());
    let mut reader = png::Decoder::new(file).read_info().unwrap();
    let mut pixels = vec![0; reader.output_buffer_size().unwrap()];
    let info = reader.next_frame(&mut pixels).unwrap();
    assert_eq!(info.color_type, png::ColorType::Rgb);
    (info.width, info.height, pixels)
}

fn failed_with(run: &std::process::Output, words: &[&str]) {
    let stderr = String::from_utf8_lossy(&run.stderr);
    assert!(!run.status.success(), "expected a failure: {stderr}");
    assert!(!stderr.contains("internal error"), "{stderr}");
    for w in words {
        assert!(stderr.contains(w), "expected `{w}` in: {stderr}");
    }
}

#[test]
fn render_writes_the_same_png_twice_and_an_svg_sheet() {
    let dir = scratch_folder("render");
    let (a, b) = (dir.join("a.png"), dir.join("b.png"));
    for out in [&a, &b] {
        let _ = std::fs::remove_file(out);
        let run = tendongrasp(&["render", "--grasp", PINCH, "--out", out.to_str().unwrap()]);
        assert!(
            run.status.success(),
            "{}",
            String::from_utf8_lossy(&run.stderr)
        );
    }
    assert_eq!(std::fs::read(&a).unwrap(), std::fs::read(&b).unwrap());
    let (w, h, pixels) = decode(&a);
    assert_eq!((w, h), (800, 600));
    // Object, hand and contact colours are all there.
    let has = |pred: &dyn Fn(&[u8]) -> bool| pixels.chunks(3).any(pred);
    assert!(has(&|p| p[0] > 150 && p[2] < 120), "object");
    assert!(has(&|p| p[2] > p[0] + 40), "hand");
    assert!(has(&|p| p == [214, 39, 40]), "contacts");
    // An existing picture is kept without --force.
    let run = tendongrasp(&["render", "--grasp", PINCH, "--out", a.to_str().unwrap()]);
    failed_with(&run, &["exists", "--force"]);

    let svg = dir.join("all.svg");
    let _ = std::fs::remove_file(&svg);
    let run = tendongrasp(&[
        "render",
        "--grasp",
        PINCH,
        "--out",
        svg.to_str().unwrap(),
        "--view",
        "all",
        "--size",
        "640x480",
        "--forces",
    ]);
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let text = std::fs::read_to_string(&svg).unwrap();
    let doc = roxmltree::Document::parse(&text).expect("well-formed SVG");
    assert_eq!(doc.root_element().attribute("width"), Some("640"));
    let polygons = doc
        .descendants()
        .filter(|n| n.has_tag_name("polygon"))
        .count();
    assert!(polygons > 1000, "{polygons}");
    let texts: Vec<&str> = doc
        .descendants()
        .filter(|n| n.has_tag_name("text"))
        .filter_map(|n| n.text())
        .collect();
    for caption in ["iso", "front", "side", "top"] {
        assert!(
            texts.iter().any(|t| t.starts_with(caption)),
            "{caption}: {texts:?}"
        );
    }
    assert!(texts.iter().any(|t| t.contains("Q = ")), "{texts:?}");
    assert!(
        texts.iter().any(|t| t.starts_with("friction cone")),
        "{texts:?}"
    );
}

#[test]
fn bad_render_input_is_a_clear_error_and_writes_nothing() {
    let dir = scratch_folder("render-errors");
    let out = dir.join("never.png");
    let _ = std::fs::remove_file(&out);
    let o = out.to_str().unwrap();
    let malformed = write_file(&dir, "malformed.json", "{ \"hand\": ");
    let as_png = write_file(&dir, "grasp.png", "{}");
    let jpg = o.replace(".png", ".jpg");
    let cases: Vec<(Vec<&str>, Vec<&str>)> = vec![
        (
            vec!["--grasp", PINCH, "--out", o, "--size", "800"],
            vec!["--size", "WIDTHxHEIGHT"],
        ),
        (
            vec!["--grasp", PINCH, "--out", o, "--size", "10x10"],
            vec!["--size", "width 10"],
        ),
        (
            vec!["--grasp", PINCH, "--out", o, "--view", "back"],
            vec!["--view", "iso, front, side, top or all"],
        ),
        (
            vec!["--grasp", "no/such.json", "--out", o],
            vec!["no/such.json"],
        ),
        (
            vec!["--grasp", malformed.to_str().unwrap(), "--out", o],
            vec!["malformed.json"],
        ),
        (
            vec!["--grasp", PINCH, "--out", &jpg],
            vec!["--out", ".png", ".svg"],
        ),
        (
            vec![
                "--grasp",
                as_png.to_str().unwrap(),
                "--out",
                as_png.to_str().unwrap(),
            ],
            vec!["also an input", "--grasp"],
        ),
        (
            vec![
                "--grasp",
                PINCH,
                "--out",
                o,
                "--forces",
                "--task",
                "no_such_task",
            ],
            vec!["no_such_task"],
        ),
        (
            vec!["--grasp", PINCH, "--out", o, "--task", "support"],
            vec!["--forces"],
        ),
    ];
    for (args, words) in cases {
        let mut all = vec!["render"];
        all.extend(&args);
        let run = tendongrasp(&all);
        failed_with(&run, &words);
        assert!(!out.exists(), "{args:?} wrote a picture");
    }
}

#[test]
fn synth_renders_each_grasp_and_a_contact_sheet() {
    let dir = scratch_folder("synth-render");
    let pictures = dir.join("pictures");
    let _ = std::fs::remove_dir_all(&pictures);
    let p = pictures.to_str().unwrap();
    let args = [
        "synth", "--budget", "160", "--seed", "3", "--quiet", "--top", "3", "--render", p,
    ];
    let run = tendongrasp(&args);
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let table = String::from_utf8_lossy(&run.stdout);
    let ranks = table
        .lines()
        .filter(|l| l.starts_with(char::is_numeric) && !l.contains("candidates"))
        .count();
    assert!(ranks >= 1, "{table}");
    for rank in 1..=ranks {
        let (w, h, _) = decode(&pictures.join(format!("grasp-{rank:02}.png")));
        assert_eq!((w, h), (800, 600));
    }
    let (w, h, _) = decode(&pictures.join("top.png"));
    assert_eq!((w, h), (320 * ranks as u32, 280 + 23));
    // The pictures exist now: the same command is refused before it searches.
    let run = tendongrasp(&args);
    failed_with(&run, &["--render", "grasp-01.png", "--force"]);
}
