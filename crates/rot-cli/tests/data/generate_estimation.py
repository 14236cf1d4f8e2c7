#!/usr/bin/env python3
"""Generates the files the `rot ahrs` and `rot align` tests read, shaped like real logs, and
the results of the reference implementations on them (needs numpy, scipy and ahrs; written
against scipy 1.17 and ahrs 0.4.0):

    python crates/rot-cli/tests/data/generate_estimation.py

Inputs (laid out as the tools that make them write them), each from a known motion with
sensor noise, rounded as the tools print:

- `px4-flight.csv`: PX4's `sensor_combined` topic as `ulog2csv` writes it: `timestamp` in
  integer microseconds (250 Hz with jitter), `gyro_rad[0..2]` (rad/s, with a bias),
  `accelerometer_m_s2[0..2]` (specific force: -g along z at rest), 8 significant digits, in
  PX4's body axes (FRD) of an attitude in NED.
- `px4-flight-mag.csv`: the older `sensor_combined` layout that carried the magnetometer
  (`magnetometer_ga[0..2]`, gauss) and the barometer beside the gyroscope and accelerometer.
- `ros-imu-raw.csv`: `rostopic echo -p` of a `sensor_msgs/Imu` topic from a driver without
  an orientation estimate (orientation zero, `orientation_covariance0` = -1, as REP 145
  says): `%time` and `field.header.stamp` in 19-digit nanoseconds (100 Hz with jitter),
  `field.angular_velocity.*`, `field.linear_acceleration.*` (+g along z at rest), body axes
  FLU of an attitude in ENU.
- `mocap-markers.csv`: a motion-capture export, one frame per line: four markers' offsets
  from the rigid body's pivot in the room's axes (`Marker1:X` ...), the same markers in the
  body's own axes (`Model1:X` ..., the rigid-body definition), and a weight per marker.
- `mocap-long.csv`: the same kind of data in long form, one marker per line
  (`frame,time,marker,x,y,z,model_x,model_y,model_z,weight`); markers drop out in some
  frames, one frame keeps only two.

Expected results (`#` header line, Python's repr of each double):

- `px4-flight.ahrs.csv`: ahrs' `Madgwick.updateIMU` (gain 0.033) along the log, from the
  true attitude at the first sample in the filters' world axes (z up, x north: NWU), the
  step `dt` the integer difference of the stamps over 10⁶: one row per line, w, x, y, z.
- `px4-flight-mag.ahrs.csv`: ahrs' `Madgwick.updateMARG` (gain 0.041) from the TRIAD
  attitude of the first line (scipy's `align_vectors` of up and north onto the first
  accelerometer and magnetometer readings, gravity weighted infinitely), w, x, y, z.
- `ros-imu-raw.ahrs.csv`: ahrs' `Mahony.updateIMU` (k_P 1, k_I 0.3) from the true attitude
  in NWU: w, x, y, z, then the bias estimate b after the step.
- `*.truth.csv`: the true attitude at each line in the filters' world axes (NWU), x, y, z, w.
- `mocap-markers.align.csv`: scipy's `align_vectors(a, b, weights, return_sensitivity=True)`
  of each line (a the room offsets, b the model's): quaternion x, y, z, w, RSSD, the
  sensitivity matrix row by row; then the same with the first marker's weight infinite:
  x, y, z, w, RSSD.
- `mocap-long.align.csv`: per frame of `mocap-long.csv`: the frame, x, y, z, w, RSSD, and the
  sensitivity matrix (NaN for a frame of fewer than two markers: none has).
"""

import os
import sys
import warnings

import numpy as np
from scipy.spatial.transform import Rotation as R
from ahrs.filters import Madgwick, Mahony

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from generate import fmt, write  # noqa: E402

RNG = np.random.default_rng(20261220 + 22)
G = 9.80665


def write_text(name, lines):
    with open(os.path.join(HERE, name), "w", newline="\n") as f:
        for line in lines:
            f.write(line + "\n")


def g8(x):
    """A float32 log value as ulog2csv prints it: 8 significant digits."""
    return "%.8g" % x


