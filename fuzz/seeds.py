#!/usr/bin/env python3
"""Writes the seed corpora of rot's fuzz targets: fuzz/corpus/<target>/seed-*.

The special cases of the inputs in every target's input layout (see the module documentation
of fuzz/src/<target>.rs): 0, -0, subnormals, 1e-38 and 1e38, MAX, NaN with payloads, +-inf,
exact gimbal lock (and a hair from it), antipodal and identical quaternion pairs, half turns;
for the CLI, text with a BOM, CRLF, mixed separators, comments, junk bytes, an unterminated
last line, an empty input. Deterministic; run again to refresh (fuzz/corpus is gitignored).

    python3 fuzz/seeds.py
"""
import itertools
import math
import os
import struct

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "corpus")

# Bit patterns: the special values, f32 and f64.
F32 = {
    "zero": 0x00000000, "negzero": 0x80000000, "one": 0x3F800000, "negone": 0xBF800000,
    "half": 0x3F000000, "min_subnormal": 0x00000001, "max_subnormal": 0x007FFFFF,
    "min_normal": 0x00800000, "1e-38": struct.unpack("<I", struct.pack("<f", 1e-38))[0],
    "1e38": struct.unpack("<I", struct.pack("<f", 1e38))[0],
    "neg1e38": struct.unpack("<I", struct.pack("<f", -1e38))[0],
    "half_max": 0x7EFFFFFF, "max": 0x7F7FFFFF, "negmax": 0xFF7FFFFF, "inf": 0x7F800000,
    "neginf": 0xFF800000, "nan": 0x7FC00000, "snan_payload": 0x7F800001,
    "negnan_payload": 0xFFC00001, "nan_allbits": 0x7FFFFFFF, "frac_pi_2": 0x3FC90FDB,
    "pi": 0x40490FDB, "tau": 0x40C90FDB, "one_plus_eps": 0x3F800001,
    "one_minus_eps": 0x3F7FFFFF, "sqrt_half": 0x3F3504F3, "1e-7": 0x33D6BF95,
}
F64 = {
    "zero": 0, "negzero": 1 << 63, "one": 0x3FF0000000000000, "negone": 0xBFF0000000000000,
    "half": 0x3FE0000000000000, "min_subnormal": 1, "max_subnormal": 0x000FFFFFFFFFFFFF,
    "min_normal": 0x0010000000000000,
    "1e-38": struct.unpack("<Q", struct.pack("<d", 1e-38))[0],
    "1e38": struct.unpack("<Q", struct.pack("<d", 1e38))[0],
    "1e-300": struct.unpack("<Q", struct.pack("<d", 1e-300))[0],
    "1e300": struct.unpack("<Q", struct.pack("<d", 1e300))[0],
    "half_max": 0x7FDFFFFFFFFFFFFF, "max": 0x7FEFFFFFFFFFFFFF, "negmax": 0xFFEFFFFFFFFFFFFF,
    "inf": 0x7FF0000000000000, "neginf": 0xFFF0000000000000, "nan": 0x7FF8000000000000,
    "snan_payload": 0x7FF0000000000001, "negnan_payload": 0xFFF8000000000001,
    "frac_pi_2": struct.unpack("<Q", struct.pack("<d", math.pi / 2))[0],
    "pi": struct.unpack("<Q", struct.pack("<d", math.pi))[0],
    "tau": struct.unpack("<Q", struct.pack("<d", 2 * math.pi))[0],
    "one_plus_eps": 0x3FF0000000000001, "one_minus_eps": 0x3FEFFFFFFFFFFFFF,
    "sqrt_half": struct.unpack("<Q", struct.pack("<d", math.sqrt(0.5)))[0],
    "1e-7": struct.unpack("<Q", struct.pack("<d", 1e-7))[0],
}


def num(prec, v):
    """One number: a special's name, or a Python float."""
    if isinstance(v, str):
        return struct.pack("<I", F32[v]) if prec == 32 else struct.pack("<Q", F64[v])
    return struct.pack("<f", v) if prec == 32 else struct.pack("<d", v)


def names(prec):
    return list(F32 if prec == 32 else F64)


