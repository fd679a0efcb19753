#!/usr/bin/env python3
"""Times MuJoCo's mj_kinematics + 5 fingertip mj_jac on a Shadow Hand model, per call (median
of 20 batches of 2000 calls), to compare with `cargo bench --bench hand`. The model is the
Menagerie Shadow Hand, or the file given as the argument (e.g. hands/shadow_hand.xml).

    pip install mujoco && python3 tools/mujoco_kinematics_timing.py [MODEL.xml]
"""
import os
import statistics
import sys
import time

import mujoco
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
FILE = sys.argv[1] if len(sys.argv) > 1 else os.path.join(
    HERE, "..", "..", "shared", "reference", "mujoco_menagerie", "shadow_hand", "right_hand.xml")

m = mujoco.MjModel.from_xml_path(FILE)
d = mujoco.MjData(m)
tips = [mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, n)
        for n in ["rh_ffdistal", "rh_mfdistal", "rh_rfdistal", "rh_lfdistal", "rh_thdistal"]]
jacp = np.zeros((3, m.nv))
batches = []
for _ in range(20):
    start = time.perf_counter()
    for k in range(2000):
        d.qpos[:] = m.jnt_range[:, 0] + (m.jnt_range[:, 1] - m.jnt_range[:, 0]) * ((k % 10) / 10.0)
        mujoco.mj_kinematics(m, d)
        for t in tips:
            mujoco.mj_jac(m, d, jacp, None, d.xpos[t], t)
    batches.append((time.perf_counter() - start) / 2000)
print(f"mj_kinematics + 5 mj_jac: {statistics.median(batches) * 1e6:.2f} us per call (Python loop included)")

# The Python cost of one binding call, from a call that does almost nothing (mju_zero on 3
# numbers), so that MuJoCo's own time can be estimated: the loop makes 7 such calls (qpos
# assignment, mj_kinematics, 5 mj_jac).
small = np.zeros(3)
start = time.perf_counter()
for _ in range(200000):
    mujoco.mju_zero(small)
call = (time.perf_counter() - start) / 200000
print(f"one near-empty binding call: {call * 1e6:.2f} us; estimated MuJoCo time: "
      f"{(statistics.median(batches) - 7 * call) * 1e6:.2f} us per call")
