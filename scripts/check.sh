#!/usr/bin/env bash
# The test command: what CI runs after installing packages. Needs Mesa's lavapipe (or a GPU)
# for the GPU and UI tests; `bash .ci/run` installs it.
set -euo pipefail
cd "$(dirname "$0")/.."
cargo fmt --all -- --check
cargo clippy --workspace --all-targets --locked -- -D warnings
# Broken or ambiguous intra-doc links fail too.
RUSTDOCFLAGS="-D warnings" cargo doc --workspace --no-deps --locked
cargo test --workspace --locked