class Writer:
    def __init__(self, target):
        self.dir = os.path.join(ROOT, target)
        os.makedirs(self.dir, exist_ok=True)
        self.n = 0

    def add(self, tag, data):
        self.n += 1
        with open(os.path.join(self.dir, f"seed-{self.n:04d}-{tag}"), "wb") as f:
            f.write(data)


def numeric(target, n_numbers, header_bytes, structured=()):
    """Seeds for a numeric target: every special everywhere, each special in each position
    among ordinary numbers, a rotation through all specials, and the structured cases.

    header_bytes(prec) yields (tag, bytes) for the mode bytes to combine with them."""
    w = Writer(target)
    ordinary = [0.3, -0.2, 0.1, 0.9, 0.5, -0.7, 0.25, 1.5]
    for prec in (32, 64):
        specials = names(prec)
        for h, (htag, head) in enumerate(header_bytes(prec)):
            for s in specials:
                w.add(f"{prec}-{htag}-all-{s}", head + b"".join(num(prec, s) for _ in range(n_numbers)))
            body = [ordinary[i % len(ordinary)] for i in range(n_numbers)]
            w.add(f"{prec}-{htag}-ordinary", head + b"".join(num(prec, v) for v in body))
            # Each special in each position: with the first mode only (the fuzzer crosses over).
            for s in specials if h == 0 else ():
                for pos in range(0, n_numbers, 3):
                    vals = list(body)
                    vals[pos] = s
                    w.add(f"{prec}-{htag}-{s}-at-{pos}", head + b"".join(num(prec, v) for v in vals))
            cyc = itertools.cycle(specials)
            w.add(f"{prec}-{htag}-cycle", head + b"".join(num(prec, next(cyc)) for _ in range(n_numbers)))
        for tag, head, vals in structured:
            w.add(f"{prec}-{tag}", head(prec) + b"".join(num(prec, v) for v in vals))
    return w.n


def bit(prec):
    return 0 if prec == 32 else 1


def quat():
    def heads(prec):
        yield "m", bytes([bit(prec)])
    ident, half_x = [0.0, 0.0, 0.0, 1.0], [1.0, 0.0, 0.0, 0.0]
    vec = [0.3, -0.4, 0.5]
    h = lambda p: bytes([bit(p)])
    s = [
        ("identity", h, ident + ident + vec + [0.0] + [1.0, 0, 0] + [1.0, 0, 0]),
        ("antiparallel-arc", h, ident + half_x + vec + ["pi"] + [1.0, 0, 0] + [-1.0, 0, 0]),
        ("antiparallel-arc-tiny", h, ident + half_x + vec + ["pi"] + ["min_subnormal", 0, 0] + ["negmax", 0, 0]),
        ("half-turn-huge-vector", h, half_x + ident + ["half_max", 1e-30, 1e-35] + [0.0] + [0, 1.0, 0] + [0, 0, 1.0]),
        ("negative-identity", h, [0.0, 0.0, 0.0, -1.0] + ident + vec + ["tau"] + [0, 0, 1.0] + [0, 0, 1.0]),
        ("huge-quat", h, ["max"] * 4 + ["negmax"] * 4 + ["max", "max", 0.0] + ["max"] + ["max"] * 3 + ["negmax"] * 3),
        ("tiny-quat", h, ["min_subnormal", 0, 0, "min_subnormal"] + ["max_subnormal"] * 4 + ["min_subnormal"] * 3 + ["1e-7"] + ["min_subnormal"] * 6),
        ("near-unit", h, ["one_plus_eps", 0, 0, "one_minus_eps"] + ["sqrt_half", 0, 0, "sqrt_half"] + vec + ["frac_pi_2"] + vec + vec),
    ]
    return numeric("quat", 18, heads, s)


