#!/usr/bin/env bash
# The README's picture: NASA's portrait of Eileen Collins (public domain, scikit-image's
# `astronaut`, grey at 512x512 in assets/images/astronaut.jpg) stippled with 20,000 dots,
# then drawn by the headless renderer and made grey (ImageMagick) to keep the file small.
# Usage: bash scripts/readme_picture.sh [POISSON_LAB_BINARY]
set -euo pipefail
cd "$(dirname "$0")/.."
bin="${1:-target/release/poisson-lab}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
"$bin" stipple assets/images/astronaut.jpg --count 20000 --gamma 1.8 --out "$tmp/dots.csv"
"$bin" render --input "$tmp/dots.csv" --radius 0.0045 --size 640x640 --theme light \
  --out "$tmp/dots.png"
convert "$tmp/dots.png" -colorspace Gray -depth 8 docs/images/astronaut-stipple.png
