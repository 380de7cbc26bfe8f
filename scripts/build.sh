#!/usr/bin/env bash
# Configures and builds phongrast in build/ (Release, shared libraries: the
# form the install test checks and an embedder links). Extra arguments go to
# cmake --build (e.g. --target phongrast_cli).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/setup_deps.sh"
jobs="$(nproc 2>/dev/null || echo 2)"
cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release -DBUILD_SHARED_LIBS=ON >/dev/null
cmake --build "$root/build" -j"$jobs" "$@"
