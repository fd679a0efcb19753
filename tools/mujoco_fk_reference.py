#!/usr/bin/env python3
"""Writes tests/data/mujoco_fk_reference.json: MuJoCo's own forward kinematics (xpos, xquat of
every named body, site_xpos/site_xmat of every named site) for the reference hand models at
seeded random joint values, so that the Rust tests check the MJCF loader and FK against MuJoCo
without Python.

    pip install mujoco && python3 tools/mujoco_fk_reference.py
"""
import json
import os
import random

import mujoco
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
SHARED = os.path.join(HERE, "..", "..", "shared", "reference")
MODELS = [
    "mujoco_menagerie/shadow_hand/right_hand.xml",
    "mujoco_menagerie/shadow_hand/left_hand.xml",
    "mujoco_menagerie/wonik_allegro/right_hand.xml",
    "mujoco_menagerie/wonik_allegro/left_hand.xml",
    "myo_sim/hand/myohand.xml",
]
# The project's own hands, relative to the project's folder.
BUNDLED = ["hands/shadow_hand.xml", "hands/human_hand.xml"]
CONFIGS = 4


def main():
    rng = random.Random(2006)
    out = {"mujoco": mujoco.__version__, "models": []}
    for rel, path in [(r, os.path.join(SHARED, r)) for r in MODELS] + \
            [(r, os.path.join(HERE, "..", r)) for r in BUNDLED]:
        m = mujoco.MjModel.from_xml_path(path)
        d = mujoco.MjData(m)
        configs = []
        for _ in range(CONFIGS):
            d.qpos[:] = m.qpos0
            joints = {}
            for j in range(m.njnt):
                if int(m.jnt_type[j]) not in (int(mujoco.mjtJoint.mjJNT_HINGE), int(mujoco.mjtJoint.mjJNT_SLIDE)):
                    continue
                lo, hi = (m.jnt_range[j] if m.jnt_limited[j] else (-1.0, 1.0))
                v = rng.uniform(lo, hi)
                d.qpos[m.jnt_qposadr[j]] = v
                joints[mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_JOINT, j)] = v
            mujoco.mj_kinematics(m, d)
            bodies = {}
            for b in range(m.nbody):
                name = mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_BODY, b)
                if name:
                    bodies[name] = {"pos": d.xpos[b].tolist(), "quat": d.xquat[b].tolist()}
            sites = {}
            # Every site would make MyoHand's file large (328 tendon path sites): every 8th.
            for s in range(0, m.nsite, 1 if m.nsite <= 40 else 8):
                name = mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_SITE, s)
                if name:
                    q = np.zeros(4)
                    mujoco.mju_mat2Quat(q, d.site_xmat[s])
                    sites[name] = {"pos": d.site_xpos[s].tolist(), "quat": q.tolist()}
            geoms = []
            rank = {}
            for g in range(m.ngeom):
                b = int(m.geom_bodyid[g])
                body = mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_BODY, b)
                k = rank.get(b, 0)
                rank[b] = k + 1
                q = np.zeros(4)
                mujoco.mju_mat2Quat(q, d.geom_xmat[g])
                entry = {"body": body, "rank": k, "type": int(m.geom_type[g]),
                         "size": m.geom_size[g].tolist(), "pos": d.geom_xpos[g].tolist(), "quat": q.tolist(),
                         "collision": bool(m.geom_contype[g] or m.geom_conaffinity[g])}
                if m.geom_type[g] == mujoco.mjtGeom.mjGEOM_MESH:
                    mid = m.geom_dataid[g]
                    verts = m.mesh_vert[m.mesh_vertadr[mid]:m.mesh_vertadr[mid] + m.mesh_vertnum[mid]]
                    world = d.geom_xpos[g] + verts @ d.geom_xmat[g].reshape(3, 3).T
                    entry["aabb"] = [world.min(axis=0).tolist(), world.max(axis=0).tolist()]
                geoms.append(entry)
            config = {"joints": joints, "bodies": bodies, "sites": sites,
                      "geoms": geoms if not configs else []}
            if m.ntendon and any(m.wrap_type[m.tendon_adr[t]] != mujoco.mjtWrap.mjWRAP_JOINT
                                 for t in range(m.ntendon)):
                # Spatial tendons: their moment arms change with the pose.
                mujoco.mj_fwdPosition(m, d)
                moment = np.zeros((m.nu, m.nv))
                mujoco.mju_sparse2dense(moment, d.actuator_moment, d.moment_rownnz,
                                        d.moment_rowadr, d.moment_colind)
                config["actuator_moment"] = moment.tolist()
            configs.append(config)
        # Actuator moments (nu × nv) and force ranges at the last configuration.
        mujoco.mj_fwdPosition(m, d)
        moment = np.zeros((m.nu, m.nv))
        mujoco.mju_sparse2dense(moment, d.actuator_moment, d.moment_rownnz, d.moment_rowadr, d.moment_colind)
        actuators = []
        for a in range(m.nu):
            actuators.append({
                "name": mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_ACTUATOR, a),
                "moment": moment[a].tolist(),
                "forcerange": m.actuator_forcerange[a].tolist() if m.actuator_forcelimited[a] else None,
                "muscle_force": float(m.actuator_gainprm[a, 2])
                if m.actuator_dyntype[a] == mujoco.mjtDyn.mjDYN_MUSCLE else None,
                "spatial": bool(m.actuator_trntype[a] == mujoco.mjtTrn.mjTRN_TENDON
                                and m.tendon_num[m.actuator_trnid[a, 0]] > 0
                                and m.wrap_type[m.tendon_adr[m.actuator_trnid[a, 0]]] != mujoco.mjtWrap.mjWRAP_JOINT),
            })
        out["models"].append({"file": rel, "bundled": rel in BUNDLED, "nq": int(m.nq), "nv": int(m.nv), "configs": configs,
                              "actuators": actuators})
    path = os.path.join(HERE, "..", "tests", "data", "mujoco_fk_reference.json")
    with open(path, "w") as f:
        json.dump(out, f)
        f.write("\n")


if __name__ == "__main__":
    main()
