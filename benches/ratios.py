#!/usr/bin/env python3
"""Prints the ratio table of the last `cargo bench -p rot-benches` run from criterion's saved
estimates (target/criterion/**/new/{benchmark,estimates}.json), as Markdown.

    python3 benches/ratios.py [TARGET_DIR]

Ratios are of median times in the same run. `scalar/<op>`: rot's time / glam's (and
nalgebra's), target ≤ 1.0 (quat_to_euler ≤ 0.5, slerp ≤ 0.7). `batch/<op>`: how many times
faster the batch kernel is than the plain loop over glam's (and nalgebra's) per-element call;
for N = 4194304 also rot's time / memcpy of the larger side's bytes (target for quat_to_mat3:
≤ 1.3). `loop/<op>`: rot's per-element call in a loop, rot's time / glam's (no target).
`time/<op>` (orientation over time, N = 4096 samples): the exact step at 1 kHz and at 10 Hz,
rot's time / the hand-written glam and nalgebra steps (target ≤ 1.0); the C2 spline's evaluation, its time /
squad's on the same keys and times (target ≤ 2.0); the gyro integrator's samples per second,
beside a loop of the hand-written glam and nalgebra steps.

The header names the machine the benches ran on, from the `machine.json` they write beside
criterion's results (the CPU's model and vendor as the OS reports them, the features
`std::arch` detected, the backend rot's batch kernels picked); without it (benches from before
it existed), the CPU of the machine running this script, marked as such.

`scalar/rigid_<op>`, `batch/rigid_<op>`: rigid transforms beside glam's `Affine3A` and
nalgebra's `Isometry3` (targets: per element ≤ 1.0 of the faster; batch apply ≥ 3× glam's loop).

`est/<filter>` (orientation from measurements, N = 4096 samples, each update from the last):
rot's Madgwick and Mahony updates, ns per sample, and rot's time / the glam port of ahrs' code
(target ≤ 1.0); `est/align_vectors`: per call for n = 3, 10, 100 pairs, and rot's f64 time /
scipy's when `align_vs_scipy.sh` measured scipy in the same run (`criterion/scipy_align.json`).
"""
import json
import os
import platform
import sys
import time
from pathlib import Path

TARGETS_SCALAR = {"quat_to_euler_zyx": 0.5, "quat_to_euler_zxz": 0.5, "slerp": 0.7}
TARGETS_BATCH = {
    "quat_to_mat3": 6, "quat_to_euler_zyx": 10, "quat_to_euler_zxz": 10,
    "euler_to_quat_zyx": 8, "euler_to_quat_zxz": 8, "slerp": 6, "mat3_to_quat": 3,
    "rotate_vec3": 3, "quat_mul": 2,
}
OPS = ["quat_to_mat3", "mat3_to_quat", "euler_to_quat_zyx", "euler_to_quat_zxz",
       "quat_to_euler_zyx", "quat_to_euler_zxz", "quat_mul", "rotate_vec3", "slerp",
       "rotvec_to_quat"]


def load(root):
    """{(group, function, value): median ns}"""
    out = {}
    for bench in Path(root, "criterion").glob("**/new/benchmark.json"):
        est = bench.with_name("estimates.json")
        if not est.exists():
            continue
        b = json.loads(bench.read_text())
        e = json.loads(est.read_text())
        out[(b["group_id"], b["function_id"], b.get("value_str"))] = e["median"]["point_estimate"]
    return out


def machine(root):
    """One line naming the machine of the run: from criterion/machine.json, else this one."""
    path = Path(root, "criterion", "machine.json")
    try:
        m = json.loads(path.read_text())
        when = time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime(path.stat().st_mtime))
        return (f"{when}, {m['model']} ({m['vendor']}), {m['arch']} {m['os']}, {m['cpus']} logical CPUs; "
                f"features: {' '.join(m['features']) or 'none detected'}; rot batch backend: {m['backend']}")
    except (OSError, ValueError, KeyError):
        pass
    model = "unknown CPU"
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    except OSError:
        model = platform.processor() or model
    return (f"{time.strftime('%Y-%m-%d')}, no machine.json: this machine is {model}, "
            f"{os.cpu_count()} cores (the benches' machine is not recorded)")


