#!/usr/bin/env python3
"""Checks that rot-core's imports follow ARCHITECTURE.md: every file imports only from its own
layer or the layers below it, and no two files import each other.

    python3 scripts/layers.py        # exit 1 with the offending imports listed

It reads `use` declarations and qualified paths (`super::x::…`, `crate::x::…`) in
crates/rot-core/src, resolves each to the file that defines the name, and compares the layers
(the folder of the file). Standard library only.
"""
import pathlib
import re
import sys

SRC = pathlib.Path(__file__).resolve().parent.parent / "crates" / "rot-core" / "src"

# Layers, lowest first: the folder (or file) and its rank.
LAYERS = {
    "error.rs": 0, "convention.rs": 0, "singularity.rs": 0,
    "f32.rs": 0, "f64.rs": 0,
    "math": 1,
    "simd": 2,
    "kernels": 3,
    "repr": 4,
    "interp": 5,
    "frames": 6,
    "time": 6,
    "estimation": 7,
    "batch": 8,
    "interop": 8,
}
# Names every shared file may assume from its precision module (ARCHITECTURE.md's contract).
PRECISION_NAMES = {"Real", "Quat", "Vec2", "Vec3", "Vec4", "Mat2", "Mat3", "Mat4", "consts",
                   "params", "public_value"}
DEF = re.compile(r"^\s*(?:pub(?:\([a-z]+\))?\s+)?(?:const\s+fn|fn|struct|enum|trait|const|type|"
                 r"mod|macro_rules!)\s+([A-Za-z_][A-Za-z0-9_]*)", re.M)
PATH = re.compile(r"\b(super(?:::super)*|crate)::([A-Za-z_][A-Za-z0-9_]*)")
USE_GROUP = re.compile(r"\buse\s+(super(?:::super)*|crate)::\{([^;]*)\};", re.S)


def layer(path):
    rel = path.relative_to(SRC)
    return LAYERS.get(rel.parts[0])


def strip_comments(text):
    text = re.sub(r"//[^\n]*", "", text)
    return re.sub(r'"(\\.|[^"\\])*"', '""', text)


def main():
    files = sorted(p for p in SRC.rglob("*.rs") if p.name != "lib.rs")
    texts = {p: strip_comments(p.read_text()) for p in files}
    # Where each name is defined (a module name maps to its file or folder's mod.rs).
    defined = {}
    for p, t in texts.items():
        for name in DEF.findall(t):
            defined.setdefault(name, set()).add(p)
        stem = p.parent.name if p.name == "mod.rs" else p.stem
        defined.setdefault(stem, set()).add(p)
    problems = []
    edges = {}
    for p, t in texts.items():
        mine = layer(p)
        if mine is None:
            problems.append(f"{p.relative_to(SRC)}: not in any layer of ARCHITECTURE.md")
            continue
        names = set(n for _, n in PATH.findall(t))
        for _, group in USE_GROUP.findall(t):
            names.update(re.findall(r"(?:^|[{,]\s*)([A-Za-z_][A-Za-z0-9_]*)", group))
        for name in names:
            if name in PRECISION_NAMES or name in ("self", "super", "crate"):
                continue
            targets = defined.get(name, set()) - {p}
            if not targets:
                continue
            # A name defined in several files (e.g. `quat_to_mat3`, a method and a batch op):
            # the lowest layer is the import's, as rustc would have to find it there.
            target = min(targets, key=lambda q: (layer(q) if layer(q) is not None else 0, str(q)))
            theirs = layer(target)
            if theirs is None:
                continue
            if theirs > mine:
                problems.append(f"{p.relative_to(SRC)} imports `{name}` from "
                                f"{target.relative_to(SRC)}, a higher layer")
            edges.setdefault(p, set()).add(target)
    for a, outs in edges.items():
        for b in outs:
            if a in edges.get(b, set()) and str(a) < str(b):
                problems.append(f"{a.relative_to(SRC)} and {b.relative_to(SRC)} import each other")
    if problems:
        print("rot-core's imports do not follow ARCHITECTURE.md:")
        for line in sorted(set(problems)):
            print("  " + line)
        return 1
    print(f"layers: {len(files)} files, imports only downward, no mutual imports")
    return 0


if __name__ == "__main__":
    sys.exit(main())
