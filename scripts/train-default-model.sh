#!/usr/bin/env bash
# Trains the shipped default model, models/gazecast-default.safetensors: held-out subjects S13–S15 of
# synthetic seed 1 (measured, never trained on); the networks trained on S01–S12 plus 78 more synthetic
# subjects of the same seed (S16–S93), augmented (VQ-VAE, generator, goal network); the served blend fitted on 12 validation subjects
# (S94–S105, --validation). Deterministic; its runtime is in docs/model.md.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${BUILD_DIR:-build/release}
if [[ ! -x "$build/bin/gazecast" ]]; then
  cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release
  cmake --build "$build" --target gazecast
fi
mkdir -p models
"$build/bin/gazecast" train --out models/gazecast-default.safetensors \
  --subjects 15 --synth-seed 1 --held-out 3 --train-subjects 90 --validation 12 --seed 1 \
  --vq-steps 6000 --generator-steps 12000 --goal-steps 8000 "$@"
