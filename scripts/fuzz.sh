#!/usr/bin/env bash
# scripts/fuzz.sh [SECONDS_PER_TARGET] [TARGET...]
#
# Builds the libFuzzer harnesses (tests/fuzz/, -DPHONGRAST_FUZZ=ON) with
# clang 14 in build-fuzz/ and runs each for SECONDS_PER_TARGET (default 60)
# on one core, starting from its checked-in seed corpus
# (tests/fuzz/corpus/NAME/, never written to; what the run adds goes to
# build-fuzz/corpus/NAME/). Fails on any finding: a crash, a sanitizer
# report, a harness's own check, a timeout (10 s per input) or an input
# taking more than 2 GB. The reproducer is left in build-fuzz/findings/.
# Targets default to all of them: obj ply gltf scene_json soup. 0 seconds
# builds them and runs nothing.
#
# Environment: FUZZ_BUILD_DIR (default build-fuzz/), FUZZ_JOBS (build
# parallelism, default 2), FUZZ_RUNS (stop each target after this many
# executions too, for a measured long run), CC/CXX (default clang-14 /
# clang++-14).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds="${1:-60}"
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(obj ply gltf scene_json soup)
build="${FUZZ_BUILD_DIR:-$root/build-fuzz}"
jobs="${FUZZ_JOBS:-2}"

"$root/scripts/setup_deps.sh" --fuzz
CC="${CC:-clang-14}" CXX="${CXX:-clang++-14}" \
    cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPHONGRAST_FUZZ=ON -DPHONGRAST_TESTS=OFF \
    -DPHONGRAST_BENCH=OFF -DPHONGRAST_INSTALL=OFF -DBUILD_SHARED_LIBS=OFF >/dev/null
cmake --build "$build" -j"$jobs" --target "${targets[@]/#/fuzz_}"
if [ "$seconds" = 0 ]; then
    echo "fuzz.sh: built; 0 seconds per target, nothing run"
    exit 0
fi

mkdir -p "$build/findings"
failed=()
summary=""
for name in "${targets[@]}"; do
    corpus="$build/corpus/$name"
    mkdir -p "$corpus"
    runs=()
    [ -n "${FUZZ_RUNS:-}" ] && runs=(-runs="$FUZZ_RUNS")
    dict=()
    [ -f "$root/tests/fuzz/$name.dict" ] && dict=(-dict="$root/tests/fuzz/$name.dict")
    log="$build/fuzz_$name.log"
    echo "fuzz.sh: fuzz_$name for ${seconds}s (log: $log)"
    started=$(date +%s)
    set +e
    ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:allocator_may_return_null=1" \
        UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1" \
        LSAN_OPTIONS="suppressions=$root/tests/fuzz/lsan.supp:print_suppressions=0" \
        "$build/fuzz_$name" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
        -artifact_prefix="$build/findings/${name}-" "${runs[@]}" "${dict[@]}" "$corpus" "$root/tests/fuzz/corpus/$name" \
        >"$log" 2>&1
    status=$?
    set -e
    executed="$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)"
    rate="$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)"
    took=$(( $(date +%s) - started ))
    line="fuzz_$name: ${executed:-?} executions in ${took}s (${rate:-?}/s), exit $status"
    echo "fuzz.sh: $line"
    summary+="$line"$'\n'
    if [ "$status" -ne 0 ]; then
        failed+=("$name")
        grep -E "FINDING|ERROR: |SUMMARY|Test unit written" "$log" | head -20 || true
    fi
done
printf '\nfuzz.sh: summary\n%s' "$summary"
if [ ${#failed[@]} -gt 0 ]; then
    echo "fuzz.sh: findings in: ${failed[*]} (reproducers in $build/findings/; run the target on one to see it)"
    exit 1
fi
echo "fuzz.sh: no findings"
