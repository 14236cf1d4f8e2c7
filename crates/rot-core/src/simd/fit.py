#!/usr/bin/env python3
"""Fits the polynomial coefficients of simd/vmath.rs (near-minimax, Lawson's iteratively
reweighted least squares in 60-digit arithmetic with mpmath) and prints them with the error
of the approximation itself (before rounding of the coefficients and of the arithmetic).

    python3 -m venv .venv && .venv/bin/pip install mpmath && .venv/bin/python crates/rot-core/src/simd/fit.py
"""
import mpmath as mp

mp.mp.dps = 60


def fit(g, weight, lo, hi, degree, nodes=400, iters=60):
    """Polynomial p of the given degree in s on [lo, hi] minimising max |weight(s)·(g(s) − p(s))|."""
    xs = [lo + (hi - lo) * (1 - mp.cos(mp.pi * (k + mp.mpf(0.5)) / nodes)) / 2 for k in range(nodes)]
    gs = [g(x) for x in xs]
    ws = [weight(x) for x in xs]
    lw = [mp.mpf(1)] * nodes
    coef = None
    for _ in range(iters):
        n = degree + 1
        a = mp.matrix(n, n)
        b = mp.matrix(n, 1)
        for x, gx, w, l in zip(xs, gs, ws, lw):
            ww = l * w * w
            pw = [x**i for i in range(n)]
            for i in range(n):
                b[i] += ww * pw[i] * gx
                for j in range(n):
                    a[i, j] += ww * pw[i] * pw[j]
        coef = mp.lu_solve(a, b)
        errs = [abs(w * (gx - sum(coef[i] * x**i for i in range(n)))) for x, gx, w in zip(xs, gs, ws)]
        tot = sum(l * e for l, e in zip(lw, errs))
        lw = [l * e / tot for l, e in zip(lw, errs)]
    errs = [abs(w * (gx - sum(coef[i] * x**i for i in range(n)))) for x, gx, w in zip(xs, gs, ws)]
    return [coef[i] for i in range(degree + 1)], max(errs)


def show(name, coef, err):
    print(f"{name}: max weighted error {mp.nstr(err, 3)}")
    print("   ", ", ".join(mp.nstr(c, 25) for c in coef))


q4 = mp.pi / 4
# atan(t) = t + t³·P(t²): relative error t²·|ΔP|.
atan_g = lambda s: (mp.atan(mp.sqrt(s)) / mp.sqrt(s) - 1) / s
# sin(r) = r + r³·P(r²): relative error r²·|ΔP|.
sin_g = lambda s: (mp.sin(mp.sqrt(s)) / mp.sqrt(s) - 1) / s
# cos(r) = 1 − r²/2 + r⁴·Q(r²): absolute error r⁴·|ΔQ|.
cos_g = lambda s: (mp.cos(mp.sqrt(s)) - 1 + s / 2) / (s * s)

# atan on |t| <= 1/2 (vmath.rs reduces by pi/4 when min/max >= 1/2): f32 degree 5, f64 12.
for deg in (5, 12):
    show(f"atan, P degree {deg}", *fit(atan_g, lambda s: s, mp.mpf(10) ** -30, mp.mpf(1) / 4, deg))
# f32: degree 2 for both; f64: degree 5 for both.
for deg in (2, 3):
    show(f"sin f32, P degree {deg}", *fit(sin_g, lambda s: s, mp.mpf(10) ** -30, q4**2, deg))
    show(f"cos f32, Q degree {deg}", *fit(cos_g, lambda s: s * s, mp.mpf(10) ** -30, q4**2, deg))
for deg in (5, 6):
    show(f"sin f64, P degree {deg}", *fit(sin_g, lambda s: s, mp.mpf(10) ** -30, q4**2, deg))
    show(f"cos f64, Q degree {deg}", *fit(cos_g, lambda s: s * s, mp.mpf(10) ** -30, q4**2, deg))
# The wide pair (Euler half angles, |r| <= 1.5708, no reduction): f32 degree 3, f64 degree 7.
wide = mp.mpf("1.5708") ** 2
for deg in (3, 7):
    show(f"sin wide, P degree {deg}", *fit(sin_g, lambda s: s, mp.mpf(10) ** -30, wide, deg))
    show(f"cos wide, Q degree {deg}", *fit(cos_g, lambda s: s * s, mp.mpf(10) ** -30, wide, deg))

# Cody-Waite split of π/2 into parts whose products with a small integer k are exact.
def split(bits_list):
    rest = mp.pi / 2
    parts = []
    for bits in bits_list:
        if bits is None:
            parts.append(rest)
            break
        e = mp.floor(mp.log(abs(rest), 2))
        scale = mp.mpf(2) ** (bits - 1 - e)
        p = mp.nint(rest * scale) / scale
        parts.append(p)
        rest -= p
    return parts

print("pi/2 split f32 (12, 12, rest):", [mp.nstr(p, 30) for p in split([12, 12, None])])
print("pi/2 split f64 (33, 33, rest):", [mp.nstr(p, 40) for p in split([33, 33, None])])
