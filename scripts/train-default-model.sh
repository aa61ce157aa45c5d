#!/usr/bin/env bash
# Trains the shipped default model, models/gazecast-default.safetensors: held-out subjects S13–S15 of
# synthetic seed 1 (measured, never trained on); training on S01–S12 plus 90 more synthetic subjects of
# the same seed (S16–S105, --train-subjects). Deterministic; ~26 min on the project's 2-core machine
# (shared), ~620 MB RSS.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${BUILD_DIR:-build/release}
if [[ ! -x "$build/bin/gazecast" ]]; then
  cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release
  cmake --build "$build" --target gazecast
fi
mkdir -p models
"$build/bin/gazecast" train --out models/gazecast-default.safetensors \
  --subjects 15 --synth-seed 1 --held-out 3 --train-subjects 90 --seed 1 \
  --vq-steps 3000 --generator-steps 8000 "$@"
