#!/usr/bin/env bash
# The test command: what CI runs after installing packages. Needs Mesa's lavapipe (or a GPU)
# for the GPU and UI tests; `bash .ci/run` installs it.
set -euo pipefail
cd "$(dirname "$0")/.."
cargo fmt --all -- --check
# The layout rules of ARCHITECTURE.md: only the CLI spells flags, and no source file of a
# crate is over 700 lines.
if grep -rnE '"[^"]*--[a-z]' crates/core/src crates/gpu/src crates/viewer/src crates/study/src \
  crates/trace/src; then
  echo "error: a library crate spells a command-line flag (only crates/cli may)"; exit 1
fi
long=$(find crates/*/src -name '*.rs' -exec awk 'END { if (NR > 700) print FILENAME ": " NR " lines" }' {} \;)
if [ -n "$long" ]; then echo "error: source files over 700 lines: $long"; exit 1; fi
cargo clippy --workspace --all-targets --locked -- -D warnings
# Broken or ambiguous intra-doc links fail too.
RUSTDOCFLAGS="-D warnings" cargo doc --workspace --no-deps --locked
cargo test --workspace --locked
