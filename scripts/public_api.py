#!/usr/bin/env python3
"""Prints rot-core's public API, one sorted line per item, from rustdoc's JSON output.

    python3 scripts/public_api.py target/doc/rot_core.json

scripts/public-api.sh builds the JSON and compares this listing with the committed
crates/rot-core/public-api.txt. Standard library only (CI has python3 without packages).

What is listed, each with its full path:
  modules; structs, enums, unions (with `#[repr]`, `#[non_exhaustive]` and generics) and their
  public fields and variants; functions and methods with their parameter and return types;
  constants, statics and associated constants with their types; type aliases and what they
  stand for; traits with their items; macros; re-exports of foreign items (`pub use` lines);
  every implementation of a trait for a type, with its associated types and constants (the
  methods of a trait impl are fixed by the trait), and the auto traits (`Send`, `Sync`, ...)
  each public type has. Blanket impls (`impl<T> From<T> for T`, ...) are left out: they hold
  for every type and say nothing about this crate.

An item appears at the path a user names it by. An item declared in a private module and
re-exported (`pub use rotation::*`) appears where it is re-exported; a re-export of a whole
public module (`pub use crate::f32::*`) is one `pub use` line rather than a second copy.
Lines sort by the item's path; an impl sorts under this crate's type that it concerns (after the
type's own line), so everything about `Rotation` stands together.
Types in signatures are written with those same paths, the standard library's with its own,
and other crates' as `crate@version::Name` (`glam@0.33::Quat`): rot-core may depend on several
versions of one crate, and a crate's internal module paths are not what its users write (glam's
even differ by SIMD backend). The version is the semver-compatible part (`0.33`, `1`), read from
the dependency file cargo writes beside each crate's metadata, so that a new patch release of a
dependency changes nothing here while moving to a new glam shows in the diff. Only items that
rustdoc marks public are listed; the script stops with an error if the JSON holds anything else.
A trait whose supertrait users cannot name is marked `(sealed)` instead of naming it.
"""

import json
import os
import re
import sys

# Auto traits whose presence is part of a type's contract. (`Freeze`, `UnsafeUnpin` and the
# derive marker `StructuralPartialEq` are compiler internals that change between toolchains.)
AUTO_TRAITS = {"Send", "Sync", "Unpin", "UnwindSafe", "RefUnwindSafe"}
INTERNAL_TRAITS = {"Freeze", "UnsafeUnpin", "StructuralPartialEq"}
STD_CRATES = {"core", "alloc", "std"}
# The rustdoc JSON format this script reads (Rust 1.95's rustdoc).
FORMAT_VERSION = 57


