#!/usr/bin/env python3
"""Does a grasp hold? A MuJoCo check of grasp files (the output of `tendongrasp synth`, a list
of grasp files, or any JSON `{"grasps": [...]}`), in the protocol of DexGraspBench's
force-closure test, with the object's real weight.

    pip install mujoco trimesh coacd      # coacd only for objects without a decomposition
    python3 tools/mujoco_hold_test.py OUT.json [MORE.json ...] [--top 10] [--json]

Scene
    The hand file (MJCF) is loaded unchanged with MjSpec; its forearm stays fixed where the
    file puts it. Gravity is switched off (the only option changed); the timestep, cone and
    impratio are the hand file's. The object is added as a free body at
    `base_pose⁻¹ ∘ object_pose` in the hand file's frame (the grasp file's scene frame mapped
    back into the hand's), its mesh scaled by `object_scale`.
Object mesh
    Collision: a convex decomposition. For a mesh `DIR/NAME.obj` with parts in
    `DIR/collision/NAME/*.obj` (the YCB reference meshes) those parts are used as they are;
    otherwise the mesh is decomposed with CoACD (threshold 0.04, seed 0; cached in
    `target/hold_test_cache/`), or, with `--hull`, replaced by its convex hull. MuJoCo
    collides every part as its convex hull.
    Contact parameters: the object's geoms have priority 1, so that their parameters are used
    for hand-object contacts: sliding friction = the grasp file's `metric.friction` (μ = 0.8,
    the μ that Q was computed with), torsional 0.005 and rolling 1e-4 (unused with condim 3:
    point contacts with friction, the metric's model for torsional_friction = 0), and the
    hand's own `plastic` solref (0.005, 1) and solimp (0.5, 0.99, 1e-4).
Mass
    `NAME.json` beside the mesh (the bundled objects) gives it; otherwise the YCB published
    mass of the object (the table `YCB_MASS` below, as carried by the source models); otherwise
    500 kg/m³ × the mesh's volume. `--mass KG` overrides all. The body's inertial is explicit:
    that mass at the mesh's volume centroid (the centre of mass tendongrasp takes torques
    about), with the mesh's inertia tensor at uniform density (the full mesh, not the parts).
Servo targets and squeeze
    The trial starts from the grasp's joint values (joints the file does not name keep the
    hand file's qpos0), all velocities 0. Each position servo's target is its joint's value
    plus a squeeze; a tendon servo (Shadow `rh_A_FFJ0` ...) gets the sum of its tendon's
    joints' targets times their coefficients (J1 + J2). The squeeze moves every contact of the
    grasp file (`scores.contacts`, else `contacts`, else MuJoCo's own hand-object contacts
    within 1 mm) by `--squeeze` (3 mm) along its normal into the object: the stacked point
    Jacobians J (mj_jac at the contact points, columns of the finger and thumb joints; the
    wrist joints get no squeeze) give Δq = Jᵀ (J Jᵀ + λ² I)⁻¹ δx, λ = 1 mm (damped least squares,
    J⁺ for well-conditioned contacts). Targets are clipped to each servo's ctrlrange (so a
    joint on its range limit gets no squeeze beyond it; the servos so held are reported).
    With the Menagerie Shadow hand's gains (kp 0.4 to 1.5 N·m/rad) a 3 mm squeeze grips with
    about 1 N in all.
    `--squeeze-force F` replaces it with a balanced grip: every contact body pushes at least F
    (N) along its contacts' mean normal, plus the forces within its friction pyramid that
    cancel the net wrench on the object (non-negative least squares); joint torques Jᵀ f are
    turned into servo forces through the actuator moments (least squares, clipped to each
    forcerange) and targets = actuator length + force / kp.
Trial, per direction
    Reset to the start, with the servo targets at the grasp's joint values; ramp the squeeze in
    linearly over the first half of the settling time (`--settle`, 0.2 s; targets updated every
    10 steps) and let the contacts settle without a force for the rest of it, then apply the
    object's weight m·9.81 N at its centre of mass (`xfrc_applied`) along one scene axis
    (+x, −x, +y, −y, +z, −z, mapped into the hand's frame by base_pose's rotation) for
    `--duration` (1 s). Reset between directions.
Criteria
    A direction is held when, over the whole trial (settling included), the object's centre of
    mass never moves 5 cm or more from where it started and the object never turns 15° or more
    (checked every 10 steps; the trial stops at the first failure). A grasp is held when all six
    directions are.
Set-up diagnostics
    At the start pose (no step taken) the script reports MuJoCo's deepest hand-object
    penetration (the most negative contact `dist`, contacts found with a 1 mm margin), the
    deepest hand self-penetration, the hand bodies MuJoCo sees touching the object (dist ≤
    1 mm) and those actually in contact (dist ≤ 0), those of the grasp file's contacts that it
    does not see, and after settling the sum of the hand-object normal forces and the bodies
    still touching.

Output: a table per grasp (source and rank, Q, held per direction, the largest displacement and
rotation over the six directions, MuJoCo's start penetration and self-penetration, the file's
contact bodies actually in contact at the start, the grip force after settling, the file's
contact bodies MuJoCo does not see within 1 mm and the bodies it sees that the file does not
name) and the fraction held; `--json` prints all of it and more as JSON.
"""
import argparse
import glob
import hashlib
import json
import math
import os
import sys

