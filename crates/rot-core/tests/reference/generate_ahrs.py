#!/usr/bin/env python3
"""Writes the reference runs of the Madgwick and Mahony filters of the `ahrs` package, which
tests/ahrs_reference.rs checks rot-core's filters against.

    python3 -m venv .venv && .venv/bin/pip install scipy numpy ahrs
    .venv/bin/python crates/rot-core/tests/reference/generate_ahrs.py

Deterministic (fixed seed). Two recordings of a moving IMU with a magnetometer: `0` at a fixed
100 Hz, `1` at a jittered rate (intervals 3..5 ms). Their readings look like a real sensor's
(m/s², rad/s with a constant bias and white noise, µT), are rounded to 9 significant digits
before any filter sees them, and include the samples the filters guard against: a gyroscope
reading of exactly zero, a zero accelerometer and a zero magnetometer reading.

Every run feeds one recording, sample by sample, to `updateIMU` or `updateMARG` of a filter
object with the run's gains, from the run's initial attitude (and, for Mahony, initial bias),
passing each sample's own `dt`. ahrs' `updateMARG`, when it falls back to `updateIMU` for a zero
magnetometer reading, uses the filter's construction-time `Dt` rather than the `dt` passed: the
filters are constructed with `Dt` equal to the interval of that sample, so the runs do not depend
on that quirk. See README.md in this folder for the columns.
"""

import os

import ahrs
import numpy as np
from ahrs.filters import Madgwick, Mahony
from scipy.spatial.transform import Rotation as R

HERE = os.path.dirname(os.path.abspath(__file__))
SEED = 20261220
rng = np.random.default_rng(SEED)
N = 3000  # samples per recording
EVERY = 4  # attitudes are written after every EVERY-th sample, and after the last
G = 9.80665
# Earth's field in a z-up world with its horizontal part along +x (48 µT, dip 64° down).
DIP = np.radians(64.0)
FIELD = 48.0 * np.array([np.cos(DIP), 0.0, -np.sin(DIP)])
GYRO_BIAS = np.array([0.012, -0.021, 0.008])
# Indices of the guarded samples in every recording.
ZERO_GYR, ZERO_ACC, ZERO_MAG = 700, 1400, 2100


def g9(x):
    """`x` rounded to 9 significant digits, as written."""
    return float("%.9g" % x)


def rates(t):
    """A smooth body rate (rad/s): a few incommensurate sinusoids per axis."""
    return np.array([
        0.9 * np.sin(0.7 * t) + 0.3 * np.sin(2.3 * t + 0.4),
        0.7 * np.sin(0.5 * t + 1.0) + 0.25 * np.cos(1.9 * t),
        0.5 * np.cos(0.3 * t) + 0.4 * np.sin(1.3 * t + 2.0),
    ])


def recording(jitter):
    """Readings (gyr, acc, mag, dt), each an array of N rows."""
    if jitter:
        dt = rng.uniform(0.003, 0.005, N)
    else:
        dt = np.full(N, 0.01)
    dt[ZERO_MAG] = 0.004 if jitter else 0.01
    truth = R.from_euler("ZYX", [0.4, -0.2, 0.3])
    t = 0.0
    gyr, acc, mag = np.zeros((N, 3)), np.zeros((N, 3)), np.zeros((N, 3))
    for k in range(N):
        # The attitude at this sample's time (fine steps of the exact exponential).
        sub = 8
        for _ in range(sub):
            h = dt[k] / sub
            truth = truth * R.from_rotvec(rates(t + 0.5 * h) * h)
            t += h
        w = rates(t)
        lin = 0.3 * np.array([np.sin(1.1 * t), np.cos(0.8 * t), 0.5 * np.sin(0.6 * t)])
        gyr[k] = w + GYRO_BIAS + rng.normal(0.0, 0.004, 3)
        acc[k] = truth.inv().apply(np.array([0.0, 0.0, G]) + lin) + rng.normal(0.0, 0.03, 3)
        mag[k] = truth.inv().apply(FIELD) + rng.normal(0.0, 0.4, 3)
    gyr[ZERO_GYR] = 0.0
    acc[ZERO_ACC] = 0.0
    mag[ZERO_MAG] = 0.0
    r = np.vectorize(g9)
    return r(gyr), r(acc), r(mag), r(dt)


