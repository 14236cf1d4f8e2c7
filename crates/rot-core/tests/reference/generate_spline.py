#!/usr/bin/env python3
"""Writes the scipy reference vectors of scipy's `RotationSpline` that
tests/scipy_spline.rs checks rot-core's `RotationSpline` against.

    python3 -m venv .venv && .venv/bin/pip install scipy
    .venv/bin/python crates/rot-core/tests/reference/generate_spline.py

scipy solves the spline's rates by a fixed-point iteration that stops after `MAX_ITER = 10`
rounds or a relative change under `TOL = 1e-9`. The curve scipy defines is the fixed point, so
this generator evaluates two splines per case:

- "converged": scipy's own algorithm with `MAX_ITER` raised and `TOL` lowered (the class
  constants monkeypatched), until the change is at rounding level; its acceleration jumps at
  the keys are then measured here and the case is kept only if they are at rounding level;
- "stock": scipy as shipped, to show what its early stop leaves.

Deterministic (fixed seed). Every float is Python's repr, which round-trips exactly through
Rust's `str::parse::<f64>()`. Files (one header line each):

- `spline_keys.csv`: `case,t,x,y,z,w` the keys of each case (quaternions scalar last);
- `spline_diverged_keys.csv`: the keys of the cases where scipy's fixed point diverges (no
  reference curve; rot-core's spline through them is checked for continuity instead);
- `spline_eval.csv`: `case,t,` then for the converged spline the rotation `x,y,z,w`, the rate
  `wx,wy,wz` and the acceleration `ax,ay,az`, then the same nine columns for stock scipy
  (`s_` prefix).
"""

import os

import numpy as np
import scipy
from scipy.spatial.transform import Rotation as R
from scipy.spatial.transform import RotationSpline
from scipy.spatial.transform import _rotation_spline as rs

SEED = 20261220
HERE = os.path.dirname(os.path.abspath(__file__))
rng = np.random.default_rng(SEED)


def fmt(x):
    return repr(float(x))


def spline(times, rots, max_iter, tol):
    """scipy's RotationSpline with the iteration constants set, restored afterwards."""
    old = (RotationSpline.MAX_ITER, RotationSpline.TOL)
    RotationSpline.MAX_ITER, RotationSpline.TOL = max_iter, tol
    try:
        return RotationSpline(times, rots)
    finally:
        RotationSpline.MAX_ITER, RotationSpline.TOL = old


def c2_jump(s, times):
    """Largest jump of angular acceleration at an interior key, relative to the largest
    acceleration at the keys, from scipy's own piecewise polynomial (left limit: the previous
    piece evaluated at the key)."""
    pp = s.interpolator
    worst = 0.0
    scale = 1e-300
    for k in range(1, len(times) - 1):
        h = times[k] - times[k - 1]
        c = pp.c[:, k - 1, :]  # cubic of segment k-1, highest power first
        p = ((c[0] * h + c[1]) * h + c[2]) * h + c[3]
        pd = (3 * c[0] * h + 2 * c[1]) * h + c[2]
        pdd = 6 * c[0] * h + 2 * c[1]
        left = rs._compute_angular_acceleration(p[None], pd[None], pdd[None])[0]
        right = s(times[k], 2)
        worst = max(worst, np.max(np.abs(left - right)))
        scale = max(scale, np.max(np.abs(right)), np.max(np.abs(left)))
    return worst / scale


def random_times(n, spread):
    dt = rng.uniform(0.05, 1.0, n - 1) * np.exp(rng.uniform(-spread, spread, n - 1))
    t0 = rng.uniform(-2.0, 2.0)
    return t0 + np.concatenate([[0.0], np.cumsum(dt)])