def fmt_ns(ns):
    return f"{ns:.2f} ns" if ns < 1000 else f"{ns / 1000:.1f} µs" if ns < 1e6 else f"{ns / 1e6:.2f} ms"


def main():
    root = sys.argv[1] if len(sys.argv) > 1 else os.environ.get("CARGO_TARGET_DIR", "target")
    t = load(root)
    if not t:
        sys.exit(f"no criterion estimates under {root}/criterion: run `cargo bench -p rot-benches` first")
    print(machine(root) + "\n")
    print("Per element (`scalar/<op>`): median time, and rot's time / the other's (lower is better).\n")
    print("| op | rot | glam | nalgebra | rot/glam | target | rot/nalgebra |")
    print("|---|---|---|---|---|---|---|")
    for op in OPS:
        g = f"scalar/{op}"
        r, gl, na = (t.get((g, f, None)) for f in ("rot", "glam", "nalgebra"))
        if r is None:
            continue
        target = TARGETS_SCALAR.get(op, 1.0)
        ratio = "—" if gl is None else f"{r / gl:.2f}" + (" ✓" if r / gl <= target else " ✗")
        print(f"| {op} | {fmt_ns(r)} | {fmt_ns(gl) if gl else '—'} | {fmt_ns(na) if na else '—'} | "
              f"{ratio} | ≤ {target} | {f'{r / na:.2f}' if na else '—'} |")
    loops = [op for op in ("rotate_vec3_pairs", "rotate_vec3_one_rotation", "quat_to_mat3")
             if (f"loop/{op}", "rot", "4096") in t]
    if loops:
        print("\nPer element in a loop (`loop/<op>`, N = 4096): ns per element, and rot's time / glam's "
              "(no target: the loop's throughput, where `scalar/<op>` times one call).\n")
        print("| op | rot ns/elem | glam ns/elem | rot/glam |")
        print("|---|---|---|---|")
        for op in loops:
            r, gl = (t.get((f"loop/{op}", f, "4096")) for f in ("rot", "glam"))
            if r is not None and gl is not None:
                print(f"| {op} | {r / 4096:.3f} | {gl / 4096:.3f} | {r / gl:.2f} |")
    for n in ("4096", "4194304"):
        print(f"\nBatch, N = {n} (`batch/<op>`): ns per element, and how many times faster rot's "
              "kernel is than the loop (higher is better)" + (", rot / memcpy" if n != "4096" else "") + ".\n")
        head = "| op | rot ns/elem | glam loop | nalgebra loop | × glam | target | × nalgebra |"
        sep = "|---|---|---|---|---|---|---|"
        if n != "4096":
            head += " rot / memcpy |"
            sep += "---|"
        print(head)
        print(sep)
        for op in OPS:
            g = f"batch/{op}"
            r, gl, na, mc = (t.get((g, f, n)) for f in ("rot", "glam", "nalgebra", "memcpy"))
            if r is None:
                continue
            k = int(n)
            target = TARGETS_BATCH.get(op)
            ok = "" if (gl is None or target is None or n != "4096") else (" ✓" if gl / r >= target else " ✗")
            row = (f"| {op} | {r / k:.3f} | {gl / k:.3f} | {f'{na / k:.3f}' if na else '—'} | "
                   f"{gl / r:.1f}{ok} | {f'≥ {target}' if target and n == '4096' else '—'} | "
                   f"{f'{na / r:.1f}' if na else '—'} |")
            if n != "4096":
                row += f" {r / mc:.2f} |" if mc else " — |"
            print(row)
    rigid(t)  # rigid transforms: see `rigid` below (it prints the `time/` tables too)
    est_tables(t, root)


# ---- rigid transforms (poses): `scalar/rigid_*`, `batch/rigid_*` -----------------------------
# Per element: rot's time / the faster of glam's `Affine3A` and nalgebra's `Isometry3`, target
# <= 1.0 (`rot_affine`: glam's `transform_point3` on `RigidTransform::to_affine`, no target).
# Batch, N = 4096: how many times faster than glam's loop, target >= 3 for applying to points.
RIGID_SCALAR = ["rigid_transform_point", "rigid_compose"]
RIGID_BATCH = {"rigid_transform_points_one": 3, "rigid_transform_points_pairs": 3, "rigid_compose": None}


