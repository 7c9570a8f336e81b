#!/usr/bin/env python3
"""The structural rules of ARCHITECTURE.md, checked from the tree and `cargo metadata`.

Each rule prints today's figure. A rule marked `enforced` fails the run when it is broken; the
others (issue 24's rules that the code does not meet yet) print their figure as `pending`, so
the distance to them is visible until the commit that meets one makes it enforced.

Run from anywhere: `python3 scripts/structure.py`. Exit status 1 when an enforced rule fails.
"""

import json
import re
import subprocess
import sys
from collections import defaultdict
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
EDGES_FILE = ROOT / "scripts" / "crate-edges.txt"
# The largest share of the library lines one crate may hold.
MAX_SHARE = 0.40
# The longest a source file may be, and its most lines of code outside `#[cfg(test)]`.
MAX_FILE_LINES = 600
MAX_CODE_LINES = 450
MAX_CORE_REEXPORTS = 30
MAX_STRUCT_FIELDS = 16
# Issue 45's target for the largest crate's share (pending until met).
ISSUE_45_SHARE = 0.30
# Issue 45's inline-path rule, enforced from the commit that meets it.
ISSUE_45_INLINE_ENFORCED = True

failures = []


def report(name, ok, figure, enforced):
    state = "ok" if ok else ("FAIL" if enforced else "pending")
    print(f"{state:7} {name}: {figure}")
    if enforced and not ok:
        failures.append(name)


def output(cmd):
    """A command's standard output, run in the repository root; fails the script on error."""
    return subprocess.run(cmd, cwd=ROOT, check=True, capture_output=True, text=True).stdout


def metadata():
    return json.loads(output(["cargo", "metadata", "--format-version", "1", "--no-deps"]))


def workspace_edges(meta):
    """(from, to, kind) for every dependency of a workspace package on another."""
    names = {p["name"] for p in meta["packages"]}
    edges = set()
    for p in meta["packages"]:
        for d in p["dependencies"]:
            if d["name"] in names:
                edges.add((p["name"], d["name"], d["kind"] or "normal"))
    return edges


def parse_edges(text):
    """Lines `from -> to` (normal) or `from -> to (dev)`, anywhere in `text`."""
    edges = set()
    for m in re.finditer(r"^\s*(poisson-[\w-]+) -> (poisson-[\w-]+)(?: \((dev)\))?\s*$", text, re.M):
        edges.add((m.group(1), m.group(2), m.group(3) or "normal"))
    return edges


