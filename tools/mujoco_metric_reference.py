#!/usr/bin/env python3
"""Writes tests/data/mujoco_metric_reference.json: MuJoCo's own contact Jacobians (mj_jac) and
actuator moments (actuator_moment) of the Menagerie Shadow hand at seeded random poses, for
contacts at fixed points of its distal bodies, so that the Rust tests can build the metric's
LP from MuJoCo's numbers alone (the file's actuators and force ranges, nothing else) and check
that `score` gives the same α on every direction, poses with J1 > J2 included.

    pip install mujoco && python3 tools/mujoco_metric_reference.py
"""
import json
import os
import random

import mujoco
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
SHARED = os.path.join(HERE, "..", "..", "shared", "reference")
MODEL = "mujoco_menagerie/shadow_hand/right_hand.xml"
POSES = 6
# Contacts: a point fixed to a distal body (in the body's frame, m) and a unit normal in the
# world frame chosen at the pose (towards the contacts' centroid, the way a pinch pushes).
CONTACTS = [
    ("rh_ffdistal", [0.0, -0.007, 0.014]),
    ("rh_thdistal", [0.0, -0.007, 0.014]),
    ("rh_mfdistal", [0.0, -0.007, 0.014]),
]


def main():
    rng = random.Random(2006)
    m = mujoco.MjModel.from_xml_path(os.path.join(SHARED, MODEL))
    d = mujoco.MjData(m)
    dof_joints = []
    for v in range(m.nv):
        dof_joints.append(mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_JOINT, int(m.dof_jntid[v])))
    poses = []
    for k in range(POSES):
        d.qpos[:] = m.qpos0
        joints = {}
        for j in range(m.njnt):
            lo, hi = m.jnt_range[j]
            v = rng.uniform(lo, hi)
            name = mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_JOINT, j)
            joints[name] = v
        # Half of the poses put each coupled finger past J1 = J2 (J1 > J2), the others below.
        for f in ["FF", "MF", "RF", "LF"]:
            j1, j2 = joints[f"rh_{f}J1"], joints[f"rh_{f}J2"]
            lo, hi = sorted([j1, j2])
            joints[f"rh_{f}J1"], joints[f"rh_{f}J2"] = (hi, lo) if k % 2 == 0 else (lo, hi)
        for name, v in joints.items():
            d.qpos[m.jnt_qposadr[mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, name)]] = v
        mujoco.mj_fwdPosition(m, d)
        points = []
        for body, local in CONTACTS:
            b = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, body)
            points.append(d.xpos[b] + d.xmat[b].reshape(3, 3) @ np.array(local))
        centroid = np.mean(points, axis=0)
        contacts = []
        for (body, _), p in zip(CONTACTS, points):
            b = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, body)
            jacp = np.zeros((3, m.nv))
            mujoco.mj_jac(m, d, jacp, None, p, b)
            n = centroid - p
            contacts.append({"body": body, "point": p.tolist(),
                             "normal": (n / np.linalg.norm(n)).tolist(),
                             "jacobian": jacp.tolist()})
        moment = np.zeros((m.nu, m.nv))
        mujoco.mju_sparse2dense(moment, d.actuator_moment, d.moment_rownnz,
                                d.moment_rowadr, d.moment_colind)
        poses.append({"joints": joints, "contacts": contacts,
                      "actuator_moment": moment.tolist()})
    actuators = []
    for a in range(m.nu):
        actuators.append({
            "name": mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_ACTUATOR, a),
            "forcerange": m.actuator_forcerange[a].tolist() if m.actuator_forcelimited[a] else None,
        })
    out = {"mujoco": mujoco.__version__, "file": MODEL, "dof_joints": dof_joints,
           "actuators": actuators, "poses": poses}
    path = os.path.join(HERE, "..", "tests", "data", "mujoco_metric_reference.json")
    with open(path, "w") as f:
        json.dump(out, f)
        f.write("\n")


if __name__ == "__main__":
    main()
