#!/usr/bin/env python3
"""Where the bytes of a .wasm go: code bytes per function, summed by crate/module prefix.

    python3 scripts/wasm_size.py MODULE.wasm [--top N] [--depth D]

MODULE.wasm needs a name section (cargo's output has one; keep it through wasm-bindgen with
`--keep-debug` and through wasm-opt with `-g`). Prints the sections, the largest functions,
and the sums per name prefix of D path segments (rot_core::f64::batch at D = 3). Reads the
binary format directly (WebAssembly core specification, sections 5.5 and the custom "name"
section of appendix 7.4), so it needs no tool beyond Python.
"""

import argparse
import collections
import sys


def leb(b, i):
    """Unsigned LEB128 at b[i]: (value, next index)."""
    v = shift = 0
    while True:
        x = b[i]
        i += 1
        v |= (x & 0x7F) << shift
        shift += 7
        if x < 0x80:
            return v, i


def name_at(b, i):
    n, i = leb(b, i)
    return b[i : i + n].decode("utf-8", "replace"), i + n


def parse(b):
    if b[:4] != b"\0asm":
        sys.exit("not a wasm module")
    i, sections, imported, bodies, names = 8, [], 0, [], {}
    while i < len(b):
        sid, i = leb(b, i)
        size, i = leb(b, i)
        start, end = i, i + size
        label = str(sid)
        if sid == 0:
            label, j = name_at(b, i)
            if label == "name":
                while j < end:
                    sub, j = leb(b, j)
                    sz, j = leb(b, j)
                    if sub == 1:
                        cnt, k = leb(b, j)
                        for _ in range(cnt):
                            idx, k = leb(b, k)
                            nm, k = name_at(b, k)
                            names[idx] = nm
                    j += sz
        elif sid == 2:
            cnt, j = leb(b, i)
            for _ in range(cnt):
                _, j = name_at(b, j)
                _, j = name_at(b, j)
                kind = b[j]
                j += 1
                if kind == 0:
                    _, j = leb(b, j)
                    imported += 1
                elif kind == 1:
                    j += 1
                    flags, j = leb(b, j)
                    _, j = leb(b, j)
                    if flags & 1:
                        _, j = leb(b, j)
                elif kind == 2:
                    flags, j = leb(b, j)
                    _, j = leb(b, j)
                    if flags & 1:
                        _, j = leb(b, j)
                elif kind == 3:
                    j += 2
                else:
                    _, j = leb(b, j)
        elif sid == 10:
            cnt, j = leb(b, i)
            for _ in range(cnt):
                sz, k = leb(b, j)
                bodies.append(k + sz - j)
                j = k + sz
        sections.append((label, size))
        i = end
    funcs = [(s, names.get(imported + n, f"func[{imported + n}]")) for n, s in enumerate(bodies)]
    return sections, funcs


SECTION = {str(k): v for k, v in enumerate(
    "custom type import function table memory global export start element code data datacount".split())}


def prefix(name, depth):
    n = name.lstrip("<").replace("_$LT$", "").replace("$u20$", " ")
    parts = n.split("::")
    if parts[0].split("[")[0] in ("rot_core", "rot_wasm"):
        return "::".join(parts[:depth])
    return parts[0].split("[")[0]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("module")
    ap.add_argument("--top", type=int, default=25)
    ap.add_argument("--depth", type=int, default=3)
    a = ap.parse_args()
    sections, funcs = parse(open(a.module, "rb").read())
    print("section bytes:", ", ".join(f"{SECTION.get(s, s)} {n}" for s, n in sections))
    total = sum(s for s, _ in funcs)
    print(f"{len(funcs)} functions, {total} code bytes\n\nlargest functions:")
    for s, n in sorted(funcs, reverse=True)[: a.top]:
        print(f"{s:8} {n[:140]}")
    by = collections.Counter()
    for s, n in funcs:
        by[prefix(n, a.depth)] += s
    print("\nby prefix:")
    for k, v in by.most_common(a.top):
        print(f"{v:8} {100 * v / total:5.1f}%  {k}")


if __name__ == "__main__":
    main()
