#!/usr/bin/env python3
"""Generates the scipy reference vectors for the `rot` CLI's poses (rigid transforms).

Run from anywhere (needs numpy and scipy >= 1.16 for RigidTransform; written against 1.17):

    python crates/rot-cli/tests/data/generate_poses.py

Every file is CSV with a `#` header line naming the columns; numbers are Python's repr(), the
shortest text that reads back as the same double. The files:

- `poses.csv`: a pose as `pose-xyzw` (x, y, z, qx, qy, qz, qw; the quaternion as scipy stores
  it, either sign), then scipy's `as_matrix()` row by row (`matrix4`, 16 numbers), then
  `as_exp_coords()` (`exp6`: rotation vector, translation part). Rows: the identity, pure
  translations and rotations, half and quarter turns, angles 1e-9 and 1e-5 from 0 and 1e-6
  from pi, translations from 1e-9 to 1e6, and random poses.
- `pose-ops.csv`: two poses a and b (`pose-xyzw` each) and a vector p, then scipy's `a * b`
  (`pose-xyzw`), `a.inv()` (`pose-xyzw`), `a.apply(p)` (a point: R p + t) and
  `a.rotation.apply(p)` (a direction: R p).

- `ros-pose.matrix4.csv`: scipy's 4x4 matrix (row by row) of each pose of `ros-pose.csv` (a
  `rostopic echo -p` export of `geometry_msgs/PoseStamped`, written by `generate_tables.py`).
- `mocap.inverse.csv`: scipy's inverse (`pose-xyzw`) of each pose of `mocap.csv` (position
  `"Hand, L:X"`..`"Hand, L:Z"`, quaternion `"Hand, L:qx"`..`"Hand, L:qw"`).

- `pose-mean.csv`: a table of groups of poses (`group`, `pose-xyzw` with quaternions of either
  sign, `weight`), and `pose-mean.expected.csv`: scipy's weighted `RigidTransform.mean` of each
  group (`pose-xyzw`).

The generator checks that scipy maps each `matrix4` and `exp6` row back to its pose to 1e-12,
so the columns are references for both directions.
"""

import csv
import os

import numpy as np
from scipy.spatial.transform import RigidTransform as T
from scipy.spatial.transform import Rotation as R

HERE = os.path.dirname(os.path.abspath(__file__))
RNG = np.random.default_rng(20261220)


def fmt(x):
    return repr(float(x))


def write(name, header, rows):
    with open(os.path.join(HERE, name), "w", newline="\n") as f:
        f.write("# " + ",".join(header) + "\n")
        for row in rows:
            f.write(",".join(fmt(x) for x in row) + "\n")


def unit(v):
    v = np.asarray(v, dtype=float)
    return v / np.linalg.norm(v)


def rotvec(axis, angle):
    return R.from_rotvec(unit(axis) * angle)


def rotations():
    rs = [R.identity(), R.from_quat([1.0, 0, 0, 0]), R.from_quat([0, 0, 1.0, 0])]
    for axis in ([1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 1], [0.3, -0.5, 0.8]):
        rs.append(rotvec(axis, np.pi / 2))
        rs.append(rotvec(axis, -np.pi / 2))
    for angle in (1e-9, 1e-5, np.pi - 1e-6, np.pi - 1e-3):
        rs.append(rotvec([0.3, -0.5, 0.8], angle))
        rs.append(rotvec([-0.9, 0.1, 0.4], angle))
    rs.extend(R.random(24, rng=RNG))
    return rs


def translations(n):
    ts = [np.zeros(3), np.array([1.0, 2.0, 3.0]), np.array([1e-9, -2e-9, 5e-10])]
    ts.append(np.array([1e6, -2.5e6, 3e5]))
    while len(ts) < n:
        scale = 10.0 ** RNG.uniform(-3, 3)
        ts.append(RNG.normal(size=3) * scale)
    return ts[:n]


def pose_xyzw(t):
    return list(t.translation) + list(t.rotation.as_quat())


