#!/usr/bin/env bash
# The main job: installs what is missing, builds, generates the synthetic grasp data set (15 subjects,
# 465 trials) into data/synthetic and prints its summary.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake -S . -B build/release -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build/release -j "$(nproc)"
build/release/bin/gazecast synth --out data/synthetic --seed 1
build/release/bin/gazecast stats data/synthetic
