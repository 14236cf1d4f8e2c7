#!/usr/bin/env python3
"""Writes the scipy reference vectors for rigid transforms (scipy's `RigidTransform`), which
tests/scipy_rigid.rs checks rot-core's `RigidTransform` against.

    python3 -m venv .venv && .venv/bin/pip install scipy
    .venv/bin/python crates/rot-core/tests/reference/generate_rigid.py

Deterministic (its own fixed seed); uses the CSV writer of generate.py (importing it computes
that file's tables without writing them). Every input is exactly representable in f32, so the
f32 tests read the same inputs without rounding and scipy's f64 output is their reference too.
See README.md in this folder for the columns.
"""

import math
import os
import sys

import numpy as np
import scipy
from scipy.spatial.transform import RigidTransform as T
from scipy.spatial.transform import Rotation as R

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from generate import SMALL, Csv, f32r, unit_vector  # noqa: E402

SEED = 20261220
rng = np.random.default_rng(SEED)

Q = ["qx", "qy", "qz", "qw"]
TR = ["tx", "ty", "tz"]
M12 = [f"m{i}{j}" for i in range(3) for j in range(4)]  # the top three rows, row-major


def comps(prefix):
    return [prefix + c for c in TR + Q]


def top_rows(tf):
    """The top three rows of the 4x4 matrix, row-major (the last row is always 0 0 0 1)."""
    return tf.as_matrix()[:3, :]


def random_translation():
    """A translation of random direction and a length from 1e-3 to 1e3."""
    return f32r(unit_vector(rng) * 10.0 ** rng.uniform(-3.0, 3.0))


def quat_at_angle(angle):
    """An f32-exact quaternion of a random axis and the given angle (either sign of q)."""
    n = unit_vector(rng)
    q = np.append(n * math.sin(0.5 * angle), math.cos(0.5 * angle))
    return f32r(q if rng.uniform() < 0.5 else -q)


def adversarial_quats():
    """(kind, quaternion) pairs: random, tiny angles, near a half turn, exact special ones."""
    out = [("random", f32r(R.random(rng=rng).as_quat())) for _ in range(150)]
    for d in SMALL:
        out.append(("near_identity", quat_at_angle(d)))
        out.append(("near_180", quat_at_angle(math.pi - d)))
    for q in [[0, 0, 0, 1], [1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0.6, 0.0, 0.8, 0.0],
              [0.5, 0.5, 0.5, 0.5], [0.5, -0.5, 0.5, -0.5]]:
        out.append(("exact", np.asarray(q, dtype=np.float64)))
    return out


# --------------------------------------------------------------------------------------------
# rigid_transforms.csv: components (t, q) -> the matrix, the exponential coordinates, the dual
# quaternion, the inverse, and a point applied forward and backward.
# --------------------------------------------------------------------------------------------
transforms = Csv(
    "rigid_transforms.csv",
    ["kind"] + TR + Q + M12 + [f"exp{i}" for i in range(6)] + [f"dq{i}" for i in range(8)]
    + [f"inv_{c}" for c in M12] + ["px", "py", "pz", "ax", "ay", "az", "bx", "by", "bz"],
)


def add_transform(kind, t, q):
    t = np.asarray(t, dtype=np.float64)
    q = np.asarray(q, dtype=np.float64)
    tf = T.from_components(t, R.from_quat(q))
    p = f32r(unit_vector(rng) * 10.0 ** rng.uniform(-2.0, 2.0))
    transforms.add(kind, t, q, top_rows(tf), tf.as_exp_coords(), tf.as_dual_quat(),
                   top_rows(tf.inv()), p, tf.apply(p), tf.apply(p, inverse=True))


for kind, q in adversarial_quats():
    add_transform(kind, random_translation(), q)
for _ in range(20):
    add_transform("large_translation", f32r(unit_vector(rng) * 10.0 ** rng.uniform(6.0, 12.0)),
                  f32r(R.random(rng=rng).as_quat()))
for _ in range(10):
    add_transform("no_translation", [0.0, 0.0, 0.0], f32r(R.random(rng=rng).as_quat()))
for d in SMALL:
    add_transform("large_translation_near_identity",
                  f32r(unit_vector(rng) * 1e6), quat_at_angle(d))

# --------------------------------------------------------------------------------------------
# rigid_exp.csv: exponential coordinates [rotvec, rho] -> the matrix (scipy from_exp_coords).
# --------------------------------------------------------------------------------------------
exps = Csv("rigid_exp.csv", ["kind"] + [f"e{i}" for i in range(6)] + M12)


def add_exp(kind, phi, rho):
    e = np.concatenate([f32r(phi), f32r(rho)])
    exps.add(kind, e, top_rows(T.from_exp_coords(e)))


