#!/usr/bin/env bash
# The figures of the README's "Generation on the GPU" section and issue 28's closing note:
# exactness of the phases algorithm at 1e6 and 1e7 samples (2D, 3D, box, periodic) by
# `stats`, its speed beside `bridson` (both on 2 threads) and on the GPU (lavapipe here, the
# same cores), and its spectrum. Release build: `cargo build --release -p poisson-lab`.
# SIZES="1e6" limits the exactness runs (default "1e6 1e7"; 3D at 1e7 takes minutes).
set -euo pipefail
B=${B:-target/release/poisson-lab}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-/tmp/xdg}
mkdir -p "$XDG_RUNTIME_DIR"
# Radii for about 1e6 and 1e7 samples (phases: rho 0.78 in 2D, about 0.8 in 3D).
radius() { # dim n
  python3 -c "import math,sys; d,n=int(sys.argv[1]),float(sys.argv[2]); print(0.78*math.sqrt(2/(math.sqrt(3)*n)) if d==2 else 0.8*(1/(4*math.sqrt(2)*n))**(1/3)*2)" "$1" "$2"
}
echo "## exactness (stats on the written file)"
for n in ${SIZES:-1e6 1e7}; do
  for dim in 2 3; do
    r=$(radius "$dim" "$n")
    for per in "" "--periodic"; do
      "$B" generate --algorithm phases --dim "$dim" --radius "$r" --seed 1 $per --threads 2 --out "$T/s.npy" 2> "$T/gen.txt"
      s=$("$B" stats "$T/s.npy" --radius "$r" $per --probes 100000 --json)
      echo "dim $dim n~$n r $r ${per:-box}: $(cut -c1-90 "$T/gen.txt" | head -1) | $(python3 -c "import json,sys; v=json.loads(sys.argv[1]); print('count', v['count'], 'pairs<r', v['pairs_closer_than_radius'], 'min/r', v['min_distance']/float(sys.argv[2]), 'rho', v['rho'], 'cover/r', (v.get('covering_radius') or float('nan'))/float(sys.argv[2]))" "$s" "$r")"
    done
  done
done
echo "## speed, 2D r = 0.0008 (~1.2e6 samples), median of 5, 2 threads"
for alg in bridson maximal phases; do
  echo "$alg: $("$B" bench --radius 0.0008 --algorithm $alg --threads 2 --reps 5 --json)"
done
echo "gpu (lavapipe on the same 2 cores): $("$B" bench --radius 0.0008 --device gpu --reps 3 --json)"
echo "## speed, 3D r = 0.01 (~1e6 samples), median of 3, 2 threads"
for alg in bridson maximal phases; do
  echo "$alg: $("$B" bench --dim 3 --radius 0.01 --algorithm $alg --threads 2 --reps 3 --json)"
done
echo "## spectrum (2D, r = 0.01, 16 sets): low band, white noise = 1"
for alg in bridson maximal phases; do
  echo "$alg: $("$B" spectrum --algorithm $alg --radius 0.01 --sets 16 --cpu 2>/dev/null | grep 'low band')"
done
