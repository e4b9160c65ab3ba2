"""Verify the `robot!` inverse-kinematics answers (ik.jsonl, written by `cargo run --release --bin ik`) with Pinocchio.

Run:  python ik_check.py [ik.jsonl]

For each answer: build Pinocchio's model from the same URDF, set our joints by name (every other joint
at 0; a continuous joint as (cos, sin)), compute the tip's pose relative to the base link, and compare
it with the target the solver was given: the distance [m] and the angle [rad] between them must be
within the solver's tolerances (1e-5 each), and every joint within its URDF limits.
"""
import json
import sys
from collections import defaultdict

import numpy as np
import pinocchio as pin

models = {}


def model_of(urdf):
    if urdf not in models:
        m = pin.buildModelFromUrdf(urdf)
        models[urdf] = (m, m.createData())
    return models[urdf]


def main(path):
    worst = defaultdict(lambda: [0.0, 0.0, 0])
    for line in open(path):
        rec = json.loads(line)
        model, data = model_of(rec["urdf"])
        q = pin.neutral(model)
        for name, value in zip(rec["joints"], rec["q"]):
            jid = model.getJointId(name)
            assert jid < model.njoints, f"{name} unknown to Pinocchio"
            j = model.joints[jid]
            if j.nq == 2:
                q[j.idx_q], q[j.idx_q + 1] = np.cos(value), np.sin(value)
            else:
                q[j.idx_q] = value
                lo, hi = model.lowerPositionLimit[j.idx_q], model.upperPositionLimit[j.idx_q]
                assert lo - 1e-12 <= value <= hi + 1e-12, f"{name} = {value} outside [{lo}, {hi}]"
        pin.forwardKinematics(model, data, q)
        pin.updateFramePlacements(model, data)
        base = data.oMf[model.getFrameId(rec["base"], pin.BODY)]
        tip = data.oMf[model.getFrameId(rec["tip"], pin.BODY)]
        pose = base.actInv(tip)
        target = pin.SE3(np.array(rec["target"]))
        dp = np.linalg.norm(pose.translation - target.translation)
        angle = np.linalg.norm(pin.log3(pose.rotation.T @ target.rotation))
        w = worst[rec["urdf"].split("/")[-1]]
        w[0], w[1], w[2] = max(w[0], dp), max(w[1], angle), w[2] + 1
    ok = True
    for name, (dp, angle, n) in sorted(worst.items()):
        good = dp <= 1.01e-5 and angle <= 1.01e-5
        ok &= good
        print(f"{name:24} {n:4} answers  worst {dp:.1e} m  {angle:.1e} rad  {'ok' if good else 'FAIL'}")
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "ik.jsonl")
