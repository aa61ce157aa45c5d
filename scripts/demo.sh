#!/usr/bin/env bash
# The main job: installs what is missing, builds, then runs the live demo on a loopback DDS bus:
# gazecast-server (shipped model) + gazecast-player (2 devices, synthetic subjects) + gazecast-robot +
# gazecast-logger + gazecast-viz. Ends by itself (~30 s) with a summary and the picture files it wrote.
# Output: out/demo/ (recording.jsonl, viz PNG frames and MP4s, each program's log).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake -S . -B build/release -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build/release -j "$(nproc)"

bin=build/release/bin
out=out/demo
domain=${GAZECAST_DOMAIN:-42}
rm -rf "$out"
mkdir -p "$out"

pids=()
stop_all() { for p in "${pids[@]}"; do kill -INT "$p" 2>/dev/null || true; done; }
trap stop_all EXIT

"$bin/gazecast-server" --config config/server.json --domain "$domain" >"$out/server.log" 2>&1 &
server=$!
"$bin/gazecast-logger" --domain "$domain" --out "$out/recording.jsonl" >"$out/logger.log" 2>&1 &
logger=$!
"$bin/gazecast-robot" --domain "$domain" >"$out/robot.log" 2>&1 &
robot=$!
"$bin/gazecast-viz" --domain "$domain" --out "$out/viz" --every 2 >"$out/viz.log" 2>&1 &
viz=$!
pids=("$viz" "$robot" "$logger" "$server")

echo "== playing 3 trials on each of 2 devices in real time (domain $domain)"
# --readers 3: the server, the logger and the viz all take the sensor streams.
"$bin/gazecast-player" --domain "$domain" --synth-subjects 2 --seed 7 --devices 2 --trials 3 --readers 3 |
  tee "$out/player.log"
sleep 2
for p in "$viz" "$robot" "$logger" "$server"; do
  kill -INT "$p" 2>/dev/null || true
  wait "$p" 2>/dev/null || true
done
pids=()

echo
echo "== robot decisions (first 12 of $(grep -c ': target' "$out/robot.log" || true))"
grep ': target' "$out/robot.log" | head -12 || true
echo
echo "== summary"
tail -n 1 "$out/server.log"
tail -n 1 "$out/robot.log"
tail -n 1 "$out/logger.log"
tail -n 1 "$out/viz.log"
echo
echo "== pictures"
find "$out/viz" -maxdepth 1 -type f | sort
echo "$(find "$out/viz" -name '*.png' | wc -l) PNG frames under $out/viz/<device>/"