def attitude(t):
    """The vehicle's attitude (body to world) at t seconds: yaw turning, pitch and roll
    swinging."""
    yaw = 0.4 + 0.6 * t + 0.2 * np.sin(0.9 * t)
    pitch = 0.25 * np.sin(1.7 * t + 0.2)
    roll = 0.35 * np.sin(1.1 * t) + 0.1 * np.cos(2.3 * t)
    return R.from_euler("ZYX", [yaw, pitch, roll])


def body_rate(t):
    """The body rate of `attitude` at t (central difference, accurate to ~1e-10)."""
    h = 1e-6
    return (attitude(t - h).inv() * attitude(t + h)).as_rotvec() / (2 * h)


# The filters' world axes (z up, x toward the horizontal field: north, west, up) from NED
# and from ENU.
NWU_FROM_NED = R.from_euler("x", 180, degrees=True)
NWU_FROM_ENU = R.from_euler("z", -90, degrees=True)


def stamps_us(n, start, period, jitter):
    steps = period + RNG.integers(-jitter, jitter + 1, size=n - 1)
    return [start] + [int(x) for x in start + np.cumsum(steps)]


def readings(r, t, gravity_world, field_world, bias):
    """Gyroscope, accelerometer, magnetometer readings of attitude r at t, with noise."""
    w = body_rate(t) + bias + RNG.normal(0, 0.003, 3)
    a = r.inv().apply(gravity_world) + RNG.normal(0, 0.04, 3)
    m = r.inv().apply(field_world) + RNG.normal(0, 0.004, 3)
    return w, a, m


def q_wxyz(r):
    x, y, z, w = r.as_quat()
    return np.array([w, x, y, z])


def px4(mag):
    n = 400
    stamps = stamps_us(n, 223460817 if mag else 123460821, 4000, 25)
    t0 = stamps[0]
    if mag:
        header = (
            ["timestamp"]
            + ["gyro_rad[%d]" % i for i in range(3)]
            + ["gyro_integral_dt", "accelerometer_timestamp_relative"]
            + ["accelerometer_m_s2[%d]" % i for i in range(3)]
            + ["accelerometer_integral_dt", "magnetometer_timestamp_relative"]
            + ["magnetometer_ga[%d]" % i for i in range(3)]
            + ["baro_timestamp_relative", "baro_alt_meter", "baro_temp_celcius"]
        )
    else:
        header = (
            ["timestamp"]
            + ["gyro_rad[%d]" % i for i in range(3)]
            + ["gyro_integral_dt", "accelerometer_timestamp_relative"]
            + ["accelerometer_m_s2[%d]" % i for i in range(3)]
            + ["accelerometer_integral_dt", "accelerometer_clipping", "gyro_clipping"]
            + ["accel_calibration_count", "gyro_calibration_count"]
        )
    lines = [",".join(header)]
    gyr, acc, mags, truth = [], [], [], []
    bias = np.array([0.004, -0.006, 0.002])
    # NED: specific force up (-z), the field north and down (a dip of about 65°).
    field = np.array([0.21, 0.0, 0.45])
    for k, s in enumerate(stamps):
        t = (s - t0) / 1e6
        r = attitude(t)
        truth.append(NWU_FROM_NED * r)
        w, a, m = readings(r, t, [0.0, 0.0, -G], field, bias)
        wt, at, mt = [g8(x) for x in w], [g8(x) for x in a], [g8(x) for x in m]
        gyr.append([float(x) for x in wt])
        acc.append([float(x) for x in at])
        mags.append([float(x) for x in mt])
        dt = s - stamps[k - 1] if k else 4000
        row = [str(s)] + wt + [str(dt), "0"] + at + [str(dt)]
        if mag:
            row += ["-1200"] + mt + ["-2400", g8(488.1 + 0.3 * t), g8(31.25)]
        else:
            row += ["0", "0", "1", "1"]
        lines.append(",".join(row))
    name = "px4-flight-mag" if mag else "px4-flight"
    write_text(name + ".csv", lines)
    write(
        name + ".truth.csv",
        ["x", "y", "z", "w (true attitude, body to NWU)"],
        [r.as_quat() for r in truth],
    )
    gyr, acc, mags = np.array(gyr), np.array(acc), np.array(mags)
    if mag:
        q0 = triad(acc[0], mags[0])
        f = Madgwick(gain=0.041)
    else:
        q0 = q_wxyz(truth[0])
        f = Madgwick(gain=0.033)
    Q = [q0]
    for k in range(1, n):
        dt = (stamps[k] - stamps[k - 1]) / 1e6
        if mag:
            Q.append(f.updateMARG(Q[-1], gyr[k], acc[k], mags[k], dt=dt))
        else:
            Q.append(f.updateIMU(Q[-1], gyr[k], acc[k], dt=dt))
    write(name + ".ahrs.csv", ["w", "x", "y", "z (ahrs Madgwick)"], Q)
    err = max(
        (R.from_quat(np.roll(q, -1)).inv() * r).magnitude() for q, r in zip(Q[100:], truth[100:])
    )
    print("%s: Madgwick within %.2f deg of the truth after 100 samples" % (name, np.degrees(err)))


