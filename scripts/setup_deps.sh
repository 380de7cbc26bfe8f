#!/usr/bin/env bash
# Installs the Debian 12 packages phongrast builds and tests with, when any
# is missing. Run as root (or with sudo available); safe to run again.
# --fuzz adds clang 14 and its runtime (libFuzzer, sanitizers) for
# scripts/fuzz.sh.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libembree-dev libtbb-dev libglm-dev libbenchmark-dev libopenimageio-dev libgtest-dev
  nlohmann-json3-dev libtinygltf-dev libpng-dev
  assimp-testmodels   # real meshes (Wuson.ply) for tests and benchmarks; tests/test_asset_sweep.cpp draws them all
  # optional parts, built or used when found:
  libosmesa6-dev      # Mesa llvmpipe for bench/osmesa_* (phongrast_bench_llvmpipe)
  python3-matplotlib  # scripts/plot_bench.py
  libopenmpi-dev openmpi-bin  # phongrast::mpi, phongrast-mpi and their tests (cmake/mpi.cmake)
  # `phongrast view` builds only where SDL2 is found, and its test runs in a
  # virtual X server where xvfb-run (and the xauth it needs) is installed;
  # without them the build says it has no viewer and those tests skip (the
  # SDL dummy-driver ones still run where SDL2 is).
  libsdl2-dev xvfb xauth
)
if [ "${1:-}" = "--fuzz" ]; then
  packages+=(clang-14 libclang-rt-14-dev)
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "phongrast: installing missing packages: ${missing[*]}" >&2
sudo=""
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then sudo="sudo"; else
    echo "phongrast: not root and no sudo; install these packages first: ${missing[*]}" >&2
    exit 1
  fi
fi
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