def cycles(graph):
    """The strongly connected components with more than one node (Tarjan)."""
    index, low, stack, on, out = {}, {}, [], set(), []
    counter = [0]

    def visit(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in sorted(graph.get(v, ())):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(sorted(comp))

    sys.setrecursionlimit(10000)
    for v in sorted(graph):
        if v not in index:
            visit(v)
    return out


def strip_comments(lines):
    """Lines without `//` comments (doc comments included; a `//` inside a string is rare in
    paths, and a false cut only hides a path, never invents one)."""
    return [ln.split("//", 1)[0] for ln in lines]


def strip_tests(text):
    """The source without its `#[cfg(test)]` modules (a module ends at its closing brace;
    `#[cfg(test)] mod name;` is one line, its file is left out by `test_only_files`)."""
    lines = text.split("\n")
    out, i = [], 0
    while i < len(lines):
        if lines[i].strip() == "#[cfg(test)]" and i + 1 < len(lines) and lines[i + 1].strip().endswith(";"):
            i += 2
            continue
        if lines[i].strip() == "#[cfg(test)]":
            depth, started = 0, False
            while i < len(lines):
                depth += lines[i].count("{") - lines[i].count("}")
                started = started or "{" in lines[i]
                i += 1
                if started and depth <= 0:
                    break
            continue
        out.append(lines[i])
        i += 1
    return out


def test_only_files(files):
    """The module files declared `#[cfg(test)] mod name;` by one of `files`: tests, not library code."""
    out = set()
    for f in files:
        for name in re.findall(r"#\[cfg\(test\)\]\s*\n\s*mod (\w+);", f.read_text()):
            base = f.parent if f.name in ("mod.rs", "lib.rs", "main.rs") else f.parent / f.stem
            out |= {base / f"{name}.rs", base / name / "mod.rs"}
    return out


def code_lines(lines):
    return sum(1 for ln in lines if ln.strip() and not ln.strip().startswith("//"))


def crate_sources(meta):
    """Library source files per package: everything under the package's src/."""
    out = {}
    for p in meta["packages"]:
        src = Path(p["manifest_path"]).parent / "src"
        out[p["name"]] = sorted(src.rglob("*.rs")) if src.is_dir() else []
    return out


def used_names(pkg_dir):
    """The text of a package's Rust sources (as cargo-machete reads them: every target)."""
    dirs = ["src", "tests", "examples", "benches"]
    text = []
    for d in dirs:
        for f in (pkg_dir / d).rglob("*.rs") if (pkg_dir / d).is_dir() else []:
            text.append(f.read_text())
    build = pkg_dir / "build.rs"
    if build.exists():
        text.append(build.read_text())
    return "\n".join(text)


def check_edges(meta):
    edges = workspace_edges(meta)
    allowed = parse_edges(EDGES_FILE.read_text())
    extra, missing = sorted(edges - allowed), sorted(allowed - edges)
    fig = f"{len(edges)} edges between workspace crates"
    if extra:
        fig += "; not in scripts/crate-edges.txt: " + ", ".join(f"{a} -> {b} ({k})" for a, b, k in extra)
    if missing:
        fig += "; listed but gone: " + ", ".join(f"{a} -> {b} ({k})" for a, b, k in missing)
    report("crate edges equal scripts/crate-edges.txt", not extra and not missing, fig, True)
    normal = defaultdict(set)
    for a, b, k in edges:
        if k == "normal":
            normal[a].add(b)
    circ = cycles(normal)
    report("no circle among the crates' dependencies", not circ, f"{len(circ)} circles {circ}", True)
    arch = parse_edges((ROOT / "ARCHITECTURE.md").read_text())
    report(
        "ARCHITECTURE.md's crate graph equals the allow-list",
        arch == allowed,
        f"{len(arch)} edges in ARCHITECTURE.md, {len(allowed)} allowed"
        + ("" if arch == allowed else f"; differ: {sorted(arch ^ allowed)}"),
        True,
    )


def check_share(meta, sources):
    lib_kinds = {"lib", "rlib", "cdylib"}
    libs = {p["name"] for p in meta["packages"] if any(lib_kinds & set(t["kind"]) for t in p["targets"])}
    lines = {
        n: sum(code_lines(strip_tests(f.read_text())) for f in fs if f not in test_only_files(fs))
        for n, fs in sources.items()
        if n in libs
    }
    total = sum(lines.values()) or 1
    top = max(lines, key=lines.get)
    share = lines[top] / total
    report(
        f"no crate over {MAX_SHARE:.0%} of the library lines",
        share <= MAX_SHARE,
        f"largest {top} {lines[top]} of {total} lines of code outside tests ({share:.1%})",
        True,
    )
    report(
        f"issue 45: no crate over {ISSUE_45_SHARE:.0%} of the library lines",
        share <= ISSUE_45_SHARE,
        f"largest {top} ({share:.1%})",
        True,
    )


def check_unused(meta):
    unused = []
    for p in meta["packages"]:
        text = used_names(Path(p["manifest_path"]).parent)
        for d in p["dependencies"]:
            name = (d.get("rename") or d["name"]).replace("-", "_")
            if not re.search(rf"\b{re.escape(name)}\b", text):
                unused.append(f"{p['name']}: {d.get('rename') or d['name']} ({d['kind'] or 'normal'})")
    report("no unused dependency", not unused, f"{len(unused)} unused {unused}", True)


def check_files(sources):
    long, code_long, worst = [], [], (0, "")
    for fs in sources.values():
        for f in fs:
            text = f.read_text()
            n = text.count("\n")
            worst = max(worst, (n, str(f.relative_to(ROOT))))
            if n > MAX_FILE_LINES:
                long.append(f"{f.relative_to(ROOT)} ({n})")
            c = code_lines(strip_tests(text))
            if c > MAX_CODE_LINES:
                code_long.append(f"{f.relative_to(ROOT)} ({c})")
    print(f"        longest file: {worst[1]} ({worst[0]} lines)")
    report(
        f"no source file over {MAX_FILE_LINES} lines or {MAX_CODE_LINES} lines of code",
        not long and not code_long,
        f"{len(long)} over {MAX_FILE_LINES} {long}; {len(code_long)} over {MAX_CODE_LINES} of code {code_long}",
        True,
    )


def use_paths(text):
    """Every path a `use` declaration names, its brace groups expanded (`use super::{a, b::{c,
    d}}` gives `super::a`, `super::b::c`, `super::b::d`; `self` inside a group names the group's
    own path, a glob `a::*` names `a`; `as` renames are dropped)."""
    paths = []
    for m in re.finditer(r"\buse\s+([^;]*);", text, re.S):
        paths += [p for p, _ in _use_items(re.sub(r"\s+", " ", m.group(1)).strip()) if p]
    return paths


def root_reexports(lib_text):
    """Names the crate root brings into scope with `use`/`pub use`, each to the path it names:
    `crate::Name` resolves through them (`pub use params::Params;` makes `crate::Params` a use of
    the module `params`)."""
    out = {}
    for m in re.finditer(r"^\s*(?:pub(?:\([\w:]+\))?\s+)?use\s+([^;]*);", lib_text, re.M | re.S):
        for path, alias in _use_items(re.sub(r"\s+", " ", m.group(1)).strip()):
            if path and alias:
                out[alias] = [x for x in path if x not in ("crate", "self")]
    return out


def _use_items(body, prefix=()):
    """(path, the name it is bound to) for each item of a `use` body, groups expanded; a glob
    `a::*` gives (`a`, None)."""
    items, depth, start, parts = [], 0, 0, []
    for i, ch in enumerate(body):
        depth += ch == "{"
        depth -= ch == "}"
        if ch == "," and depth == 0:
            parts.append(body[start:i])
            start = i + 1
    parts.append(body[start:])
    for part in (x.strip() for x in parts):
        if not part:
            continue
        if "{" in part:
            head, inner = part.split("{", 1)
            head = [x for x in head.strip().split("::") if x]
            items += _use_items(inner.rsplit("}", 1)[0], tuple(prefix) + tuple(head))
            continue
        name, _, alias = part.partition(" as ")
        path = list(prefix) + [x for x in name.strip().split("::") if x]
        if path and path[-1] == "*":
            items.append((path[:-1], None))
            continue
        if path and path[-1] == "self":
            path = path[:-1]
        if path:
            items.append((path, alias.strip() or path[-1]))
    return items


def module_files(src):
    """Each source file of a crate and the module path it holds (`lib.rs`: the root, `[]`)."""
    mods = {}
    for f in src.rglob("*.rs"):
        rel = f.relative_to(src).with_suffix("")
        parts = list(rel.parts)
        if parts[-1] in ("mod", "lib", "main"):
            parts = parts[:-1]
        mods[f] = parts
    return mods


def resolve(me, path, known, reexports):
    """The module a path names from the module `me`, or None: `crate::`, `super::` and `self::`
    paths, and `crate::Name` through the root's re-exports. The longest known module prefix is
    taken (a path to an item names the module that holds it)."""
    if not path:
        return None
    head, rest = path[0], path[1:]
    if head == "crate":
        base = []
    elif head == "super":
        base = me[:-1]
        while rest and rest[0] == "super":
            base, rest = base[:-1], rest[1:]
    elif head == "self":
        base = me
    else:
        return None
    target = base + rest
    if head == "crate" and rest and (rest[0],) not in known and rest[0] in reexports:
        target = reexports[rest[0]] + rest[1:]
    while target and tuple(target) not in known:
        target = target[:-1]
    return target


def module_edges(src):
    """(from, to) between a crate's source files, by module path: `use` declarations with their
    brace groups expanded, inline `crate::`/`super::`/`self::` paths, `crate::Name` resolved
    through the root's re-exports, and bare paths to a child module or to a module a `use`
    brought in. A path to one of a module's own ancestors is no edge (children use their parents'
    items by design)."""
    mods = module_files(src)
    known = {tuple(p) for p in mods.values()}
    lib = src / "lib.rs" if (src / "lib.rs").exists() else src / "main.rs"
    reexports = root_reexports("\n".join(strip_comments(lib.read_text().split("\n")))) if lib.exists() else {}
    edges = set()
    for f, me in mods.items():
        text = "\n".join(strip_comments(strip_tests(f.read_text())))
        targets = []
        for path in use_paths(text):
            targets.append(resolve(me, path, known, reexports))
            # `use super::terms;` then `terms::plain`: the bare name is a module alias.
        without_uses = re.sub(r"\buse\s+[^;]*;", "", text, flags=re.S)
        for m in re.finditer(r"\b(crate|super|self)((?:\s*::\s*\w+)+)", without_uses):
            path = [m.group(1)] + [x.strip() for x in m.group(2).split("::") if x.strip()]
            targets.append(resolve(me, path, known, reexports))
        for child in re.findall(r"^\s*(?:pub(?:\([\w:]+\))?\s+)?mod (\w+);", text, re.M):
            if re.search(rf"(?<![:\w]){child}::", without_uses):
                targets.append(me + [child])
        for t in targets:
            if t is not None and t and t != me and t != me[: len(t)]:
                edges.add(("::".join(me) or "lib", "::".join(t)))
    return edges


def module_graph(src):
    """The file-level graph of [`module_edges`]: one node a module file."""
    graph = defaultdict(set)
    for a, b in module_edges(src):
        graph[a].add(b)
    return graph


def top_module_graph(src):
    """The module-level graph: each file counted as its top-level module (`sampler::count` is
    `sampler`), an edge where one top-level module names another; the root is no node."""
    graph = defaultdict(set)
    for a, b in module_edges(src):
        ta, tb = a.split("::")[0], b.split("::")[0]
        if ta != tb and "lib" not in (ta, tb):
            graph[ta].add(tb)
    return graph


def module_circles(src):
    """Circles among a crate's modules: at file level, then at module level (each marked)."""
    out = [" <-> ".join(c) for c in cycles(module_graph(src))]
    out += ["module level: " + " <-> ".join(c) for c in cycles(top_module_graph(src))]
    return out


def inline_root_paths(src):
    """Inline `crate::Name` paths (outside `use`, comments and tests) where Name is no module:
    items reached through the crate root in the middle of code, which hide a module's real
    dependency."""
    modules = {f.stem for f in src.glob("*.rs")} | {d.name for d in src.iterdir() if d.is_dir()}
    skip = test_only_files(sorted(src.rglob("*.rs")))
    found = []
    for f in sorted(src.rglob("*.rs")):
        if f in skip:
            continue
        text = "\n".join(strip_comments(strip_tests(f.read_text())))
        text = re.sub(r"\buse\s+[^;]*;", "", text, flags=re.S)
        for m in re.finditer(r"\bcrate::(\w+)", text):
            if m.group(1) not in modules:
                found.append(f"{f.relative_to(ROOT) if ROOT in f.parents else f}: crate::{m.group(1)}")
    return found


def check_root_uses(meta):
    """`use crate::Name` where Name is no module: an item reached through the crate root."""
    found = []
    for p in meta["packages"]:
        src = Path(p["manifest_path"]).parent / "src"
        if not src.is_dir():
            continue
        modules = {f.stem for f in src.glob("*.rs")} | {d.name for d in src.iterdir() if d.is_dir()}
        for f in sorted(src.rglob("*.rs")):
            text = "\n".join(strip_comments(strip_tests(f.read_text())))
            for m in re.finditer(r"\buse crate::(\{[^}]*\}|\w+)", text):
                heads = [n for n in re.split(r"\s*,\s*", m.group(1).strip("{}")) if n]
                for h in heads:
                    head = h.split("::")[0].strip()
                    if head and head not in modules and head != "self":
                        found.append(f"{f.relative_to(ROOT)}: crate::{head}")
    report(
        "no `use crate::Name` through the crate root",
        not found,
        f"{len(found)} uses in {len({x.split(':')[0] for x in found})} files" + (f": {found}" if found else ""),
        True,
    )


def check_modules(meta):
    found, inline = [], []
    for p in meta["packages"]:
        src = Path(p["manifest_path"]).parent / "src"
        if src.is_dir():
            found += [f"{p['name']}: {c}" for c in module_circles(src)]
            inline += inline_root_paths(src)
    report(
        "no module circle in any crate (file level and module level)",
        not found,
        f"{len(found)} circles {found}",
        True,
    )
    report(
        "no inline `crate::Name` path through the crate root (outside `use`, comments, tests)",
        not inline,
        f"{len(inline)} paths" + (f": {inline}" if inline else ""),
        ISSUE_45_INLINE_ENFORCED,
    )


def check_reexports():
    lib = (ROOT / "crates/core/src/lib.rs").read_text()
    names, twice = [], []
    public = set(re.findall(r"^pub mod (\w+);", lib, re.M))
    for m in re.finditer(r"^pub use ([\w:]+)::(?:\{([^}]*)\}|(\w+));", lib, re.M):
        body = m.group(2) if m.group(2) is not None else m.group(3)
        found = [n.strip() for n in body.split(",") if n.strip()]
        names += found
        # An item of a public module re-exported at the root has two public paths.
        if m.group(1).split("::")[0] in public:
            twice += [f"{m.group(1)}::{n}" for n in found]
    report(
        f"core's root re-exports at most {MAX_CORE_REEXPORTS} names, each by one public path",
        len(names) <= MAX_CORE_REEXPORTS and not twice,
        f"{len(names)} names; {len(twice)} also public in their module {twice}",
        True,
    )


def check_literals():
    params, flags = [], []
    for f in sorted((ROOT / "crates").rglob("*.rs")):
        rel = str(f.relative_to(ROOT))
        if "/fuzz/" in rel:
            continue
        text = f.read_text()
        if not rel.startswith("crates/core/"):
            # A literal, not a function returning `Params` (`-> Params {`, `-> &Params {`).
            params += [rel] * len(re.findall(r"(?<!-> )(?<!-> &)\bParams \{", text))
        # Sources only: a test spells a flag as a user types it, which is what it tests.
        if "/src/" in rel and not rel.startswith("crates/cli/src/flags/"):
            flags += [rel] * len(re.findall(r"\"--[a-z]", text))
    report("zero `Params {` literals outside core", not params, f"{len(params)} in {sorted(set(params))}", True)
    report(
        'zero "-- strings in sources outside the CLI\'s flags module (crates/cli/src/flags/)',
        not flags,
        f"{len(flags)} in {sorted(set(flags))}",
        True,
    )


def check_structs(sources):
    worst = (0, "")
    for fs in sources.values():
        for f in fs:
            text = "\n".join(strip_tests(f.read_text()))
            for m in re.finditer(r"((?:#\[[^\]]*\]\s*)*)pub(?:\([\w:]+\))? struct (\w+)(?:<[^{;]*>)? \{(.*?)\n\}", text, re.S):
                attrs, name, body = m.groups()
                if "Pod" in attrs or "Serialize" in attrs or "Deserialize" in attrs:
                    continue
                fields = len(re.findall(r"^\s*(?:pub(?:\([\w:]+\))? )?\w+: ", body, re.M))
                worst = max(worst, (fields, f"{name} in {f.relative_to(ROOT)}"))
    report(
        f"no struct of more than {MAX_STRUCT_FIELDS} fields outside serde/Pod layouts",
        worst[0] <= MAX_STRUCT_FIELDS,
        f"largest {worst[1]} ({worst[0]} fields)",
        True,
    )


def check_string_errors(meta):
    """`Result<_, String>` in any crate's sources: errors are typed (issue 24, item 5)."""
    found = []
    for p in meta["packages"]:
        src = Path(p["manifest_path"]).parent / "src"
        for f in sorted(src.rglob("*.rs")) if src.is_dir() else []:
            text = "\n".join(strip_comments(f.read_text().split("\n")))
            n = len(re.findall(r"\bResult<(?:[^<>]|<(?:[^<>]|<[^<>]*>)*>)*,\s*String>", text))
            found += [str(f.relative_to(ROOT))] * n
    report("no `Result<_, String>` in sources", not found, f"{len(found)} in {sorted(set(found))}", True)


def module_dir(f):
    """The folder of the module a file defines: `a/mod.rs` and `a.rs` both head `a/`."""
    return f.parent if f.name in ("mod.rs", "lib.rs") else f.parent / f.stem


def check_inherent(meta):
    """Inherent `impl T` blocks outside the module that defines T: the file that defines it or
    the files of that module's own folder (`sampler/checks.rs` holds `Sampler`'s checks, as
    `sampler/mod.rs` defines it; wgpu-core's `Global` is split the same way). A name defined
    twice in a crate is skipped: the check cannot tell which one an impl is for."""
    found = []
    for p in meta["packages"]:
        src = Path(p["manifest_path"]).parent / "src"
        if not src.is_dir():
            continue
        defs, impls = defaultdict(list), defaultdict(set)
        for f in sorted(src.rglob("*.rs")):
            text = "\n".join(strip_tests(f.read_text()))
            for m in re.finditer(r"^\s*(?:pub(?:\([^)]*\))? )?(?:struct|enum) (\w+)", text, re.M):
                defs[m.group(1)].append(f)
            for m in re.finditer(r"^impl(?:<[^>]*>)? (\w+)(?:<[^>]*>)? \{", text, re.M):
                impls[m.group(1)].add(f)
        for name, files in sorted(impls.items()):
            if len(defs.get(name, [])) == 1:
                home = defs[name][0]
                found += [
                    f"{name}: {f.relative_to(ROOT)}"
                    for f in sorted(files)
                    if f != home and module_dir(home) not in f.parents
                ]
    report(
        "each type's inherent methods in the module that defines it",
        not found,
        f"{len(found)} impl blocks elsewhere {found}",
        True,
    )


def count_matches(pattern, paths, exts=(".rs",), skip_tests=True):
    """(count, files) of `pattern`'s matches in the files under `paths` (comments stripped for
    Rust; `#[cfg(test)]` modules and `tests/` folders left out when `skip_tests`)."""
    n, where = 0, set()
    for base in paths:
        base = ROOT / base
        files = [base] if base.is_file() else sorted(f for e in exts for f in base.rglob(f"*{e}"))
        for f in files:
            rel = str(f.relative_to(ROOT))
            if skip_tests and (f.name == "tests.rs" or "/tests/" in rel or "/fuzz/" in rel or "/fixtures/" in rel):
                continue
            lines = f.read_text().split("\n")
            if f.suffix == ".rs":
                lines = strip_comments(strip_tests("\n".join(lines)) if skip_tests else lines)
            k = len(re.findall(pattern, "\n".join(lines)))
            if k:
                n += k
                where.add(rel)
    return n, sorted(where)


def check_issue_45(meta, sources):
    """Issue 45's targets, each printed with today's figure (`pending` until the commit that
    meets it makes it enforced)."""
    fronts = ["crates/cli/src", "crates/viewer/src", "crates/python/src"]
    rules = [
        # (name, pattern, where, the most allowed, enforced: met and held from then on)
        ("front ends plan or run the GPU themselves (poisson-run does)", r"plan_dyn\(|phase_plan\(|phases::(?:generate|run)\(|check_limits\(", fronts, 0, True),
        ("`Algorithm::Phases` in the front ends (poisson_run::GPU_ALGORITHM)", r"Algorithm::Phases", fronts, 0, True),
        ("`WithSampler`/`WithDim` visitor impls", r"impl\b[^{;]*\b(?:WithSampler|WithDim)\b[^{;]* for\b", ["crates"], 1, True),
        ("placeholder radii", r"radius\(\)\.unwrap_or\(1\.0\)|Spacing::Radius\(1\.0\)", ["crates"], 0, True),
        ("free functions taking `s: &Sampler<N>` (methods of `Sampler` instead)", r"(?m)^(?:pub(?:\([^)]*\))? )?fn \w+(?:<[^>]*>)?\(\s*s: &Sampler<N>", ["crates"], 5, True),
        ("Python: `k: int = 30`", r"k: int = 30", ["crates/python/python"], 1, True),
        ("Python: `Dict[str, Any]` in _core.pyi", r"Dict\[str, Any\]", ["crates/python/python/poisson_lab/_core.pyi"], 0, True),
        ("the Rec. 709 weight outside tests", r"0\.2126\s*\*", ["crates"], 1, True),
    ]
    for name, pattern, paths, most, enforced in rules:
        n, where = count_matches(pattern, paths, exts=(".rs", ".py", ".pyi"))
        report(f"issue 45: {name}: at most {most}", n <= most, f"{n} in {where}", enforced)
    # A run's description is assigned field by field nowhere outside the core: its fields are
    # private (the compiler then refuses any such assignment), built by `with_*` builders.
    text = (ROOT / "crates/core/src/params/mod.rs").read_text()
    body = re.search(r"pub struct Params \{(.*?)\n\}", text, re.S).group(1)
    public = re.findall(r"^\s*pub(?:\([\w:]+\))? (\w+):", body, re.M)
    report("issue 45: the run's description (Params) has no public field", not public,
           f"{len(public)} public {public}", True)
    banned = sorted(
        str(f.relative_to(ROOT)) for fs in sources.values() for f in fs if f.name in ("terms.rs", "dynamic.rs", "variable.rs")
    )
    report("issue 45: no terms.rs, dynamic.rs or variable.rs under a src/", not banned, f"{len(banned)} {banned}", True)


def check_crate_headlines(meta):
    """Each crate says what it holds: a `description` in its Cargo.toml, and a first line of
    its `lib.rs` that is more than its name (issue 45, item 6)."""
    bare = []
    for pk in meta["packages"]:
        lib = Path(pk["manifest_path"]).parent / "src" / "lib.rs"
        if not pk.get("description"):
            bare.append(f"{pk['name']}: no description")
        if lib.exists():
            first = lib.read_text().split("\n", 1)[0].strip()
            words = first.lstrip("/!# ").replace("`", "")
            if words in (pk["name"], pk["name"].replace("-", "_")) or len(words) < len(pk["name"]) + 12:
                bare.append(f"{pk['name']}: lib.rs opens with {first!r}")
    report("each crate's description and lib.rs first line say what it holds", not bare,
           f"{len(bare)} bare {bare}", True)


def check_architecture_files():
    text = (ROOT / "ARCHITECTURE.md").read_text()
    named = set(re.findall(r"`([\w./-]+\.(?:rs|wgsl|py|sh|toml|md|txt))`", text))
    tracked = output(["git", "ls-files", "--cached", "--others", "--exclude-standard"]).split("\n")
    missing = sorted(n for n in named if not any(t == n or t.endswith("/" + n) for t in tracked))
    report(
        "ARCHITECTURE.md names only files that exist",
        not missing,
        f"{len(named)} file names, missing: {missing}",
        True,
    )


def check_readme():
    """Issue 51: a README read in five minutes. At most 250 lines; the CLI's install in the first
    40 and the package's in the first 60; no commit hash, date or machine outside the CHANGELOG
    link (measurements live in docs/benchmarks.md)."""
    lines = (ROOT / "README.md").read_text().split("\n")
    first = lambda pat: next((i + 1 for i, l in enumerate(lines) if pat in l), None)
    cli, pip = first("cargo install --path crates/cli"), first("pip install ./crates/python")
    dated = [
        f"{i + 1}: {m.group(0)}"
        for i, l in enumerate(lines)
        if "CHANGELOG" not in l
        for m in [re.search(
            r"\b20\d\d-\d\d-\d\d\b|\b[0-9a-f]{7,40}\b(?<![0-9]{7})|\b\d+-core\b|\bVM\b|\bEPYC\b|lscpu",
            l)]
        if m
    ]
    ok = len(lines) <= 250 and cli is not None and cli <= 40 and pip is not None and pip <= 60 and not dated
    report("README.md: at most 250 lines, installs first, no dates, hashes or machines", ok,
           f"{len(lines)} lines, cargo install at line {cli}, pip install at line {pip}, "
           f"dated {dated}", True)


def main():
    check_readme()
    meta = metadata()
    sources = crate_sources(meta)
    check_edges(meta)
    check_share(meta, sources)
    check_unused(meta)
    check_files(sources)
    check_architecture_files()
    check_modules(meta)
    check_root_uses(meta)
    check_reexports()
    check_literals()
    check_structs(sources)
    check_string_errors(meta)
    check_inherent(meta)
    check_issue_45(meta, sources)
    check_crate_headlines(meta)
    if failures:
        print(f"error: {len(failures)} structural rule(s) broken: {failures}")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
