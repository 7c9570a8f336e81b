#!/usr/bin/env bash
# The test command: what CI runs after installing packages. Needs Mesa's lavapipe (or a GPU)
# for the GPU and UI tests; `bash .ci/run` installs it.
set -euo pipefail
cd "$(dirname "$0")/.."
cargo fmt --all -- --check
# The layout rules of ARCHITECTURE.md: only the CLI spells flags.
if grep -rnE '"[^"]*--[a-z]' crates/core/src crates/measure/src crates/plot/src crates/gpu/src \
  crates/viewer/src crates/study/src crates/trace/src crates/noise/src crates/run/src; then
  echo "error: a library crate spells a command-line flag (only crates/cli may)"; exit 1
fi
# The structural rules (ARCHITECTURE.md): crate edges, shares, unused dependencies, file
# sizes, the architecture's file names; each prints today's figure.
python3 scripts/test_structure.py
python3 scripts/structure.py
cargo clippy --workspace --all-targets --locked -- -D warnings
# poisson-run without its `gpu` feature, as the default Python wheel builds it.
cargo clippy -p poisson-run --no-default-features --locked -- -D warnings
# Broken or ambiguous intra-doc links fail too.
RUSTDOCFLAGS="-D warnings" cargo doc --workspace --no-deps --locked
# Unit and integration tests, then the doctests; the examples are left out of the test build
# (clippy's --all-targets above already checks that they compile), which saves their links.
cargo test --workspace --locked --tests
cargo test --workspace --locked --doc
