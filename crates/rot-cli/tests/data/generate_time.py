#!/usr/bin/env python3
"""Generates the time-series files the `rot integrate`, `rot velocity` and `rot unwrap` tests
read, shaped like real logs, and their expected results (needs numpy and scipy; written
against scipy 1.17):

    python crates/rot-cli/tests/data/generate_time.py

Inputs (laid out as the tools that make them write them):

- `px4-sensor-combined.csv`: PX4's `sensor_combined` topic as `ulog2csv` writes it:
  `timestamp` in integer microseconds (250 Hz with jitter), the body rates `gyro_rad[0..2]`
  (8 significant digits, as float32), and the accelerometer and counter columns beside them.
- `px4-vehicle-imu.csv`: PX4's `vehicle_imu`: `timestamp`, `timestamp_sample`, device ids,
  the delta angles `delta_angle[0..2]` (radians over each interval, integrated from the same
  motion), the delta velocities and the other fields.
- `ros-imu.csv`: `rostopic echo -p` of a `sensor_msgs/Imu` topic: `%time` and
  `field.header.stamp` in 19-digit nanoseconds (100 Hz with jitter), `field.header.frame_id`,
  the orientation quaternion (x, y, z, w; the sign flipped on some rows, as drivers do), its
  covariance, the gyroscope's `field.angular_velocity` (the body rate of the motion), and the
  rest of the message.
- `euler-track.csv`: `timestamp,yaw,pitch,roll` in degrees, canonical (scipy's
  `as_euler("ZYX", degrees=True)`) along a motion whose yaw passes ±180° and whose pitch goes
  over 90° and back.

Expected results, one row per input row (`#` header line, Python's repr of each double):

- `px4-sensor-combined.attitude.csv`: the attitude (x, y, z, w) integrated from the identity
  at the first sample with the second-order method, then with zero-order hold; each step
  `R ← R · Rotation.from_rotvec(φ)`, with `φ = ½(ω₀ + ω₁)·dt + dt²/12·ω₀ × ω₁` or
  `φ = ω₀·dt`, `dt` the integer difference of the stamps over 10⁶.
- `px4-vehicle-imu.attitude.csv`: the attitude at the end of each interval, with the coning
  correction `φₖ = Δθₖ + Δθₖ₋₁ × Δθₖ / 12`, then uncorrected (`φₖ = Δθₖ`).
- `ros-imu.velocity.csv`: the angular velocity at each row, body then world
  (`R.apply(ω_body)`): the central difference `(h₊ ω₋ + h₋ ω₊) / (h₋ + h₊)` of the interval
  rates `ω₋ = (R₋⁻¹ R).as_rotvec() / h₋`, `ω₊ = (R⁻¹ R₊).as_rotvec() / h₊`, one-sided at the
  ends, `h` the integer difference of the stamps over 10⁹.
- `euler-track.unwrapped.csv`: the continuous yaw, pitch, roll (degrees) the motion was made
  from (its first row is canonical, so it is the row `unwrap` leaves as it is).
"""

import os
import sys

import numpy as np
from scipy.spatial.transform import Rotation as R

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from generate import fmt, write  # noqa: E402

RNG = np.random.default_rng(20261220)


def write_text(name, lines):
    with open(os.path.join(HERE, name), "w", newline="\n") as f:
        for line in lines:
            f.write(line + "\n")


def g8(x):
    """A float32 log value as ulog2csv prints it: 8 significant digits."""
    return "%.8g" % x


def body_rate(t):
    """The body rate (rad/s) of the gyroscope logs' motion."""
    return np.array(
        [
            0.8 * np.sin(2 * np.pi * 0.7 * t),
            0.5 * np.cos(2 * np.pi * 0.4 * t),
            1.2 + 0.3 * np.sin(2 * np.pi * 1.1 * t),
        ]
    )


def px4_stamps(n, start, period_us, jitter_us):
    steps = period_us + RNG.integers(-jitter_us, jitter_us + 1, size=n - 1)
    return [start] + list(start + np.cumsum(steps))


def integrate(rates, stamps, method):
    out = [R.identity()]
    for k in range(1, len(rates)):
        dt = (stamps[k] - stamps[k - 1]) / 1e6
        w0, w1 = rates[k - 1], rates[k]
        if method == "second-order":
            phi = 0.5 * dt * (w0 + w1) + dt * dt / 12.0 * np.cross(w0, w1)
        else:
            phi = w0 * dt
        out.append(out[-1] * R.from_rotvec(phi))
    return out


def sensor_combined():
    n = 500
    stamps = [int(s) for s in px4_stamps(n, 123460821, 4000, 25)]
    t0 = stamps[0]
    header = [
        "timestamp",
        "gyro_rad[0]",
        "gyro_rad[1]",
        "gyro_rad[2]",
        "gyro_integral_dt",
        "accelerometer_timestamp_relative",
        "accelerometer_m_s2[0]",
        "accelerometer_m_s2[1]",
        "accelerometer_m_s2[2]",
        "accelerometer_integral_dt",
        "accelerometer_clipping",
        "gyro_clipping",
        "accel_calibration_count",
        "gyro_calibration_count",
    ]
    lines = [",".join(header)]
    rates = []
    for k, s in enumerate(stamps):
        w = body_rate((s - t0) / 1e6) + RNG.normal(0, 0.002, 3)
        text = [g8(x) for x in w]
        rates.append(np.array([float(x) for x in text]))
        acc = [g8(x) for x in RNG.normal([0.1, -0.2, -9.81], 0.05)]
        dt = stamps[k] - stamps[k - 1] if k else 4000
        lines.append(
            ",".join(
                [str(s)] + text + [str(dt), "0"] + acc + [str(dt), "0", "0", "1", "1"]
            )
        )
    write_text("px4-sensor-combined.csv", lines)
    second = integrate(rates, stamps, "second-order")
    zoh = integrate(rates, stamps, "zero-order-hold")
    rows = [list(a.as_quat()) + list(b.as_quat()) for a, b in zip(second, zoh)]
    write(
        "px4-sensor-combined.attitude.csv",
        ["x", "y", "z", "w (second-order)", "x", "y", "z", "w (zero-order-hold)"],
        rows,
    )


