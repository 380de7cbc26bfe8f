#!/usr/bin/env bash
# The whole test suite: installs what is missing, builds everything
# (library, CLI, tests, benchmarks) and runs the tests with ctest.
#
# Under CI (CI=true), or with PHONGRAST_SANITIZE_TESTS=1, it then also builds
# the tests with AddressSanitizer and UBSan (build-asan/, ~8 minutes on 2
# cores) and runs the SIMD kernels', the render targets' and the C API's
# tests under them: a vector load or store past a tile plane's end, or a
# write past a caller's plane, leaves the image unchanged, so only the
# sanitizer sees it.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/build.sh"
jobs="$(nproc 2>/dev/null || echo 2)"
(cd "$root/build" && ctest --output-on-failure -j"$jobs" "$@")

if [ "${CI:-}" = "true" ] || [ "${PHONGRAST_SANITIZE_TESTS:-0}" = "1" ]; then
    echo "test.sh: the kernels' tests under AddressSanitizer and UBSan (build-asan/)"
    cmake -S "$root" -B "$root/build-asan" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPHONGRAST_SANITIZE=ON >/dev/null
    cmake --build "$root/build-asan" -j"$jobs" --target phongrast_tests
    ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
        "$root/build-asan/phongrast_tests" --gtest_brief=1 \
        --gtest_filter='*KernelEquivalence.*:*TiledRendererIsa.*:*SimdOps.*:TiledRenderer.*:*RenderTarget*:CApi.*:ExtremeCoordinates.*'
fi