import mujoco
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
CACHE = os.path.join(HERE, "..", "target", "hold_test_cache")

# YCB objects' masses (kg), as published with the YCB Object and Model Set (Calli et al. 2015)
# and carried by the models the reference meshes come from.
YCB_MASS = {
    "mustard_bottle": 0.603,
    "tomato_soup_can": 0.349,
    "banana": 0.066,
    "tennis_ball": 0.058,
    "gelatin_box": 0.097,
    "potted_meat_can": 0.370,
    "cracker_box": 0.411,
    "sugar_box": 0.514,
    "master_chef_can": 0.414,
    "power_drill": 0.895,
}
DEFAULT_DENSITY = 500.0
GRAVITY = 9.81
DIRECTIONS = [("+x", 0, 1.0), ("-x", 0, -1.0), ("+y", 1, 1.0), ("-y", 1, -1.0),
              ("+z", 2, 1.0), ("-z", 2, -1.0)]
MAX_SHIFT = 0.05
MAX_TURN = 15.0
CONTACT_TOLERANCE = 1e-3
CHECK_EVERY = 10
RAMP = 0.5  # the squeeze is ramped in over this fraction of the settling time
HINGE_SLIDE = (int(mujoco.mjtJoint.mjJNT_HINGE), int(mujoco.mjtJoint.mjJNT_SLIDE))
PLASTIC_SOLREF = [0.005, 1.0]
PLASTIC_SOLIMP = [0.5, 0.99, 0.0001, 0.5, 2.0]


# ---------------------------------------------------------------------------------------------
# Poses
# ---------------------------------------------------------------------------------------------

def quat_mul(a, b):
    w1, x1, y1, z1 = a
    w2, x2, y2, z2 = b
    return np.array([
        w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2,
        w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
        w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
        w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2,
    ])


def quat_conj(q):
    return np.array([q[0], -q[1], -q[2], -q[3]])


def quat_mat(q):
    m = np.zeros(9)
    mujoco.mju_quat2Mat(m, np.asarray(q, dtype=float))
    return m.reshape(3, 3)


def pose_of(p):
    return np.array(p["position"], dtype=float), np.array(p["quaternion"], dtype=float)


def pose_inv(pose):
    t, q = pose
    qi = quat_conj(q)
    return -quat_mat(qi) @ t, qi


def pose_mul(a, b):
    ta, qa = a
    tb, qb = b
    return ta + quat_mat(qa) @ tb, quat_mul(qa, qb)


def turn_angle(q0, q1):
    """The angle (degrees) of the rotation from q0 to q1."""
    r = quat_mul(quat_conj(q0), q1)
    w = min(1.0, abs(r[0]) / max(np.linalg.norm(r), 1e-12))
    return math.degrees(2.0 * math.acos(w))


# ---------------------------------------------------------------------------------------------
# Inputs
# ---------------------------------------------------------------------------------------------

def resolve(path, folder):
    return path if os.path.isabs(path) else os.path.normpath(os.path.join(folder, path))


def load_grasps(paths, top):
    """(grasp dict, folder its paths are relative to, source label) for every grasp given."""
    out = []
    for path in paths:
        with open(path) as f:
            doc = json.load(f)
        folder = os.path.dirname(os.path.abspath(path))
        if "grasps" in doc:
            grasps = doc["grasps"]
            if top is not None:
                grasps = grasps[:top]
            for k, g in enumerate(grasps):
                out.append((g, folder, f"{os.path.basename(path)}#{g.get('rank', k + 1)}"))
        else:
            out.append((doc, folder, os.path.basename(path)))
    return out


# ---------------------------------------------------------------------------------------------
# The object: collision parts, mass properties
# ---------------------------------------------------------------------------------------------