def main():
    rs = rotations()
    ts = translations(len(rs))
    # Pair rotations and translations two ways, so every rotation appears with no
    # translation and with one.
    poses = [T.from_components(np.zeros(3), r) for r in rs[:8]]
    poses += [T.from_translation(t) for t in ts[1:5]]
    poses += [T.from_components(t, r) for t, r in zip(ts, rs)]

    rows = []
    for p in poses:
        m = p.as_matrix()
        e = p.as_exp_coords()
        back_m = T.from_matrix(m)
        back_e = T.from_exp_coords(e)
        for b in (back_m, back_e):
            scale = max(1.0, np.abs(p.translation).max())
            assert np.abs(b.as_matrix() - m)[:3, :3].max() < 1e-12
            assert np.abs(b.translation - p.translation).max() < 1e-12 * scale
        rows.append(pose_xyzw(p) + list(m.reshape(16)) + list(e))
    header = ["x", "y", "z", "qx", "qy", "qz", "qw"]
    header += [f"m{i}{j}" for i in range(1, 5) for j in range(1, 5)]
    header += ["rx", "ry", "rz", "vx", "vy", "vz"]
    write("poses.csv", header, rows)

    ops = []
    n = len(poses)
    for k in range(n):
        a = poses[k]
        b = poses[(7 * k + 3) % n]
        pt = RNG.normal(size=3) * 10.0 ** RNG.uniform(-2, 2)
        ops.append(
            pose_xyzw(a)
            + pose_xyzw(b)
            + list(pt)
            + pose_xyzw(a * b)
            + pose_xyzw(a.inv())
            + list(a.apply(pt))
            + list(a.rotation.apply(pt))
        )
    names = ["x", "y", "z", "qx", "qy", "qz", "qw"]
    header = [f"a.{c}" for c in names] + [f"b.{c}" for c in names] + ["px", "py", "pz"]
    header += [f"ab.{c}" for c in names] + [f"inv.{c}" for c in names]
    header += ["point.x", "point.y", "point.z", "dir.x", "dir.y", "dir.z"]
    write("pose-ops.csv", header, ops)


def read_table(name):
    with open(os.path.join(HERE, name), newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


def exports():
    header, rows = read_table("ros-pose.csv")
    at = header.index("field.pose.position.x")
    out = []
    for r in rows:
        t, q = [float(x) for x in r[at : at + 3]], [float(x) for x in r[at + 3 : at + 7]]
        out.append(list(T.from_components(t, R.from_quat(q)).as_matrix().reshape(16)))
    write("ros-pose.matrix4.csv", [f"m{i}{j}" for i in range(1, 5) for j in range(1, 5)], out)

    header, rows = read_table("mocap.csv")
    tx, qx = header.index("Hand, L:X"), header.index("Hand, L:qx")
    out = []
    for r in rows:
        t, q = [float(x) for x in r[tx : tx + 3]], [float(x) for x in r[qx : qx + 4]]
        out.append(pose_xyzw(T.from_components(t, R.from_quat(q)).inv()))
    write("mocap.inverse.csv", ["x", "y", "z", "qx", "qy", "qz", "qw"], out)


def means():
    lines = ["group,x,y,z,qx,qy,qz,qw,weight"]
    out = []
    spreads = {"near": 0.2, "wide": 1.5, "far": 10.0, "one": 0.0}
    for name, spread in spreads.items():
        n = 1 if name == "one" else 9
        centre = R.random(rng=RNG)
        rs = centre * R.from_rotvec(RNG.normal(size=(n, 3)) * min(spread, 0.8))
        ts = RNG.normal(size=(n, 3)) * spread + RNG.normal(size=3) * 5.0
        ws = RNG.uniform(0.0, 2.0, size=n)
        if n > 2:
            ws[1] = 0.0
        qs = rs.as_quat()
        qs[::2] *= -1.0  # either sign: the same rotations
        for t, q, w in zip(ts, qs, ws):
            lines.append(f"{name}," + ",".join(fmt(x) for x in list(t) + list(q) + [w]))
        mean = T.from_components(ts, R.from_quat(qs)).mean(weights=ws)
        out.append(pose_xyzw(mean))
    with open(os.path.join(HERE, "pose-mean.csv"), "w", newline="\n") as f:
        f.write("\n".join(lines) + "\n")
    write("pose-mean.expected.csv", ["x", "y", "z", "qx", "qy", "qz", "qw"], out)


if __name__ == "__main__":
    main()
    exports()
    means()
