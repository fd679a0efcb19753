//! The bundled hands (`hands/`) against the fact sheet they were written from and, where
//! `../shared` is present, against the Menagerie model of the same Shadow hand. (MuJoCo's own
//! kinematics of both files are checked in `hand_kinematics.rs`.)

mod common;

use nalgebra::{UnitQuaternion, Vector3};
use std::path::PathBuf;
use tendongrasp::hand::{load_mjcf, GeomShape, HandModel, HandState};

fn bundled(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("hands")
        .join(name)
}

fn site(model: &HandModel, name: &str) -> usize {
    model
        .sites
        .iter()
        .position(|s| s.name.as_deref() == Some(name))
        .unwrap_or_else(|| panic!("no site {name}"))
}

/// A pose relative to a frame: `(R_fᵀ (x − x_f), q_f⁻¹ q)`.
fn relative(
    state: &HandState,
    frame: usize,
    pos: Vector3<f64>,
    quat: UnitQuaternion<f64>,
) -> (Vector3<f64>, UnitQuaternion<f64>) {
    let inv = state.body_quat[frame].inverse();
    (inv * (pos - state.body_pos[frame]), inv * quat)
}

#[test]
fn shadow_fingertips_at_zero_are_the_fact_sheet_values() {
    // hand-data.md §1.3: fingertips at q = 0 in the palm frame (mm).
    let want = [
        ("rh_fftip", [33.0, 0.0, 191.0]),
        ("rh_mftip", [11.0, 0.0, 195.0]),
        ("rh_rftip", [-11.0, 0.0, 191.0]),
        ("rh_lftip", [-33.0, 0.0, 182.5]),
        ("rh_thtip", [102.94, -8.58, 97.94]),
    ];
    let model = load_mjcf(&bundled("shadow_hand.xml")).unwrap();
    assert_eq!((model.nq, model.joints.len()), (24, 24));
    let state = HandState::new(&model);
    let palm = model.body("rh_palm").unwrap();
    for (name, mm) in want {
        let s = site(&model, name);
        let (p, _) = relative(&state, palm, state.site_pos[s], state.site_quat[s]);
        let want = Vector3::from(mm) / 1000.0;
        assert!((p - want).norm() < 1e-5, "{name}: {p:?} against {want:?}");
    }
}

#[test]
fn shadow_kinematics_equal_the_menagerie_model_in_the_palm_frame() {
    let menagerie = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../shared/reference/mujoco_menagerie/shadow_hand/right_hand.xml");
    if !menagerie.is_file() {
        eprintln!("skipped: {} is absent", menagerie.display());
        return;
    }
    let ours = load_mjcf(&bundled("shadow_hand.xml")).unwrap();
    let theirs = load_mjcf(&menagerie).unwrap();
    let (mut a, mut b) = (HandState::new(&ours), HandState::new(&theirs));
    for trial in 0..5 {
        for (k, joint) in ours.joints.iter().enumerate() {
            let name = joint.name.as_deref().unwrap();
            let [lo, hi] = joint.range.unwrap();
            let value = lo + (hi - lo) * (((k * 7 + trial * 13) % 11) as f64 / 10.0);
            a.set_joint(&ours, name, value).unwrap();
            b.set_joint(&theirs, name, value).unwrap();
        }
        a.forward(&ours);
        b.forward(&theirs);
        let (pa, pb) = (
            ours.body("rh_palm").unwrap(),
            theirs.body("rh_palm").unwrap(),
        );
        let mut compared = 0;
        for (i, body) in ours.bodies.iter().enumerate() {
            let name = body.name.as_deref().unwrap();
            let Some(j) = theirs.body(name) else { continue };
            if ["world", "rh_forearm", "rh_wrist"].contains(&name) {
                continue;
            }
            let (x, q) = relative(&a, pa, a.body_pos[i], a.body_quat[i]);
            let (y, r) = relative(&b, pb, b.body_pos[j], b.body_quat[j]);
            assert!(
                (x - y).norm() < 1e-9 && q.angle_to(&r) < 1e-9,
                "{name}: {x:?} {y:?}"
            );
            compared += 1;
        }
        assert_eq!(
            compared, 23,
            "palm, 4 × 4 finger bodies, LF metacarpal, 5 thumb bodies"
        );
    }
}