class Api:
    def __init__(self, doc):
        if doc.get("format_version") != FORMAT_VERSION:
            sys.exit(
                f"public_api.py: rustdoc JSON format {doc.get('format_version')}, this script "
                f"reads {FORMAT_VERSION}: check what changed in rustdoc_json_types and update it"
            )
        if doc.get("includes_private"):
            sys.exit("public_api.py: the JSON was built with --document-private-items")
        self.doc = doc
        self.index = doc["index"]
        self.paths = doc["paths"]
        self.crates = doc["external_crates"]
        self.krate = self.index[str(doc["root"])]["name"]
        self.canonical = {}  # item id -> the path users name it by
        self.lines = set()  # (sort key, rank, line): an item sorts by its path, an impl by its type
        self.reexports = []  # (path, target id, target as written), printed once paths are known
        self.versions = {}  # external crate id -> "@0.33"

    # ---------------------------------------------------------------- walking the modules

    def item(self, i):
        return self.index.get(str(i))

    @staticmethod
    def kind(it):
        inner = it["inner"]
        return next(iter(inner)) if isinstance(inner, dict) else inner

    def check_public(self, it, where):
        vis = it["visibility"]
        if vis not in ("public", "default"):
            sys.exit(f"public_api.py: non-public item {it.get('name')!r} ({vis}) in {where}")

    def public_modules(self):
        """Ids of the modules reachable through `pub mod` alone, and of the items they declare."""
        declared, stack = set(), [self.doc["root"]]
        while stack:
            m = self.item(stack.pop())
            for i in m["inner"]["module"]["items"]:
                it = self.item(i)
                if it is None or self.kind(it) == "use":
                    continue
                declared.add(i)
                if self.kind(it) == "module":
                    stack.append(i)
        return declared

    def collect(self):
        """Assigns every public item its path (first pass), then renders them (second pass)."""
        self.declared = self.public_modules()
        self.todo = []  # (path, item id)
        self.walk_module(self.doc["root"], self.krate, set())
        for path, i in self.todo:
            self.canonical.setdefault(i, path)
        for path, i in self.todo:
            if self.canonical[i] == path:
                self.render_item(path, self.item(i))
            else:  # a second name for an item listed at its first
                self.emit(path, f"pub use {path} = {self.canonical[i]}")
        for path, i, written in self.reexports:
            local = self.paths.get(str(i), {}).get("crate_id") == 0
            target = self.canonical.get(i, written) if local else self.declared_path(i, written)
            glob = "::*" if path.endswith("::*") else ""
            self.emit(path, f"pub use {path} = {target}{glob}")
        self.render_impls()

    def walk_module(self, mid, prefix, seen):
        if mid in seen:
            return
        seen = seen | {mid}
        for i in self.item(mid)["inner"]["module"]["items"]:
            it = self.item(i)
            if it is None:
                continue
            self.check_public(it, prefix)
            if self.kind(it) == "use":
                self.walk_use(it, prefix, seen)
                continue
            path = f"{prefix}::{it['name']}"
            self.todo.append((path, i))
            if self.kind(it) == "module":
                self.walk_module(i, path, seen)

    def walk_use(self, it, prefix, seen):
        u = it["inner"]["use"]
        target = self.item(u["id"]) if u["id"] is not None else None
        if u["is_glob"]:
            private = target is not None and u["id"] not in self.declared
            if private and self.kind(target) == "module":
                self.walk_module(u["id"], prefix, seen)  # a private module: its items live here
            else:
                self.reexports.append((f"{prefix}::*", u["id"], u["source"]))
            return
        path = f"{prefix}::{u['name']}"
        if target is not None and u["id"] not in self.declared:
            self.todo.append((path, u["id"]))  # declared in a private module: named here
            if self.kind(target) == "module":
                self.walk_module(u["id"], path, seen)
            return
        if u["id"] is not None:
            self.canonical.setdefault(("reexport", u["id"]), path)
        self.reexports.append((path, u["id"], u["source"]))

    # ---------------------------------------------------------------- paths of referenced items

    def ref_path(self, i, written):
        """The path to print for a reference to item `i`, written `written` in the source."""
        if i is not None and i in self.canonical:
            return self.canonical[i]
        if i is not None and ("reexport", i) in self.canonical:
            return self.canonical[("reexport", i)]
        return self.declared_path(i, written)

    def declared_path(self, i, written):
        """Where item `i` is declared: this crate's own path, the standard library's path, or
        `crate@version::Name` for another crate (it may hold several versions of one crate, and
        a crate's internal modules are not its public paths: glam's differ by SIMD backend)."""
        entry = self.paths.get(str(i)) if i is not None else None
        if entry is None:
            return written
        segments = entry["path"]
        if entry["crate_id"] == 0:
            return "::".join([self.krate] + segments[1:])
        crate = self.crates[str(entry["crate_id"])]["name"]
        if crate in STD_CRATES:
            return "::".join([crate] + segments[1:])
        crate += self.version(entry["crate_id"])
        return crate if len(segments) == 1 else f"{crate}::{segments[-1]}"

    def version(self, crate_id):
        """`@0.33` (the semver-compatible part of the version) of an external crate, read from
        the dependency file cargo writes beside its metadata; empty if not found."""
        krate = self.crates[str(crate_id)]
        if crate_id not in self.versions:
            self.versions[crate_id] = ""
            meta = krate.get("path") or ""
            base = os.path.basename(meta)
            stem = base[3:] if base.startswith("lib") else base
            dep_info = os.path.join(os.path.dirname(meta), stem.rsplit(".", 1)[0] + ".d")
            name = re.escape(krate["name"]).replace("_", "[-_]")
            try:
                with open(dep_info, encoding="utf-8") as f:
                    found = re.search(rf"[/\\]{name}-(\d+)\.(\d+)\.\d+[^/\\]*[/\\]", f.read())
            except OSError:
                found = None
            if found:
                major, minor = found.groups()
                self.versions[crate_id] = f"@{major}" if major != "0" else f"@0.{minor}"
        return self.versions[crate_id]

    # ---------------------------------------------------------------- types

    def ty(self, t):
        if t is None:
            return "()"
        (k, v), = t.items()
        if k == "resolved_path":
            return self.path(v)
        if k == "generic":
            return v
        if k == "primitive":
            return v
        if k == "tuple":
            inner = ", ".join(self.ty(x) for x in v)
            return f"({inner},)" if len(v) == 1 else f"({inner})"
        if k == "slice":
            return f"[{self.ty(v)}]"
        if k == "array":
            return f"[{self.ty(v['type'])}; {v['len']}]"
        if k == "borrowed_ref":
            lt = f"{v['lifetime']} " if v["lifetime"] else ""
            mut = "mut " if v["is_mutable"] else ""
            return f"&{lt}{mut}{self.ty(v['type'])}"
        if k == "raw_pointer":
            return f"*{'mut' if v['is_mutable'] else 'const'} {self.ty(v['type'])}"
        if k == "impl_trait":
            return "impl " + self.bounds(v)
        if k == "dyn_trait":
            parts = [self.poly_trait(p) for p in v["traits"]]
            if v.get("lifetime"):
                parts.append(v["lifetime"])
            return "dyn " + " + ".join(parts)
        if k == "qualified_path":
            self_ty = self.ty(v["self_type"])
            args = self.generic_args(v.get("args"))
            if v.get("trait") is None:
                return f"{self_ty}::{v['name']}{args}"
            return f"<{self_ty} as {self.path(v['trait'])}>::{v['name']}{args}"
        if k == "function_pointer":
            header = self.header(v["header"])
            hrtb = self.hrtb(v.get("generic_params", []))
            ins = ", ".join(self.ty(p[1]) for p in v["sig"]["inputs"])
            return f"{hrtb}{header}fn({ins}){self.ret(v['sig']['output'])}"
        if k == "infer":
            return "_"
        if k == "pat":
            return f"{self.ty(v['type'])} is {v.get('__pat_unstable_do_not_use', '_')}"
        return f"<{k}>"

    def path(self, p):
        return self.ref_path(p["id"], p["path"]) + self.generic_args(p.get("args"))

    def generic_args(self, a):
        if not a:
            return ""
        (k, v), = a.items()
        if k == "angle_bracketed":
            parts = [self.generic_arg(x) for x in v["args"]]
            parts += [self.constraint(c) for c in v["constraints"]]
            return f"<{', '.join(parts)}>" if parts else ""
        if k == "parenthesized":
            ins = ", ".join(self.ty(x) for x in v["inputs"])
            return f"({ins}){self.ret(v['output'])}"
        return "(..)"

    def generic_arg(self, x):
        (k, v), = x.items() if isinstance(x, dict) else (("infer", None),)
        if k == "lifetime":
            return v
        if k == "type":
            return self.ty(v)
        if k == "const":
            return v.get("value") or v["expr"]
        return "_"

    def constraint(self, c):
        name = c["name"] + self.generic_args(c.get("args"))
        (k, v), = c["binding"].items()
        if k == "equality":
            (tk, tv), = v.items()
            return f"{name} = {self.ty(tv) if tk == 'type' else tv.get('value') or tv['expr']}"
        return f"{name}: {self.bounds(v)}"

    def bounds(self, bs):
        out = []
        for b in bs:
            (k, v), = b.items()
            if k == "trait_bound":
                mod = {"maybe": "?", "maybe_const": "~const "}.get(v["modifier"], "")
                out.append(self.hrtb(v.get("generic_params", [])) + mod + self.path(v["trait"]))
            elif k == "outlives":
                out.append(v)
            elif k == "use":
                names = [next(iter(x.values())) if isinstance(x, dict) else x for x in v]
                out.append(f"use<{', '.join(names)}>")
        return " + ".join(out)

    def poly_trait(self, p):
        return self.hrtb(p.get("generic_params", [])) + self.path(p["trait"])

    def hrtb(self, params):
        if not params:
            return ""
        return f"for<{', '.join(self.param(p) for p in params)}> "

    def ret(self, out):
        return f" -> {self.ty(out)}" if out is not None else ""

    # ---------------------------------------------------------------- generics and signatures

    def param(self, p):
        (k, v), = p["kind"].items()
        if k == "lifetime":
            return p["name"] + (": " + " + ".join(v["outlives"]) if v["outlives"] else "")
        if k == "type":
            s = p["name"] + (": " + self.bounds(v["bounds"]) if v["bounds"] else "")
            return s + (f" = {self.ty(v['default'])}" if v.get("default") else "")
        if k == "const":
            s = f"const {p['name']}: {self.ty(v['type'])}"
            return s + (f" = {v['default']}" if v.get("default") else "")
        return p["name"]

    def generics(self, g):
        """(`<params>`, ` where ...`) of a generics block, without synthetic `impl Trait` params."""
        params = [
            self.param(p)
            for p in g["params"]
            if not (next(iter(p["kind"])) == "type" and p["kind"]["type"].get("is_synthetic"))
        ]
        preds = []
        for w in g["where_predicates"]:
            (k, v), = w.items()
            if k == "bound_predicate":
                hrtb = self.hrtb(v.get("generic_params", []))
                preds.append(f"{hrtb}{self.ty(v['type'])}: {self.bounds(v['bounds'])}")
            elif k == "lifetime_predicate":
                preds.append(f"{v['lifetime']}: {' + '.join(v['outlives'])}")
            elif k == "eq_predicate":
                rhs = v["rhs"]
                if "type" in rhs:
                    rhs = self.ty(rhs["type"])
                else:
                    rhs = rhs["constant"].get("value") or rhs["constant"]["expr"]
                preds.append(f"{self.ty(v['lhs'])} = {rhs}")
        params = f"<{', '.join(params)}>" if params else ""
        return params, f" where {', '.join(preds)}" if preds else ""

    @staticmethod
    def header(h):
        s = ""
        if h.get("is_const"):
            s += "const "
        if h.get("is_async"):
            s += "async "
        if h.get("is_unsafe"):
            s += "unsafe "
        abi = h.get("abi")
        if abi and abi != "Rust":
            name = abi if isinstance(abi, str) else next(iter(abi))
            s += f'extern "{name}" '
        return s

    def fn_input(self, name, t):
        if name == "self":
            (k, v), = t.items()
            if k == "generic" and v == "Self":
                return "self"
            if k == "borrowed_ref" and v["type"] == {"generic": "Self"}:
                lt = f"{v['lifetime']} " if v["lifetime"] else ""
                return f"&{lt}{'mut ' if v['is_mutable'] else ''}self"
        return f"{name}: {self.ty(t)}"

    def function(self, path, f, extra_where=""):
        params, where = self.generics(f["generics"])
        if extra_where:
            where = f"{where}, {extra_where[7:]}" if where else extra_where
        ins = ", ".join(self.fn_input(n, t) for n, t in f["sig"]["inputs"])
        if f["sig"].get("is_c_variadic"):
            ins += ", ..."
        out = self.ret(f["sig"]["output"])
        return f"pub {self.header(f['header'])}fn {path}{params}({ins}){out}{where}"

    @staticmethod
    def attrs(it):
        out = []
        for a in it["attrs"]:
            if a == "non_exhaustive":
                out.append("#[non_exhaustive]")
            elif isinstance(a, dict) and "repr" in a:
                r = a["repr"]
                parts = [r["kind"]] if r.get("kind") and r["kind"] != "rust" else []
                if r.get("int"):
                    parts.append(r["int"])
                if r.get("align"):
                    parts.append(f"align({r['align']})")
                if r.get("packed"):
                    parts.append(f"packed({r['packed']})")
                if parts:
                    out.append(f"#[repr({', '.join(parts)})]")
        return "".join(a + " " for a in out)

    # ---------------------------------------------------------------- items

    def emit(self, key, line):
        # Under one key the item itself comes first, then the impls for it.
        rank = 1 if line.startswith(("impl", "unsafe impl")) else 0
        self.lines.add((key, rank, line))

    def fields(self, owner, ids, tuple_like):
        for n, fid in enumerate(ids):
            if fid is None:
                continue  # a private field of a tuple struct
            f = self.item(fid)
            self.check_public(f, owner)
            name = str(n) if tuple_like else f["name"]
            self.emit(f"{owner}::{name}", f"pub {owner}::{name}: {self.field_ty(fid)}")

    def field_ty(self, fid):
        """The type of a field, `_` for a private field of a tuple struct or variant."""
        return "_" if fid is None else self.ty(self.item(fid)["inner"]["struct_field"])

    def render_item(self, path, it):
        k, v = self.kind(it), it["inner"][self.kind(it)]
        a = self.attrs(it)
        def emit(line):
            self.emit(path, line)

        if k == "module":
            emit(f"pub mod {path}")
        elif k == "function":
            emit(self.function(path, v))
        elif k in ("struct", "union"):
            params, where = self.generics(v["generics"])
            kind = v["kind"] if k == "struct" else {"plain": v}
            if kind == "unit":
                shape = ";"
            elif "tuple" in kind:
                tys = ("_" if f is None else "pub " + self.field_ty(f) for f in kind["tuple"])
                shape = f"({', '.join(tys)})"
                self.fields(path, kind["tuple"], True)
            else:
                body = kind["plain"]
                shape = " { .. }" if body["has_stripped_fields"] else ""
                self.fields(path, body["fields"], False)
            emit(f"{a}pub {k} {path}{params}{shape}{where}")
        elif k == "enum":
            params, where = self.generics(v["generics"])
            emit(f"{a}pub enum {path}{params}{where}")
            for vid in v["variants"]:
                var = self.item(vid)
                vk = var["inner"]["variant"]
                vpath = f"{path}::{var['name']}"
                disc = f" = {vk['discriminant']['value']}" if vk.get("discriminant") else ""
                kind = vk["kind"]
                if kind == "plain":
                    self.emit(vpath, f"{self.attrs(var)}{vpath}{disc}")
                elif "tuple" in kind:
                    tys = ", ".join(self.field_ty(f) for f in kind["tuple"])
                    self.emit(vpath, f"{self.attrs(var)}{vpath}({tys}){disc}")
                else:
                    body = kind["struct"]
                    fields = []
                    for fid in body["fields"]:
                        f = self.item(fid)
                        fields.append(f"{f['name']}: {self.ty(f['inner']['struct_field'])}")
                    if body["has_stripped_fields"]:
                        fields.append("..")
                    self.emit(vpath, f"{self.attrs(var)}{vpath} {{ {', '.join(fields)} }}{disc}")
        elif k == "trait":
            params, where = self.generics(v["generics"])
            # A supertrait users cannot name seals the trait: say so rather than print its path.
            bounds = [b for b in v["bounds"] if not self.unnameable(b)]
            sealed = " (sealed)" if len(bounds) < len(v["bounds"]) else ""
            sup = f": {self.bounds(bounds)}" if bounds else ""
            q = ("unsafe " if v["is_unsafe"] else "") + ("auto " if v["is_auto"] else "")
            emit(f"pub {q}trait {path}{params}{sup}{where}{sealed}")
            for ii in v["items"]:
                self.assoc_item(path, self.item(ii), "trait")
        elif k == "type_alias":
            params, where = self.generics(v["generics"])
            emit(f"pub type {path}{params} = {self.ty(v['type'])}{where}")
        elif k == "constant":
            emit(f"pub const {path}: {self.ty(v['type'])}")
        elif k == "static":
            mut = "mut " if v["is_mutable"] else ""
            emit(f"pub static {mut}{path}: {self.ty(v['type'])}")
        elif k == "macro":
            emit(f"macro_rules! {path}")
        elif k == "proc_macro":
            emit(f"pub proc_macro {path}")
        elif k == "trait_alias":
            params, where = self.generics(v["generics"])
            emit(f"pub trait {path}{params} = {self.bounds(v['params'])}{where}")
        elif k == "extern_crate":
            emit(f"pub extern crate {path}")
        else:
            emit(f"pub {k} {path}")

    def unnameable(self, bound):
        """True for a bound on a trait of this crate that has no public path."""
        tb = bound.get("trait_bound")
        if tb is None:
            return False
        tid = tb["trait"]["id"]
        entry = self.paths.get(str(tid))
        return bool(entry) and entry["crate_id"] == 0 and tid not in self.canonical

    def assoc_item(self, owner, it, context, impl_where=""):
        """An item of a trait definition or an inherent impl, at `owner::name`."""
        self.check_public(it, owner)
        k, v = self.kind(it), it["inner"][self.kind(it)]
        path = f"{owner}::{it['name']}"
        def emit(line):
            self.emit(path, line)

        if k == "function":
            line = self.function(path, v, impl_where)
            if context == "trait" and v.get("has_body"):
                line += " (provided)"
            emit(line)
        elif k == "assoc_const":
            emit(f"pub const {path}: {self.ty(v['type'])}")
        elif k == "assoc_type":
            params, where = self.generics(v["generics"])
            b = f": {self.bounds(v['bounds'])}" if v["bounds"] else ""
            d = f" = {self.ty(v['type'])}" if v.get("type") else ""
            emit(f"pub type {path}{params}{b}{d}{where}")
        else:
            emit(f"pub {k} {path}")

    # ---------------------------------------------------------------- impls

    def render_impls(self):
        for i, it in self.index.items():
            if self.kind(it) != "impl":
                continue
            im = it["inner"]["impl"]
            if im.get("blanket_impl") is not None:
                continue
            trait = im.get("trait")
            for_ty = self.ty(im["for"])
            params, where = self.generics(im["generics"])
            if trait is None:
                # Inherent methods and constants, at the type's path (with the impl's generics).
                for ii in im["items"]:
                    item = self.item(ii)
                    if item is not None:
                        self.assoc_item(for_ty, item, "impl", where)
                continue
            name = trait["path"].split("::")[-1]
            if name in INTERNAL_TRAITS or (im["is_synthetic"] and name not in AUTO_TRAITS):
                continue
            if self.unnameable({"trait_bound": {"trait": trait}}):
                continue  # a trait users cannot name (e.g. a sealing supertrait)
            neg = "!" if im["is_negative"] else ""
            unsafe = "unsafe " if im["is_unsafe"] else ""
            assoc = []
            for ii in im["items"]:
                item = self.item(ii)
                if item is None:
                    continue
                k = self.kind(item)
                if k == "assoc_type":
                    assoc.append(f"type {item['name']} = {self.ty(item['inner'][k]['type'])}")
                elif k == "assoc_const":
                    assoc.append(f"const {item['name']}: {self.ty(item['inner'][k]['type'])}")
            body = f" {{ {'; '.join(sorted(assoc))} }}" if assoc else ""
            key = self.impl_key(im, for_ty)
            head = f"{unsafe}impl{params} {neg}{self.path(trait)}"
            self.emit(key, f"{head} for {for_ty}{where}{body}")

    def local_type(self, t):
        """The path of the first of this crate's items named in type `t`, or None."""
        if not isinstance(t, dict):
            return None
        rp = t.get("resolved_path")
        entry = self.paths.get(str(rp["id"]), {}) if rp is not None else {}
        if entry.get("crate_id") == 0 and entry.get("kind") != "type_alias":
            return self.ref_path(rp["id"], rp["path"])
        for v in t.values():
            for x in v if isinstance(v, list) else [v]:
                found = self.local_type(x)
                if found:
                    return found
        return None

    def impl_key(self, im, for_ty):
        """Sorts an impl under this crate's type it is for, else the first one its trait names
        (`impl From<Rotation> for glam::Quat` goes with `Rotation`), else its trait."""
        trait = im["trait"]
        rp = im["for"].get("resolved_path")
        own = self.local_type({"resolved_path": {**rp, "args": None}}) if rp else None
        return (
            own
            or self.local_type({"args": trait.get("args")})
            or self.local_type(im["for"])
            or self.ref_path(trait["id"], trait["path"])
        )


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    with open(sys.argv[1], encoding="utf-8") as f:
        doc = json.load(f)
    api = Api(doc)
    api.collect()
    sys.stdout.write("".join(line + "\n" for _, _, line in sorted(api.lines)))


if __name__ == "__main__":
    main()
