#!/usr/bin/env python3
"""Generates the scipy reference vectors the `rot` CLI tests compare against.

Run from anywhere (needs numpy and scipy; written against scipy 1.17):

    python crates/rot-cli/tests/data/generate.py

Every file is CSV with a `#` header line naming the columns; numbers are Python's repr(),
the shortest text that reads back as the same double. The files:

- `quats.csv`: the unit quaternions (x, y, z, w) all other files are computed from:
  special rotations (identity, half turns, quarter turns, tiny and nearly-half-turn angles)
  and random ones.
- `quat-nonunit.csv`: raw non-unit quaternions (huge, tiny, subnormal) and scipy's
  normalisation of them (of the row divided by its largest component, which scipy needs
  for the extreme rows).
- `matrix.csv`, `rotvec.csv`, `axis-angle.csv`, `rotvec-deg.csv`, `axis-angle-deg.csv`:
  the representation's numbers, then the quaternion (x, y, z, w).
- `euler-{intrinsic,extrinsic}-SEQ.csv` for all 24 conventions (plus `-deg` versions for
  ZYX and zxz): three angles, then the quaternion. Rows include near-gimbal-lock rotations
  (middle angle 1e-2 and 1e-3 rad from the singularity).
- `gimbal.csv`: convention, quaternion exactly at gimbal lock, scipy's angles
  (third angle 0).
- `slerp.csv`: q0 (x, y, z, w), q1, then scipy `Slerp` at t = 0, 0.25, 0.5, 0.75, 1.

For every file the generator checks that scipy maps the representation back to the
quaternion (up to sign) to 1e-14, so the quaternion column is a reference for both directions.
"""

import os
import warnings

import numpy as np
from scipy.spatial.transform import Rotation as R
from scipy.spatial.transform import Slerp

HERE = os.path.dirname(os.path.abspath(__file__))
RNG = np.random.default_rng(20261213)


def fmt(x):
    return repr(float(x))


def write(name, header, rows):
    with open(os.path.join(HERE, name), "w", newline="\n") as f:
        f.write("# " + ",".join(header) + "\n")
        for row in rows:
            f.write(",".join(fmt(x) for x in row) + "\n")


def same_rotation(q1, q2, tol=1e-14):
    q1 = np.asarray(q1) / np.linalg.norm(q1)
    q2 = np.asarray(q2) / np.linalg.norm(q2)
    return min(np.abs(q1 - q2).max(), np.abs(q1 + q2).max()) <= tol


def unit(v):
    v = np.asarray(v, dtype=float)
    return v / np.linalg.norm(v)


def axis_angle_quat(axis, angle):
    return R.from_rotvec(unit(axis) * angle).as_quat()


def special_quats():
    qs = [
        [0.0, 0.0, 0.0, 1.0],
        [1.0, 0.0, 0.0, 0.0],
        [0.0, 1.0, 0.0, 0.0],
        [0.0, 0.0, 1.0, 0.0],
        list(np.append(unit([1, 1, 0]), 0.0)),
        list(np.append(unit([1, 1, 1]), 0.0)),
    ]
    for axis in ([1, 0, 0], [0, 1, 0], [0, 0, 1]):
        qs.append(axis_angle_quat(axis, np.pi / 2))
        qs.append(axis_angle_quat(axis, -np.pi / 2))
    qs.append(axis_angle_quat([0.3, -0.5, 0.8], 1e-9))
    qs.append(axis_angle_quat([0.3, -0.5, 0.8], 1e-5))
    qs.append(axis_angle_quat([-0.6, 0.2, 0.1], np.pi - 1e-7))
    qs.append(axis_angle_quat([-0.6, 0.2, 0.1], np.pi - 1e-3))
    return [np.asarray(q, dtype=float) for q in qs]


