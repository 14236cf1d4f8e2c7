#!/usr/bin/env python3
"""Writes the scipy reference vectors that tests/scipy_reference.rs checks rot-core against.

    python3 -m venv .venv && .venv/bin/pip install scipy
    .venv/bin/python crates/rot-core/tests/reference/generate.py

Deterministic (fixed seed); the CSV files it writes next to itself are committed, so the Rust
tests need no Python. See README.md in this folder for what each file holds.

Every float is written with Python's repr, which round-trips exactly through Rust's
`str::parse::<f64>()`. Rows whose inputs are exactly representable in f32 carry `f32=1`: the
f32 tests read those inputs without rounding, so scipy's f64 output is an exact-input reference
for the f32 path as well.
"""

import math
import os
import sys

import numpy as np
import scipy
from scipy.spatial.transform import Rotation as R

SEED = 20261213
HERE = os.path.dirname(os.path.abspath(__file__))
rng = np.random.default_rng(SEED)

# Offsets from a singular or special point: 1e-9 .. 1e-3, plus a few tinier.
SMALL = [1e-15, 1e-12, 1e-9, 3e-9, 1e-8, 1e-7, 1e-6, 1e-5, 1e-4, 1e-3]


def f32r(a):
    """`a` rounded to the nearest f32 values, as f64."""
    return np.asarray(a, dtype=np.float64).astype(np.float32).astype(np.float64)


def is_f32(a):
    a = np.asarray(a, dtype=np.float64)
    return bool(np.all(f32r(a) == a))


def fmt(x):
    return repr(float(x))


class Csv:
    def __init__(self, name, header):
        self.name = name
        self.header = header
        self.rows = []

    def add(self, *fields):
        row = []
        for f in fields:
            if isinstance(f, str):
                row.append(f)
            elif np.ndim(f) == 0:
                row.append(fmt(f))
            else:
                row.extend(fmt(x) for x in np.ravel(f))
        assert len(row) == len(self.header), (self.name, len(row), len(self.header))
        self.rows.append(",".join(row))

    def write(self):
        path = os.path.join(HERE, self.name)
        with open(path, "w", newline="\n") as f:
            f.write(",".join(self.header) + "\n")
            for r in self.rows:
                f.write(r + "\n")
        print(f"{self.name}: {len(self.rows)} rows, {os.path.getsize(path)} bytes")


def unit_vector(gen):
    """A uniformly distributed random unit vector drawn from the generator `gen`."""
    while True:
        v = gen.uniform(-1.0, 1.0, 3)
        n = np.linalg.norm(v)
        if 0.1 < n <= 1.0:
            return v / n


# --------------------------------------------------------------------------------------------
# quaternions.csv: quaternion input (possibly non-unit) -> everything scipy reports about it.
# --------------------------------------------------------------------------------------------
M9 = [f"m{i}{j}" for i in range(3) for j in range(3)]
quats = Csv(
    "quaternions.csv",
    ["kind", "f32", "in_x", "in_y", "in_z", "in_w",
     "x", "y", "z", "w", "sf_w", "sf_x", "sf_y", "sf_z", *M9,
     "rv_x", "rv_y", "rv_z", "rvdeg_x", "rvdeg_y", "rvdeg_z", "magnitude"],
)


def add_quat(kind, q):
    q = np.asarray(q, dtype=np.float64)
    r = R.from_quat(q)
    quats.add(kind, "1" if is_f32(q) else "0", q, r.as_quat(), r.as_quat(scalar_first=True),
              r.as_matrix(), r.as_rotvec(), r.as_rotvec(degrees=True), r.magnitude())


for _ in range(150):
    add_quat("random", f32r(rng.normal(size=4)))
for _ in range(40):
    add_quat("nonunit", f32r(rng.normal(size=4) * 10.0 ** rng.uniform(-30, 30)))
for d in SMALL:
    for _ in range(4):
        n = unit_vector(rng)
        s = 10.0 ** rng.uniform(-2, 2)
        add_quat("near_identity", f32r(np.append(d * n, 1.0) * s))
        add_quat("near_180", f32r(np.append(n, d * rng.choice([-1.0, 1.0])) * s))
for _ in range(30):
    q = f32r(rng.normal(size=4))
    add_quat("antipodal", q)
    add_quat("antipodal", -q)
for d in SMALL[::3]:
    n = f32r(unit_vector(rng))
    add_quat("antipodal", f32r(np.append(d * n, -1.0)))
    add_quat("antipodal", f32r(np.append(-n, d)))
