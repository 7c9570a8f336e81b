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


def module_graph(src):
    """Edges between a crate's modules from `use crate::a::b` and `super::` paths."""
    mods = {}
    for f in src.rglob("*.rs"):
        rel = f.relative_to(src).with_suffix("")
        parts = list(rel.parts)
        if parts[-1] in ("mod", "lib", "main"):
            parts = parts[:-1]
        mods[f] = parts
    known = {tuple(p) for p in mods.values()}
    graph = defaultdict(set)
    for f, me in mods.items():
        text = "\n".join(strip_comments(strip_tests(f.read_text())))
        for m in re.finditer(r"\b(crate|super)((?:::\w+)+)", text):
            path = m.group(2).strip(":").split("::")
            base = [] if m.group(1) == "crate" else me[:-1]
            target = base + path
            while target and tuple(target) not in known:
                target = target[:-1]
            if target and target != me and target != me[: len(target)]:
                graph["::".join(me) or "lib"].add("::".join(target))
    return graph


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
    found = []
    for p in meta["packages"]:
        src = Path(p["manifest_path"]).parent / "src"
        if src.is_dir():
            for c in cycles(module_graph(src)):
                found.append(f"{p['name']}: {' <-> '.join(c)}")
    report("no module circle in any crate", not found, f"{len(found)} circles {found}", True)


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
            # A literal, not a function returning `Params` (`-> Params {`).
            params += [rel] * len(re.findall(r"(?<!-> )\bParams \{", text))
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


def check_inherent(meta):
    """Inherent `impl T` blocks outside the file that defines T (a name defined twice in a
    crate is skipped: the check cannot tell which one an impl is for)."""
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
                found += [f"{name}: {f.relative_to(ROOT)}" for f in sorted(files) if f != defs[name][0]]
    report(
        "each type's inherent methods in the file that defines it",
        not found,
        f"{len(found)} impl blocks elsewhere {found}",
        True,
    )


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


def main():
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
    if failures:
        print(f"error: {len(failures)} structural rule(s) broken: {failures}")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