#[test]
fn shadow_actuation_is_antagonistic_pairs_at_the_urdf_efforts() {
    let info = common::hand_info_json(&bundled("shadow_hand.xml"));
    let actuators = info["actuators"].as_array().unwrap();
    // 20 driven degrees of freedom (the J1/J2 pair of each finger is one), two tendons each.
    assert_eq!(actuators.len(), 40);
    // hand-data.md §1.2: URDF effort limits.
    let efforts = [
        ("rh_WRJ2", 10.0),
        ("rh_WRJ1", 30.0),
        ("rh_FFJ4", 2.0),
        ("rh_FFJ3", 2.0),
        ("rh_FFJ2", 2.0),
        ("rh_FFJ1", 2.0),
        ("rh_LFJ5", 2.0),
        ("rh_THJ5", 5.0),
        ("rh_THJ4", 3.0),
        ("rh_THJ3", 2.0),
        ("rh_THJ2", 2.0),
        ("rh_THJ1", 1.0),
    ];
    for (joint, tau) in efforts {
        let range = info["torque_ranges"]
            .as_array()
            .unwrap()
            .iter()
            .find(|r| r["joint"] == joint)
            .unwrap();
        assert_eq!(
            range["torque_range"],
            serde_json::json!([-tau, tau]),
            "{joint}"
        );
    }
    assert_eq!(
        info["joint_inequalities"],
        serde_json::json!([
            ["rh_FFJ1", "rh_FFJ2"],
            ["rh_MFJ1", "rh_MFJ2"],
            ["rh_RFJ1", "rh_RFJ2"],
            ["rh_LFJ1", "rh_LFJ2"]
        ])
    );
}

#[test]
fn human_hand_has_the_papers_tendon_counts_and_marks_the_middle_finger() {
    let info = common::hand_info_json(&bundled("human_hand.xml"));
    // Fu & Pollard: thumb 8 tendons, index 7, middle 6; ring and little have none.
    assert_eq!(
        info["actuators_per_digit"],
        serde_json::json!({"thumb_metacarpal": 8, "index_proximal": 7, "middle_proximal": 6})
    );
    assert_eq!(info["dof"], 21, "4 fingers × 4 + thumb 5");
    let note = info["notes"]["model_derived"].as_str().unwrap();
    assert!(
        note.contains("middle finger") && note.contains("[M]"),
        "{note}"
    );
    for a in info["actuators"].as_array().unwrap() {
        let [lo, hi] = [0, 1].map(|k| a["force_limits"][k].as_f64().unwrap());
        assert!(lo < 0.0 && hi == 0.0, "muscles only pull: {a}");
    }
}

#[test]
fn human_index_tendons_are_the_1998_moment_arms() {
    // hand-data.md §2.1 (mm; ab/adduction with adduction +, the file's joint has radial +).
    let model = load_mjcf(&bundled("human_hand.xml")).unwrap();
    let state = HandState::new(&model);
    let joints = [
        "index_mcp_abduction",
        "index_mcp_flexion",
        "index_pip_flexion",
        "index_dip_flexion",
    ]
    .map(|j| model.joints[model.joint(j).unwrap()].dof_address);
    let table = [
        ("index_FDP", [-2.90, 12.00, 6.50, 3.64]),
        ("index_FDS", [-1.45, 13.20, 5.85, 0.0]),
        ("index_FDI", [6.77, 2.00, 0.0, 0.0]),
        ("index_EDC", [1.19, -7.77, -1.375, -0.75]),
    ];
    let mut moment = vec![0.0; model.nv];
    for (name, arms) in table {
        let a = model
            .actuators
            .iter()
            .position(|x| x.name.as_deref() == Some(name))
            .unwrap();
        state.actuator_moment(&model, a, &mut moment);
        // A pulling muscle (force −T) gives τ = moment · (−T) = r T.
        for (dof, r) in joints.iter().zip(arms) {
            assert!(
                (-moment[*dof] * 1000.0 - r).abs() < 1e-9,
                "{name}: {moment:?}"
            );
        }
    }
}