class ObjectAsset:
    def __init__(self, path, scale, hull, mass_override):
        import trimesh

        self.path = path
        self.scale = scale
        mesh = trimesh.load(path, force="mesh", process=True)
        mesh.apply_scale(scale)
        self.name = os.path.splitext(os.path.basename(path))[0]
        folder = os.path.dirname(path)
        # Mass properties from the full mesh at uniform density.
        if not mesh.is_watertight:
            trimesh.repair.fix_normals(mesh)
        volume = float(abs(mesh.volume))
        self.volume = volume
        self.com = np.array(mesh.center_mass, dtype=float)
        unit_inertia = np.array(mesh.moment_inertia, dtype=float) / max(mesh.mass, 1e-12)
        sidecar = os.path.join(folder, self.name + ".json")
        if mass_override is not None:
            self.mass, self.mass_source = mass_override, "--mass"
        elif os.path.isfile(sidecar) and "mass" in json.load(open(sidecar)):
            self.mass, self.mass_source = float(json.load(open(sidecar))["mass"]), f"{self.name}.json"
        elif self.name in YCB_MASS and abs(scale - 1.0) < 1e-12:
            self.mass, self.mass_source = YCB_MASS[self.name], "YCB published mass"
        else:
            self.mass = DEFAULT_DENSITY * volume
            self.mass_source = f"{DEFAULT_DENSITY:.0f} kg/m³ × volume"
        self.inertia = unit_inertia * self.mass
        # Collision parts.
        parts_dir = os.path.join(folder, "collision", self.name)
        part_files = sorted(glob.glob(os.path.join(parts_dir, "*.obj")))
        if hull:
            h = mesh.convex_hull
            self.parts = [(np.array(h.vertices), np.array(h.faces))]
            self.decomposition = "convex hull"
        elif part_files:
            self.parts = []
            for p in part_files:
                m = trimesh.load(p, force="mesh", process=True)
                m.apply_scale(scale)
                self.parts.append((np.array(m.vertices), np.array(m.faces)))
            self.decomposition = f"{len(self.parts)} convex parts from collision/{self.name}/"
        else:
            self.parts = coacd_parts(path, mesh)
            self.decomposition = f"CoACD, {len(self.parts)} convex parts"


def coacd_parts(path, mesh, threshold=0.04):
    key = hashlib.sha1(open(path, "rb").read() + repr((mesh.scale, threshold)).encode()).hexdigest()[:16]
    cache = os.path.join(CACHE, f"{os.path.splitext(os.path.basename(path))[0]}-{key}.npz")
    if os.path.isfile(cache):
        z = np.load(cache)
        return [(z[f"v{k}"], z[f"f{k}"]) for k in range(int(z["n"]))]
    import coacd

    coacd.set_log_level("error")
    parts = coacd.run_coacd(coacd.Mesh(np.array(mesh.vertices), np.array(mesh.faces)),
                            threshold=threshold, seed=0)
    parts = [(np.asarray(v, dtype=float), np.asarray(f, dtype=np.int64)) for v, f in parts]
    os.makedirs(CACHE, exist_ok=True)
    arrays = {"n": np.array(len(parts))}
    for k, (v, f) in enumerate(parts):
        arrays[f"v{k}"], arrays[f"f{k}"] = v, f
    np.savez(cache, **arrays)
    return parts


# ---------------------------------------------------------------------------------------------
# The scene
# ---------------------------------------------------------------------------------------------

class Scene:
    """The unchanged hand file plus the object as a free body; one model per hand and object."""

    def __init__(self, hand_path, obj, friction):
        spec = mujoco.MjSpec.from_file(hand_path)
        spec.option.gravity = [0.0, 0.0, 0.0]
        body = spec.worldbody.add_body(name="hold_test_object")
        body.add_freejoint(name="hold_test_object_free")
        body.explicitinertial = True
        body.mass = obj.mass
        body.ipos = obj.com
        body.fullinertia = [obj.inertia[0, 0], obj.inertia[1, 1], obj.inertia[2, 2],
                            obj.inertia[0, 1], obj.inertia[0, 2], obj.inertia[1, 2]]
        for k, (v, f) in enumerate(obj.parts):
            mesh = spec.add_mesh(name=f"hold_test_part{k}")
            mesh.uservert = np.asarray(v, dtype=float).ravel().tolist()
            mesh.userface = np.asarray(f, dtype=np.int64).ravel().tolist()
            mesh.inertia = mujoco.mjtMeshInertia.mjMESH_INERTIA_SHELL
            g = body.add_geom(name=f"hold_test_part{k}", type=mujoco.mjtGeom.mjGEOM_MESH,
                              meshname=f"hold_test_part{k}")
            g.friction = [friction, 0.005, 0.0001]
            g.priority = 1
            g.condim = 3
            g.solref = PLASTIC_SOLREF
            g.solimp = PLASTIC_SOLIMP
            g.density = 0.0
        self.model = spec.compile()
        self.data = mujoco.MjData(self.model)
        m = self.model
        self.body = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, "hold_test_object")
        joint = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, "hold_test_object_free")
        self.obj_qpos = int(m.jnt_qposadr[joint])
        self.obj_dof = int(m.jnt_dofadr[joint])
        self.obj_geoms = set(int(g) for g in np.nonzero(m.geom_bodyid == self.body)[0])
        self.joint_names = {mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_JOINT, j): j
                            for j in range(m.njnt) if j != joint}
        # Finger and thumb dofs: hinge/slide joints other than the wrist's (WRJ) and the object's.
        self.squeeze_dofs = [int(m.jnt_dofadr[j]) for name, j in self.joint_names.items()
                             if int(m.jnt_type[j]) in HINGE_SLIDE and "WRJ" not in name.upper()]


