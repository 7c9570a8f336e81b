#!/usr/bin/env bash
# Five alternated pairs, one thread each, of this project's sampler against thinks' C++ header
# (../shared/peers/thinks), the fastest peer: ours is the probe example with THREADS=1
# (`Sampler::generate` on one thread), theirs the header's driver, medians of REPS runs each.
# Prints samples/s and the ratio per pair, for issue 30's targets (2D r = 0.0025 and 0.0008,
# 3D r = 0.014, 4D r = 0.054). Usage: bash scripts/thinks_pairs.sh [REPS] (default 3).
# PIN=N runs both sides on CPU N (taskset): unpinned, about one process of ours in ten ran
# 1.3-2.1x slower throughout (the peer's worst was 1.14x its best), and none did in 70 pinned
# runs; no migration, page fault, steal or huge-page setting explained it (see the CHANGELOG).
# Before, between and after each side, scripts/host_noise.c times a high-IPC loop against a
# latency-bound one on the same CPU and prints their quotient, `busy`: 1.01-1.05 on a quiet
# core, up to 1.45 while something outside the VM shares the physical core. That slows
# high-IPC code (ours) up to 2x and latency-bound code (the peer's) barely, so a pair with a
# high `busy` is the host's, not the code's (README, "Why ours varies more than the peer's").
set -euo pipefail
cd "$(dirname "$0")/.."
reps="${1:-3}"
peer=../shared/peers/thinks
[ -d "$peer/include" ] || { echo "error: $peer not found (the peer's header)" >&2; exit 1; }
g++ -O3 -march=native -std=c++17 -I"$peer/include" "$peer/driver.cpp" -o target/thinks
cc -O2 -fno-tree-vectorize scripts/host_noise.c -o target/host_noise
cargo build --release -q -p poisson-core --example probe
lscpu | grep -E "Model name|L2 cache|L3 cache" || true
pin=()
if [ -n "${PIN:-}" ]; then
  pin=(taskset -c "$PIN")
  echo "both sides pinned to CPU $PIN"
fi
for cfg in "2 0.0025" "2 0.0008" "3 0.014" "4 0.054"; do
  set -- $cfg
  for i in 1 2 3 4 5; do
    b1=$("${pin[@]}" target/host_noise 3 | sed -E 's/.*"busy":([0-9.]+).*/\1/')
    ours=$(THREADS=1 "${pin[@]}" target/release/examples/probe "$1" "$2" "$reps" | sed -E 's/.*median ns\/sample ([0-9]+).*/\1/')
    b2=$("${pin[@]}" target/host_noise 3 | sed -E 's/.*"busy":([0-9.]+).*/\1/')
    theirs=$("${pin[@]}" target/thinks "$1" "$2" "$reps" | sed -E 's/.*"samples_per_s":([0-9.]+).*/\1/')
    b3=$("${pin[@]}" target/host_noise 3 | sed -E 's/.*"busy":([0-9.]+).*/\1/')
    python3 -c "o = 1e9 / $ours; t = $theirs; print(f'$1D r=$2 pair $i: ours {o:,.0f}/s thinks {t:,.0f}/s ratio {o / t:.2f} busy $b1 $b2 $b3')"
  done
done