/// The signed distance from `p` (in the body's frame) to a primitive geom's surface.
fn signed_distance(model: &HandModel, g: usize, p: &Vector3<f64>) -> Option<f64> {
    let geom = &model.geoms[g];
    let local = geom.quat.inverse() * (p - geom.pos);
    Some(match &geom.shape {
        GeomShape::Sphere { radius } => local.norm() - radius,
        GeomShape::Capsule {
            radius,
            half_length,
        } => {
            let axial = local.z.clamp(-half_length, *half_length);
            (local - Vector3::new(0.0, 0.0, axial)).norm() - radius
        }
        GeomShape::Box { half_extents } => {
            let q = local.abs() - half_extents;
            q.map(|x| x.max(0.0)).norm() + q.max().min(0.0)
        }
        _ => return None,
    })
}

/// The signed distance from `p` to the union of a body's collision geoms.
fn body_distance(model: &HandModel, body: usize, p: &Vector3<f64>) -> f64 {
    (0..model.geoms.len())
        .filter(|&g| model.geoms[g].body == body && model.geoms[g].collision)
        .filter_map(|g| signed_distance(model, g, p))
        .fold(f64::INFINITY, f64::min)
}

#[test]
fn every_pad_lies_on_its_bodys_collision_surface_facing_out() {
    for file in ["shadow_hand.xml", "human_hand.xml"] {
        let model = load_mjcf(&bundled(file)).unwrap();
        let segments = model
            .pads
            .iter()
            .filter(|p| p.name.ends_with("_pad"))
            .count();
        assert!(segments >= 16, "{file}: {segments} pads");
        for pad in &model.pads {
            let d = body_distance(&model, pad.body, &pad.position);
            assert!(d.abs() < 1e-9, "{file}: pad {} is {d} m off", pad.name);
            // Outward: a step along the normal leaves the body, a step against it enters.
            let h = 1e-4;
            let out = body_distance(&model, pad.body, &(pad.position + pad.normal * h));
            let inside = body_distance(&model, pad.body, &(pad.position - pad.normal * h));
            assert!(
                (out - h).abs() < 1e-9 && inside < 0.0,
                "{file}: pad {} normal {:?}: {out} {inside}",
                pad.name,
                pad.normal
            );
        }
    }
}

/// The largest force a fingertip can apply along `local` (a direction in the frame of `body`)
/// at `posture` (degrees by joint): a frictionless point contact at site `tip` pushing along
/// it, every muscle pulling up to its maximal force.
fn tip_force(
    model: &HandModel,
    posture: &[(&str, f64)],
    body: &str,
    tip: &str,
    local: Vector3<f64>,
) -> f64 {
    tip_force_with_rigid(model, posture, body, tip, local, &[])
}

