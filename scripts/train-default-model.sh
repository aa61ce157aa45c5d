#!/usr/bin/env bash
# Trains the shipped default model, models/gazecast-default.safetensors, on 15 synthetic subjects (seed 1)
# with the last 3 held out for the reported metrics. Deterministic; ~15 min on the project's 2-core machine.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${BUILD_DIR:-build/release}
if [[ ! -x "$build/bin/gazecast" ]]; then
  cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release
  cmake --build "$build" --target gazecast
fi
mkdir -p models
"$build/bin/gazecast" train --out models/gazecast-default.safetensors \
  --subjects 15 --synth-seed 1 --held-out 3 --seed 1 --vq-steps 3000 --generator-steps 4000 "$@"
