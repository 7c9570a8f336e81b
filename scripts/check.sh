#!/usr/bin/env bash
# The test command: what CI runs after installing packages. Needs Mesa's lavapipe (or a GPU)
# for the GPU and UI tests; `bash .ci/run` installs it.
set -euo pipefail
cd "$(dirname "$0")/.."
cargo fmt --all -- --check
cargo clippy --workspace --all-targets --locked -- -D warnings
cargo test --workspace --locked
