#!/usr/bin/env bash
# The compositing figures of the README's "Distributed rendering (MPI)":
# phongrast_bench_mpi at P = 2, 4, 8 ranks (oversubscribed past the cores),
# 1920x1080 and 3840x2160, one JSON line each.
#   bench/mpi/run_mpi_bench.sh [BUILD_DIR] [SCENE] [FRAMES]
set -euo pipefail
build="${1:-build}"
scene="${2:-sphere:200000}"
frames="${3:-5}"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
for size in 1920x1080 3840x2160; do
    for ranks in 2 4 8; do
        mpirun --oversubscribe -np "$ranks" "$build/phongrast_bench_mpi" "$scene" "$size" "$frames" 1
    done
done