for q in [[0, 0, 0, 1], [0, 0, 0, -1], [1, 0, 0, 0], [0, -1, 0, 0], [0, 0, 1, 0],
          [1, 1, 1, 1], [1, -1, 1, -1], [1, 1, 0, 0], [0, 1, 0, 1], [0, 0, -1, 1],
          [3, 0, 4, 0], [0.5, 0.5, 0.5, -0.5]]:
    add_quat("exact", q)
for axis in np.eye(3):
    for theta in [math.pi / 2, math.pi, 2 * math.pi / 3, math.pi / 3, 3 * math.pi / 2]:
        add_quat("axis", np.append(math.sin(theta / 2) * axis, math.cos(theta / 2)))

# --------------------------------------------------------------------------------------------
# rotvecs.csv: rotation vector (radians or degrees) -> scipy from_rotvec quaternion.
# --------------------------------------------------------------------------------------------
rotvecs = Csv("rotvecs.csv", ["kind", "unit", "f32", "vx", "vy", "vz", "x", "y", "z", "w"])


def add_rotvec(kind, v, unit="rad"):
    v = np.asarray(v, dtype=np.float64)
    q = R.from_rotvec(v, degrees=(unit == "deg")).as_quat()
    rotvecs.add(kind, unit, "1" if is_f32(v) else "0", v, q)


add_rotvec("zero", [0.0, 0.0, 0.0])
for _ in range(100):
    add_rotvec("random", f32r(unit_vector(rng) * rng.uniform(0, math.pi)))
for _ in range(40):
    add_rotvec("long", f32r(unit_vector(rng) * rng.uniform(math.pi, 50.0)))
for d in SMALL + [1e-20, 1e-30]:
    for _ in range(5):
        add_rotvec("tiny", f32r(unit_vector(rng) * d * rng.uniform(0.5, 2.0)))
for d in [1e-200, 1e-300]:
    add_rotvec("tiny", unit_vector(rng) * d)
for d in SMALL:
    for sign in [-1.0, 1.0]:
        v = unit_vector(rng) * (math.pi + sign * d)
        add_rotvec("near_pi", v)
        add_rotvec("near_pi", f32r(v))
for k in [1.0, 2.0, 3.0]:
    add_rotvec("multiple_of_pi", [0.0, k * math.pi, 0.0])
    add_rotvec("multiple_of_pi", f32r([0.0, 0.0, -k * math.pi]))
for v in [[90, 0, 0], [0, 180, 0], [0, 0, -270], [360, 0, 0], [45, 45, 0], [1e-7, 0, 0]]:
    add_rotvec("degrees", v, "deg")
for _ in range(20):
    add_rotvec("degrees", f32r(unit_vector(rng) * rng.uniform(0, 720.0)), "deg")

# --------------------------------------------------------------------------------------------
# Euler conventions: scipy text, uppercase intrinsic, lowercase extrinsic; 24 of them.
# --------------------------------------------------------------------------------------------
SEQUENCES = ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"]
CONVENTIONS = SEQUENCES + [s.lower() for s in SEQUENCES]


def is_proper(conv):
    return conv[0].lower() == conv[2].lower()


def lock_values(conv):
    return [0.0, math.pi] if is_proper(conv) else [math.pi / 2, -math.pi / 2]


def lock_distance(conv, middle):
    return min(abs(middle - v) for v in lock_values(conv))


def canonical_random_angles(conv):
    a, c = rng.uniform(-math.pi, math.pi, 2)
    b = rng.uniform(0, math.pi) if is_proper(conv) else rng.uniform(-math.pi / 2, math.pi / 2)
    return [a, b, c]


# euler_from.csv: Euler angles -> scipy from_euler quaternion (exact up to rounding).
euler_from = Csv("euler_from.csv",
                 ["conv", "kind", "unit", "f32", "a", "b", "c", "x", "y", "z", "w"])


def add_euler_from(conv, kind, angles, unit="rad"):
    angles = np.asarray(angles, dtype=np.float64)
    q = R.from_euler(conv, angles, degrees=(unit == "deg")).as_quat()
    euler_from.add(conv, kind, unit, "1" if is_f32(angles) else "0", angles, q)