def matrix():
    def heads(prec):
        for mode in range(4):
            for k in (0, 3, 10, 20, 30, 52, 63):
                if mode == 0 and k:
                    continue
                yield f"mode{mode}-k{k}", bytes([mode << 1 | bit(prec), k])
    eye = [1.0, 0, 0, 0, 1.0, 0, 0, 0, 1.0]
    q = [0.0, 0.0, 0.0, 1.0]
    h0 = lambda p: bytes([bit(p), 0])
    h1 = lambda p: bytes([1 << 1 | bit(p), 63])
    s = [
        ("identity", h0, q + eye + [1.0, 1e-6, 0, 0, 0]),
        ("reflection", h0, q + [1.0, 0, 0, 0, 1.0, 0, 0, 0, -1.0] + [1.0, 1e-6, 0, 0, 0]),
        ("zero", h0, q + [0.0] * 9 + [1.0, 1.0, 0, 0, 0]),
        ("diag-max", h0, q + ["max", 0, 0, 0, "max", 0, 0, 0, "max"] + [1.0, "max", 0, 0, 0]),
        ("diag-subnormal", h0, q + ["min_subnormal", 0, 0, 0, "min_subnormal", 0, 0, 0, "min_subnormal"] + [1.0, "inf", 0, 0, 0]),
        ("half-turn-xy", h1, [0.7, 0.7, 0.0, 0.0] + [0.0] * 9 + [1.0, 1e-6, 0, 0, 0]),
        ("translated", h0, q + eye + [1.0, 1e-6, 1e-3, 0, 0]),
        ("singular-rank1", h0, q + [1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0] + [1.0, 10.0, 0, 0, 0]),
    ]
    return numeric("matrix", 18, heads, s)


def euler():
    def heads(prec):
        for mode in range(4):
            for conv in range(24):
                for k in ((0, 1) if mode == 1 else (20,) if mode == 2 else (0,)):
                    if mode in (0, 3) and conv % 6:
                        continue
                    yield f"mode{mode}-c{conv}-k{k}", bytes([mode << 1 | bit(prec), conv, k])
    s = []
    for conv in range(24):
        for k in (1, 10, 22, 23, 24, 25, 26, 50, 52, 53, 62):
            s.append((f"near-lock-c{conv}-k{k}", lambda p, c=conv, k=k: bytes([2 << 1 | bit(p), c, k]), [0.5, 0.0, 0.25] + [0.0] * 4))
        # Quaternions at gimbal lock: pitch 90 degrees (ZYX) and a zero middle angle (proper).
        s.append((f"lock-quat-c{conv}", lambda p, c=conv: bytes([3 << 1 | bit(p), c, 0]), [0.0] * 3 + [0.0, "sqrt_half", 0.0, "sqrt_half"]))
        s.append((f"identity-c{conv}", lambda p, c=conv: bytes([3 << 1 | bit(p), c, 0]), [0.0] * 3 + [0.0, 0.0, 0.0, 1.0]))
        s.append((f"half-turn-c{conv}", lambda p, c=conv: bytes([3 << 1 | bit(p), c, 0]), [0.0] * 3 + [0.0, 0.0, 1.0, 0.0]))
    return numeric("euler", 7, heads, s)


def axis_angle():
    def heads(prec):
        for mode in range(4):
            for k in ((0,) if mode in (0, 3) else (1, 12, 24, 40, 53, 63)):
                yield f"mode{mode}-k{k}", bytes([mode << 1 | bit(prec), k])
    h = lambda p: bytes([bit(p), 0])
    s = [
        ("zero-axis", h, [0.0, 0.0, 0.0, 1.0] + [0.0] * 3 + [0.5] + [0.0, 0, 0, 1.0]),
        ("huge-angle", h, [0.0, 0.0, 1.0, "max"] + ["max", "max", "max"] + ["max"] + [0.0, 0, 1.0, 0.0]),
        ("half-turn-power", lambda p: bytes([3 << 1 | bit(p), 0]), [1.0, 0, 0, 1.0] + [0.0] * 3 + [0.5] + [0.0, 0, 1.0, 0.0]),
        ("almost-half-turn-power", lambda p: bytes([3 << 1 | bit(p), 0]), [1.0, 0, 0, 1.0] + [0.0] * 3 + [-0.5] + [0.0, 0, 1.0, "min_subnormal"]),
        ("subnormal-rotvec", h, ["min_subnormal", 0, 0, "min_subnormal"] + ["min_subnormal", "max_subnormal", 0.0] + ["max"] + [0.0, 0, 0, 1.0]),
    ]
    return numeric("axis_angle", 12, heads, s)


