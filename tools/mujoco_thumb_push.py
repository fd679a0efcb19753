#!/usr/bin/env python3
"""How hard can MyoHand's thumb press its tip along its palmar direction? An independent check
of `tests/bundled_hands.rs::myohands_thumb_presses_its_tip_along_its_normal_only_with_the_cmc_extended`
with MuJoCo's own moment arms and Jacobians and SciPy's LP.

    pip install mujoco scipy
    python3 tools/mujoco_thumb_push.py [PATH/myohand.xml]

For each of 81 postures of the thumb's four joints (CMC abduction 0/20/40°, CMC flexion
−20/0/30°, MP 0/17/40°, IP 10/23/50°; every other joint at 0, the wrist and forearm held rigid),
the LP  max f  s.t.  Σ_m τ_m a_m = Jᵀ (f n),  0 ≤ a ≤ 1,  f ≥ 0  over the thumb's joints, with
`τ_m` the torques of muscle m at full activation (MuJoCo's actuator moments times its peak
force −F0, muscles pulling), `J` the translational Jacobian of site `THtip` and `n` the tip's
motion under IP flexion, normalised: the tip pressing an object along `n` with no friction.
Prints one line per posture (degrees, then f in N).
"""
import itertools
import sys

import mujoco
import numpy as np
from scipy.optimize import linprog

THUMB = ["cmc_abduction", "cmc_flexion", "mp_flexion", "ip_flexion"]


def main():
    path = sys.argv[1] if len(sys.argv) > 1 else "../shared/reference/myo_sim/hand/myohand.xml"
    m = mujoco.MjModel.from_xml_path(path)
    d = mujoco.MjData(m)
    dofs = [m.joint(j).dofadr[0] for j in THUMB]
    qadr = [m.joint(j).qposadr[0] for j in THUMB]
    tip = m.site("THtip").id
    peak = np.abs(m.actuator_gainprm[:, 2])
    for angles in itertools.product([0, 20, 40], [-20, 0, 30], [0, 17, 40], [10, 23, 50]):
        mujoco.mj_resetData(m, d)
        for a, v in zip(qadr, np.radians(angles)):
            d.qpos[a] = v
        mujoco.mj_forward(m, d)
        jp = np.zeros((3, m.nv))
        mujoco.mj_jacSite(m, d, jp, None, tip)
        jac = jp[:, dofs]
        n = jac[:, 3] / np.linalg.norm(jac[:, 3])
        moment = np.zeros((m.nu, m.nv))
        mujoco.mju_sparse2dense(moment, d.actuator_moment, d.moment_rownnz, d.moment_rowadr,
                                d.moment_colind)
        moment = moment[:, dofs]
        used = [i for i in range(m.nu) if np.abs(moment[i]).max() > 1e-9]
        torques = moment[used].T * -peak[used]
        cost = np.zeros(len(used) + 1)
        cost[0] = -1.0
        a_eq = np.hstack([-(jac.T @ n)[:, None], torques])
        res = linprog(cost, A_eq=a_eq, b_eq=np.zeros(len(dofs)),
                      bounds=[(0, None)] + [(0, 1)] * len(used), method="highs")
        force = res.x[0] if res.status == 0 else float("nan")
        print(*angles, f"{force:.2f}")


if __name__ == "__main__":
    main()
