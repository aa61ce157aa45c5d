#!/usr/bin/env bash
# Installs what is missing, then builds and runs the whole test suite twice: Release, and Debug with
# AddressSanitizer + UndefinedBehaviorSanitizer. Build folders: build/release, build/sanitize.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh

run_suite() {  # NAME CMAKE_ARGS...
  local name=$1
  shift
  echo "== $name build"
  cmake -S . -B "build/$name" -G Ninja "$@" >/dev/null
  cmake --build "build/$name" -j "$(nproc)"
  echo "== $name tests"
  (cd "build/$name" && ctest --output-on-failure --timeout 600 -j "$(nproc)")
}

run_suite release -DCMAKE_BUILD_TYPE=Release
source scripts/sanitizer-env.sh
run_suite sanitize -DCMAKE_BUILD_TYPE=Debug -DGAZECAST_SANITIZE=ON
