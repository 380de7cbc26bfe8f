#!/usr/bin/env bash
# The whole test suite: installs what is missing, builds everything
# (library, CLI, tests, benchmarks) and runs the tests with ctest.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/build.sh"
jobs="$(nproc 2>/dev/null || echo 2)"
cd "$root/build"
ctest --output-on-failure -j"$jobs" "$@"
