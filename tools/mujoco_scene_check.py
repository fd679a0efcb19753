#!/usr/bin/env python3
"""Loads a scene written by `tendongrasp export --mjcf` in MuJoCo and reports, as JSON, what the
tests compare: the bodies' poses at the keyframe and how the object moves when simulated.

    pip install mujoco
    python3 tools/mujoco_scene_check.py SCENE.xml [--duration 1.0] [--key grasp]

Output (stdout, JSON):
    mujoco          MuJoCo's version
    nq, nu, nkey    the model's sizes
    bodies          {name: {"position": [x, y, z], "quaternion": [w, x, y, z]}} of every named
                    body after mj_resetDataKeyframe + mj_forward, in MuJoCo's world frame (the
                    hand file's)
    base_pose       the scene's custom numeric tendongrasp_base_pose (7 numbers), if any
    object_shift    the largest distance (m) the object's body frame moves from where the
                    keyframe puts it, over `--duration` seconds of simulation with no applied
                    force (checked every step)
    object_turn     the largest rotation (degrees) of the object over the same time
    grip_force      the sum of the normal forces (N) of the contacts between the object and
                    the hand at the end
    object_contacts the hand bodies touching the object at the end
    finite          whether the state stayed finite
"""
import argparse
import json
import math

import mujoco
import numpy as np

OBJECT = "tendongrasp_object"


def turn(q0, q1):
    r = np.zeros(4)
    q0c = np.array([q0[0], -q0[1], -q0[2], -q0[3]])
    mujoco.mju_mulQuat(r, q0c, q1)
    w = min(1.0, abs(r[0]) / max(np.linalg.norm(r), 1e-300))
    return math.degrees(2.0 * math.acos(w))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("scene")
    ap.add_argument("--duration", type=float, default=1.0)
    ap.add_argument("--key", default="grasp")
    args = ap.parse_args()
    m = mujoco.MjModel.from_xml_path(args.scene)
    d = mujoco.MjData(m)
    key = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_KEY, args.key)
    if key < 0:
        raise SystemExit(f"{args.scene}: no keyframe named {args.key}")
    mujoco.mj_resetDataKeyframe(m, d, key)
    mujoco.mj_forward(m, d)
    bodies = {}
    for b in range(m.nbody):
        name = mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_BODY, b)
        if name:
            bodies[name] = {"position": d.xpos[b].tolist(), "quaternion": d.xquat[b].tolist()}
    base = None
    n = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_NUMERIC, "tendongrasp_base_pose")
    if n >= 0:
        adr, size = m.numeric_adr[n], m.numeric_size[n]
        base = m.numeric_data[adr:adr + size].tolist()
    obj = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, OBJECT)
    p0, q0 = d.xpos[obj].copy(), d.xquat[obj].copy()
    shift, rotation, finite = 0.0, 0.0, True
    for _ in range(int(round(args.duration / m.opt.timestep))):
        mujoco.mj_step(m, d)
        if not np.all(np.isfinite(d.qpos)):
            finite = False
            break
        shift = max(shift, float(np.linalg.norm(d.xpos[obj] - p0)))
        rotation = max(rotation, turn(q0, d.xquat[obj]))
    grip, touching = 0.0, set()
    f6 = np.zeros(6)
    for i in range(d.ncon):
        c = d.contact[i]
        b1, b2 = int(m.geom_bodyid[c.geom1]), int(m.geom_bodyid[c.geom2])
        if (b1 == obj) != (b2 == obj):
            mujoco.mj_contactForce(m, d, i, f6)
            grip += float(f6[0])
            touching.add(mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_BODY, b2 if b1 == obj else b1))
    print(json.dumps({
        "mujoco": mujoco.__version__,
        "nq": int(m.nq), "nu": int(m.nu), "nkey": int(m.nkey),
        "bodies": bodies,
        "base_pose": base,
        "object_shift": shift,
        "object_turn": rotation,
        "grip_force": grip,
        "object_contacts": sorted(touching),
        "finite": finite,
    }))


if __name__ == "__main__":
    main()
