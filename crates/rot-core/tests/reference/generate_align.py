#!/usr/bin/env python3
"""Writes the scipy reference vectors for `Rotation.align_vectors` (Wahba's problem), which
tests/scipy_align.rs checks rot-core's `Rotation::align_vectors` against.

    python3 -m venv .venv && .venv/bin/pip install scipy
    .venv/bin/python crates/rot-core/tests/reference/generate_align.py

Deterministic (its own fixed seed); uses the CSV writer of generate.py. The inputs of the
well-conditioned sets are exactly representable in f32 (`f32` = 1), so the f32 tests read the
same inputs without rounding; the near-degenerate sets are exact in f64 only (`f32` = 0: a
rounding to f32 would move their rotation by ε_f32·σ₁/(σ₂+σ₃)). See README.md in this folder
for the columns.

Sets (`kind`): `random` (well-conditioned, n = 1, 2, 3, 10, 100, with and without weights:
vectors of lengths 0.5 .. 2, the targets rotated and perturbed by noise so that the rssd is
not small), `antiparallel` (one pair, exactly opposite), `inf` (one infinite weight at a random
place, n = 1, 2, 3, 10), and the near-degenerate `triad` (three orthogonal directions of a
random frame weighted 1, t, t·s with s in {0, 1}: singular values 1, t, t·s) and `bunched`
(directions within t of one line), t from 1e-2 to 1e-9, exact (noise-free: a = R b in f64) so
that the true rotation is known to ε_f64. `cond` is σ₁/(σ₂+σ₃) of scipy's SVD of B = Σ wᵢ aᵢ bᵢᵀ (the last singular
value with the sign of det B); `warned` is 1 when scipy warned that the rotation is not unique.
"""

import math
import os
import sys
import warnings

import numpy as np
import scipy
from scipy.spatial.transform import Rotation as R

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from generate import Csv, f32r, unit_vector  # noqa: E402

SEED = 20261222
rng = np.random.default_rng(SEED)

V = ["x", "y", "z"]
Q = ["qx", "qy", "qz", "qw"]
S9 = [f"s{i}{j}" for i in range(3) for j in range(3)]

pairs = Csv("align_pairs.csv", ["set", "f32", "w"] + ["a" + c for c in V] + ["b" + c for c in V])
results = Csv(
    "align_results.csv",
    ["set", "kind", "n", "weighted", "sens"] + Q + ["rssd"] + S9 + ["cond", "warned"]
    + ["true_" + c for c in Q],
)
next_set = 0


def signed_cond(a, b, w):
    """σ₁/(σ₂+σ₃) of B = Σ wᵢ aᵢ bᵢᵀ, σ₃ with the sign of det B (inf for a single pair)."""
    if len(a) == 1 or np.any(np.isinf(w)):
        return math.inf
    B = (w[:, None] * a).T @ b
    s = np.linalg.svd(B, compute_uv=False)
    if np.linalg.det(B) < 0:
        s[2] = -s[2]
    return s[0] / (s[1] + s[2]) if s[1] + s[2] > 0 else math.inf


def add(kind, a, b, w, weighted, truth=None, f32=True):
    """One set: its pairs, then scipy's answer (and the true rotation, if known). With `f32`
    the inputs are first rounded to f32 values."""
    global next_set
    if f32:
        a, b, w = f32r(a), f32r(b), f32r(w)
    n = len(a)
    sens = n > 1 and not np.any(np.isinf(w))
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        args = (a, b, w if weighted else None)
        if sens:
            rot, rssd, s = R.align_vectors(*args, return_sensitivity=True)
        else:
            rot, rssd = R.align_vectors(*args)
            s = np.zeros((3, 3))
    warned = any("not uniquely" in str(c.message) for c in caught)
    for i in range(n):
        pairs.add(str(next_set), str(int(f32)), w[i], a[i], b[i])
    tq = truth.as_quat() if truth is not None else np.zeros(4)
    results.add(str(next_set), kind, str(n), str(int(weighted)), str(int(sens)), rot.as_quat(),
                rssd, s, signed_cond(a, b, w), str(int(warned)), tq)
    next_set += 1


def random_vectors(n):
    return np.array([unit_vector(rng) * rng.uniform(0.5, 2.0) for _ in range(n)])


# Well-conditioned random sets, with noise.
for n, count in [(1, 30), (2, 30), (3, 30), (10, 30), (100, 10)]:
    for weighted in [False, True]:
        for _ in range(count):
            truth = R.random(rng=rng)
            b = f32r(random_vectors(n))
            a = truth.apply(b) + rng.normal(scale=rng.uniform(0.01, 0.2), size=(n, 3))
            w = rng.uniform(0.1, 3.0, n) if weighted else np.ones(n)
            add("random", a, b, w, weighted)

# One pair, exactly antiparallel (the half turn about scipy's chosen axis).
for _ in range(10):
    b = f32r(random_vectors(1))
    add("antiparallel", -2.0 * b, b, np.ones(1), False)
add("antiparallel", np.array([[0.0, 0.0, 1.0]]), np.array([[0.0, 0.0, -1.0]]), np.ones(1), False)

# One infinite weight.
for n, count in [(1, 10), (2, 30), (3, 30), (10, 30)]:
    for _ in range(count):
        truth = R.random(rng=rng)
        b = f32r(random_vectors(n))
        a = truth.apply(b) + rng.normal(scale=0.05, size=(n, 3))
        w = f32r(rng.uniform(0.1, 3.0, n))
        w[rng.integers(n)] = math.inf
        add("inf", a, b, w, True)

# Near-degenerate sets, exact: a = R b to rounding, the true rotation known.
for exponent in np.linspace(2.0, 9.0, 15):
    t = 10.0 ** -exponent
    for s in [0.0, 1.0]:
        for _ in range(4):
            truth = R.random(rng=rng)
            frame = R.random(rng=rng)
            b = frame.as_matrix().T  # rows: the frame's axes
            a = truth.apply(b)
            add("triad", a, b, np.array([1.0, t, t * s]), True, truth, f32=False)
    for _ in range(4):
        truth = R.random(rng=rng)
        axis = unit_vector(rng)
        n = 3 + int(rng.integers(8))
        b = np.array([axis + unit_vector(rng) * t for _ in range(n)])
        a = truth.apply(b)
        add("bunched", a, b, np.ones(n), False, truth, f32=False)


if __name__ == "__main__":
    print(f"scipy {scipy.__version__}, numpy {np.__version__}, seed {SEED}")
    for table in [pairs, results]:
        table.write()
