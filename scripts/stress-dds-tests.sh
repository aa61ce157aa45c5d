#!/usr/bin/env bash
# The sanitizer build's DDS and interop tests, PASSES full passes in a row (default 20) at ctest -j2 while
# `stress` keeps both cores busy; stops at the first failure. A flaky test shows up here first.
# Needs build/sanitize (scripts/test.sh makes it).
#   scripts/stress-dds-tests.sh [PASSES]
set -euo pipefail
cd "$(dirname "$0")/.."
passes=${1:-20}
scripts/install-deps.sh --stress
source scripts/sanitizer-env.sh
stress --cpu "$(nproc)" >/dev/null 2>&1 &
stress_pid=$!
trap 'kill "$stress_pid" 2>/dev/null; pkill -P "$stress_pid" 2>/dev/null || true' EXIT
start=$(date +%s)
for pass in $(seq "$passes"); do
  ctest --test-dir build/sanitize -j2 --timeout 600 --output-on-failure \
    -R 'DdsService|SecurityTest|MultiServer|CycloneInterop' >"build/sanitize/stress-pass.log" 2>&1 || {
    cat build/sanitize/stress-pass.log
    echo "stress-dds-tests: pass $pass of $passes failed after $((pass - 1)) clean passes"
    exit 1
  }
  echo "stress-dds-tests: pass $pass of $passes clean ($(grep -c ' Passed ' build/sanitize/stress-pass.log)" \
    "tests), $(($(date +%s) - start)) s"
done
echo "stress-dds-tests: $passes passes in a row under stress --cpu $(nproc), $(($(date +%s) - start)) s"