def hand_qpos(scene, grasp):
    q = scene.model.qpos0.copy()
    for name, v in grasp["joints"].items():
        if name not in scene.joint_names:
            raise ValueError(f"joint {name} is not in the hand file")
        j = scene.joint_names[name]
        q[scene.model.jnt_qposadr[j]] = v
    return q


def contacts_in_hand_frame(grasp, base_inv):
    """The grasp file's contacts (body, point, normal into the object) in the hand's frame."""
    src = (grasp.get("scores") or {}).get("contacts") or grasp.get("contacts") or []
    out = []
    for c in src:
        p = base_inv[0] + quat_mat(base_inv[1]) @ np.array(c["point"], dtype=float)
        n = quat_mat(base_inv[1]) @ np.array(c["normal"], dtype=float)
        out.append((c["body"], p, n / max(np.linalg.norm(n), 1e-12)))
    return out


def mujoco_contacts(scene, margin):
    """Hand-object and hand-hand contacts at the current qpos: [(hand body, dist, pos, normal
    into the object)], deepest self-penetration (m, ≥ 0)."""
    m, d = scene.model, scene.data
    saved = m.geom_margin.copy()
    for g in scene.obj_geoms:
        m.geom_margin[g] = margin
    mujoco.mj_forward(m, d)
    hand_obj, self_pen = [], 0.0
    for c in d.contact[: d.ncon]:
        g1, g2 = int(c.geom1), int(c.geom2)
        in1, in2 = g1 in scene.obj_geoms, g2 in scene.obj_geoms
        if in1 != in2:
            hg = g2 if in1 else g1
            body = mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_BODY, int(m.geom_bodyid[hg]))
            # frame[0:3] points from geom1 to geom2.
            n = np.array(c.frame[:3]) * (1.0 if in2 else -1.0)
            hand_obj.append((body, float(c.dist), np.array(c.pos), n))
        elif not in1 and not in2 and c.dist < 0:
            self_pen = max(self_pen, -float(c.dist))
    m.geom_margin[:] = saved
    mujoco.mj_forward(m, d)
    return hand_obj, self_pen


def squeeze_targets(scene, q, contacts, squeeze):
    """Servo targets: q plus the damped least-squares joint step that moves every contact by
    `squeeze` along its normal; tendon servos get their tendon's length at the targets."""
    m, d = scene.model, scene.data
    d.qpos[:] = q
    mujoco.mj_kinematics(m, d)
    mujoco.mj_comPos(m, d)
    dq = np.zeros(m.nv)
    rows, rhs = [], []
    for body, p, n in contacts:
        b = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, body)
        if b < 0:
            continue
        jacp = np.zeros((3, m.nv))
        mujoco.mj_jac(m, d, jacp, None, p, b)
        rows.append(jacp[:, scene.squeeze_dofs])
        rhs.append(squeeze * n)
    if rows and squeeze > 0:
        J = np.vstack(rows)
        dx = np.concatenate(rhs)
        lam2 = 1e-3 ** 2
        step = J.T @ np.linalg.solve(J @ J.T + lam2 * np.eye(J.shape[0]), dx)
        dq[scene.squeeze_dofs] = step
    target_q = q.copy()
    # Hinge/slide joints: one qpos per dof.
    for name, j in scene.joint_names.items():
        if int(m.jnt_type[j]) in HINGE_SLIDE:
            target_q[m.jnt_qposadr[j]] += dq[m.jnt_dofadr[j]]
    ctrl = np.zeros(m.nu)
    for a in range(m.nu):
        trn = int(m.actuator_trntype[a])
        tid = m.actuator_trnid[a, 0]
        if trn == int(mujoco.mjtTrn.mjTRN_JOINT):
            ctrl[a] = target_q[m.jnt_qposadr[tid]]
        elif trn == int(mujoco.mjtTrn.mjTRN_TENDON):
            adr, num = m.tendon_adr[tid], m.tendon_num[tid]
            length = 0.0
            for w in range(adr, adr + num):
                if int(m.wrap_type[w]) != int(mujoco.mjtWrap.mjWRAP_JOINT):
                    raise ValueError("only fixed tendons are supported for tendon servos")
                length += m.wrap_prm[w] * target_q[m.jnt_qposadr[m.wrap_objid[w]]]
            ctrl[a] = length
        else:
            raise ValueError(f"actuator {a}: transmission type {trn} is not supported")
        if m.actuator_ctrllimited[a]:
            lo, hi = m.actuator_ctrlrange[a]
            ctrl[a] = min(max(ctrl[a], lo), hi)
    return ctrl, float(np.linalg.norm(dq))


