#!/usr/bin/env python3
"""Generates the table files the `rot` CLI tests read, shaped like real exports, and scipy's
results for them (needs numpy and scipy; written against scipy 1.17):

    python crates/rot-cli/tests/data/generate_tables.py

Inputs (laid out as the tools that make them write them):

- `flight-log.csv`: a flight controller's attitude log exported to CSV (PX4's
  `vehicle_attitude`): `timestamp` in microseconds, the quaternion scalar first as
  `q[0],q[1],q[2],q[3]` with 8 significant digits (so slightly off unit length), the reset
  columns beside it.
- `ros-pose.csv`: `rostopic echo -p` of a `geometry_msgs/PoseStamped` topic: `%time` and
  `field.header.stamp` in 19-digit nanoseconds, `field.header.frame_id`, the position, and
  `field.pose.orientation.x..w` (scalar last).
- `ros2-pose.csv`: `ros2 topic echo --csv` of the same message type: no header; seconds,
  nanoseconds, frame, position, orientation x, y, z, w.
- `mocap.csv`: a motion-capture export: frame number, time, a subject name in quotes with
  commas and doubled quotes, the rotation's columns named `"Hand, L:qx"` ..., the position,
  and an empty field on some rows.
- `ops.csv` (plain numbers): pairs of quaternions `a`, `b` and a vector `v`.
- `mean.csv`: `group,weight,qx,qy,qz,qw`, groups of contiguous rows.

scipy's results, one row per input row (`#` header line, Python's repr of each double;
written by generate.py's `write`):

- `flight-log.ypr-deg.csv`: yaw, pitch, roll in degrees (`as_euler("ZYX", degrees=True)`).
- `ros-pose.ypr.csv`: yaw, pitch, roll in radians.
- `ros2-pose.matrix.csv`: the row-major matrix.
- `mocap.rotvec.csv`: the rotation vector.
- `ops.expected.csv`: `a·b` (x, y, z, w), `a⁻¹`, `a` applied to `v`, the angle between `a`
  and `b` (`(a.inv() * b).magnitude()`).
- `mean.expected.csv`: per group, scipy's `Rotation.mean(weights=...)` and the unweighted
  mean (x, y, z, w each); the last row is the mean of the whole file, unweighted.
"""

import os
import sys

import numpy as np
from scipy.spatial.transform import Rotation as R

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from generate import fmt, write  # noqa: E402

RNG = np.random.default_rng(20261219)


def write_text(name, lines):
    with open(os.path.join(HERE, name), "w", newline="\n") as f:
        for line in lines:
            f.write(line + "\n")


def attitudes(n):
    """Orientations of a flying vehicle: any yaw, pitch and roll within ±70°."""
    ypr = np.column_stack(
        [
            RNG.uniform(-180, 180, n),
            RNG.uniform(-70, 70, n),
            RNG.uniform(-70, 70, n),
        ]
    )
    return R.from_euler("ZYX", ypr, degrees=True)


def flight_log():
    n = 24
    q = attitudes(n).as_quat(scalar_first=True)
    q[::3] *= -1  # either sign, as an estimator writes them
    lines = [
        "timestamp,q[0],q[1],q[2],q[3],delta_q_reset[0],delta_q_reset[1],"
        "delta_q_reset[2],delta_q_reset[3],quat_reset_counter"
    ]
    texts = []
    t = 123_456_789
    for k in range(n):
        t += 4000 + int(RNG.integers(0, 50))
        qt = [f"{x:.8g}" for x in q[k]]
        texts.append([float(x) for x in qt])
        reset = "0,0,0,0" if k < 12 else "1,0,0,0"
        lines.append(f"{t}," + ",".join(qt) + f",{reset},{k // 12}")
    write_text("flight-log.csv", lines)
    wxyz = np.array(texts)
    r = R.from_quat(wxyz, scalar_first=True)
    write("flight-log.ypr-deg.csv", ["yaw", "pitch", "roll"], r.as_euler("ZYX", degrees=True))


