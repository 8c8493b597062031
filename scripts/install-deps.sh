#!/usr/bin/env bash
# Installs every Debian 12 package fpas needs to build, test and run. Idempotent: packages that
# are already installed are skipped, and apt-get is not touched at all when nothing is missing.
# With --fuzz, also clang and its libFuzzer runtime for scripts/fuzz.sh (docs/hardening.md).
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  libbullet-dev          # physics, vehicle, ray-test LiDAR
  liboctomap-dev         # occupancy map
  libeigen3-dev          # geometry
  libcli11-dev           # command line
  nlohmann-json3-dev     # metrics.json
  libyaml-cpp-dev        # world files, options
  libassimp-dev          # mesh import (DAE, OBJ, PLY, STL)
  libtinyxml2-dev        # Gazebo SDF world import
  libcairo2-dev          # 2D pictures (PNG), HUD text
  libosmesa6-dev         # offscreen OpenGL rendering
  libavcodec-dev libavformat-dev libavutil-dev libswscale-dev  # H.264 MP4 encoding
  zlib1g-dev             # episode log compression (fpas render)
  libstb-dev             # image decoding for ROS maps (PGM/PNG) and heightmaps
  libopencv-core-dev libopencv-imgproc-dev  # contour extraction for the far baseline
  libgtest-dev libgmock-dev
  libbenchmark-dev
  jq                     # scripts/soak.sh reads metrics.json
)
if [ "${1:-}" = --fuzz ]; then
  packages+=(clang-14 libclang-rt-14-dev)  # libFuzzer (-fsanitize=fuzzer), ASan + UBSan for clang
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages already installed"
  exit 0
fi

if [ "$(id -u)" -ne 0 ]; then
  echo "install-deps: missing packages: ${missing[*]}; run this script as root" >&2
  exit 1
fi

echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}"