def nnls(A, b, iterations=500):
    """min ‖A x − b‖ subject to x ≥ 0 (Lawson and Hanson's active-set method)."""
    n = A.shape[1]
    x = np.zeros(n)
    passive = np.zeros(n, dtype=bool)
    w = A.T @ (b - A @ x)
    for _ in range(iterations):
        if passive.all() or w[~passive].max(initial=0.0) <= 1e-12:
            break
        j = int(np.argmax(np.where(passive, -np.inf, w)))
        passive[j] = True
        while True:
            z = np.zeros(n)
            z[passive] = np.linalg.lstsq(A[:, passive], b, rcond=None)[0]
            if (z[passive] > 0).all():
                x = z
                break
            neg = passive & (z <= 0)
            alpha = np.min(x[neg] / (x[neg] - z[neg]))
            x = x + alpha * (z - x)
            passive &= x > 1e-12
        w = A.T @ (b - A @ x)
    return x


def force_squeeze_targets(scene, q, contacts, force, com, friction, sides=8):
    """Servo targets for a balanced grip: every contact body pushes at least `force` (N) along
    its contacts' mean normal, plus the forces within its friction pyramid (μ, 8 edges) that
    make the contact forces' net wrench about the object's centre of mass `com` smallest
    (non-negative least squares; the wrench left is reported). Joint torques τ = Σ Jᵀ f over
    the finger and thumb joints, actuator forces u = argmin ‖Aᵀ u − τ‖ (A the actuator
    moments), clipped to each forcerange; targets = actuator length + u / kp, clipped to the
    ctrlrange. Returns (targets, net wrench norm left, largest |u| / forcerange)."""
    m, d = scene.model, scene.data
    d.qpos[:] = q
    d.qvel[:] = 0
    mujoco.mj_forward(m, d)
    groups = {}
    for body, p, n in contacts:
        groups.setdefault(body, []).append((p, n))
    bodies, points, normals, edges = [], [], [], []
    for body, items in groups.items():
        b = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, body)
        if b < 0:
            continue
        p = np.mean([x[0] for x in items], axis=0)
        n = np.sum([x[1] for x in items], axis=0)
        n /= max(np.linalg.norm(n), 1e-12)
        a = np.eye(3)[int(np.argmin(np.abs(n)))]
        t1 = np.cross(n, a)
        t1 /= np.linalg.norm(t1)
        t2 = np.cross(n, t1)
        for k in range(sides):
            th = 2 * math.pi * k / sides
            edges.append((len(bodies), n + friction * (math.cos(th) * t1 + math.sin(th) * t2)))
        bodies.append(b)
        points.append(p)
        normals.append(n)
    if not bodies:
        return squeeze_targets(scene, q, [], 0.0)[0], 0.0, 0.0

    def wrench(i, f):
        return np.concatenate([f, np.cross(points[i] - com, f)])

    w0 = sum(wrench(i, force * normals[i]) for i in range(len(bodies)))
    E = np.array([wrench(i, e) for i, e in edges]).T
    lam = nnls(E, -w0)
    residual = float(np.linalg.norm(w0 + E @ lam))
    forces = [force * normals[i] for i in range(len(bodies))]
    for (i, e), l in zip(edges, lam):
        forces[i] = forces[i] + l * e
    tau = np.zeros(m.nv)
    for i, b in enumerate(bodies):
        jacp = np.zeros((3, m.nv))
        mujoco.mj_jac(m, d, jacp, None, points[i], b)
        tau += jacp.T @ forces[i]
    dofs = scene.squeeze_dofs
    moment = np.zeros((m.nu, m.nv))
    mujoco.mju_sparse2dense(moment, d.actuator_moment, d.moment_rownnz, d.moment_rowadr,
                            d.moment_colind)
    u = np.linalg.lstsq(moment[:, dofs].T, tau[dofs], rcond=None)[0]
    ctrl = np.zeros(m.nu)
    load = 0.0
    for a in range(m.nu):
        if m.actuator_forcelimited[a]:
            lo, hi = m.actuator_forcerange[a]
            load = max(load, abs(u[a]) / max(abs(lo) if u[a] < 0 else abs(hi), 1e-12))
            u[a] = min(max(u[a], lo), hi)
        kp = m.actuator_gainprm[a, 0]
        ctrl[a] = d.actuator_length[a] + (u[a] / kp if kp > 0 else 0.0)
        if m.actuator_ctrllimited[a]:
            lo, hi = m.actuator_ctrlrange[a]
            ctrl[a] = min(max(ctrl[a], lo), hi)
    return ctrl, residual, load


