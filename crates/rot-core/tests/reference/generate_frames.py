#!/usr/bin/env python3
"""Writes the scipy reference vectors for Davenport angles and modified Rodrigues parameters,
which tests/scipy_frames.rs checks rot-core against.

    python3 -m venv .venv && .venv/bin/pip install scipy
    .venv/bin/python crates/rot-core/tests/reference/generate_frames.py

Deterministic (its own fixed seed, passed to generate.py's unit_vector); uses the CSV writer
of generate.py (importing it computes that file's tables without writing them). See README.md
in this folder for the columns.
"""

import math
import os
import sys
import warnings

import numpy as np
import scipy
from scipy.spatial.transform import Rotation as R

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from generate import SMALL, Csv, unit_vector  # noqa: E402

SEED = 20261219
rng = np.random.default_rng(SEED)


def perpendicular(n):
    """A random unit vector perpendicular to the unit vector `n` (to rounding: Gram-Schmidt
    twice, so that the axes' own non-perpendicularity does not dominate the comparison)."""
    while True:
        v = unit_vector(rng)
        v = v - np.dot(v, n) * n
        if np.linalg.norm(v) > 0.1:
            v = v / np.linalg.norm(v)
            v = v - np.dot(v, n) * n
            return v / np.linalg.norm(v)


# --------------------------------------------------------------------------------------------
# mrp_from.csv: MRP -> quaternion; mrp_to.csv: quaternion -> MRP (the one of norm <= 1).
# --------------------------------------------------------------------------------------------
mrp_from = Csv("mrp_from.csv", ["kind", "px", "py", "pz", "x", "y", "z", "w"])
mrp_to = Csv("mrp_to.csv", ["kind", "in_x", "in_y", "in_z", "in_w", "px", "py", "pz"])


def add_mrp_from(kind, p):
    p = np.asarray(p, dtype=np.float64)
    mrp_from.add(kind, p, R.from_mrp(p).as_quat())


def add_mrp_to(kind, q):
    q = np.asarray(q, dtype=np.float64)
    mrp_to.add(kind, q, R.from_quat(q).as_mrp())


for _ in range(200):
    add_mrp_from("random", unit_vector(rng) * rng.uniform(0.0, 1.0))
for _ in range(60):
    add_mrp_from("shadow", unit_vector(rng) * 10.0 ** rng.uniform(0.0, 6.0))
for d in SMALL:
    add_mrp_from("near_identity", unit_vector(rng) * d)
    add_mrp_from("near_180", unit_vector(rng) * (1.0 - d))
    add_mrp_from("near_180", unit_vector(rng) * (1.0 + d))
for p in [[0, 0, 0], [1, 0, 0], [0, -1, 0], [0, 0, 1], [0.6, 0.8, 0], [3, 4, 0]]:
    add_mrp_from("exact", p)

for _ in range(200):
    add_mrp_to("random", R.random(rng=rng).as_quat())
for _ in range(40):
    add_mrp_to("nonunit", rng.normal(size=4) * 10.0 ** rng.uniform(-20, 20))
for d in SMALL:
    n = unit_vector(rng)
    add_mrp_to("near_identity", np.append(d * n, 1.0))
    add_mrp_to("near_identity", np.append(d * n, -1.0))
    for s in [1.0, -1.0]:
        add_mrp_to("near_180", np.append(n, s * d))
for q in [[0, 0, 0, 1], [0, 0, 0, -1], [1, 0, 0, 0], [0, -1, 0, 0], [0.6, 0, -0.8, 0],
          [1, 1, 1, 1], [1, -1, 1, -1]]:
    add_mrp_to("exact", q)
for _ in range(20):
    q = R.random(rng=rng).as_quat()
    add_mrp_to("antipodal", q)
    add_mrp_to("antipodal", -q)


# --------------------------------------------------------------------------------------------
# davenport_from.csv: axes, order, angles -> quaternion;
# davenport_to.csv: axes, order, quaternion -> angles (rows away from gimbal lock).
# --------------------------------------------------------------------------------------------
AX = ["a1x", "a1y", "a1z", "a2x", "a2y", "a2z", "a3x", "a3y", "a3z"]
dav_from = Csv("davenport_from.csv", ["kind", "order", *AX, "t1", "t2", "t3", "x", "y", "z", "w"])
dav_to = Csv("davenport_to.csv",
             ["kind", "order", *AX, "in_x", "in_y", "in_z", "in_w", "t1", "t2", "t3",
              "lock_distance"])


def random_axes():
    """Three axes with the middle one perpendicular to the others (lambda anywhere)."""
    n2 = unit_vector(rng)
    return np.array([perpendicular(n2), n2, perpendicular(n2)])


