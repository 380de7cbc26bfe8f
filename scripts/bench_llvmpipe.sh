#!/usr/bin/env bash
# Builds and runs phongrast_bench_llvmpipe: BENCH_SCENES.md's benchmark frames
# drawn by Mesa's llvmpipe (through OSMesa) and by phongrast, with phongrast's
# speed-up over llvmpipe. Installs Debian's libosmesa6-dev first if pkg-config
# cannot find osmesa. Arguments go to the benchmark (see --help and
# docs/LLVMPIPE.md), e.g.
#   scripts/bench_llvmpipe.sh --threads 2 --frames 5 --dump /tmp/llvmpipe
# BUILD_DIR chooses the build directory (default: build-llvmpipe).
set -euo pipefail

source_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${BUILD_DIR:-$source_dir/build-llvmpipe}

if ! pkg-config --exists osmesa 2>/dev/null; then
    echo "bench_llvmpipe: installing libosmesa6-dev (Debian's OSMesa)" >&2
    sudo=""
    if [ "$(id -u)" -ne 0 ]; then sudo=sudo; fi
    if ! $sudo apt-get install -y libosmesa6-dev; then
        $sudo apt-get update
        $sudo apt-get install -y libosmesa6-dev
    fi
fi

cmake -S "$source_dir" -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DPHONGRAST_TESTS=OFF >/dev/null
cmake --build "$build_dir" -j"$(nproc)" --target phongrast_bench_llvmpipe
exec "$build_dir/phongrast_bench_llvmpipe" "$@"
