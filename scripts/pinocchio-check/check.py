"""Compare the `robot!` macro's tree kinematics (out.jsonl, written by the Rust binary) with Pinocchio.

Run:  python check.py [out.jsonl]

For each robot: build the Pinocchio model from the URDF (free-flyer root joint when floating), lock
every joint not in the macro's JOINTS at 0 (buildReducedModel), map q / the base pose by joint
name, and compare frame poses, LOCAL_WORLD_ALIGNED frame Jacobians, CoM, CoM Jacobian,
generalized gravity and total mass.

Differences: abs = max |ours - pin| over all entries and samples; rel = max over samples of
max|ours - pin| / max|pin| for that quantity in that sample (a norm-wise relative error).
"""
import json
import sys
from collections import OrderedDict, defaultdict

import numpy as np
import pinocchio as pin


def build(urdf, floating, joints, base_link, tip_links):
    full = pin.buildModelFromUrdf(urdf, pin.JointModelFreeFlyer()) if floating else pin.buildModelFromUrdf(urdf)
    keep = set(joints)
    first = 2 if floating else 1  # universe (and root_joint) are never locked
    lock = [jid for jid in range(first, full.njoints) if full.names[jid] not in keep]
    missing = keep - set(full.names)
    assert not missing, f"joints of ours unknown to Pinocchio: {missing}"
    q0 = pin.neutral(full)
    # neutral() is 0 for revolute/prismatic and (cos, sin) = (1, 0) for continuous: every lock at 0
    model = pin.buildReducedModel(full, lock, q0) if lock else full
    names = set(model.names[first:])
    assert names == keep, f"reduced joints differ: extra {names - keep}, missing {keep - names}"
    # The base link must be the body of Pinocchio's root (joint 0 fixed / root_joint floating).
    bf = model.getFrameId(base_link, pin.BODY)
    assert bf < len(model.frames), f"no frame {base_link}"
    assert model.frames[bf].parentJoint == (1 if floating else 0), f"{base_link} is not on Pinocchio's root"
    assert np.allclose(model.frames[bf].placement.homogeneous, np.eye(4)), f"{base_link} is offset from the root joint"
    fids = []
    for t in tip_links:
        f = model.getFrameId(t, pin.BODY)
        assert f < len(model.frames), f"no frame {t}"
        fids.append(f)
    return full, model, fids


def mapping(model, floating, joints):
    """For each of our joints: (idx_q, nq, idx_v); and our column -> Pinocchio velocity index."""
    info = []
    cols = list(range(6)) if floating else []
    for name in joints:
        j = model.joints[model.getJointId(name)]
        assert j.nv == 1, f"{name}: nv {j.nv}"
        info.append((j.idx_q, j.nq, j.idx_v))
        cols.append(j.idx_v)
    assert sorted(cols) == list(range(model.nv)), "column map is not a permutation"
    return info, np.array(cols)


def to_pin_q(model, floating, info, q, base):
    qp = pin.neutral(model)
    if floating:
        R = np.array(base["R"])
        qp[0:3] = base["p"]
        qp[3:7] = pin.Quaternion(R).coeffs()  # x y z w
    for (iq, nq, _), x in zip(info, q):
        if nq == 1:
            qp[iq] = x
        elif nq == 2:  # continuous / unbounded revolute
            qp[iq], qp[iq + 1] = np.cos(x), np.sin(x)
        else:
            raise ValueError(nq)
    return qp


class Stats:
    def __init__(self):
        self.abs = defaultdict(float)
        self.rel = defaultdict(float)
        self.where = {}

    def add(self, key, ours, ref, tag):
        ours, ref = np.asarray(ours, float), np.asarray(ref, float)
        assert ours.shape == ref.shape, (key, ours.shape, ref.shape)
        d = np.max(np.abs(ours - ref)) if ours.size else 0.0
        scale = np.max(np.abs(ref)) if ref.size else 0.0
        r = d / scale if scale > 0 else (0.0 if d == 0 else np.inf)
        if d > self.abs[key]:
            self.abs[key] = d
            self.where[key] = tag
        self.rel[key] = max(self.rel[key], r)


def main(path):
    rows = defaultdict(list)
    for line in open(path):
        d = json.loads(line)
        rows[d["robot"]].append(d)
    keys = ["pose_R", "pose_p", "jacobian", "com", "com_jacobian", "gravity", "total_mass"]
    table = OrderedDict()
    notes = []
    for robot, samples in rows.items():
        s0 = samples[0]
        floating, joints = s0["floating"], s0["joints"]
        full, model, fids = build(s0["urdf"], floating, joints, s0["base_link"], s0["tip_links"])
        info, cols = mapping(model, floating, joints)
        data = model.createData()
        model.gravity.linear = np.array(s0["gravity"])
        st = Stats()
        pin_mass = pin.computeTotalMass(model)
        st.add("total_mass", s0["total_mass"], pin_mass, 0)
        for n, s in enumerate(samples):
            qp = to_pin_q(model, floating, info, s["q"], s["base"])
            pin.framesForwardKinematics(model, data, qp)
            pin.computeJointJacobians(model, data, qp)
            for k, f in enumerate(fids):
                M = data.oMf[f]
                st.add("pose_R", s["poses"][k]["R"], M.rotation, (n, k))
                st.add("pose_p", s["poses"][k]["p"], M.translation, (n, k))
                J = pin.getFrameJacobian(model, data, f, pin.LOCAL_WORLD_ALIGNED)
                st.add("jacobian", s["jacobians"][k], J[:, cols], (n, k))
            c = pin.centerOfMass(model, data, qp)
            st.add("com", s["com"], c, n)
            Jc = pin.jacobianCenterOfMass(model, data, qp)
            st.add("com_jacobian", s["com_jacobian"], Jc[:, cols], n)
            g = pin.computeGeneralizedGravity(model, data, qp)
            st.add("gravity", s["gravity_torques"], g[cols], n)
        table[robot] = st
        notes.append(f"{robot}: nq {model.nq} nv {model.nv}, locked {full.njoints - model.njoints} joints, "
                     f"mass ours {s0['total_mass']:.9g} pin {pin_mass:.9g}, worst sample/frame {st.where}")
    w = max(len(r) for r in table)
    print(f"{'robot':<{w}}  " + "  ".join(f"{k:>21}" for k in keys))
    print(f"{'':<{w}}  " + "  ".join(f"{'abs':>10} {'rel':>10}" for _ in keys))
    for robot, st in table.items():
        print(f"{robot:<{w}}  " + "  ".join(f"{st.abs[k]:10.2e} {st.rel[k]:10.2e}" for k in keys))
    print()
    for n in notes:
        print(n)


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "out.jsonl")
