//! The formats under fuzzing: their seeds (the valid files of the project), their dictionary,
//! and what runs on each input: the loader, then what the tool does with what it loaded (forward
//! kinematics, moments, collisions; mesh repair, mass, queries, sampling; both solvers).
//! Besides "no panic", each run checks what must hold of any answer (its oracle): an error names
//! the file, two solvers agree, a capped abstract problem is never unbounded.

use nalgebra::{Isometry3, Point3, Vector3};
use std::path::{Path, PathBuf};
use tendongrasp::format::read_problem;
use tendongrasp::grasp::{GraspFile, TargetsFile};
use tendongrasp::hand::{load_hand, HandState, JointKind};
use tendongrasp::metric::{
    direction_solver, evaluate_quality, Backend, DirectionStatus, FrictionModel, Quality,
};
use tendongrasp::object::{
    load_mesh, repair, sample_even, sample_surface, Collider, MassProperties, ObjectShape,
};
use tendongrasp::task::Task;

/// A format under fuzzing.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    Mjcf,
    Urdf,
    Obj,
    Stl,
    Ply,
    Msh,
    Grasp,
    Targets,
    Task,
    Problem,
}

/// The project's folder.
fn project(path: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(path)
}

fn read(paths: &[&str]) -> Vec<Vec<u8>> {
    paths
        .iter()
        .map(|p| std::fs::read(project(p)).unwrap_or_else(|e| panic!("seed {p}: {e}")))
        .collect()
}

const XML_WORDS: &[&str] = &[
    "<body>", "</body>", "<body name=\"palm\">", "<joint/>", "<joint name=\"mcp\"/>",
    "<geom size=\"1\"/>", "<geom type=\"mesh\" mesh=\"tip\"/>", "<site name=\"x_pad\"/>",
    "<include file=\"finger_defaults.xml\"/>", "<include file=\"finger.xml\"/>",
    "<include file=\"/dev/zero\"/>", "<default class=\"finger\">", "</default>",
    "<frame>", " class=\"pad\"", " childclass=\"nope\"", " quat=\"0 0 0 0\"", " euler=\"0 0 90\"",
    " range=\"1 -1\"", " forcerange=\"2 -2\"", " size=\"-1\"", " axis=\"0 0 0\"",
    " fromto=\"0 0 0 0 0 0\"", "<worldbody>", "</worldbody>", "<mujoco>", "</mujoco>",
    "<robot name=\"r\">", "</robot>", "<link name=\"base\"/>", "<mimic joint=\"pip\"/>",
    "<mimic joint=\"dip\"/>", "<limit lower=\"1\" upper=\"-1\" effort=\"-1\" velocity=\"1\"/>",
    "<mesh filename=\"box.obj\"/>", "<!--", "-->", "<![CDATA[", "&lt;", "&#0;", "\"", "<", ">",
    "<tendon><spatial><site site=\"via\"/><geom geom=\"proximal_geom\"/><site site=\"via\"/></spatial></tendon>",
    "<text name=\"joint_inequalities\" data=\"mcp &lt;= mcp\"/>",
];
const OBJ_WORDS: &[&str] = &[
    "v 0 0 0\n",
    "v 1e200 0 0\n",
    "v nan 0 0\n",
    "f 1 2 3\n",
    "f 1 2\n",
    "f -1 -2 -3\n",
    "f 1/1/1 2//2 3/3\n",
    "f 0 0 0\n",
    "f 1 1 1\n",
    "vn 0 0 1\n",
    "o part\n",
    "g group\n",
    "# comment\n",
    "\u{e9}",
    "\\\n",
];
const STL_WORDS: &[&str] = &[
    "solid x\n",
    "facet normal 0 0 1\n",
    "outer loop\n",
    "vertex 0 0 0\n",
    "vertex 1e308 1 1\n",
    "endloop\n",
    "endfacet\n",
    "endsolid x\n",
];
const PLY_WORDS: &[&str] = &[
    "ply\n",
    "format ascii 1.0\n",
    "format binary_little_endian 1.0\n",
    "element vertex 3\n",
    "element vertex 4294967296\n",
    "element face 1\n",
    "element edge 100000\n",
    "property float x\n",
    "property double z\n",
    "property list uchar int vertex_indices\n",
    "property list int int vertex_indices\n",
    "property list uchar float x\n",
    "end_header\n",
    "comment c\n",
    "3 0 1 2\n",
    "255 0 1 2\n",
];
const JSON_WORDS: &[&str] = &[
    "\"hand\": \"x.xml\",",
    "\"object\": \"/dev/zero\",",
    "\"joints\": {\"a\": 1},",
    "\"contacts\": [],",
    "\"task\": [[1, 0, 0]],",
    "\"friction_model\": \"cone\",",
    "\"pyramid_sides\": 3,",
    "\"max_normal_force\": 1e12,",
    "\"friction\": 1000,",
    "\"jacobian\": [[0]],",
    "\"actuation\": {\"matrix\": [[1]]},",
    "null",
    "true",
    "[]",
    "{}",
    "\"targets\": [],",
    "\"frame\": \"world\",",
    "\"locked\": [\"x\"],",
    "\"max_iterations\": 0,",
    "\"quaternion\": [0, 0, 0, 0]",
    "\"scores\": {\"quality\": \"x\"},",
    ",",
    ":",
    "\\u0000",
    "\"\\ud800\"",
];
const TOML_WORDS: &[&str] = &[
    "preset = \"support\"\n",
    "preset = \"sphere\"\n",
    "preset = \"push\"\n",
    "preset = \"axes\"\n",
    "count = 100000\n",
    "count = 2000\n",
    "dimension = 6\n",
    "magnitude = 1e12\n",
    "mass = 0\n",
    "force = inf\n",
    "gravity = [0, 0, 0]\n",
    "direction = [nan, 0, 0]\n",
    "torque = -1\n",
    "frame = \"world\"\n",
    "wrenches = []\n",
    "wrenches = [[0, 0, 0]]\n",
    "[table]\n",
    "[[wrenches]]\n",
    "x = { a = 1 }\n",
    "length = 1e-300\n",
    "\"quoted key\" = 1\n",
];