def triad(acc, mag):
    """The TRIAD attitude (w, x, y, z) in NWU: up onto the accelerometer exactly, north onto
    the magnetometer's part across it."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        r, _ = R.align_vectors([[0, 0, 1], [1, 0, 0]], [acc, mag], weights=[np.inf, 1])
    return q_wxyz(r)


def ros():
    n = 300
    start = 1700000123456789012
    steps = 10_000_000 + RNG.integers(-300_000, 300_001, size=n - 1)
    stamps = [start] + [int(x) for x in start + np.cumsum(steps)]
    cov = ["0.0"] * 9
    header = (
        ["%time", "field.header.seq", "field.header.stamp", "field.header.frame_id"]
        + ["field.orientation." + c for c in "xyzw"]
        + ["field.orientation_covariance%d" % i for i in range(9)]
        + ["field.angular_velocity." + c for c in "xyz"]
        + ["field.angular_velocity_covariance%d" % i for i in range(9)]
        + ["field.linear_acceleration." + c for c in "xyz"]
        + ["field.linear_acceleration_covariance%d" % i for i in range(9)]
    )
    lines = [",".join(header)]
    gyr, acc, truth = [], [], []
    bias = np.array([-0.01, 0.008, 0.005])
    for k, s in enumerate(stamps):
        t = (s - start) / 1e9
        r = attitude(t)
        truth.append(NWU_FROM_ENU * r)
        w, a, _ = readings(r, t, [0.0, 0.0, G], np.zeros(3), bias)
        wt, at = ["%.9g" % x for x in w], ["%.9g" % x for x in a]
        gyr.append([float(x) for x in wt])
        acc.append([float(x) for x in at])
        lines.append(
            ",".join(
                [str(s + 385_000), str(k), str(s), "imu_link"]
                + ["0.0", "0.0", "0.0", "0.0", "-1.0"]
                + cov[1:]
                + wt
                + ["0.0004"] + cov[1:4] + ["0.0004"] + cov[5:8] + ["0.0004"]
                + at
                + ["0.0016"] + cov[1:4] + ["0.0016"] + cov[5:8] + ["0.0016"]
            )
        )
    write_text("ros-imu-raw.csv", lines)
    write(
        "ros-imu-raw.truth.csv",
        ["x", "y", "z", "w (true attitude, body to NWU)"],
        [r.as_quat() for r in truth],
    )
    f = Mahony(k_P=1.0, k_I=0.3)
    f.b = np.zeros(3)
    Q = [q_wxyz(truth[0])]
    rows = [list(Q[0]) + [0.0, 0.0, 0.0]]
    for k in range(1, n):
        dt = (stamps[k] - stamps[k - 1]) / 1e9
        Q.append(f.updateIMU(Q[-1], np.array(gyr[k]), np.array(acc[k]), dt=dt))
        rows.append(list(Q[-1]) + list(f.b))
    write(
        "ros-imu-raw.ahrs.csv",
        ["w", "x", "y", "z (ahrs Mahony)", "bx", "by", "bz"],
        rows,
    )


# The rigid body's markers in its own axes (metres).
MODEL = np.array(
    [
        [0.052, 0.004, -0.011],
        [-0.018, 0.079, 0.006],
        [-0.041, -0.033, 0.024],
        [0.012, 0.021, 0.066],
        [0.030, -0.045, -0.020],
    ]
)


def f6(x):
    return "%.6f" % x


def mocap_markers():
    n = 60
    lines = [
        ",".join(
            ["Frame", "Time (Seconds)"]
            + ["Marker%d:%s" % (i + 1, c) for i in range(4) for c in "XYZ"]
            + ["Model%d:%s" % (i + 1, c) for i in range(4) for c in "XYZ"]
            + ["Weight%d" % (i + 1) for i in range(4)]
        )
    ]
    rows = []
    for k in range(n):
        t = k / 120.0
        r = attitude(3 * t) * R.from_rotvec([0.3, -0.2, 1.1])
        a = r.apply(MODEL[:4]) + RNG.normal(0, 0.0004, (4, 3))
        wt = RNG.uniform(0.5, 1.0, 4)
        at = [[f6(x) for x in v] for v in a]
        bt = [[f6(x) for x in v] for v in MODEL[:4]]
        wtt = ["%.3f" % x for x in wt]
        lines.append(
            ",".join(
                [str(k + 1), f6(t)] + sum(at, []) + sum(bt, []) + wtt
            )
        )
        a = np.array([[float(x) for x in v] for v in at])
        b = np.array([[float(x) for x in v] for v in bt])
        w = np.array([float(x) for x in wtt])
        rot, rssd, sens = R.align_vectors(a, b, weights=w, return_sensitivity=True)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            wp = w.copy()
            wp[0] = np.inf
            prim, prssd = R.align_vectors(a, b, weights=wp)
        rows.append(
            list(rot.as_quat()) + [rssd] + list(sens.ravel()) + list(prim.as_quat()) + [prssd]
        )
    write_text("mocap-markers.csv", lines)
    write(
        "mocap-markers.align.csv",
        ["x", "y", "z", "w", "rssd"]
        + ["s%d%d" % (i, j) for i in range(3) for j in range(3)]
        + ["x", "y", "z", "w", "rssd (first marker weighted infinitely)"],
        rows,
    )


def mocap_long():
    lines = ["frame,time,marker,x,y,z,model_x,model_y,model_z,weight"]
    rows = []
    for k in range(40):
        frame = 1000 + k
        t = k / 100.0
        r = attitude(2 * t + 1.0) * R.from_rotvec([-0.7, 0.4, 0.2])
        present = [i for i in range(5) if not (k % 9 == 4 and i == 2) and not (k % 13 == 7 and i == 0)]
        if k == 21:
            present = [1, 3]
        a_rows, b_rows, w_rows = [], [], []
        for i in present:
            a = r.apply(MODEL[i]) + RNG.normal(0, 0.0004, 3)
            at, bt = [f6(x) for x in a], [f6(x) for x in MODEL[i]]
            wt = "%.3f" % RNG.uniform(0.5, 1.0)
            lines.append(
                ",".join([str(frame), f6(t), "M%d" % (i + 1)] + at + bt + [wt])
            )
            a_rows.append([float(x) for x in at])
            b_rows.append([float(x) for x in bt])
            w_rows.append(float(wt))
        rot, rssd, sens = R.align_vectors(
            np.array(a_rows), np.array(b_rows), weights=np.array(w_rows), return_sensitivity=True
        )
        rows.append([frame] + list(rot.as_quat()) + [rssd] + list(sens.ravel()))
    write_text("mocap-long.csv", lines)
    write(
        "mocap-long.align.csv",
        ["frame", "x", "y", "z", "w", "rssd"]
        + ["s%d%d" % (i, j) for i in range(3) for j in range(3)],
        rows,
    )


if __name__ == "__main__":
    px4(False)
    px4(True)
    ros()
    mocap_markers()
    mocap_long()
