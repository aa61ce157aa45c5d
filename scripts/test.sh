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
# new_delete_type_mismatch=0: Debian's Fast DDS 2.9.1 deletes its own statistics writers and readers through a
# base of another size (RTPSWriter::~RTPSWriter, StatisticsWriterImpl); that is inside libfastrtps, not here,
# and every other ASan check stays on.
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:new_delete_type_mismatch=0 \
  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  run_suite sanitize -DCMAKE_BUILD_TYPE=Debug -DGAZECAST_SANITIZE=ON