for _ in range(150):
    add_exp("random", unit_vector(rng) * rng.uniform(0.0, math.pi), random_translation())
for d in SMALL:
    for _ in range(2):
        add_exp("tiny_angle", unit_vector(rng) * d, random_translation())
        add_exp("near_180", unit_vector(rng) * (math.pi - d), random_translation())
        add_exp("beyond_180", unit_vector(rng) * (math.pi + d), random_translation())
for _ in range(30):
    add_exp("wound", unit_vector(rng) * rng.uniform(math.pi, 12.0), random_translation())
for _ in range(10):
    add_exp("zero_rotation", [0.0, 0.0, 0.0], random_translation())
    add_exp("large_translation", unit_vector(rng) * rng.uniform(0.0, math.pi),
            unit_vector(rng) * 10.0 ** rng.uniform(6.0, 12.0))

# --------------------------------------------------------------------------------------------
# rigid_compose.csv: a * b (b applied first), both as components.
# --------------------------------------------------------------------------------------------
compose = Csv("rigid_compose.csv", ["kind"] + comps("a_") + comps("b_") + M12)


def add_compose(kind, ta, qa, tb, qb):
    a = T.from_components(ta, R.from_quat(qa))
    b = T.from_components(tb, R.from_quat(qb))
    compose.add(kind, ta, qa, tb, qb, top_rows(a * b))


qs = adversarial_quats()
for i, (kind, qa) in enumerate(qs):
    _, qb = qs[(7 * i + 3) % len(qs)]
    add_compose(kind, random_translation(), qa, random_translation(), qb)
for _ in range(10):
    # b undoes a: the translations cancel.
    ta, qa = random_translation(), f32r(R.random(rng=rng).as_quat())
    inv = T.from_components(ta, R.from_quat(qa)).inv()
    tb, qb = inv.as_components()
    add_compose("near_inverse", ta, qa, f32r(tb), f32r(qb.as_quat()))

# --------------------------------------------------------------------------------------------
# rigid_dual.csv: a dual quaternion [real xyzw, dual xyzw], possibly not unit -> the matrix
# (scipy from_dual_quat, which normalises).
# --------------------------------------------------------------------------------------------
duals = Csv("rigid_dual.csv", ["kind"] + [f"dq{i}" for i in range(8)] + M12)


def add_dual(kind, dq):
    dq = f32r(dq)
    duals.add(kind, dq, top_rows(T.from_dual_quat(dq)))


for kind, q in adversarial_quats():
    dq = T.from_components(random_translation(), R.from_quat(q)).as_dual_quat()
    add_dual(kind, dq)
for _ in range(40):
    dq = T.from_components(random_translation(), R.random(rng=rng)).as_dual_quat()
    add_dual("scaled", dq * 10.0 ** rng.uniform(-3.0, 3.0))
for _ in range(40):
    dq = T.from_components(random_translation(), R.random(rng=rng)).as_dual_quat()
    dq[4:] += rng.normal(size=4) * 0.1 * np.linalg.norm(dq[4:])  # off the unit condition
    add_dual("not_orthogonal", dq)

# --------------------------------------------------------------------------------------------
# rigid_mean.csv: groups of transforms and their (weighted) mean. Rows of role "in" are a
# group's members with their weight; the row of role "mean" is scipy's result.
# --------------------------------------------------------------------------------------------
means = Csv("rigid_mean.csv", ["group", "weighted", "role", "weight"] + TR + Q)


def add_mean(group, members, weights):
    tfs = T.from_components(np.array([m[0] for m in members]),
                            R.from_quat(np.array([m[1] for m in members])))
    weighted = weights is not None
    w = np.asarray(weights if weighted else np.ones(len(members)), dtype=np.float64)
    for (t, q), wi in zip(members, w):
        means.add(str(group), str(int(weighted)), "in", wi, t, q)
    m = tfs.mean(weights=w) if weighted else tfs.mean()
    t, r = m.as_components()
    means.add(str(group), str(int(weighted)), "mean", 0.0, t, r.as_quat())


group = 0
for n in [1, 2, 3, 5, 8, 13]:
    for weighted in [False, True]:
        for _ in range(6):
            center = R.random(rng=rng)
            members = []
            for _ in range(n):
                # Rotations spread around a centre (a mean of scattered rotations is ill-posed).
                r = center * R.from_rotvec(unit_vector(rng) * rng.uniform(0.0, 0.8))
                members.append((random_translation(), f32r(r.as_quat())))
            weights = f32r(rng.uniform(0.1, 3.0, n)) if weighted else None
            add_mean(group, members, weights)
            group += 1


if __name__ == "__main__":
    print(f"scipy {scipy.__version__}, numpy {np.__version__}, seed {SEED}")
    for table in [transforms, exps, compose, duals, means]:
        table.write()