def run_trial(scene, q0, ctrl0, ctrl, force, settle, duration):
    """One direction: {held, max_shift m, max_turn deg, failed_in ("settle", "force" or None),
    settle_shift m, settle_turn deg}, and the grip after settling: (sum of hand-object normal
    forces N, hand bodies touching), or the grip when it failed while settling."""
    m, d = scene.model, scene.data
    mujoco.mj_resetData(m, d)
    d.qpos[:] = q0
    d.qvel[:] = 0
    d.ctrl[:] = ctrl0
    mujoco.mj_forward(m, d)
    c0 = d.xipos[scene.body].copy()
    r0 = d.xquat[scene.body].copy()
    dt = m.opt.timestep
    settle_steps = int(round(settle / dt))
    total = settle_steps + int(round(duration / dt))
    out = {"held": True, "max_shift": 0.0, "max_turn": 0.0, "failed_in": None,
           "settle_shift": None, "settle_turn": None}
    grip = None
    step = 0
    while step < total:
        if step == settle_steps:
            grip = grip_state(scene)
            out["settle_shift"] = float(np.linalg.norm(d.xipos[scene.body] - c0))
            out["settle_turn"] = turn_angle(r0, d.xquat[scene.body])
            d.xfrc_applied[scene.body, :3] = force
        ramp = min(1.0, step * dt / (RAMP * settle)) if settle > 0 else 1.0
        d.ctrl[:] = ctrl0 + ramp * (ctrl - ctrl0)
        n = min(CHECK_EVERY, (settle_steps if step < settle_steps else total) - step)
        mujoco.mj_step(m, d, nstep=n)
        step += n
        phase = "settle" if step <= settle_steps else "force"
        if not np.all(np.isfinite(d.qpos)):
            out.update(held=False, max_shift=float("inf"), max_turn=float("inf"), failed_in=phase)
            break
        shift = float(np.linalg.norm(d.xipos[scene.body] - c0))
        turn = turn_angle(r0, d.xquat[scene.body])
        out["max_shift"] = max(out["max_shift"], shift)
        out["max_turn"] = max(out["max_turn"], turn)
        if out["max_shift"] >= MAX_SHIFT or out["max_turn"] >= MAX_TURN:
            out.update(held=False, failed_in=phase)
            break
    if grip is None:
        grip = grip_state(scene)
        out["settle_shift"] = float(np.linalg.norm(d.xipos[scene.body] - c0))
        out["settle_turn"] = turn_angle(r0, d.xquat[scene.body])
    return out, grip


def grip_state(scene):
    """The sum of the hand-object contacts' normal forces (N) and the hand bodies touching."""
    m, d = scene.model, scene.data
    f6 = np.zeros(6)
    total, bodies = 0.0, set()
    for i in range(d.ncon):
        c = d.contact[i]
        g1, g2 = int(c.geom1), int(c.geom2)
        if (g1 in scene.obj_geoms) != (g2 in scene.obj_geoms):
            mujoco.mj_contactForce(m, d, i, f6)
            total += f6[0]
            hg = g2 if g1 in scene.obj_geoms else g1
            bodies.add(mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_BODY, int(m.geom_bodyid[hg])))
    return float(total), sorted(bodies)