def ros_pose():
    n = 16
    q = attitudes(n).as_quat()
    pos = RNG.normal(size=(n, 3)) * 10
    header = (
        "%time,field.header.seq,field.header.stamp,field.header.frame_id,"
        "field.pose.position.x,field.pose.position.y,field.pose.position.z,"
        "field.pose.orientation.x,field.pose.orientation.y,field.pose.orientation.z,"
        "field.pose.orientation.w"
    )
    lines = [header]
    ros2 = []
    stamp = 1_700_000_000_123_456_789
    for k in range(n):
        stamp += 33_333_333
        received = stamp + 1_234_567
        p = ",".join(fmt(x) for x in pos[k])
        o = ",".join(fmt(x) for x in q[k])
        lines.append(f"{received},{k},{stamp},map,{p},{o}")
        ros2.append(f"{stamp // 10**9},{stamp % 10**9},map,{p},{o}")
    write_text("ros-pose.csv", lines)
    write_text("ros2-pose.csv", ros2)
    r = R.from_quat(q)
    write("ros-pose.ypr.csv", ["yaw", "pitch", "roll"], r.as_euler("ZYX"))
    m = r.as_matrix().reshape(n, 9)
    write("ros2-pose.matrix.csv", [f"m{i}{j}" for i in "123" for j in "123"], m)


def mocap():
    n = 12
    q = R.random(n, rng=RNG).as_quat()
    pos = RNG.normal(size=(n, 3))
    lines = [
        'Frame,Time (Seconds),Name,"Hand, L:qx","Hand, L:qy","Hand, L:qz","Hand, L:qw",'
        '"Hand, L:X","Hand, L:Y","Hand, L:Z",Marker "quality"'
    ]
    for k in range(n):
        name = '"Hand ""L"", left"' if k % 2 == 0 else "Hand R"
        quality = "" if k % 3 == 0 else f"{0.9 + 0.001 * k:.4f}"
        p = ",".join(f"{x:.6f}" for x in pos[k])
        o = ",".join(fmt(x) for x in q[k])
        lines.append(f"{k + 1},{k / 120:.6f},{name},{o},{p},{quality}")
    write_text("mocap.csv", lines)
    write("mocap.rotvec.csv", ["rx", "ry", "rz"], R.from_quat(q).as_rotvec())


def ops():
    n = 20
    a = R.random(n, rng=RNG)
    b = R.random(n, rng=RNG)
    # Nearby pairs (two estimators of one attitude), a tiny and a half-turn difference.
    b_list = b.as_quat()
    near = R.from_rotvec(RNG.normal(size=(5, 3)) * 1e-3) * a[:5]
    b_list[:5] = near.as_quat()
    b_list[5] = (R.from_rotvec([1e-9, 0, 0]) * a[5]).as_quat()
    b_list[6] = (R.from_rotvec([0, np.pi - 1e-6, 0]) * a[6]).as_quat()
    b = R.from_quat(b_list)
    v = RNG.normal(size=(n, 3)) * 5
    rows = [np.concatenate([a.as_quat()[k], b.as_quat()[k], v[k]]) for k in range(n)]
    write_text("ops.csv", [",".join(fmt(x) for x in r) for r in rows])
    ab = (a * b).as_quat()
    inv = a.inv().as_quat()
    av = a.apply(v)
    ang = (a.inv() * b).magnitude()
    exp = [np.concatenate([ab[k], inv[k], av[k], [ang[k]]]) for k in range(n)]
    header = [f"ab{c}" for c in "xyzw"] + [f"inv{c}" for c in "xyzw"] + ["vx", "vy", "vz", "angle"]
    write("ops.expected.csv", header, exp)


def mean():
    groups = [("walk", 7), ("run", 5), ("turn", 9), ("still", 1)]
    lines = ["group,weight,qx,qy,qz,qw"]
    exp = []
    all_q = []
    for name, n in groups:
        centre = R.random(rng=RNG)
        spread = 0.3 if name != "turn" else 1.2
        r = R.from_rotvec(RNG.normal(size=(n, 3)) * spread) * centre
        q = r.as_quat()
        q[1::2] *= -1  # signs do not matter
        w = RNG.uniform(0.1, 3.0, n)
        for k in range(n):
            lines.append(f"{name},{fmt(w[k])}," + ",".join(fmt(x) for x in q[k]))
        all_q.append(q)
        rq = R.from_quat(q)
        exp.append(np.concatenate([rq.mean(weights=w).as_quat(), rq.mean().as_quat()]))
    everything = R.from_quat(np.concatenate(all_q)).mean().as_quat()
    exp.append(np.concatenate([everything, everything]))
    write_text("mean.csv", lines)
    header = [f"w{c}" for c in "xyzw"] + [f"u{c}" for c in "xyzw"]
    write("mean.expected.csv", header, exp)


if __name__ == "__main__":
    flight_log()
    ros_pose()
    mocap()
    ops()
    mean()