/// [`tip_force`] with the joints `rigid` locked: each gets a free reaction column (any torque),
/// as the passive constraint `rigid` does, so its equilibrium no longer constrains the muscles.
fn tip_force_with_rigid(
    model: &HandModel,
    posture: &[(&str, f64)],
    body: &str,
    tip: &str,
    local: Vector3<f64>,
    rigid: &[&str],
) -> f64 {
    use nalgebra::{DMatrix, DVector, Vector6};
    use tendongrasp::metric::{
        direction_solver, evaluate_quality, Actuation, Backend, Contact, FrictionModel, Problem,
        Transmission,
    };
    let mut state = HandState::new(model);
    for (joint, degrees) in posture {
        state.set_joint(model, joint, degrees.to_radians()).unwrap();
    }
    state.forward(model);
    let b = model.body(body).unwrap();
    let p = state.site_pos[site(model, tip)];
    let mut rows = [Vec::new(), Vec::new(), Vec::new()];
    state.point_jacobian(model, b, &p, &mut rows);
    let (nv, nu) = (model.nv, model.actuators.len());
    // Muscle a at activation e ∈ [0, 1] pulls with force −e F0 (MuJoCo's sign).
    let columns = nu + rigid.len();
    let mut matrix = DMatrix::zeros(nv, columns);
    let mut moment = vec![0.0; nv];
    for a in 0..nu {
        state.actuator_moment(model, a, &mut moment);
        let [lo, _] = model.actuators[a].force_limits().unwrap();
        for d in 0..nv {
            matrix[(d, a)] = moment[d] * lo;
        }
    }
    let (mut lower, mut upper) = (DVector::zeros(columns), DVector::from_element(columns, 1.0));
    for (k, name) in rigid.iter().enumerate() {
        let joint = &model.joints[model.joint(name).unwrap()];
        matrix[(joint.dof_address, nu + k)] = 1.0;
        lower[nu + k] = f64::NEG_INFINITY;
        upper[nu + k] = f64::INFINITY;
    }
    let d = state.body_quat[b] * local;
    let problem = Problem::new(
        vec![Contact::point(p, d, 0.0)],
        p,
        FrictionModel::Pyramid { sides: 4 },
        Some(Transmission {
            jacobian: DMatrix::from_fn(3, nv, |r, c| rows[r][c]),
            actuation: Actuation {
                matrix,
                lower,
                upper,
            },
        }),
    )
    .unwrap();
    let mut solver = direction_solver(&problem, Backend::Auto).unwrap();
    let q = evaluate_quality(
        solver.as_mut(),
        &[Vector6::new(d.x, d.y, d.z, 0.0, 0.0, 0.0)],
    )
    .unwrap();
    q.directions[0].solution.alpha.unwrap()
}

/// The index finger of the human hand at the posture of Valero-Cuevas, Zajac & Burgar (1998)
/// (MCP 45°, PIP 45°, DIP 10°, no ab/adduction): the largest fingertip force along each
/// direction of the distal phalanx's frame, against their nominal model's predictions
/// (hand-data.md §2.3: palmar 17.3, distal 17.4, medial 15.0, lateral 27.2, dorsal 4.1 N). The
/// flexor-driven directions agree within 25 %; dorsal is the weakest in both (ours is weaker
/// still: the extensor mechanism here is reduced to fixed effective moment arms, not solved as
/// their tendon network) and medial is lower here (8.6 N).
#[test]
fn human_index_fingertip_forces_match_the_1998_model() {
    let model = load_mjcf(&bundled("human_hand.xml")).unwrap();
    let posture = [
        ("index_mcp_flexion", 45.0),
        ("index_pip_flexion", 45.0),
        ("index_dip_flexion", 10.0),
    ];
    // Distal-phalanx frame: z distal, −y palmar, +x radial (lateral for the index finger).
    let force = |d: Vector3<f64>| tip_force(&model, &posture, "index_distal", "index_tip", d);
    let (palmar, dorsal, distal, lateral, medial) = (
        force(-Vector3::y()),
        force(Vector3::y()),
        force(Vector3::z()),
        force(Vector3::x()),
        force(-Vector3::x()),
    );
    for (name, got, want) in [
        ("palmar", palmar, 17.3),
        ("distal", distal, 17.4),
        ("lateral", lateral, 27.2),
    ] {
        assert!(
            (got / want - 1.0).abs() < 0.25,
            "{name}: {got:.2} N against 1998's {want} N"
        );
    }
    assert!(
        dorsal < palmar.min(distal).min(lateral).min(medial),
        "dorsal {dorsal} is the weakest"
    );
}

/// The thumb at the key-pinch posture of Valero-Cuevas et al. 2003 (hand-data.md §3.2: CMC
/// flexion 30°, MP 17°, IP 23°): with ADD and APB acting at the IP through the extensor hood
/// (the file's reduction), it pushes distally (56 N; the source measured 65 ± 28 N and its model
/// predicted ~3.5× less) and a little palmarly; without the hood's IP action it could push
/// nowhere. It still cannot press its pad: the tabulated MP flexion moment arms are too small
/// against the CMC's for the torques a pad force needs (a limitation of the data's 5-axis
/// description that the source itself reports).
#[test]
fn human_thumb_pushes_distally_at_the_key_posture() {
    let model = load_mjcf(&bundled("human_hand.xml")).unwrap();
    let posture = [
        ("thumb_cmc_flexion", 30.0),
        ("thumb_mp_flexion", 17.0),
        ("thumb_ip_flexion", 23.0),
    ];
    // Thumb distal frame: z distal, −x the pad (flexion side), −y palmar.
    let force = |d: Vector3<f64>| tip_force(&model, &posture, "thumb_distal", "thumb_tip", d);
    let distal = force(Vector3::z());
    assert!(distal > 40.0 && distal < 80.0, "distal {distal}");
    assert!(force(-Vector3::y()) > 1.0);
    assert!(
        force(-Vector3::x()) < 1e-9,
        "the pad: see the test's comment"
    );
}