def plane():
    def heads(prec):
        for mode in range(4):
            for k in ((0,) if mode == 0 else (0, 1, 30, 60, 63)):
                yield f"mode{mode}-k{k}", bytes([mode << 1 | bit(prec), k])
    h = lambda p: bytes([bit(p), 0])
    s = [
        ("origin", h, [0.0] * 3 + [0.0, 0.0, 0.0] + [0.0, 0.0] + [1.0, 0, 0, 1.0] + [1e-6, 0.0] + [1.0, 1.0]),
        ("negzero-azimuth", h, [-1.0, "negzero", 0.5] + [1.0, "pi", "pi"] + [-1.0, "negzero"] + [-1.0, 0, 0, -1.0] + [1e-6, "pi"] + ["max", "max"]),
        ("overflowing-radius", h, ["max", "max", "max"] + ["max", "max", "max"] + ["max", "max"] + ["max", 0, 0, "max"] + [1.0, "max"] + ["half_max", "half_max"]),
        ("subnormal-point", h, ["min_subnormal", "max_subnormal", "min_subnormal"] + ["min_subnormal", 1.0, 1.0] + ["min_subnormal", "min_subnormal"] + ["min_subnormal", 0, 0, "min_subnormal"] + [1.0, 0.0] + ["min_subnormal", 0.0]),
    ]
    return numeric("plane", 16, heads, s)


def interp():
    def heads(prec):
        for mode in range(6):
            for k in ((0,) if mode in (0, 3, 4) else (1, 10, 24, 52, 63)):
                yield f"mode{mode}-k{k}", bytes([mode << 1 | bit(prec), k])
    q = [0.1, 0.2, 0.3, 0.9]
    rest = q + q + q
    s = []
    for t in (0.0, 1.0, 0.5, -1.0, 2.0, "max", "negmax", "nan", "inf", "min_subnormal", "one_minus_eps", 1e30):
        for mode in (0, 2, 3, 5):
            s.append((f"t-{t}-mode{mode}", lambda p, m=mode: bytes([m << 1 | bit(p), 30]), q + rest + [t, 0.5, 1.0, 1.0] + [0.0] * 6))
    s.append(("lerp-overflow", lambda p: bytes([bit(p), 0]), q + rest + [0.0, 0.5, "min_subnormal", "max"] + ["max", "negmax", 1.0, "negmax", "max", -1.0]))
    return numeric("interp", 26, heads, s)


def spline():
    def heads(prec):
        for mode in range(8):
            mode_byte = mode << 1 | bit(prec)
            for n in (0, 1, 2, 7):
                yield f"mode{mode}-n{n}", bytes([mode_byte, 3, n])
    s = []
    keys = [[0.0, 0.0, 0.0, 1.0], [0.0, 0.0, 0.0, -1.0], [1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0]] * 2
    times = [0.0, 1.0, 1.0, 2.0, 3.0, 1e30, "max", "inf"]
    for n in range(8):
        s.append((f"antipodal-keys-n{n}", lambda p, n=n: bytes([2 | bit(p), 3, n]), times + sum(keys, []) + [1.0, 0.0, -1.0, "nan", 0.0, 0.0, 1.0, 1.0] + [0.5, 1.0, "nan"]))
        s.append((f"cluster-n{n}", lambda p, n=n: bytes([6 | bit(p), 2, n]), [0.1] * 8 + sum(keys, []) + [1.0] * 8 + [0.15, 0.35, 0.0]))
        s.append((f"subnormal-times-n{n}", lambda p, n=n: bytes([2 | bit(p), 3, n]), ["min_subnormal"] * 8 + sum(keys, []) + [0.0] * 8 + ["min_subnormal", "max_subnormal", "min_normal"]))
    return numeric("spline", 51, heads, s)