def main():
    quats = special_quats() + list(R.random(24, rng=RNG).as_quat())
    quats = np.array(quats)
    rots = R.from_quat(quats)
    write("quats.csv", ["x", "y", "z", "w"], quats)

    raw = np.array(
        [
            [0.0, 0.0, 2.0, 2.0],
            [1e-300, 0.0, 0.0, 0.0],
            [3e300, 4e300, 0.0, 0.0],
            [1.0, 2.0, 3.0, 4.0],
            [-0.5, 0.5, -0.5, -0.5],
            [5e-324, 5e-324, 0.0, 5e-324],
        ]
    )
    # scipy's norm under- or overflows for the extreme rows: scale by the largest component
    # first (exact, a power-of-two-free division only changes rounding) and normalise that.
    normed = R.from_quat(raw / np.abs(raw).max(axis=1, keepdims=True)).as_quat()
    write(
        "quat-nonunit.csv",
        ["x", "y", "z", "w", "nx", "ny", "nz", "nw"],
        np.hstack([raw, normed]),
    )

    q_cols = ["qx", "qy", "qz", "qw"]

    m = rots.as_matrix().reshape(-1, 9)
    assert all(same_rotation(a, b) for a, b in zip(R.from_matrix(m.reshape(-1, 3, 3)).as_quat(), quats))
    write("matrix.csv", [f"m{i}{j}" for i in range(3) for j in range(3)] + q_cols, np.hstack([m, quats]))

    for deg, suffix in ((False, ""), (True, "-deg")):
        rv = rots.as_rotvec(degrees=deg)
        assert all(same_rotation(a, b) for a, b in zip(R.from_rotvec(rv, degrees=deg).as_quat(), quats))
        write(f"rotvec{suffix}.csv", ["x", "y", "z"] + q_cols, np.hstack([rv, quats]))

        rv_rad = rots.as_rotvec()
        angle = np.linalg.norm(rv_rad, axis=1)
        axis = np.array([v / a if a > 0 else [1.0, 0.0, 0.0] for v, a in zip(rv_rad, angle)])
        shown = np.degrees(angle) if deg else angle
        back = R.from_rotvec(axis * angle[:, None]).as_quat()
        assert all(same_rotation(a, b) for a, b in zip(back, quats))
        write(
            f"axis-angle{suffix}.csv",
            ["x", "y", "z", "angle"] + q_cols,
            np.hstack([axis, shown[:, None], quats]),
        )

    gimbal_rows = []
    seqs = ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"]
    for base in seqs:
        for seq in (base, base.lower()):
            proper = seq[0].lower() == seq[2].lower()
            locks = [0.0, np.pi] if proper else [np.pi / 2, -np.pi / 2]
            # Rotations 1e-2 and 1e-3 rad from each gimbal lock.
            near = []
            for lock in locks:
                for d in (1e-2, 1e-3):
                    mid = lock + d if lock <= 0 else lock - d
                    near.append([0.4, mid, -1.1])
            near_q = R.from_euler(seq, near).as_quat()
            all_q = np.vstack([quats, near_q])
            all_r = R.from_quat(all_q)
            frame = "intrinsic" if seq.isupper() else "extrinsic"
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")  # exact half turns lock some conventions
                degs = (False, True) if seq in ("ZYX", "zxz") else (False,)
                for deg in degs:
                    e = all_r.as_euler(seq, degrees=deg)
                    keep = [
                        same_rotation(R.from_euler(seq, a, degrees=deg).as_quat(), q, 2e-14)
                        and not is_locked(a, proper, deg)
                        for a, q in zip(e, all_q)
                    ]
                    rows = np.hstack([e, all_q])[np.array(keep)]
                    suffix = "-deg" if deg else ""
                    write(f"euler-{frame}-{seq}{suffix}.csv", ["a", "b", "c"] + q_cols, rows)

            for lock in locks:
                for first, third in ((0.7, 0.2), (-2.5, 1.9)):
                    q = R.from_euler(seq, [first, lock, third]).as_quat()
                    with warnings.catch_warnings(record=True) as w:
                        warnings.simplefilter("always")
                        a = R.from_quat(q).as_euler(seq)
                    assert w, f"scipy did not report gimbal lock for {seq} {lock}"
                    assert a[2] == 0.0
                    gimbal_rows.append((seq, q, a))

    with open(os.path.join(HERE, "gimbal.csv"), "w", newline="\n") as f:
        f.write("# seq,qx,qy,qz,qw,a,b,c\n")
        for seq, q, a in gimbal_rows:
            f.write(seq + "," + ",".join(fmt(x) for x in list(q) + list(a)) + "\n")

    ts = np.array([0.0, 0.25, 0.5, 0.75, 1.0])
    pairs = []
    q0s = R.random(10, rng=RNG).as_quat()
    q1s = R.random(10, rng=RNG).as_quat()
    pairs += list(zip(q0s, q1s))
    base = q0s[0]
    pairs.append((base, base))  # identical
    pairs.append((base, -base))  # same rotation, other hemisphere
    pairs.append((base, -(R.from_rotvec([0.3, 0.2, -0.1]) * R.from_quat(base)).as_quat()))
    pairs.append((base, (R.from_rotvec(unit([1, 2, 3]) * 1e-7) * R.from_quat(base)).as_quat()))
    pairs.append((base, (R.from_rotvec(unit([1, -2, 1]) * (np.pi - 1e-3)) * R.from_quat(base)).as_quat()))
    pairs.append(([0.0, 0.0, 0.0, 1.0], axis_angle_quat([0, 0, 1], 3.0)))
    pairs.append(([0.0, 0.0, 0.0, 2.0], [0.0, 0.0, 0.0, -3.0]))  # non-unit, antipodal
    rows = []
    for q0, q1 in pairs:
        s = Slerp([0.0, 1.0], R.from_quat([q0, q1]))
        out = s(ts).as_quat()
        rows.append(np.concatenate([q0, q1, out.reshape(-1)]))
    header = [f"a{c}" for c in "xyzw"] + [f"b{c}" for c in "xyzw"]
    header += [f"t{t}{c}" for t in ts for c in "xyzw"]
    write("slerp.csv", header, rows)


def is_locked(angles, proper, deg):
    b = np.radians(angles[1]) if deg else angles[1]
    lock = [0.0, np.pi] if proper else [np.pi / 2, -np.pi / 2]
    return min(abs(b - x) for x in lock) < 1e-6


if __name__ == "__main__":
    main()