def rigid(t):
    rows = [op for op in RIGID_SCALAR if (f"scalar/{op}", "rot", None) in t]
    if rows:
        print("\nRigid transforms per element (`scalar/rigid_<op>`): median time, and rot's time / the "
              "faster of glam's `Affine3A` and nalgebra's `Isometry3` (lower is better).\n")
        print("| op | rot | rot_affine | glam | nalgebra | rot / faster | target |")
        print("|---|---|---|---|---|---|---|")
        for op in rows:
            r, a, gl, na = (t.get((f"scalar/{op}", f, None)) for f in ("rot", "rot_affine", "glam", "nalgebra"))
            best = min(x for x in (gl, na) if x is not None)
            print(f"| {op} | {fmt_ns(r)} | {fmt_ns(a) if a else '—'} | {fmt_ns(gl) if gl else '—'} | "
                  f"{fmt_ns(na) if na else '—'} | {r / best:.2f}{' ✓' if r / best <= 1.0 else ' ✗'} | ≤ 1.0 |")
    rows = [op for op in RIGID_BATCH if (f"batch/{op}", "rot", "4096") in t]
    if rows:
        print("\nRigid transforms in batch, N = 4096 (`batch/rigid_<op>`): ns per element, and how many "
              "times faster rot's kernel is than the loop (higher is better); `rot` on "
              "`[x, y, z, qx, qy, qz, qw]` poses, `rot_transforms` on `RigidTransform` slices.\n")
        print("| op | rot ns/elem | rot_transforms | glam loop | nalgebra loop | × glam | target | × nalgebra |")
        print("|---|---|---|---|---|---|---|---|")
        for op in rows:
            k = 4096
            r, rt, gl, na = (t.get((f"batch/{op}", f, "4096")) for f in ("rot", "rot_transforms", "glam", "nalgebra"))
            target = RIGID_BATCH[op]
            ok = "" if target is None else (" ✓" if gl / r >= target else " ✗")
            print(f"| {op} | {r / k:.3f} | {f'{rt / k:.3f}' if rt else '—'} | {gl / k:.3f} | "
                  f"{f'{na / k:.3f}' if na else '—'} | {gl / r:.1f}{ok} | "
                  f"{f'≥ {target}' if target else '—'} | {f'{na / r:.1f}' if na else '—'} |")
# ---- end of rigid transforms -----------------------------------------------------------------

    time_tables(t)


# Orientation over time: (group, rot's function, the other's, target of rot / other).
TIME_RATIOS = [
    ("exact_step", "rot", "glam", 1.0), ("exact_step", "rot", "nalgebra", 1.0),
    ("exact_step", "rot_checked", "glam", 1.0), ("exact_step", "rot_checked", "nalgebra", 1.0),
    ("exact_step_10hz", "rot", "glam", 1.0), ("exact_step_10hz", "rot", "nalgebra", 1.0),
    ("exact_step_10hz", "rot_checked", "glam", 1.0),
    ("exact_step_10hz", "rot_checked", "nalgebra", 1.0),
    ("spline_eval", "c2", "squad", 2.0), ("spline_eval", "c2_state", "squad", None),
    ("gyro_integrate", "rot_zero_order_hold", "glam", None),
    ("gyro_integrate", "rot_zero_order_hold", "nalgebra", None),
    ("gyro_integrate", "rot_second_order", "glam", None),
]
TIME_N = "4096"