def batch():
    w = Writer("batch")
    for prec in (32, 64):
        specials = names(prec)
        for kernel in range(24):
            for mode in (2, 6, 10, 0):  # valid, valid typed, valid short, raw
                for n in (0, 1, 3, 4, 5, 8, 9, 17, 23):
                    head = bytes([mode | bit(prec), kernel, 0 if n % 2 else 1, n, 5])
                    body = [0.3, -0.2, 0.1, 0.9, 0.5, -0.7, 0.25, 1.5, 0.4] * 24
                    w.add(f"{prec}-k{kernel}-m{mode}-n{n}", head + num(prec, 0.5) + b"".join(num(prec, v) for v in body))
            for s_ in specials:
                head = bytes([2 | bit(prec), kernel, 0, 9, 5])
                w.add(f"{prec}-k{kernel}-{s_}", head + num(prec, s_) + b"".join(num(prec, s_) for _ in range(24 * 9)))
    return w.n


def parse():
    w = Writer("parse")
    texts = ["ZYX", "zyx", "xyz", "XYX", "zxz", " ZYX\t", "ZyX", "ZZY", "ZYXZ", "ZY", "", "XYZ\n",
             "\u00e9YX", "\ufeffZYX", "euler:ZYX", "quat-xyzw", "quat-wxyz", "quat", "matrix",
             "matrix-colmajor", "rotvec", "axis-angle", "ypr", "euler:", "euler:zyxz", "x\u0300yz",
             "\u2003ZYX\u2003", "zYx", "XxY"]
    for t in texts:
        w.add("text", t.encode())
    w.add("junk", bytes(range(256)))
    w.add("invalid-utf8", b"ZY\xff")
    return w.n


def cli():
    w = Writer("cli")
    texts = [
        b"", b"\n", b"\r\n", b"\xef\xbb\xbf", b"# only a comment\n",
        b"0,0,0,1\n0 0 1 1\n",
        b"\xef\xbb\xbf0,0,0,1\r\n0\t0 ,1, 1\r\n",
        b"0,0,0,1\n0,0,1", b"0,0,0,1\n0,0,1,1",  # truncated last line
        b"0;0;0;1\n", b"0,,0,1\n", b",0,0,0,1\n", b"0,0,0,1,\n", b"0,0,0,1, \r\n",
        b"nan,0,0,1\n", b"0,inf,0,1\n", b"1e999,0,0,1\n", b"1e39,0,0,1\n", b"1e-320,0,0,1e-320\n",
        b"-0,-0,-0,-0\n", b"0x1p3,0,0,1\n", b"1_000,0,0,1\n", b"\x00\x01\x02\xff\xfe\n",
        b"0,0,0,1 # comment\n# another\n\n   \t\n0,0,1,1",
        b"1,0,0,0,1,0,0,0,1\n0,1,0,-1,0,0,0,0,1\n-1,0,0,0,1,0,0,0,1\n",
        b"1.001,0.002,0,-0.001,0.999,0,0,0,1.0005\n",
        b"0,90,0\n0,89.99999,0\n30,45,60\n", b"0,1.5707963267948966,0\n",
        b"1,2,3,4,5,6,7,8\n0,0,0,1,0,0,0,-1\n", b"0,0,0,1,0,0,0,0\n",
        b"\xef\xbb\xbfx,y,z,w\r\n0,0,0,1\r\n",
        b"\xe9,\xfc,x\n", "0,\u00fc,0,1\n".encode(),
        b"3.4028235e38,3.4028235e38,3.4028235e38,3.4028235e38\n",
        b"1.7976931348623157e308,1.7976931348623157e308,0,0\n",
        b"0,0,0,1\r0,0,1,1\r",  # old Mac line ends: one line of 8 numbers
    ]
    configs = []
    for frm, to in [(0, 1), (1, 0), (2, 0), (3, 2), (4, 5), (5, 4), (6, 6), (7, 2), (0, 6), (0, 7)]:
        configs.append(bytes([0, frm, to, 5, 0, 0, 128, 255]))
    configs += [bytes([1, 0, 6, 5, 0, 0, 0, 0]), bytes([2, 0, 1, 0, 0, 0, 0, 0]),
                bytes([4, 0, 1, 0, 0, 0, 0, 0]), bytes([8, 6, 6, 5, 0, 0, 0, 0]),
                bytes([16, 2, 0, 0, 0, 0, 0, 0]), bytes([32, 0, 0, 0, 2, 0, 128, 255]),
                bytes([32 | 64 | 2, 0, 0, 0, 1, 64, 200, 0]), bytes([1 | 2 | 8, 7, 7, 0, 0, 0, 0, 0])]
    for c, t in itertools.product(configs, texts):
        w.add("text", c + t)
    return w.n