for conv in CONVENTIONS:
    for _ in range(12):
        add_euler_from(conv, "random", f32r(canonical_random_angles(conv)))
    for _ in range(4):
        add_euler_from(conv, "wide", f32r(rng.uniform(-2 * math.pi, 2 * math.pi, 3)))
    for lock in lock_values(conv):
        # f64 rows: the middle angle 0 .. 1e-3 from the singularity, both sides.
        for d in [0.0, 1e-12, 1e-9, 1e-7, 1e-5, 1e-3]:
            for sign in ([1.0] if d == 0.0 else [-1.0, 1.0]):
                a, _, c = rng.uniform(-math.pi, math.pi, 3)
                add_euler_from(conv, "near_lock", [a, lock + sign * d, c])
        # f32 rows: offsets an f32 can hold (its ulp near π/2 is 1.2e-7).
        for d in [0.0, 1e-6, 1e-5, 1e-4, 1e-3]:
            for sign in ([1.0] if d == 0.0 else [-1.0, 1.0]):
                a, _, c = rng.uniform(-math.pi, math.pi, 3)
                add_euler_from(conv, "near_lock", f32r([a, lock + sign * d, c]))
    add_euler_from(conv, "degrees", [30.0, 45.0, 60.0], "deg")
    add_euler_from(conv, "degrees", [10.0, 0.0 if is_proper(conv) else 90.0, 20.0], "deg")
    add_euler_from(conv, "degrees", f32r(rng.uniform(-180.0, 180.0, 3)), "deg")

# euler_to.csv: quaternion -> scipy as_euler, only where the middle angle is at least AWAY rad
# from the singularity (scipy forces the third angle to 0 up to 1e-7 rad from it, and near it
# the first and third angles are ill-conditioned for any method: there compare rotations).
AWAY = 0.05
euler_to = Csv("euler_to.csv",
               ["conv", "kind", "f32", "in_x", "in_y", "in_z", "in_w", "a", "b", "c",
                "lock_distance"])


def add_euler_to(conv, kind, q):
    q = np.asarray(q, dtype=np.float64)
    e = R.from_quat(q).as_euler(conv)
    dist = lock_distance(conv, e[1])
    if dist < AWAY:
        return False
    euler_to.add(conv, kind, "1" if is_f32(q) else "0", q, e, dist)
    return True


for conv in CONVENTIONS:
    n = 0
    while n < 24:
        n += add_euler_to(conv, "random", f32r(rng.normal(size=4)))
    n = 0
    while n < 3:
        n += add_euler_to(conv, "antipodal", -f32r(rng.normal(size=4)))
    n = 0
    while n < 3:
        q = np.append(unit_vector(rng), rng.choice(SMALL) * rng.choice([-1.0, 1.0]))
        n += add_euler_to(conv, "near_180", f32r(q))

# --------------------------------------------------------------------------------------------
# matrices.csv: orthonormal matrices (row-major) -> scipy from_matrix quaternion.
# --------------------------------------------------------------------------------------------
matrices = Csv("matrices.csv", ["kind", *M9, "x", "y", "z", "w"])


def add_matrix(kind, m):
    m = np.asarray(m, dtype=np.float64)
    matrices.add(kind, m, R.from_matrix(m).as_quat())


for perm in [(0, 1, 2), (0, 2, 1), (1, 0, 2), (1, 2, 0), (2, 0, 1), (2, 1, 0)]:
    for signs in np.ndindex(2, 2, 2):
        m = np.zeros((3, 3))
        for i in range(3):
            m[i, perm[i]] = -1.0 if signs[i] else 1.0
        if np.linalg.det(m) > 0:
            add_matrix("signed_permutation", m)
for _ in range(60):
    add_matrix("random", R.random(rng=rng).as_matrix())
for d in SMALL:
    for _ in range(2):
        add_matrix("near_identity", R.from_rotvec(unit_vector(rng) * d).as_matrix())
        add_matrix("near_180", R.from_rotvec(unit_vector(rng) * (math.pi - d)).as_matrix())
for _ in range(10):
    add_matrix("half_turn", R.from_rotvec(unit_vector(rng) * math.pi).as_matrix())
for axis in np.eye(3):
    for theta in [math.pi - 1e-6, math.pi - 0.1, 2.5, math.pi / 2]:
        add_matrix("axis", R.from_rotvec(axis * theta).as_matrix())

if __name__ == "__main__":
    print(f"scipy {scipy.__version__}, numpy {np.__version__}, python {sys.version.split()[0]}")
    for table in [quats, rotvecs, euler_from, euler_to, matrices]:
        table.write()