/// Why the thumb cannot press its pad (hand-data.md §3.1, key-pinch moment arms; the posture of
/// the test above): a pad force along the pad's normal needs flexion torques at the CMC, MP and
/// IP in the ratio of their distances to the contact (95 : 54 : 17 mm at this posture) and none
/// at the two ab/adduction joints; no combination of the eight muscles gives that ratio (every
/// MP flexor flexes the CMC more than 1.75 times as much, except FPL, which flexes the IP too
/// much), so the pad pushes 0 N. Relieving any one of the CMC flexion, CMC abduction, MP flexion
/// or IP equilibria (a rigid joint there) lets it push 10–30 N, the key-pinch order of magnitude
/// (measured 52 ± 20 N palmar, §3.2); relieving the MP abduction does not. The model lacks
/// whatever balances those torques in the real thumb; the data at hand (the moment arms, the
/// MyoHand's oblique axes, the extensor hood's shares) does not supply it.
#[test]
fn the_human_thumb_pad_is_blocked_by_its_joint_equilibria_together() {
    let model = load_mjcf(&bundled("human_hand.xml")).unwrap();
    let posture = [
        ("thumb_cmc_flexion", 30.0),
        ("thumb_mp_flexion", 17.0),
        ("thumb_ip_flexion", 23.0),
    ];
    let pad = |rigid: &[&str]| {
        tip_force_with_rigid(
            &model,
            &posture,
            "thumb_distal",
            "thumb_distal_pad",
            -Vector3::x(),
            rigid,
        )
    };
    assert!(pad(&[]) < 1e-9, "the pad pushes {} N", pad(&[]));
    for joint in [
        "thumb_cmc_flexion",
        "thumb_cmc_abduction",
        "thumb_mp_flexion",
        "thumb_ip_flexion",
    ] {
        let f = pad(&[joint]);
        assert!((10.0..30.0).contains(&f), "{joint} rigid: {f} N");
    }
    assert!(pad(&["thumb_mp_abduction"]) < 1e-9);
}

