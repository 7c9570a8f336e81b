#!/usr/bin/env python3
"""Runs every `sh` and `python` block of README.md and docs/*.md as a reader would paste it.

Each page's blocks run in order in one scratch folder of their own (a later block may read
what an earlier one wrote), with `assets/` linked into it, `poisson-lab` on PATH (the
binary given by --bin) and `python` the interpreter given by --python; a `python` block runs
as a script file of its own. A block fails the run when it exits non-zero.

Two markers, each an HTML comment on the line before a block's fence:

- `<!-- illustrative -->`: the block is not run (an install, a command that opens a
  window). At most MAX_ILLUSTRATIVE such blocks in all.
- `<!-- small: A => B -->`: run with the text A replaced by B (a size that takes minutes at
  full scale, run small here). Several may precede one block.

Usage: python3 scripts/snippets.py [--bin target/debug/poisson-lab] [--python .venv/bin/python]
       [--list] [FILE.md ...]
"""

from __future__ import annotations

import argparse
import os
import re
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
MAX_ILLUSTRATIVE = 5
RUNNABLE = {"sh", "python"}
FENCE = re.compile(r"^```(\S*)\s*$")
SMALL = re.compile(r"^<!--\s*small:\s*(.+?)\s*=>\s*(.*?)\s*-->\s*$")
ILLUSTRATIVE = re.compile(r"^<!--\s*illustrative\s*-->\s*$")


@dataclass
class Block:
    """One fenced block of a page."""

    page: Path
    line: int
    lang: str
    text: str
    illustrative: bool = False
    small: list[tuple[str, str]] = field(default_factory=list)

    def where(self) -> str:
        return f"{self.page.relative_to(ROOT)}:{self.line}"


def blocks_of(page: Path) -> list[Block]:
    """The fenced blocks of one page, with the markers just above each."""
    lines = page.read_text(encoding="utf-8").splitlines()
    out: list[Block] = []
    i = 0
    while i < len(lines):
        m = FENCE.match(lines[i])
        if not m:
            i += 1
            continue
        lang, start = m.group(1), i
        j = i + 1
        while j < len(lines) and not lines[j].startswith("```"):
            j += 1
        if j == len(lines):
            sys.exit(f"error: {page.relative_to(ROOT)}:{start + 1}: a fence that never closes")
        block = Block(page, start + 1, lang, "\n".join(lines[start + 1 : j]) + "\n")
        k = start - 1
        while k >= 0 and lines[k].startswith("<!--"):
            if ILLUSTRATIVE.match(lines[k]):
                block.illustrative = True
            elif s := SMALL.match(lines[k]):
                block.small.append((s.group(1), s.group(2)))
            k -= 1
        out.append(block)
        i = j + 1
    return out


def run_page(page: Path, blocks: list[Block], exe: Path, python: Path) -> list[str]:
    """Runs a page's runnable blocks in one scratch folder; returns the failures."""
    failures: list[str] = []
    with tempfile.TemporaryDirectory(prefix="snippets-") as scratch:
        work = Path(scratch)
        (work / "assets").symlink_to(ROOT / "assets")
        bindir = work / ".bin"
        bindir.mkdir()
        (bindir / "poisson-lab").symlink_to(exe)
        (bindir / "python").symlink_to(python)
        (bindir / "python3").symlink_to(python)
        env = dict(os.environ)
        env["PATH"] = f"{bindir}{os.pathsep}{python.parent}{os.pathsep}{env.get('PATH', '')}"
        for block in blocks:
            text = block.text
            for old, new in block.small:
                if old not in text:
                    failures.append(f"{block.where()}: the small marker's '{old}' is not in the block")
                text = text.replace(old, new)
            if block.lang == "sh":
                cmd = ["bash", "-euo", "pipefail", "-c", text]
            else:
                # As a reader runs it: a script of its own (a Dask cluster's workers import
                # it again, which `python -c` would hide).
                script = work / f"snippet_{block.line}.py"
                script.write_text(text, encoding="utf-8")
                cmd = [str(python), script.name]
            t0 = time.monotonic()
            proc = subprocess.run(cmd, cwd=work, env=env, capture_output=True, text=True)
            took = time.monotonic() - t0
            status = "ok" if proc.returncode == 0 else f"FAILED (exit {proc.returncode})"
            print(f"  {block.where()} {block.lang}: {status}, {took:.1f} s", flush=True)
            if proc.returncode != 0:
                tail = (proc.stdout + proc.stderr).strip().splitlines()[-15:]
                failures.append(f"{block.where()}:\n    " + "\n    ".join(tail))
    return failures


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bin", default=str(ROOT / "target/debug/poisson-lab"))
    ap.add_argument("--python", default=str(ROOT / ".venv/bin/python"))
    ap.add_argument("--list", action="store_true", help="list the blocks, run none")
    ap.add_argument("pages", nargs="*")
    args = ap.parse_args()
    pages = [Path(p).resolve() for p in args.pages] or [ROOT / "README.md"] + sorted(
        (ROOT / "docs").glob("*.md")
    )
    exe, python = Path(args.bin).resolve(), Path(args.python).absolute()
    if not args.list:
        for what, path in (("--bin", exe), ("--python", python)):
            if not path.exists():
                sys.exit(f"error: {what} {path} does not exist")
    every = {page: blocks_of(page) for page in pages}
    runnable = [b for bs in every.values() for b in bs if b.lang in RUNNABLE]
    illustrative = [b for b in runnable if b.illustrative]
    print(
        f"snippets: {len(runnable)} sh/python blocks in {len(pages)} pages, "
        f"{len(illustrative)} illustrative (at most {MAX_ILLUSTRATIVE})"
    )
    failures: list[str] = []
    if len(illustrative) > MAX_ILLUSTRATIVE:
        failures.append(
            f"{len(illustrative)} illustrative blocks, at most {MAX_ILLUSTRATIVE}: "
            + ", ".join(b.where() for b in illustrative)
        )
    for b in illustrative:
        print(f"  {b.where()} {b.lang}: illustrative, not run")
    if args.list:
        for b in runnable:
            print(f"  {b.where()} {b.lang}{' (illustrative)' if b.illustrative else ''}")
        return 0
    for page, blocks in every.items():
        todo = [b for b in blocks if b.lang in RUNNABLE and not b.illustrative]
        if todo:
            failures += run_page(page, todo, exe, python)
    if failures:
        print("error: snippets that do not run as pasted:\n" + "\n".join(failures), file=sys.stderr)
        return 1
    print(f"snippets: all {len(runnable) - len(illustrative)} runnable blocks ran")
    return 0


if __name__ == "__main__":
    sys.exit(main())
