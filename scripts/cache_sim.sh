#!/usr/bin/env bash
# Cache misses per sample, ours against thinks' C++ header (../shared/peers/thinks), for issue
# 30's cases, from valgrind's cachegrind: this VM has no hardware counters (`perf stat -e
# cache-misses` is "not supported"), so the caches are simulated, with the sizes and ways of
# this machine's L1d and L2 (read from /sys; L2 is cachegrind's "last level"). Prints, per
# case and side: instructions, L1d misses and L2 misses per sample (reads and writes).
# Ours is the probe example on one thread (`Sampler::generate`, tiled), one run of seed 0;
# the peer's driver makes a warm-up set and one timed set, so its totals are halved.
# Usage: bash scripts/cache_sim.sh [PROBE] (default target/release/examples/probe; pass
# another build's probe to compare commits). CASES="2 0.0025;3 0.014" picks the cases
# (default: 2D r = 0.0025 and 0.0008, 3D r = 0.014). About 25 minutes with the defaults.
set -euo pipefail
cd "$(dirname "$0")/.."
probe="${1:-target/release/examples/probe}"
peer=../shared/peers/thinks
command -v valgrind > /dev/null || { echo "error: valgrind not found (apt install valgrind)" >&2; exit 1; }
[ -d "$peer/include" ] || { echo "error: $peer not found (the peer's header)" >&2; exit 1; }
if [ -z "${1:-}" ]; then
  cargo build --release -q -p poisson-core --example probe
fi
[ -x "$probe" ] || { echo "error: PROBE '$probe' is not an executable" >&2; exit 1; }
g++ -O3 -march=native -std=c++17 -I"$peer/include" "$peer/driver.cpp" -o target/thinks
cache() {
  local d=/sys/devices/system/cpu/cpu0/cache/index$1
  local kib
  kib=$(sed 's/K$//' "$d/size")
  echo "$((kib * 1024)),$(cat "$d/ways_of_associativity"),$(cat "$d/coherency_line_size")"
}
# index0 is L1d, index1 L1i, index2 L2 on x86 Linux.
l1d=$(cache 0)
l1i=$(cache 1)
l2=$(cache 2)
echo "simulated: L1d $l1d, L1i $l1i, L2 $l2 (bytes,ways,line)"
sim=(valgrind --tool=cachegrind --cache-sim=yes "--D1=$l1d" "--I1=$l1i" "--LL=$l2"
  --cachegrind-out-file=/dev/null)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
IFS=';' read -ra cases <<< "${CASES:-2 0.0025;2 0.0008;3 0.014}"
for cfg in "${cases[@]}"; do
  set -- $cfg
  WARMUP=0 THREADS=1 "${sim[@]}" "$probe" "$1" "$2" 1 > "$tmp/ours" 2>&1
  "${sim[@]}" target/thinks "$1" "$2" 1 > "$tmp/theirs" 2>&1
  python3 - "$1" "$2" "$tmp/ours" "$tmp/theirs" <<'EOF'
import re, sys
dim, r, ours, theirs = sys.argv[1:]
def totals(path):
    text = open(path).read()
    def count(label):
        m = re.search(label + r":\s+([\d,]+)", text)
        return int(m.group(1).replace(",", ""))
    return count("I +refs"), count("D1 +misses"), count("LLd misses"), text
for side, path in (("ours", ours), ("thinks", theirs)):
    i, d1, l2, text = totals(path)
    if side == "ours":
        n, runs = int(re.search(r"samples (\d+)", text).group(1)), 1
    else:
        n, runs = int(re.search(r'"samples":(\d+)', text).group(1)), 2
    per = lambda v: v / runs / n
    print(f"{dim}D r={r} {side:6} {n:>8} samples: {per(i):8.0f} instructions, "
          f"{per(d1):6.2f} L1d misses, {per(l2):5.2f} L2 misses per sample")
EOF
done
