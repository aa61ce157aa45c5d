#!/usr/bin/env bash
# Where a served forecast's heap allocations are: heaptrack over BM_ServedReach/1 (a device's memory along
# one reach of 19 forecasts, PredictReusing) or another of its arguments (2: through PredictEach, as the
# server's worker for a lone device; 3: two devices a PredictEach; 4: as 2, one memory from reach to reach)
# of bench_model_uncounted, each allocating function's calls per forecast.
# Needs heaptrack (scripts/install-deps.sh --profiling) and a Release build (build/release). About 10 s.
#   bench/allocation_sites.sh [BUILD_DIR] [ARG]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/release}
arg=${2:-1}
command -v heaptrack > /dev/null || { echo "allocation_sites: needs heaptrack (scripts/install-deps.sh --profiling)" >&2; exit 2; }
ninja -C "$build" bin/bench_model_uncounted > /dev/null
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
heaptrack -o "$out/trace" "$build/bin/bench_model_uncounted" --benchmark_filter="BM_ServedReach/$arg\$" \
  --benchmark_min_time=2 --benchmark_out="$out/runs.json" --benchmark_out_format=json > /dev/null 2>&1
heaptrack_print -f "$out/trace.zst" -n 60 --print-allocators 1 --print-peaks 0 --print-temporary 0 \
  --print-leaks 0 2> /dev/null > "$out/sites.txt"
python3 - "$out/sites.txt" "$out/runs.json" <<'PY'
import json, re, sys
lines = open(sys.argv[1]).read().splitlines()
forecasts = int(json.load(open(sys.argv[2]))["benchmarks"][-1]["forecasts_in_all_runs"])
sites = []
for i, line in enumerate(lines):
    m = re.match(r"(\d+) calls to allocation functions", line)
    if m and i + 1 < len(lines):
        sites.append((int(m.group(1)), lines[i + 1].strip()))
print("%d served forecasts; allocations per forecast by allocating function:" % forecasts)
shown = [(n, name.replace("(anonymous namespace)", "{anonymous}")) for n, name in sites if n >= forecasts // 20]
for n, name in shown:
    print("%6.2f  %s" % (n / forecasts, name.split("(")[0]))
print("%6.2f  in all (the benchmark's own setup, gazecast::synth, included)" % (sum(n for n, _ in shown) / forecasts))
PY