def test_grasp(grasp, folder, args, scenes, objects):
    hand_path = resolve(grasp["hand"], folder)
    obj_path = resolve(grasp["object"], folder)
    scale = float(grasp.get("object_scale", 1.0))
    friction = float((grasp.get("metric") or {}).get("friction", 0.8))
    okey = (obj_path, scale)
    if okey not in objects:
        objects[okey] = ObjectAsset(obj_path, scale, args.hull, args.mass)
    obj = objects[okey]
    skey = (hand_path, okey, friction)
    if skey not in scenes:
        scenes[skey] = Scene(hand_path, obj, friction)
    scene = scenes[skey]
    m, d = scene.model, scene.data
    base = pose_of(grasp["base_pose"])
    base_inv = pose_inv(base)
    obj_in_hand = pose_mul(base_inv, pose_of(grasp.get("object_pose") or
                                             {"position": [0, 0, 0], "quaternion": [1, 0, 0, 0]}))
    q0 = hand_qpos(scene, grasp)
    q0[scene.obj_qpos:scene.obj_qpos + 3] = obj_in_hand[0]
    q0[scene.obj_qpos + 3:scene.obj_qpos + 7] = obj_in_hand[1] / np.linalg.norm(obj_in_hand[1])
    mujoco.mj_resetData(m, d)
    d.qpos[:] = q0
    seen, self_pen = mujoco_contacts(scene, CONTACT_TOLERANCE)
    pen = max([0.0] + [-c[1] for c in seen])
    touching = sorted({c[0] for c in seen if c[1] <= CONTACT_TOLERANCE})
    in_contact = sorted({c[0] for c in seen if c[1] <= 0.0})
    contacts = contacts_in_hand_frame(grasp, base_inv)
    if not contacts:
        contacts = [(b, p, n) for b, dist, p, n in seen if dist <= CONTACT_TOLERANCE]
    file_bodies = sorted({c[0] for c in contacts})
    missed = [b for b in file_bodies if b not in touching]
    extra = [b for b in touching if b not in file_bodies]
    ctrl0, _ = squeeze_targets(scene, q0, contacts, 0.0)
    ctrl, dq_norm = squeeze_targets(scene, q0, contacts, args.squeeze)
    squeeze_residual = squeeze_load = None
    if args.squeeze_force is not None:
        com = obj_in_hand[0] + quat_mat(obj_in_hand[1]) @ obj.com
        ctrl, squeeze_residual, squeeze_load = force_squeeze_targets(
            scene, q0, contacts, args.squeeze_force, com, friction)
        dq_norm = None
    clipped = [mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_ACTUATOR, a) for a in range(m.nu)
               if m.actuator_ctrllimited[a] and abs(ctrl[a] - ctrl0[a]) < 1e-9
               and (ctrl[a] <= m.actuator_ctrlrange[a, 0] + 1e-9
                    or ctrl[a] >= m.actuator_ctrlrange[a, 1] - 1e-9)]
    rot = quat_mat(base_inv[1])
    weight = obj.mass * GRAVITY
    directions = []
    for label, axis, sign in DIRECTIONS:
        e = np.zeros(3)
        e[axis] = sign
        trial, grip = run_trial(scene, q0, ctrl0, ctrl, weight * (rot @ e), args.settle, args.duration)
        directions.append({"direction": label, **trial})
    at_limit = []
    for name, j in scene.joint_names.items():
        if m.jnt_limited[j] and int(m.jnt_type[j]) in HINGE_SLIDE:
            v = q0[m.jnt_qposadr[j]]
            lo, hi = m.jnt_range[j]
            if v <= lo + 1e-6 or v >= hi - 1e-6:
                at_limit.append(name)
    scores = grasp.get("scores") or {}
    return {
        "rank": grasp.get("rank"),
        "grasp_type": grasp.get("grasp_type"),
        "quality": scores.get("quality"),
        "object": os.path.basename(obj_path),
        "mass": obj.mass,
        "held": all(x["held"] for x in directions),
        "directions": directions,
        "max_shift": max(x["max_shift"] for x in directions),
        "max_turn": max(x["max_turn"] for x in directions),
        "settle_shift": directions[0]["settle_shift"],
        "settle_turn": directions[0]["settle_turn"],
        "failed_in_settle": directions[0]["failed_in"] == "settle",
        "file_penetration": scores.get("penetration"),
        "mujoco_penetration": pen,
        "mujoco_self_penetration": self_pen,
        "mujoco_touching": touching,
        "mujoco_in_contact": in_contact,
        "file_contact_bodies": file_bodies,
        "missed_by_mujoco": missed,
        "extra_in_mujoco": extra,
        "squeeze_joint_step": dq_norm,
        "grip_force_after_settle": grip[0],
        "touching_after_settle": grip[1],
        "weight": weight,
        "joints_at_limit": at_limit,
        "servos_held_at_ctrlrange": clipped,
        "squeeze_wrench_left": squeeze_residual,
        "squeeze_servo_load": squeeze_load,
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("inputs", nargs="+", help="synthesis outputs, grasp files or {\"grasps\": [...]}")
    ap.add_argument("--top", type=int, default=10, help="grasps of each synthesis output (default 10)")
    ap.add_argument("--all", action="store_true", help="every grasp of each input, not the top")
    ap.add_argument("--squeeze", type=float, default=3.0, help="squeeze per contact (mm, default 3)")
    ap.add_argument("--squeeze-force", type=float, default=None,
                    help="instead of --squeeze: servo targets for a balanced grip in which each "
                         "contact body pushes at least this force (N) along its normal")
    ap.add_argument("--settle", type=float, default=0.2, help="settling time before the force (s)")
    ap.add_argument("--duration", type=float, default=1.0, help="time the force acts (s)")
    ap.add_argument("--mass", type=float, default=None, help="object mass (kg) for every object")
    ap.add_argument("--hull", action="store_true", help="collide the object as its convex hull")
    ap.add_argument("--json", action="store_true", help="machine-readable output")
    args = ap.parse_args()
    args.squeeze *= 1e-3
    grasps = load_grasps(args.inputs, None if args.all else args.top)
    scenes, objects, results = {}, {}, []
    for g, folder, label in grasps:
        try:
            r = test_grasp(g, folder, args, scenes, objects)
        except Exception as e:  # a grasp that cannot be set up is reported, not skipped
            r = {"rank": g.get("rank"), "quality": (g.get("scores") or {}).get("quality"),
                 "held": False, "error": str(e)}
        r["source"] = label
        results.append(r)
        if not args.json:
            print_row(r, len(results) == 1)
    held = sum(r["held"] for r in results)
    summary = {
        "grasps": len(results),
        "held": held,
        "fraction_held": held / len(results) if results else None,
        "protocol": {"squeeze_m": args.squeeze, "squeeze_force_n": args.squeeze_force,
                     "settle_s": args.settle,
                     "duration_s": args.duration, "max_shift_m": MAX_SHIFT,
                     "max_turn_deg": MAX_TURN, "force": "m*9.81 N along ±x, ±y, ±z of the scene"},
        "objects": [{"path": o.path, "scale": o.scale, "mass": o.mass, "mass_source": o.mass_source,
                     "collision": o.decomposition, "volume": o.volume} for o in objects.values()],
    }
    if args.json:
        print(json.dumps({"summary": summary, "results": results}, indent=1))
    else:
        for o in summary["objects"]:
            print(f"object {os.path.basename(o['path'])}: {o['mass']:.3f} kg ({o['mass_source']}), "
                  f"collision {o['collision']}")
        squeeze = (f"{args.squeeze_force:g} N per contact body" if args.squeeze_force is not None
                   else f"{args.squeeze * 1e3:g} mm")
        print(f"held {held}/{len(results)} = {100.0 * summary['fraction_held']:.0f} % "
              f"(squeeze {squeeze}, settle {args.settle:g} s, "
              f"force m·g for {args.duration:g} s per direction)")


def print_row(r, header):
    if header:
        print(f"{'source':<28} {'Q':>8}  +x -x +y -y +z -z  {'shift mm':>8} {'turn °':>7} "
              f"{'pen mm':>6} {'self':>5} {'touch':>5} {'grip N':>6}  held  missed / extra bodies")
    if "error" in r:
        print(f"{r['source']:<28} {r['quality'] or 0:>8.4f}  error: {r['error']}")
        return
    marks = "  ".join("H" if x["held"] else "." for x in r["directions"])
    touch = f"{len(r['mujoco_in_contact'])}/{len(r['file_contact_bodies'])}"
    print(f"{r['source']:<28} {r['quality'] or 0:>8.4f}  {marks}  {1e3 * r['max_shift']:>8.1f} "
          f"{r['max_turn']:>7.1f} {1e3 * r['mujoco_penetration']:>6.2f} "
          f"{1e3 * r['mujoco_self_penetration']:>5.2f} {touch:>5} "
          f"{r['grip_force_after_settle']:>6.2f}  {'yes ' if r['held'] else 'no  '}  "
          f"{','.join(x.replace('rh_', '') for x in r['missed_by_mujoco']) or '-'} / "
          f"{','.join(x.replace('rh_', '') for x in r['extra_in_mujoco']) or '-'}")
    sys.stdout.flush()


if __name__ == "__main__":
    main()