def lam(axes, order):
    n1, n2, n3 = axes / np.linalg.norm(axes, axis=1, keepdims=True)
    if order == "i":
        n1, n3 = n3, n1
    return abs(math.atan2(np.dot(n3, np.cross(n1, n2)), np.dot(n3, n1)))


def middle_range(axes, order):
    """scipy's range of the middle angle: [-lambda, pi - lambda], or its negative."""
    n1, n2, n3 = axes / np.linalg.norm(axes, axis=1, keepdims=True)
    if order == "i":
        n1, n3 = n3, n1
    lm = math.atan2(np.dot(n3, np.cross(n1, n2)), np.dot(n3, n1))
    return (-lm, math.pi - lm) if lm >= 0 else (-(math.pi + lm), -lm)


def add_dav_from(kind, axes, order, t):
    axes = np.asarray(axes, dtype=np.float64)
    t = np.asarray(t, dtype=np.float64)
    dav_from.add(kind, order, axes, t, R.from_davenport(axes, order, t).as_quat())


def add_dav_to(kind, axes, order, q):
    axes = np.asarray(axes, dtype=np.float64)
    q = np.asarray(q, dtype=np.float64)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        t = R.from_quat(q).as_davenport(axes, order)
    lo, hi = middle_range(axes, order)
    dav_to.add(kind, order, axes, q, t, min(abs(t[1] - lo), abs(t[1] - hi)))


EULER_AXES = {
    "xyz": np.eye(3), "zyx": np.eye(3)[::-1], "zxz": np.eye(3)[[2, 0, 2]],
    "yzy": np.eye(3)[[1, 2, 1]], "xzy": np.eye(3)[[0, 2, 1]],
}

for order in ["e", "i"]:
    for _ in range(60):
        axes = random_axes() * rng.uniform(0.5, 3.0, (3, 1))
        lo, hi = middle_range(axes, order)
        add_dav_from("random", axes, order,
                     [rng.uniform(-math.pi, math.pi), rng.uniform(lo, hi),
                      rng.uniform(-math.pi, math.pi)])
        add_dav_from("wide", axes, order, rng.uniform(-10, 10, 3))
    for name, axes in EULER_AXES.items():
        for _ in range(6):
            add_dav_from("euler_axes", axes, order, rng.uniform(-math.pi, math.pi, 3))
    for _ in range(12):
        axes = random_axes()
        lo, hi = middle_range(axes, order)
        for d in SMALL:
            for edge in [lo, hi]:
                for s in [1.0, -1.0]:
                    add_dav_from("near_lock", axes, order,
                                 [rng.uniform(-3, 3), edge + s * d, rng.uniform(-3, 3)])
        add_dav_from("near_lock", axes, order, [0.3, lo, -0.7])
        add_dav_from("near_lock", axes, order, [0.3, hi, -0.7])

    for _ in range(150):
        axes = random_axes() * rng.uniform(0.5, 3.0, (3, 1))
        lo, hi = middle_range(axes, order)
        t = [rng.uniform(-math.pi, math.pi), rng.uniform(lo + 0.05, hi - 0.05),
             rng.uniform(-math.pi, math.pi)]
        q = R.from_davenport(axes, order, t).as_quat()
        add_dav_to("random", axes, order, q * rng.choice([-1.0, 1.0]))
    for name, axes in EULER_AXES.items():
        for _ in range(6):
            lo, hi = middle_range(axes, order)
            t = [rng.uniform(-3, 3), rng.uniform(lo + 0.05, hi - 0.05), rng.uniform(-3, 3)]
            add_dav_to("euler_axes", axes, order, R.from_davenport(axes, order, t).as_quat())
    # Nearly degenerate lambda (third axis close to +-first) and exactly pi/2.
    for _ in range(20):
        n2 = unit_vector(rng)
        n1 = perpendicular(n2)
        for d in [1e-6, 1e-3, math.pi / 2, math.pi - 1e-3]:
            n3 = R.from_rotvec(n2 * d).apply(n1)
            axes = np.array([n1, n2, n3])
            lo, hi = middle_range(axes, order)
            if hi - lo < 0.2:
                continue
            t = [rng.uniform(-3, 3), rng.uniform(lo + 0.05, hi - 0.05), rng.uniform(-3, 3)]
            add_dav_to("lambda", axes, order, R.from_davenport(axes, order, t).as_quat())

if __name__ == "__main__":
    print(f"scipy {scipy.__version__}, numpy {np.__version__}, python {sys.version.split()[0]}")
    for table in [mrp_from, mrp_to, dav_from, dav_to]:
        table.write()