impl Format {
    /// Every format.
    pub const ALL: [Format; 10] = [
        Format::Mjcf,
        Format::Urdf,
        Format::Obj,
        Format::Stl,
        Format::Ply,
        Format::Msh,
        Format::Grasp,
        Format::Targets,
        Format::Task,
        Format::Problem,
    ];

    /// The format's name (and the temporary file's stem).
    pub fn name(self) -> &'static str {
        match self {
            Format::Mjcf => "mjcf",
            Format::Urdf => "urdf",
            Format::Obj => "obj",
            Format::Stl => "stl",
            Format::Ply => "ply",
            Format::Msh => "msh",
            Format::Grasp => "grasp",
            Format::Targets => "targets",
            Format::Task => "task",
            Format::Problem => "problem",
        }
    }

    /// The input file's extension.
    pub fn extension(self) -> &'static str {
        match self {
            Format::Mjcf => "xml",
            Format::Urdf => "urdf",
            Format::Obj => "obj",
            Format::Stl => "stl",
            Format::Ply => "ply",
            Format::Msh => "msh",
            Format::Grasp | Format::Targets | Format::Problem => "json",
            Format::Task => "toml",
        }
    }

    /// Binary formats get byte-level mutations only.
    pub fn binary(self) -> bool {
        self == Format::Msh
    }

    /// Words of the format for the mutator.
    pub fn dictionary(self) -> &'static [&'static str] {
        match self {
            Format::Mjcf | Format::Urdf => XML_WORDS,
            Format::Obj => OBJ_WORDS,
            Format::Stl => STL_WORDS,
            Format::Ply => PLY_WORDS,
            Format::Msh => &[],
            Format::Grasp | Format::Targets | Format::Problem => JSON_WORDS,
            Format::Task => TOML_WORDS,
        }
    }

    /// The valid files the mutations start from.
    pub fn seeds(self) -> Vec<Vec<u8>> {
        match self {
            Format::Mjcf => read(&[
                "tests/data/fuzz/finger.xml",
                "hands/shadow_hand.xml",
                "hands/human_hand.xml",
            ]),
            Format::Urdf => read(&["tests/data/fuzz/finger.urdf"]),
            Format::Obj => read(&[
                "tests/data/fuzz/box.obj",
                "objects/cylinder.obj",
                "objects/hammer.obj",
                "objects/plate.obj",
                "tests/data/fuzz/found/subnormal_coordinate.obj",
            ]),
            Format::Stl => read(&["tests/data/fuzz/box.stl", "tests/data/fuzz/box_binary.stl"]),
            Format::Ply => read(&[
                "tests/data/fuzz/box.ply",
                "tests/data/fuzz/box_binary.ply",
                "tests/data/fuzz/box_big.ply",
            ]),
            Format::Msh => read(&["tests/data/fuzz/box.msh"]),
            Format::Grasp => read(&["grasps/shadow_pinch_bottle.json"]),
            Format::Targets => read(&[
                "grasps/shadow_pinch_bottle.targets.json",
                "grasps/human_key_pinch_cylinder.targets.json",
            ]),
            Format::Task => read(&[
                "tasks/support.toml",
                "tasks/push_down.toml",
                "tasks/axes.toml",
                "tasks/sphere.toml",
                "tasks/lift_mug.toml",
                "tests/data/fuzz/task_explicit.toml",
                "tests/data/fuzz/task_sphere.toml",
            ]),
            Format::Problem => read(&[
                "problems/bottle_abstract.json",
                "problems/two_link_finger.json",
                "tests/data/fuzz/problem_cone.json",
            ]),
        }
    }
}

