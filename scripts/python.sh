#!/usr/bin/env bash
# The Python package's tests: a venv in .venv (made when missing) with maturin, numpy, scipy,
# pytest, mypy, and dask + distributed (poisson_lab.dask's tests on a local cluster); the extension built into it with `maturin develop` (the workspace's dev
# profile, so it reuses the Rust build); `mypy --strict` over the typed use of every function;
# pytest over crates/python/tests (the CLI comparisons use target/debug/poisson-lab, which
# `cargo test` builds first); then the wheel, built once and installed into a fresh venv with
# no Rust on PATH.
set -euo pipefail
cd "$(dirname "$0")/.."
PY="${PYTHON:-python3}"
if [ ! -x .venv/bin/python ]; then
  "$PY" -m venv .venv
fi
.venv/bin/python -m pip install -q --disable-pip-version-check "maturin>=1.5,<2" numpy scipy pillow pytest mypy \
  "dask[dataframe]>=2024.1" "distributed>=2024.1"
VIRTUAL_ENV="$PWD/.venv" .venv/bin/maturin develop -q -m crates/python/Cargo.toml
# The vpype plug-in (issue 47) over the package just built, with vpype itself.
.venv/bin/python -m pip install -q --disable-pip-version-check vpype ./crates/python/vpype-poisson
# CI: `cargo test` has just built it; alone, build it once (a stale one compares old points).
[ -x target/debug/poisson-lab ] || cargo build -q -p poisson-lab --locked
.venv/bin/python -m mypy --strict --no-incremental crates/python/python/poisson_lab crates/python/tests/test_types.py
# The package as a user gets it: pytest from outside the source tree.
.venv/bin/python -m pytest crates/python/tests -p no:cacheprovider -q
# Every sh and python block of the README and docs/*.md, as pasted (issue 51).
.venv/bin/python scripts/snippets.py --bin target/debug/poisson-lab --python .venv/bin/python
bash scripts/wheel.sh