def frames():
    # Header: mode (bit 0 precision, bit 1 perpendicular Davenport axes), four frame bytes
    # (mod 48: signed permutations), a signed-axis byte; then q[4] axis[3] dav[9] angles[3]
    # p[3] u[3].
    def heads(prec):
        for perp in (0, 1):
            for frames_ in ((0, 0, 0, 0), (3, 9, 17, 40), (1, 46, 5, 23)):
                yield f"p{perp}-f{frames_[1]}", bytes([perp << 1 | bit(prec), *frames_, 4])
    h = lambda p: bytes([2 | bit(p), 0, 5, 11, 30, 1])
    dav = [0.0, 0, 1.0] + [0.0, 1.0, 0] + [1.0, 0, 1.0]
    s = [
        ("half-turn-axis", h, [0.0, 0.6, 0.8, 0.0] + [1.0, 0, 0] + dav + [0.3, 0.2, 0.1] + [1.0, 0, 0] + [0.0, 0.0, 0.0]),
        ("twist-pi", h, [0.0, 0.0, 1.0, 0.0] + [0.0, 0, 1.0] + dav + [0.3, "pi", 0.1] + [0.0, 0, 0] + ["one_minus_eps", 0.5, 0.0]),
        ("davenport-lock", h, [0.0, 0.0, 0.0, 1.0] + ["min_subnormal", 0, 1.0] + dav + [0.3, 0.0, 0.1] + ["max", "max", 0] + [0.5, 0.5, 0.5]),
        ("mrp-shadow-huge", h, [0.1, 0.2, 0.3, 0.9] + [0.0, 0, 0] + dav + [0.0, 0.0, 0.0] + ["min_subnormal", 0, 0] + [1.0, 0.5, 0.5]),
    ]
    n = numeric("frames", 25, heads, s)
    # Frame text after the numbers: names, letters, world/body pairs (split in the middle).
    w = Writer("frames")
    w.n = n
    for prec in (32, 64):
        body = bytes([bit(prec), 0, 1, 2, 3, 4]) + b"".join(num(prec, 0.5) for _ in range(25))
        for t in ["ENU", "NED/FRDENU/FLU", "Unity", "three.js", "RDF", "glTFUnreal", "NSU", "ENX", "\ufeffENU", "FLU/", ""]:
            w.add(f"{prec}-text", body + t.encode("utf-8"))
    return w.n


def rigid():
    def heads(prec):
        for mode in range(3):
            for k in ((0,) if mode == 0 else (1, 10, 24, 52, 63)):
                yield f"mode{mode}-k{k}", bytes([mode << 1 | bit(prec), k])
    a = [1.0, -2.0, 0.5, 0.1, 0.2, 0.3, 0.9]
    b = [0.0, 3.0, -1.0, 0.0, 0.0, 1.0, 0.0]
    rows = [0.0, -1.0, 0.0, 5.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0]
    e = [0.0, 0.0, math.pi, 0.0, 0.0, 1.0]
    dq = [0.0, 0.0, 0.0, 1.0, 0.5, 0.0, 0.0, 0.0]
    tail = [1.0, 1.0, 1.0, 0.3, -0.7, 0.2]
    s = []
    for t in (0.0, 1.0, 0.5, -1.0, 2.0, "max", "nan", "inf", 1e30):
        s.append((f"t-{t}", lambda p: bytes([bit(p), 0]), a + b + rows + e + dq + tail + [t, 1.0, 2.0]))
    s.append(("half-turns", lambda p: bytes([bit(p), 0]), [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0] + [0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0] + rows + e + dq + tail + [0.5, 1.0, 1.0]))
    s.append(("huge", lambda p: bytes([bit(p), 0]), ["max", "negmax", "max", 0.1, 0.2, 0.3, 0.9] + ["half_max"] * 3 + [0.0, 0.0, 1.0, 0.0] + rows + ["max"] * 6 + [1.0, 0.0, 0.0, 0.0, "max", "max", 0.0, 0.0] + tail + [0.5, "max", "max"]))
    s.append(("last-row", lambda p: bytes([bit(p), 0]), a + b + rows[:12] + [0.0, 0.0, -1.0, 1.0] + e + dq + [2.0, 1.0, -1.0] + tail[3:] + [0.5, 0.0, 0.0]))
    return numeric("rigid", 53, heads, s)


