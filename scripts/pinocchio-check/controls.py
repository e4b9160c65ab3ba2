"""Negative controls and convention facts for check.py: shows the comparison would catch the
conventions it is meant to pin down. Run: python controls.py [out.jsonl]"""
import json, sys
from collections import defaultdict
import numpy as np
import pinocchio as pin
sys.path.insert(0, __import__("os").path.dirname(__import__("os").path.abspath(__file__)))
from check import build, mapping, to_pin_q

rows = defaultdict(list)
for line in open(sys.argv[1] if len(sys.argv) > 1 else "out.jsonl"):
    d = json.loads(line); rows[d["robot"]].append(d)
for robot, samples in rows.items():
    s0 = samples[0]; fl, joints = s0["floating"], s0["joints"]
    full, model, fids = build(s0["urdf"], fl, joints, s0["base_link"], s0["tip_links"])
    info, cols = mapping(model, fl, joints)
    data = model.createData(); model.gravity.linear = np.array(s0["gravity"])
    ident = np.arange(model.nv)
    same_order = bool(np.all(cols == ident))
    worst = defaultdict(float)
    for s in samples[:10]:
        qp = to_pin_q(model, fl, info, s["q"], s["base"])
        pin.framesForwardKinematics(model, data, qp); pin.computeJointJacobians(model, data, qp)
        for k, f in enumerate(fids):
            ours = np.array(s["jacobians"][k])
            worst["WORLD ref"] = max(worst["WORLD ref"], np.abs(ours - pin.getFrameJacobian(model, data, f, pin.WORLD)[:, cols]).max())
            worst["LOCAL ref"] = max(worst["LOCAL ref"], np.abs(ours - pin.getFrameJacobian(model, data, f, pin.LOCAL)[:, cols]).max())
            J = pin.getFrameJacobian(model, data, f, pin.LOCAL_WORLD_ALIGNED)
            worst["pin column order"] = max(worst["pin column order"], np.abs(ours - J).max())
            if fl:
                # base columns expressed in world axes instead of the base's own
                R = np.array(s["base"]["R"]); Jw = J[:, cols].copy()
                Jw[:, 0:3] = J[:, 0:3] @ R.T; Jw[:, 3:6] = J[:, 3:6] @ R.T
                worst["base cols in world axes"] = max(worst["base cols in world axes"], np.abs(ours - Jw).max())
        if fl:
            g = pin.computeGeneralizedGravity(model, data, qp)[cols]
            R = np.array(s["base"]["R"]); gw = g.copy(); gw[0:3] = R @ g[0:3]; gw[3:6] = R @ g[3:6]
            worst["base wrench in world axes"] = max(worst["base wrench in world axes"], np.abs(np.array(s["gravity_torques"]) - gw).max())
    mfull = pin.computeTotalMass(full)
    mall = sum(model_i.mass for model_i in full.inertias)  # incl. universe (links fixed to a fixed base)
    print(f"{robot}: JOINTS order == Pinocchio idx_v order: {same_order}; ours mass {s0['total_mass']:.6g}, "
          f"pin reduced {pin.computeTotalMass(model):.6g}, pin full(unlocked) {mfull:.6g}, incl. universe body {mall:.6g}")
    print("   controls (max abs diff if that convention were used):", {k: f"{v:.3g}" for k, v in worst.items()})