def vehicle_imu():
    n = 500
    stamps = [int(s) for s in px4_stamps(n, 98765432, 5000, 30)]
    t0 = stamps[0] - 5000
    header = [
        "timestamp",
        "timestamp_sample",
        "accel_device_id",
        "gyro_device_id",
        "delta_angle[0]",
        "delta_angle[1]",
        "delta_angle[2]",
        "delta_velocity[0]",
        "delta_velocity[1]",
        "delta_velocity[2]",
        "delta_angle_dt",
        "delta_velocity_dt",
        "delta_angle_clipping",
        "delta_velocity_clipping",
        "accel_calibration_count",
        "gyro_calibration_count",
    ]
    lines = [",".join(header)]
    deltas = []
    prev = t0
    for s in stamps:
        # The integral of the body rate over the interval (Simpson's rule, 64 panels).
        ts = np.linspace((prev - t0) / 1e6, (s - t0) / 1e6, 129)
        ws = np.array([body_rate(t) for t in ts])
        h = ts[1] - ts[0]
        d = h / 3 * (ws[0] + ws[-1] + 4 * ws[1:-1:2].sum(0) + 2 * ws[2:-1:2].sum(0))
        text = [g8(x) for x in d]
        deltas.append(np.array([float(x) for x in text]))
        dv = [g8(x) for x in RNG.normal([0.0005, -0.001, -0.049], 0.0002)]
        lines.append(
            ",".join(
                [str(s), str(s - 180), "1310988", "2490378"]
                + text
                + dv
                + [str(s - prev), str(s - prev), "0", "0", "1", "1"]
            )
        )
        prev = s
    write_text("px4-vehicle-imu.csv", lines)
    rows = []
    coning, plain = R.identity(), R.identity()
    before = np.zeros(3)
    for d in deltas:
        coning = coning * R.from_rotvec(d + np.cross(before, d) / 12.0)
        plain = plain * R.from_rotvec(d)
        before = d
        rows.append(list(coning.as_quat()) + list(plain.as_quat()))
    write(
        "px4-vehicle-imu.attitude.csv",
        ["x", "y", "z", "w (coning)", "x", "y", "z", "w (uncorrected)"],
        rows,
    )


def imu_attitude(t):
    """The ROS log's attitude: yaw through ±180°, pitch and roll swinging."""
    yaw = 2.8 + 0.9 * t
    pitch = 0.3 * np.sin(1.3 * t)
    roll = 0.5 * np.sin(0.7 * t + 0.3)
    return R.from_euler("ZYX", [yaw, pitch, roll])


def ros_imu():
    n = 300
    start = 1700000000158024689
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
    rots = []
    for k, s in enumerate(stamps):
        t = (s - start) / 1e9
        r = imu_attitude(t)
        q = r.as_quat()
        if k % 7 == 3:
            q = -q
        q = np.array([float(fmt(x)) for x in q])
        rots.append(R.from_quat(q))
        h = 1e-6
        w = (imu_attitude(t - h).inv() * imu_attitude(t + h)).as_rotvec() / (2 * h)
        acc = RNG.normal([0.0, 0.0, 9.81], 0.05)
        lines.append(
            ",".join(
                [str(s + 412_000), str(k), str(s), "imu_link"]
                + [fmt(x) for x in q]
                + cov
                + ["%.9g" % x for x in w]
                + cov
                + ["%.9g" % x for x in acc]
                + cov
            )
        )
    write_text("ros-imu.csv", lines)
    # %time (the first column, when the message was recorded) is the header stamp (when the
    # sample was taken) plus a fixed delay here: both give the same intervals.
    rows = []
    for k in range(n):
        rate = lambda a, b: (  # noqa: E731
            (rots[a].inv() * rots[b]).as_rotvec() / ((stamps[b] - stamps[a]) / 1e9)
        )
        if k == 0:
            w = rate(0, 1)
        elif k == n - 1:
            w = rate(n - 2, n - 1)
        else:
            hl = (stamps[k] - stamps[k - 1]) / 1e9
            hr = (stamps[k + 1] - stamps[k]) / 1e9
            w = (hr * rate(k - 1, k) + hl * rate(k, k + 1)) / (hl + hr)
        rows.append(list(w) + list(rots[k].apply(w)))
    write(
        "ros-imu.velocity.csv",
        ["wx", "wy", "wz (body)", "wx", "wy", "wz (world)"],
        rows,
    )


def euler_track():
    n = 240
    lines = ["timestamp,yaw,pitch,roll"]
    truth = []
    for k in range(n):
        s = k / (n - 1)
        yaw = 150.0 + 170.0 * s
        pitch = 10.0 + 115.0 * np.sin(np.pi * s)
        roll = 20.0 - 50.0 * s
        truth.append([yaw, pitch, roll])
        ypr = R.from_euler("ZYX", [yaw, pitch, roll], degrees=True).as_euler(
            "ZYX", degrees=True
        )
        lines.append(",".join([str(1000 + 20 * k)] + [fmt(x) for x in ypr]))
    write_text("euler-track.csv", lines)
    write("euler-track.unwrapped.csv", ["yaw", "pitch", "roll"], truth)


if __name__ == "__main__":
    sensor_combined()
    vehicle_imu()
    ros_imu()
    euler_track()
