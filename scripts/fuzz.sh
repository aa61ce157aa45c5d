#!/usr/bin/env bash
# Runs every libFuzzer target of fuzz/ for SECONDS each (default 30), or for RUNS executions each, on its
# committed seed corpus plus what earlier runs found (build/fuzz/corpus/), and prints the executions and
# time of each. Stops at the first finding: the input that crashed is kept in out/fuzz/. Builds with clang-14
# (AddressSanitizer, UBSan) in build/fuzz.
#   scripts/fuzz.sh [SECONDS | --runs RUNS]
set -euo pipefail
cd "$(dirname "$0")/.."
if [[ ${1:-} == --runs ]]; then
  limit=(-runs="${2:?--runs needs a count}")
  what="${2} executions"
else
  limit=(-max_total_time="${1:-30}")
  what="${1:-30} s"
fi
targets=(fuzz_trial_json fuzz_server_config fuzz_model_file fuzz_aria_csv fuzz_server_session)
scripts/install-deps.sh --fuzzing
cmake -S . -B build/fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DGAZECAST_FUZZ=ON -DGAZECAST_BUILD_TESTS=OFF >/dev/null
nice -n 10 cmake --build build/fuzz --target "${targets[@]}"
mkdir -p out/fuzz
summary=()
for t in "${targets[@]}"; do
  mkdir -p "build/fuzz/corpus/$t"
  log=out/fuzz/$t.log
  echo "== $t: $what"
  start=$(date +%s)
  if ! build/fuzz/bin/"$t" "${limit[@]}" -rss_limit_mb=2048 -timeout=10 -print_final_stats=1 \
    -artifact_prefix="out/fuzz/$t-" "build/fuzz/corpus/$t" "fuzz/corpus/$t" >"$log" 2>&1; then
    tail -n 40 "$log"
    echo "fuzz.sh: $t found an input that fails; it is in out/fuzz/ (see $log)" >&2
    exit 1
  fi
  runs=$(grep -oE 'stat::number_of_executed_units: [0-9]+' "$log" | grep -oE '[0-9]+$')
  summary+=("$(printf '%-22s %12s executions in %s s, corpus %s inputs' "$t" "$runs" "$(($(date +%s) - start))" \
    "$(find "build/fuzz/corpus/$t" -type f | wc -l)")")
done
echo "== fuzzing: no findings"
printf '  %s\n' "${summary[@]}"