def cases():
    out = []
    # Random keys (uniform rotations: large turns between keys) at uneven times.
    for _ in range(60):
        n = int(rng.integers(3, 12))
        out.append(("random", random_times(n, 1.0), R.random(n, random_state=rng)))
    # Hard cases: turns near π between keys, very uneven times, many keys, small steps.
    for _ in range(6):
        n = int(rng.integers(4, 9))
        axes = rng.normal(size=(n - 1, 3))
        axes /= np.linalg.norm(axes, axis=1)[:, None]
        steps = R.from_rotvec(axes * rng.uniform(2.8, 3.1, (n - 1, 1)))
        keys = [R.random(random_state=rng)]
        for s in steps:
            keys.append(keys[-1] * s)
        out.append(("near_pi", random_times(n, 0.3), R.concatenate(keys)))
    for _ in range(4):
        n = int(rng.integers(4, 9))
        out.append(("uneven", random_times(n, 3.0), R.random(n, random_state=rng)))
    for _ in range(2):
        n = 30
        out.append(("many", random_times(n, 1.0), R.random(n, random_state=rng)))
    for _ in range(3):
        n = int(rng.integers(4, 9))
        rv = np.cumsum(rng.normal(scale=0.2, size=(n, 3)), axis=0)
        out.append(("smooth", random_times(n, 0.5), R.from_rotvec(rv)))
    # Two keys (no solve) and three keys (one interior rate).
    out.append(("two", random_times(2, 0.5), R.random(2, random_state=rng)))
    out.append(("three", random_times(3, 0.5), R.random(3, random_state=rng)))
    return out


def main():
    keys_rows = ["case,t,x,y,z,w"]
    cols = ["x", "y", "z", "w", "wx", "wy", "wz", "ax", "ay", "az"]
    eval_rows = ["case,t," + ",".join(cols[:10]) + "," + ",".join("s_" + c for c in cols)]
    summary = []
    diverged_rows = ["case,t,x,y,z,w"]
    kept = 0
    for case, (kind, times, rots) in enumerate(cases()):
        stock = spline(times, rots, 10, 1e-9)
        try:
            with np.errstate(all="ignore"):
                conv = spline(times, rots, 20000, 1e-15)
        except ValueError:
            summary.append(f"case {case} ({kind}): scipy's fixed point diverges, skipped")
            for t, q in zip(times, rots.as_quat()):
                diverged_rows.append(",".join([str(case), fmt(t)] + [fmt(c) for c in q]))
            continue
        jump = c2_jump(conv, times)
        jump_stock = c2_jump(stock, times)
        if len(times) > 2 and not jump < 1e-11:
            summary.append(f"case {case} ({kind}): fixed point not reached (jump {jump:.1e}), skipped")
            continue
        kept += 1
        for t, q in zip(times, rots.as_quat()):
            keys_rows.append(",".join([str(case), fmt(t)] + [fmt(c) for c in q]))
        lo, hi = times[0], times[-1]
        ts = np.concatenate([
            times,
            rng.uniform(lo, hi, 40),
            rng.uniform(lo - 0.3 * (hi - lo), lo, 3),
            rng.uniform(hi, hi + 0.3 * (hi - lo), 3),
        ])
        for t in ts:
            row = [str(case), fmt(t)]
            for s in (conv, stock):
                row += [fmt(c) for c in s(t).as_quat()]
                row += [fmt(c) for c in s(t, 1)]
                row += [fmt(c) for c in s(t, 2)]
            eval_rows.append(",".join(row))
        err = np.max((conv(ts).inv() * stock(ts)).magnitude())
        summary.append(f"case {case} ({kind}, {len(times)} keys): stock scipy {err:.2e} rad from "
                       f"converged; jumps converged {jump:.1e}, stock {jump_stock:.1e}")
    with open(os.path.join(HERE, "spline_keys.csv"), "w") as f:
        f.write("\n".join(keys_rows) + "\n")
    with open(os.path.join(HERE, "spline_eval.csv"), "w") as f:
        f.write("\n".join(eval_rows) + "\n")
    with open(os.path.join(HERE, "spline_diverged_keys.csv"), "w") as f:
        f.write("\n".join(diverged_rows) + "\n")
    print("\n".join(summary))
    print(f"scipy {scipy.__version__}, numpy {np.__version__}: {kept} cases written")


if __name__ == "__main__":
    main()