RECORDINGS = [recording(False), recording(True)]

# (filter, mode, recording, gains, initial attitude [w, x, y, z], initial bias)
Q_TILTED = R.from_euler("ZYX", [1.1, 0.5, -0.7]).as_quat(scalar_first=True)
Q_NEAR = R.from_euler("ZYX", [0.35, -0.15, 0.25]).as_quat(scalar_first=True)
IDENTITY = np.array([1.0, 0.0, 0.0, 0.0])
RUNS = [
    ("madgwick", "imu", 0, (0.033, 0.0), IDENTITY, None),
    ("madgwick", "imu", 1, (0.1, 0.0), Q_TILTED, None),
    ("madgwick", "marg", 0, (0.041, 0.0), Q_NEAR, None),
    ("madgwick", "marg", 1, (0.2, 0.0), Q_TILTED, None),
    ("mahony", "imu", 0, (1.0, 0.3), IDENTITY, np.zeros(3)),
    ("mahony", "imu", 1, (2.5, 0.05), Q_TILTED, np.array([0.01, -0.02, 0.005])),
    ("mahony", "marg", 0, (1.0, 0.3), Q_NEAR, np.zeros(3)),
    ("mahony", "marg", 1, (0.5, 0.8), Q_TILTED, np.array([-0.004, 0.003, 0.02])),
]


def run(spec):
    """The attitude (and bias) after every sample of one run."""
    name, mode, rec, (g1, g2), q0, b0 = spec
    gyr, acc, mag, dt = RECORDINGS[rec]
    if name == "madgwick":
        f = Madgwick(gain=g1, Dt=dt[ZERO_MAG])
    else:
        f = Mahony(k_P=g1, k_I=g2, b0=b0, Dt=dt[ZERO_MAG])
    q = np.array(q0, dtype=float)
    qs, bs = [], []
    for k in range(N):
        if mode == "imu":
            q = f.updateIMU(q, gyr[k], acc[k], dt=dt[k])
        else:
            q = f.updateMARG(q, gyr[k], acc[k], mag[k], dt=dt[k])
        q = np.array(q, dtype=float)
        qs.append(q)
        bs.append(np.copy(f.b) if name == "mahony" else np.zeros(3))
    return np.array(qs), np.array(bs)


def f17(x):
    return "%.17g" % x


def main():
    path = os.path.join(HERE, "ahrs_inputs.csv")
    with open(path, "w", newline="\n") as out:
        out.write("recording,k,dt,gx,gy,gz,ax,ay,az,mx,my,mz\n")
        for i, (gyr, acc, mag, dt) in enumerate(RECORDINGS):
            for k in range(N):
                vals = [dt[k], *gyr[k], *acc[k], *mag[k]]
                out.write(f"{i},{k}," + ",".join("%.9g" % v for v in vals) + "\n")
    print(f"ahrs_inputs.csv: {os.path.getsize(path)} bytes")

    path = os.path.join(HERE, "ahrs_runs.csv")
    with open(path, "w", newline="\n") as out:
        out.write("run,filter,mode,recording,gain1,gain2,q0w,q0x,q0y,q0z,b0x,b0y,b0z\n")
        for i, (name, mode, rec, (g1, g2), q0, b0) in enumerate(RUNS):
            b0 = np.zeros(3) if b0 is None else b0
            vals = [g1, g2, *q0, *b0]
            out.write(f"{i},{name},{mode},{rec}," + ",".join(f17(v) for v in vals) + "\n")
    print(f"ahrs_runs.csv: {os.path.getsize(path)} bytes")

    path = os.path.join(HERE, "ahrs_attitudes.csv")
    with open(path, "w", newline="\n") as out:
        out.write("run,k,qw,qx,qy,qz,bx,by,bz\n")
        for i, spec in enumerate(RUNS):
            qs, bs = run(spec)
            for k in range(N):
                if k % EVERY == 0 or k == N - 1 or k in (ZERO_GYR, ZERO_ACC, ZERO_MAG):
                    vals = [*qs[k], *bs[k]]
                    out.write(f"{i},{k}," + ",".join(f17(v) for v in vals) + "\n")
    print(f"ahrs_attitudes.csv: {os.path.getsize(path)} bytes (ahrs {ahrs.__version__})")


if __name__ == "__main__":
    main()