def time_tables(t):
    """The `time/<op>` tables, if the run has them."""
    if not any(g.startswith("time/") for g, _, _ in t):
        return
    print(f"\nOrientation over time (`time/<op>`, N = {TIME_N} samples): ns per sample, and rot's "
          "time / the other's (lower is better).\n")
    print("| op | rot function | ns/sample | other | ns/sample | ratio | target |")
    print("|---|---|---|---|---|---|---|")
    k = int(TIME_N)
    for op, rf, of, target in TIME_RATIOS:
        r, o = t.get((f"time/{op}", rf, TIME_N)), t.get((f"time/{op}", of, TIME_N))
        if r is None or o is None:
            continue
        ok = "" if target is None else (" ✓" if r / o <= target else " ✗")
        print(f"| {op} | {rf} | {r / k:.2f} | {of} | {o / k:.2f} | {r / o:.2f}{ok} | "
              f"{f'≤ {target}' if target else '—'} |")
    fns = [f for f in ("rot_zero_order_hold", "rot_second_order", "glam", "nalgebra")
           if (f"time/gyro_integrate", f, TIME_N) in t]
    if fns:
        print(f"\nGyro integration (`time/gyro_integrate`, {TIME_N} rate samples, each step from the "
              "last): million samples per second (higher is better).\n")
        print("| " + " | ".join(fns) + " |")
        print("|" + "---|" * len(fns))
        print("| " + " | ".join(f"{k / t[('time/gyro_integrate', f, TIME_N)] * 1e3:.1f}" for f in fns) + " |")


# Orientation from measurements: the filters per sample against the glam ports (target <= 1.0),
# align_vectors per call (and against scipy, if `align_vs_scipy.sh` recorded it).
EST_FILTERS = ["madgwick_imu", "madgwick_marg", "mahony_imu", "mahony_marg"]
EST_N = "4096"


def est_tables(t, root):
    """The `est/<op>` tables, if the run has them."""
    rows = [f for f in EST_FILTERS if (f"est/{f}", "rot", EST_N) in t]
    if rows:
        print(f"\nFilters (`est/<filter>`, {EST_N} samples, each update from the last): ns per "
              "sample, and rot's time / the glam port of ahrs' code (lower is better).\n")
        print("| filter | rot | rot_exact | rot_run | glam port | rot / glam | target | rot_exact / glam | rot_run / glam |")
        print("|---|---|---|---|---|---|---|---|---|")
        k = int(EST_N)
        for f in rows:
            r, e, run, gl = (t.get((f"est/{f}", fn, EST_N)) for fn in ("rot", "rot_exact", "rot_run", "glam"))
            cell = lambda x: f"{x / k:.2f}" if x else "—"
            ratio = lambda x: f"{x / gl:.2f}" if x and gl else "—"
            ok = "" if not gl else (" ✓" if r / gl <= 1.0 else " ✗")
            print(f"| {f} | {cell(r)} | {cell(e)} | {cell(run)} | {cell(gl)} | {ratio(r)}{ok} | ≤ 1.0 | "
                  f"{ratio(e)} | {ratio(run)} |")
    ns = [n for n in ("3", "10", "100") if ("est/align_vectors", "rot", n) in t]
    if not ns:
        return
    scipy = {}
    path = Path(root, "criterion", "scipy_align.json")
    try:
        scipy = json.loads(path.read_text())
    except (OSError, ValueError):
        pass
    print("\n`align_vectors` (`est/align_vectors`): per call, rot in f32 and f64; scipy's "
          "`Rotation.align_vectors` on the same f64 vectors (`align_vs_scipy.sh`), with and without "
          "the sensitivity matrix (rot always returns it), and rot f64's time / scipy's.\n")
    print("| n | rot (f32) | rot (f64) | scipy | scipy + sensitivity | rot f64 / scipy | rot f64 / scipy + sensitivity |")
    print("|---|---|---|---|---|---|---|")
    for n in ns:
        r, r64 = t.get(("est/align_vectors", "rot", n)), t.get(("est/align_vectors", "rot_f64", n))
        s0, s1 = scipy.get(f"plain/{n}"), scipy.get(f"sensitivity/{n}")
        print(f"| {n} | {fmt_ns(r)} | {fmt_ns(r64) if r64 else '—'} | {fmt_ns(s0) if s0 else '—'} | "
              f"{fmt_ns(s1) if s1 else '—'} | {f'{r64 / s0:.4f}' if r64 and s0 else '—'} | "
              f"{f'{r64 / s1:.4f}' if r64 and s1 else '—'} |")


if __name__ == "__main__":
    main()
