#!/usr/bin/env bash
# The wheel: `maturin build` makes one abi3 wheel (CPython 3.9+), installed into a fresh venv
# whose PATH holds no Rust toolchain, then imported and run from outside the source tree.
# CI builds it with the dev profile (reusing the test build; WHEEL_PROFILE=release for the
# wheel users get, as the README's `maturin build --release`).
set -euo pipefail
cd "$(dirname "$0")/.."
profile="${WHEEL_PROFILE:-dev}"
out="target/wheels-$profile"
rm -rf "$out"
.venv/bin/maturin build -q --profile "$profile" -m crates/python/Cargo.toml -o "$out"
wheel=$(ls "$out"/poisson_lab-*.whl)
case "$wheel" in *abi3*) ;; *) echo "error: $wheel is not an abi3 wheel"; exit 1 ;; esac
venv="target/wheel-venv"
rm -rf "$venv"
python3 -m venv "$venv"
"$venv/bin/python" -m pip install -q --disable-pip-version-check "$wheel"
# No cargo, rustc or maturin on PATH: the system's directories and the venv's only.
clean_path="$PWD/$venv/bin:/usr/local/bin:/usr/bin:/bin"
if PATH="$clean_path" command -v cargo >/dev/null || PATH="$clean_path" command -v rustc >/dev/null; then
  echo "error: a Rust toolchain is on the clean PATH ($clean_path)"; exit 1
fi
(cd /tmp && PATH="$clean_path" python -c "
import numpy as np, poisson_lab
from poisson_lab import mri
p = poisson_lab.generate(2, radius=0.05, seed=1)
assert p.shape[1] == 2 and poisson_lab.stats(p, 0.05, probes=100)['pairs_closer_than_radius'] == 0
m = mri.poisson((64, 64), 4, seed=1)
s = poisson_lab.sample_mesh(np.eye(3), [[0, 1, 2]], 0.1, seed=1)
assert s.shape[1] == 3 and len(s) > 20
print(f'wheel ok: {poisson_lab.__file__}, {len(p)} points, mask accel {m.size / abs(m).sum():.3f}, {len(s)} on a triangle')
")
# The vpype plug-in from this fresh venv (issue 47): vpype and the plug-in pip-installed over
# the wheel, then the issue's pipeline `vpype poisson ... stipple ... tour ... stat write`.
"$venv/bin/python" -m pip install -q --disable-pip-version-check vpype ./crates/python/vpype-poisson
scratch=$(mktemp -d)
pic="$PWD/assets/images/sphere.png"
(cd /tmp && PATH="$clean_path" vpype poisson -n 300 -s 1 --page-size a5 \
  stipple -n 400 --page-size a5 "$pic" tour stat write "$scratch/plot.svg" >"$scratch/stat.txt")
dots=$(grep -o "<polyline\|<line\|<path" "$scratch/plot.svg" | wc -l)
if [ "$dots" != 700 ] || ! grep -q "Pen-up length" "$scratch/stat.txt"; then
  echo "error: the vpype pipeline wrote $dots dots (300 + 400 expected):"; cat "$scratch/stat.txt"; exit 1
fi
echo "vpype plug-in ok from a fresh venv: $dots dots, $(grep -m1 'Pen-up length' "$scratch/stat.txt" | xargs)"
rm -rf "$scratch"