/// The largest normal force (N) the thumb's distal pad presses into an object with, its force
/// anywhere inside an 8-sided friction pyramid of coefficient `mu` about the pad's normal, the
/// other digits free: the LP `max Σ w  s.t.  Σ_m τ_m e_m = Jᵀ Σ_k w_k (n + μ t_k)`,
/// `0 ≤ e ≤ 1`, `w ≥ 0` over the thumb's five joints (`τ_m` muscle m's torques at full
/// activation, `n` the pad's outward normal, `t_k` unit tangents), solved by clarabel directly
/// rather than by the project's metric.
fn thumb_pad_normal_force_in_cone(model: &HandModel, posture: &[(&str, f64)], mu: f64) -> f64 {
    use clarabel::algebra::CscMatrix;
    use clarabel::solver::{
        DefaultSettingsBuilder, DefaultSolver, IPSolver, SolverStatus, SupportedConeT,
    };
    let mut state = HandState::new(model);
    for (joint, degrees) in posture {
        state.set_joint(model, joint, degrees.to_radians()).unwrap();
    }
    state.forward(model);
    let body = model.body("thumb_distal").unwrap();
    let pad = site(model, "thumb_distal_pad");
    let p = state.site_pos[pad];
    let n = state.site_quat[pad] * Vector3::z();
    let mut rows = [Vec::new(), Vec::new(), Vec::new()];
    state.point_jacobian(model, body, &p, &mut rows);
    let dofs: Vec<usize> = model
        .joints
        .iter()
        .filter(|j| j.name.as_deref().is_some_and(|n| n.starts_with("thumb_")))
        .map(|j| j.dof_address)
        .collect();
    let muscles: Vec<usize> = (0..model.actuators.len())
        .filter(|&a| {
            model.actuators[a]
                .name
                .as_deref()
                .is_some_and(|n| n.starts_with("thumb_"))
        })
        .collect();
    let t1 = n.cross(&Vector3::z()).normalize();
    let t2 = n.cross(&t1);
    let edges: Vec<Vector3<f64>> = (0..8)
        .map(|k| {
            let angle = k as f64 * std::f64::consts::FRAC_PI_4;
            n + (t1 * angle.cos() + t2 * angle.sin()) * mu
        })
        .collect();
    // Columns: activations, then edge weights. Rows: the joints' equilibria (zero cone), then
    // e ≤ 1, −e ≤ 0, −w ≤ 0 (non-negative cone).
    let (nm, nw) = (muscles.len(), edges.len());
    let mut entries = Vec::new();
    let mut moment = vec![0.0; model.nv];
    for (c, &a) in muscles.iter().enumerate() {
        state.actuator_moment(model, a, &mut moment);
        let [lo, _] = model.actuators[a].force_limits().unwrap();
        for (r, &d) in dofs.iter().enumerate() {
            entries.push((r, c, moment[d] * lo));
        }
    }
    for (k, e) in edges.iter().enumerate() {
        for (r, &d) in dofs.iter().enumerate() {
            let jt_e = (0..3).map(|i| rows[i][d] * e[i]).sum::<f64>();
            entries.push((r, nm + k, -jt_e));
        }
    }
    let eq = dofs.len();
    let mut b = vec![0.0; eq];
    for c in 0..nm {
        entries.push((eq + c, c, 1.0));
        entries.push((eq + nm + c, c, -1.0));
        b.extend([1.0]);
    }
    b.extend(vec![0.0; nm + nw]);
    for k in 0..nw {
        entries.push((eq + 2 * nm + k, nm + k, -1.0));
    }
    let (m, cols) = (eq + 2 * nm + nw, nm + nw);
    entries.sort_by_key(|&(r, c, _)| (c, r));
    let mut colptr = vec![0; cols + 1];
    for &(_, c, _) in &entries {
        colptr[c + 1] += 1;
    }
    for c in 0..cols {
        colptr[c + 1] += colptr[c];
    }
    let a = CscMatrix::new(
        m,
        cols,
        colptr,
        entries.iter().map(|e| e.0).collect(),
        entries.iter().map(|e| e.2).collect(),
    );
    let mut q = vec![0.0; cols];
    q[nm..].iter_mut().for_each(|x| *x = -1.0);
    let cones = [
        SupportedConeT::ZeroConeT(eq),
        SupportedConeT::NonnegativeConeT(2 * nm + nw),
    ];
    let settings = DefaultSettingsBuilder::default()
        .verbose(false)
        .build()
        .unwrap();
    let p = CscMatrix::zeros((cols, cols));
    let mut solver = DefaultSolver::new(&p, &q, &a, &b, &cones, settings).unwrap();
    solver.solve();
    assert_eq!(solver.solution.status, SolverStatus::Solved);
    solver.solution.x[nm..].iter().sum()
}

