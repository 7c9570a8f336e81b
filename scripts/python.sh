#!/usr/bin/env bash
# The Python package's tests: a venv in .venv (made when missing) with maturin, numpy, scipy
# and pytest; the extension built into it with `maturin develop` (the workspace's dev
# profile, so it reuses the Rust build); then pytest over crates/python/tests.
set -euo pipefail
cd "$(dirname "$0")/.."
PY="${PYTHON:-python3}"
if [ ! -x .venv/bin/python ]; then
  "$PY" -m venv .venv
fi
.venv/bin/python -m pip install -q --disable-pip-version-check "maturin>=1.5,<2" numpy scipy pytest
VIRTUAL_ENV="$PWD/.venv" .venv/bin/maturin develop -q -m crates/python/Cargo.toml
# The package as a user gets it: pytest from outside the source tree.
.venv/bin/python -m pytest crates/python/tests -p no:cacheprovider -q