def estimation():
    # Header: mode (bit 0 precision, bit 1 weights, bit 2 an infinite weight, bit 3 the exact
    # step), n (1 + n % 6 pairs), k (the infinite pair), the world axes byte (6: NED, 17: ENU);
    # then a[18] b[18] w[6] accel[3] mag[3] declination gains[3] q[4] bias[3] dt and four
    # samples of gyr[3] acc[3] mag[3].
    def heads(prec):
        for mode in (0, 2, 6, 8, 14):
            for n, world in ((0, 6), (1, 17), (2, 6), (5, 17)):
                yield f"m{mode}-n{n}-w{world}", bytes([mode | bit(prec), n, 1, world])
    h = lambda p: bytes([2 | bit(p), 5, 0, 6])
    b = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.6, 0.8, 0.0, -0.3, 0.1, 0.9, 0.5, -0.5, 0.7]
    a = [0.0, 1.0, 0.0, -1.0, 0.0, 0.0, 0.0, 0.0, 1.0, -0.8, 0.6, 0.0, -0.1, -0.3, 0.9, 0.5, 0.5, 0.7]
    w = [1.0, 2.0, 0.5, 1.0, 1.0, 3.0]
    tri = [0.1, -0.2, 9.8] + [20.0, 1.0, -40.0] + [0.1]
    gains = [0.041, 1.0, 0.3]
    state = [0.0, 0.0, 0.0, 1.0] + [0.0, 0.0, 0.0] + [0.01]
    sample = [0.3, -0.2, 0.1] + [0.2, 0.1, 9.7] + [21.0, 2.0, -41.0]
    s = [
        ("imu", h, a + b + w + tri + gains + state + sample * 4),
        ("zero-gyro", h, a + b + w + tri + gains + state + ([0.0, 0.0, 0.0] + sample[3:]) * 4),
        ("zero-acc-mag", h, a + b + w + tri + gains + state + (sample[:3] + [0.0] * 6) * 4),
        ("dt-zero", h, a + b + w + tri + gains + state[:7] + [0.0] + sample * 4),
        ("dt-negative", h, a + b + w + tri + gains + state[:7] + [-0.01] + sample * 4),
        ("nan-sample-3", h, a + b + w + tri + gains + state + sample * 2 + sample[:4] + ["nan"] + sample[5:] + sample),
        ("field-along-gravity", h, a + b + w + [0.0, 0.0, 9.8] + [0.0, "1e-7", -40.0] + [0.0] + gains + state + sample * 4),
        ("collinear-pairs", h, [1.0, 0, 0] * 6 + [2.0, 0, 0] * 6 + w + tri + gains + state + sample * 4),
        ("antiparallel-single", lambda p: bytes([bit(p), 0, 0, 17]), [1.0, 0, 0] + a[3:] + [-1.0, 0, 0] + b[3:] + w + tri + gains + state + sample * 4),
        ("huge-readings", h, a + b + w + ["max", "max", "max"] + ["negmax", 1.0, "max"] + ["1e38"] + ["max", "max", "max"] + state + ["max"] * 36),
    ]
    return numeric("estimation", 96, heads, s)


if __name__ == "__main__":
    counts = {f.__name__: f() for f in (quat, matrix, euler, parse, axis_angle, plane, interp, spline, batch, cli, frames, rigid, estimation)}
    print("seeds: " + ", ".join(f"{k} {v}" for k, v in counts.items()))