/// The thumb's pad does press into an object when its force may lean inside the friction cone
/// (μ = 0.8, the paper's), at both postures of Valero-Cuevas et al. 2003 (hand-data.md §3.2):
/// 12 N of normal force at the key posture and 20 N at the opposition posture (CMC 24° flexion
/// and 19° abduction, MP 24° and 6°, IP 51°), the key-pinch order of magnitude (measured
/// 52 ± 20 N palmar, which the source's own model under-predicted about 3.5-fold). Along the
/// exact normal it presses nothing at either posture (the test above): the lean lets the
/// force's line pass nearer the MP and CMC. Checked independently with MuJoCo's Jacobians and
/// SciPy's LP on the same file: 12.31 N and 19.85 N.
#[test]
fn the_human_thumb_pad_presses_inside_its_friction_cone() {
    let model = load_mjcf(&bundled("human_hand.xml")).unwrap();
    let key = [
        ("thumb_cmc_flexion", 30.0),
        ("thumb_mp_flexion", 17.0),
        ("thumb_ip_flexion", 23.0),
    ];
    let opposition = [
        ("thumb_cmc_flexion", 24.0),
        ("thumb_cmc_abduction", 19.0),
        ("thumb_mp_flexion", 24.0),
        ("thumb_mp_abduction", 6.0),
        ("thumb_ip_flexion", 51.0),
    ];
    for (name, posture, want) in [
        ("key", &key[..], 12.31),
        ("opposition", &opposition[..], 19.85),
    ] {
        let along_normal = thumb_pad_normal_force_in_cone(&model, posture, 0.0);
        assert!(
            along_normal < 1e-6,
            "{name}: {along_normal} N along the normal"
        );
        let leaning = thumb_pad_normal_force_in_cone(&model, posture, 0.8);
        assert!(
            (leaning / want - 1.0).abs() < 1e-3,
            "{name}: {leaning} N, SciPy {want} N"
        );
    }
}

/// MyoHand's thumb (the reference folder's `myo_sim/hand/myohand.xml`, from the MoBL-ARMS
/// model: five thumb muscles, EPL, EPB, FPL, APL and OP, whose moment arms over its four joints
/// change with posture along their tendon paths; no adductor, short flexor or short abductor)
/// presses its tip (`THtip`) along the tip's palmar direction (its motion under IP flexion),
/// the wrist and forearm held rigid, with 0 N at the key posture of Valero-Cuevas et al. 2003
/// (CMC 30° flexion, MP 17°, IP 23°), as our human thumb does, but with 8.1 N with the CMC
/// extended 20°, the MP straight and the IP at 10°: of 81 postures (CMC abduction 0/20/40°,
/// CMC flexion −20/0/30°, MP 0/17/40°, IP 10/23/50°) 23 press, up to 15.2 N, most of them with
/// the CMC extended. Checked independently with MuJoCo 3.3.3's moment arms and Jacobians and
/// SciPy's LP (8.08 N and 0 N).
#[test]
fn myohands_thumb_presses_its_tip_along_its_normal_only_with_the_cmc_extended() {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../shared/reference/myo_sim/hand/myohand.xml");
    if !path.is_file() {
        eprintln!("skipped: {} is absent", path.display());
        return;
    }
    let model = load_mjcf(&path).unwrap();
    let tip = site(&model, "THtip");
    let body = model.sites[tip].body;
    let body_name = model.bodies[body].name.clone().unwrap();
    let ip = model.joint("ip_flexion").unwrap();
    let push = |abduction: f64, cmc: f64, mp: f64, ip_angle: f64| {
        let posture = [
            ("cmc_abduction", abduction),
            ("cmc_flexion", cmc),
            ("mp_flexion", mp),
            ("ip_flexion", ip_angle),
        ];
        let mut state = HandState::new(&model);
        for (joint, degrees) in posture {
            state
                .set_joint(&model, joint, f64::to_radians(degrees))
                .unwrap();
        }
        state.forward(&model);
        let mut rows = [Vec::new(), Vec::new(), Vec::new()];
        state.point_jacobian(&model, body, &state.site_pos[tip], &mut rows);
        let dof = model.joints[ip].dof_address;
        let palmar = Vector3::new(rows[0][dof], rows[1][dof], rows[2][dof]).normalize();
        tip_force_with_rigid(
            &model,
            &posture,
            &body_name,
            "THtip",
            state.body_quat[body].inverse() * palmar,
            &["pro_sup", "deviation", "flexion"],
        )
    };
    let key = push(0.0, 30.0, 17.0, 23.0);
    assert!(key.abs() < 1e-6, "key posture: {key} N");
    let extended = push(0.0, -20.0, 0.0, 10.0);
    assert!(
        (extended / 8.08 - 1.0).abs() < 2e-3,
        "CMC extended: {extended} N"
    );
}