/// A folder for one fuzzing thread: the input file, the files the seeds refer to, and an
/// object to collide hands with.
pub struct Workspace {
    dir: PathBuf,
    input: PathBuf,
    object: ObjectShape,
}

impl Workspace {
    /// The workspace of `format` under `root`.
    pub fn new(format: Format, root: &Path) -> Self {
        let dir = root.join(format!("work-{}-{}", format.name(), std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        for support in ["finger_defaults.xml", "box.obj", "finger.xml"] {
            std::fs::copy(
                project(&format!("tests/data/fuzz/{support}")),
                dir.join(support),
            )
            .unwrap();
        }
        let mesh = load_mesh(&project("objects/sphere.obj"), 1.0).unwrap().mesh;
        let (mesh, report) = repair(&mesh);
        Workspace {
            input: dir.join(format!("input.{}", format.extension())),
            object: ObjectShape::new(mesh, report.watertight()).unwrap(),
            dir,
        }
    }
}

/// What a run found wrong, besides a panic.
pub type Finding = String;

impl Format {
    /// Runs one input; `Ok(true)` when it was accepted, `Ok(false)` when refused with a proper
    /// error, `Err` for a broken oracle.
    pub fn run(self, ws: &Workspace, input: &[u8]) -> Result<bool, Finding> {
        std::fs::write(&ws.input, input).map_err(|e| format!("cannot write the input: {e}"))?;
        // An error must name the file it is about (or, for a hand, a file of its folder).
        let names_file = |e: &dyn std::fmt::Display| {
            let e = e.to_string();
            let named = e.contains(ws.dir.to_str().unwrap_or("?"))
                || e.contains(ws.input.to_str().unwrap_or("?"));
            if named {
                Ok(false)
            } else {
                Err(format!("the error does not name the file: {e}"))
            }
        };
        match self {
            Format::Mjcf | Format::Urdf => match load_hand(&ws.input) {
                Ok(model) => {
                    exercise_hand(&model, &ws.object);
                    Ok(true)
                }
                Err(e) => names_file(&e),
            },
            Format::Obj | Format::Stl | Format::Ply | Format::Msh => {
                match load_mesh(&ws.input, 1.0) {
                    Ok(loaded) => exercise_mesh(&loaded.mesh).map(|()| true),
                    Err(e) => names_file(&e),
                }
            }
            Format::Grasp => {
                let text = String::from_utf8_lossy(input);
                Ok(GraspFile::parse(&text).is_ok())
            }
            Format::Targets => match TargetsFile::read(&ws.input) {
                Ok(_) => Ok(true),
                Err(e) => names_file(&e),
            },
            Format::Task => match Task::read(&ws.input) {
                Ok(_) => Ok(true),
                Err(e) => names_file(&e),
            },
            Format::Problem => match read_problem(&ws.input) {
                Ok(spec) => solve_both(&spec.problem, &spec.task).map(|()| true),
                Err(e) => names_file(&e),
            },
        }
    }
}

/// What `hand info`, `fk`, `score` and `fit` do with a hand: kinematics at the reference pose
/// and mid-range, actuator moments, pad Jacobians, collisions with an object.
fn exercise_hand(model: &tendongrasp::hand::HandModel, object: &ObjectShape) {
    let mut state = HandState::new(model);
    for j in &model.joints {
        if let (Some(name), Some([lo, hi]), JointKind::Hinge | JointKind::Slide) =
            (&j.name, j.range, j.kind)
        {
            let _ = state.set_joint(model, name, 0.5 * (lo + hi));
        }
    }
    state.forward(model);
    let mut moment = vec![0.0; model.nv];
    for a in 0..model.actuators.len().min(100) {
        state.actuator_moment(model, a, &mut moment);
    }
    let mut jacobian = [Vec::new(), Vec::new(), Vec::new()];
    for pad in model.pads.iter().take(50) {
        let p = state.body_pos[pad.body] + state.body_quat[pad.body] * pad.position;
        state.point_jacobian(model, pad.body, &p, &mut jacobian);
    }
    // The first 50 collision geoms (a model may have any number; each query costs the same).
    for g in (0..model.geoms.len())
        .filter(|&g| model.geoms[g].collision)
        .take(50)
    {
        if let Some(collider) = &model.colliders[g] {
            let pose = state.geom_pose(model, g);
            let _ = object.penetration(collider, &pose);
            let _ = object.nearest_contact(collider, &pose, 0.01);
        }
    }
}

/// What `object info|sample` and a scene do with a mesh.
fn exercise_mesh(mesh: &tendongrasp::object::TriangleMesh) -> Result<(), Finding> {
    let (mesh, report) = repair(mesh);
    if mesh.triangles.is_empty() {
        return Err("a mesh was accepted with no triangle left after repair".into());
    }
    if report.watertight() {
        match MassProperties::with_density(&mesh, &report, 1000.0) {
            Ok(m) if !(m.center_of_mass.iter().all(|x| x.is_finite()) && m.volume.is_finite()) => {
                return Err(format!("mass properties are not numbers: {m:?}"));
            }
            _ => {}
        }
    }
    let [lo, hi] = mesh.bounds();
    let shape = ObjectShape::new(mesh.clone(), report.watertight())
        .map_err(|e| format!("an accepted mesh is refused by ObjectShape: {e}"))?;
    for p in [
        nalgebra::center(&lo, &hi),
        lo,
        hi + (hi - lo),
        Point3::new(1e9, -1e9, 3.0),
    ] {
        let _ = shape.closest_point(&p);
        let _ = shape.signed_distance(&p);
        let _ = shape.cast_ray(&p, &Vector3::new(0.3, -0.2, 1.0), 10.0);
        let pose = Isometry3::translation(p.x, p.y, p.z);
        let _ = shape.penetration(&Collider::Sphere { radius: 0.01 }, &pose);
        let _ = shape.nearest_contact(
            &Collider::Capsule {
                half_length: 0.02,
                radius: 0.005,
            },
            &pose,
            0.01,
        );
    }
    // The mesh as a hand's collider (a mesh geom's convex hull).
    let hull = Collider::convex_hull(mesh.vertices.clone());
    let _ = shape.penetration(&hull, &Isometry3::identity());
    let _ = hull.overlap(
        &Isometry3::identity(),
        &hull,
        &Isometry3::translation(0.001, 0.0, 0.0),
    );
    let _ = sample_surface(&mesh, 20, 1);
    let _ = sample_even(&mesh, 5, 1);
    Ok(())
}

/// The largest force a problem's numbers allow: its largest cap, or the largest torque an
/// actuator produces over the largest lever arm; at least 1.
fn force_scale(problem: &tendongrasp::metric::Problem) -> f64 {
    let caps = problem
        .contacts()
        .iter()
        .filter_map(|c| c.max_normal_force)
        .fold(1.0, f64::max);
    problem.transmission().map_or(caps, |t| {
        let a = &t.actuation;
        let lever = t.jacobian.amax().max(1e-300);
        (0..a.matrix.ncols())
            .map(|k| {
                let bound = [a.lower[k], a.upper[k]]
                    .iter()
                    .filter(|x| x.is_finite())
                    .fold(0.0, |m: f64, x| m.max(x.abs()));
                a.matrix.column(k).amax() * bound / lever
            })
            .fold(caps, f64::max)
    })
}

/// Whether the nonzero magnitudes of `values` span more than `ratio`. A task direction whose
/// components span more than 1e5 (`[0, 4e9, 1]`) has components near the solvers' precision,
/// where α may jump (with `[0, 1, 0]` exactly, a torque balance may force α = 0; with a 1e-10
/// component, within tolerance, it does not): the two answers may differ and both be right to
/// tolerance, so the fuzzer does not compare them.
fn spans_more_than(values: &mut dyn Iterator<Item = f64>, ratio: f64) -> bool {
    let (lo, hi) = values
        .map(f64::abs)
        .filter(|x| *x > 0.0)
        .fold((f64::INFINITY, 0.0f64), |(lo, hi), x| {
            (lo.min(x), hi.max(x))
        });
    hi / lo > ratio
}

/// Whether the problem is too badly conditioned for the solvers' tolerances to decide between
/// their answers (a known limit, not counted as a failure): the nonzero entries of the
/// Jacobian or of the actuation matrix span more than 1e6 in magnitude (no hand's do: moment
/// arms of millimetres to decimetres, forces of newtons to kilonewtons).
fn ill_conditioned(problem: &tendongrasp::metric::Problem) -> bool {
    let span = |values: &mut dyn Iterator<Item = f64>| {
        let (lo, hi) = values
            .map(f64::abs)
            .filter(|x| *x > 0.0)
            .fold((f64::INFINITY, 0.0f64), |(lo, hi), x| {
                (lo.min(x), hi.max(x))
            });
        hi / lo > 1e6
    };
    problem.transmission().is_some_and(|t| {
        span(&mut t.jacobian.iter().copied()) || span(&mut t.actuation.matrix.iter().copied())
    })
}

/// Both back ends on a problem: where both are optimal their α agree; a problem of the
/// abstract model whose every contact is capped is never unbounded.
fn solve_both(
    problem: &tendongrasp::metric::Problem,
    task: &[nalgebra::Vector6<f64>],
) -> Result<(), Finding> {
    let run = |backend| -> Option<Quality> {
        let mut solver = direction_solver(problem, backend).ok()?;
        evaluate_quality(solver.as_mut(), task).ok()
    };
    let capped = problem.transmission().is_none()
        && problem
            .contacts()
            .iter()
            .all(|c| c.max_normal_force.is_some());
    let pyramid = problem.friction_model() != FrictionModel::Cone;
    let clarabel = run(Backend::Clarabel);
    let simplex = if pyramid { run(Backend::Simplex) } else { None };
    for (name, q) in [("clarabel", &clarabel), ("simplex", &simplex)] {
        let Some(q) = q else { continue };
        if capped {
            if let Some(d) = q
                .directions
                .iter()
                .find(|d| d.solution.status == DirectionStatus::Unbounded)
            {
                return Err(format!(
                    "{name}: unbounded although every contact is capped, along {:?}",
                    d.task
                ));
            }
        }
    }
    if let (Some(c), Some(s)) = (&clarabel, &simplex) {
        // Agreement to 1e-6 of the problem's force scale (its largest cap, or the largest
        // force an actuator can resist through the largest lever arm) or of its largest α:
        // interior-point and simplex answers agree to their tolerances of the problem's largest
        // numbers, not of each direction's α.
        let scale = c
            .directions
            .iter()
            .chain(&s.directions)
            .filter_map(|d| d.solution.alpha)
            .fold(force_scale(problem), |m: f64, a| m.max(a.abs()));
        for (dc, ds) in c.directions.iter().zip(&s.directions) {
            if let (Some(a), Some(b)) = (dc.solution.alpha, ds.solution.alpha) {
                let tiny = spans_more_than(&mut dc.task.iter().copied(), 1e5);
                if (a - b).abs() > 1e-6 * scale && !ill_conditioned(problem) && !tiny {
                    return Err(format!(
                        "clarabel and the simplex disagree along {:?}: α = {a} and {b}",
                        dc.task
                    ));
                }
            }
        }
    }
    Ok(())
}
