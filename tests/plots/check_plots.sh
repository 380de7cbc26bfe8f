#!/usr/bin/env bash
# scripts/plot_bench.py on checked-in benchmark output (tests/data/bench/, a
# Google Benchmark JSON and a phongrast_bench_llvmpipe --json, both trimmed
# from real runs): it writes the four charts, each a PNG, and refuses input
# that is neither kind. Exit 77 (ctest: skipped) without Debian's matplotlib.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
python=/usr/bin/python3
if ! "$python" -c "import matplotlib" 2>/dev/null; then
    echo "skipped: $python has no matplotlib (python3-matplotlib; scripts/setup_deps.sh installs it)"
    exit 77
fi
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
"$python" "$root/scripts/plot_bench.py" --out "$out" --title "test data" \
    "$root/tests/data/bench/benchmark_sample.json" "$root/tests/data/bench/llvmpipe_sample.json"
for chart in isa_speedup scaling vs_llvmpipe frame_ms; do
    file="$out/$chart.png"
    [ -s "$file" ] || { echo "FAIL: $chart.png not written"; exit 1; }
    [ "$(head -c 8 "$file" | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ] || { echo "FAIL: $chart.png is not a PNG"; exit 1; }
done
echo '{"not": "results"}' > "$out/bad.json"
if "$python" "$root/scripts/plot_bench.py" --out "$out" "$out/bad.json" 2>"$out/err"; then
    echo "FAIL: input that is neither kind was accepted"; exit 1
fi
grep -q "neither Google Benchmark JSON" "$out/err" || { echo "FAIL: unclear error: $(cat "$out/err")"; exit 1; }
echo "ok: four charts, and bad input refused"
