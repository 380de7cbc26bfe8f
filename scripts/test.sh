#!/usr/bin/env bash
# The whole test suite: installs what is missing, builds everything
# (library, CLI, tests, benchmarks) and runs the tests with ctest, then the
# instruction-set-dependent ones again under lower PHONGRAST_ISA caps.
# Where MPI is found, ctest includes the Mpi.* tests (mpirun with 1 to 4
# ranks, --oversubscribe, allowed as root; cmake/mpi.cmake).
#
# Under CI (CI=true), or with PHONGRAST_SANITIZE_TESTS=1, it then also builds
# the tests with AddressSanitizer and UBSan (build-asan/, ~8 minutes on 2
# cores) and runs the SIMD kernels', the render targets', the C API's, the
# PNG writer's and the vertex colours' tests under them: a vector load or store past a tile plane's end, or a
# write past a caller's plane, leaves the image unchanged, so only the
# sanitizer sees it. That build has the hot paths' checks on too
# (src/debug/dcheck.h: indices, slot counts, tile bounds, which a gather or
# a slot naming the wrong record hides from ASan); Dcheck.* shows they fire.
# Under CI, or with PHONGRAST_FUZZ_TESTS=1, it last builds the fuzz harnesses
# with clang 14 (the library's clang build) and runs each for 60 s
# (scripts/fuzz.sh; ~12 minutes on 2 cores), failing on any finding.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/build.sh"
jobs="$(nproc 2>/dev/null || echo 2)"
(cd "$root/build" && ctest --output-on-failure -j"$jobs" "$@")

# The suite again as CPUs without AVX-512, and without AVX2, would run it
# (PHONGRAST_ISA caps every part, picking included): a test that assumes the
# machine's instruction set fails here, not on a user's older CPU. The tests
# that depend on the instruction set: kernels, SIMD operations, the tiled
# renderer, render targets, picking, the C API, vertex colours. ~1 minute each
# on 2 cores.
isa_dependent='*Isa*:*KernelEquivalence.*:*LaneSetup.*:*SimdOps.*:CpuDispatch.*:TiledRenderer*:*RenderTarget*:Pick*:CApi.*:ExtremeCoordinates.*:PreparedScene.*:IndependentChecks.*:*GoldenImages.*:VertexColors*'
for cap in avx2 sse4; do
    echo "test.sh: the instruction-set-dependent tests with PHONGRAST_ISA=$cap"
    PHONGRAST_ISA=$cap "$root/build/phongrast_tests" --gtest_brief=1 --gtest_filter="$isa_dependent"
done

if [ "${CI:-}" = "true" ] || [ "${PHONGRAST_SANITIZE_TESTS:-0}" = "1" ]; then
    echo "test.sh: the kernels' tests under AddressSanitizer and UBSan (build-asan/)"
    cmake -S "$root" -B "$root/build-asan" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPHONGRAST_SANITIZE=ON >/dev/null
    cmake --build "$root/build-asan" -j"$jobs" --target phongrast_tests
    ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
        "$root/build-asan/phongrast_tests" --gtest_brief=1 \
        --gtest_filter='*KernelEquivalence.*:*TiledRendererIsa.*:*SimdOps.*:TiledRenderer.*:*RenderTarget*:CApi*:ExtremeCoordinates.*:Dcheck.*:ImageFiles.*:VertexColors*'
fi

if [ "${CI:-}" = "true" ] || [ "${PHONGRAST_FUZZ_TESTS:-0}" = "1" ]; then
    echo "test.sh: the fuzz harnesses, 60 s each (build-fuzz/, clang 14)"
    "$root/scripts/fuzz.sh" 60
fi
