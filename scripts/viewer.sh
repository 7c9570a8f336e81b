#!/usr/bin/env bash
# Opens the viewer: installs the X/Vulkan runtime libraries when missing (Debian/Ubuntu),
# then `cargo run --release -p poisson-lab`. Extra arguments go to poisson-lab.
set -euo pipefail
cd "$(dirname "$0")/.."
packages=(mesa-vulkan-drivers libvulkan1 libxkbcommon-x11-0 libxkbcommon0 libx11-xcb1 libxcursor1
  libxrandr2 libxi6 libwayland-client0 libgl1 libegl1)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
command -v cargo >/dev/null || { echo "cargo not found: install Rust 1.95+ (https://rustup.rs)"; exit 1; }
exec cargo run --release -p poisson-lab -- "$@"
