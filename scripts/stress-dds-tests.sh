#!/usr/bin/env bash
# The sanitizer build's DDS and interop tests, REPEATS times each (default 20) at ctest -j2 while `stress`
# keeps both cores busy: a flaky test shows up here first. Needs build/sanitize (scripts/test.sh makes it).
#   scripts/stress-dds-tests.sh [REPEATS]
set -euo pipefail
cd "$(dirname "$0")/.."
repeats=${1:-20}
source scripts/sanitizer-env.sh
stress --cpu "$(nproc)" >/dev/null 2>&1 &
stress_pid=$!
trap 'kill "$stress_pid" 2>/dev/null; pkill -P "$stress_pid" 2>/dev/null || true' EXIT
start=$(date +%s)
ctest --test-dir build/sanitize -j2 --timeout 600 --output-on-failure --repeat "until-fail:$repeats" \
  -R 'DdsService|SecurityTest|MultiServer|CycloneInterop'
echo "stress-dds-tests: every test passed $repeats times in a row under stress --cpu $(nproc)," \
  "$(($(date +%s) - start)) s"
