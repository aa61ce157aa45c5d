#!/usr/bin/env bash
# Soak: MINUTES (default 2) of 16 devices in real time against the shipped model, with a logger and a robot,
# on a loopback domain of its own. The player is restarted as often as it takes to fill the time (a new
# participant each round, as sensors come and go), with the trials of 6 seeds in turn, so that a 2-minute
# run's warm-up has played each once. At the end it checks that the server's RSS grew at most 5 % after
# warm-up (the first half, at most 5 minutes: the allocator's warm-up and the devices' memories growing to
# their longest reach, docs/service.md), that nothing was rejected, that the logger saw no gap, and that the
# forecast latency did not drift: the last minute's p99 at most 1.5 x the first minute's + 5 ms. Writes
# out/soak/soak.json (RSS series, latency windows) and prints it.
#   scripts/soak.sh [MINUTES]
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/lib/steps.sh
minutes=${1:-2}
out=$PWD/out/soak
rm -rf "$out"
mkdir -p "$out"
nice -n 19 cmake -S . -B build/release -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
nice -n 19 cmake --build build/release -j "$(nproc)" --target gazecast_installed >/dev/null
bin=$PWD/build/release/bin
domain=$((150 + $$ % 50))
pids=()
cleanup() { local p; for p in "${pids[@]}"; do kill -KILL "$p" 2>/dev/null || true; done; }
trap cleanup EXIT

"$bin/gazecast-server" --domain "$domain" >"$out/server.log" 2>&1 &
server=$!
pids+=("$server")
"$bin/gazecast-logger" --domain "$domain" --out "$out/recording.jsonl" >"$out/logger.log" 2>&1 &
logger=$!
pids+=("$logger")
"$bin/gazecast-robot" --domain "$domain" >"$out/robot.log" 2>&1 &
robot=$!
pids+=("$robot")

start=$(date +%s)
end=$((start + minutes * 60))
warm_up=$((minutes * 30 < 300 ? minutes * 30 : 300))
rss=()
rounds=0
sample_rss() { rss+=("$(($(date +%s) - start)):$(ps -o rss= -p "$server" | tr -d ' ')"); }
echo "soak: $minutes min, 16 devices, domain $domain"
while [ "$(date +%s)" -lt "$end" ]; do
  "$bin/gazecast-player" --domain "$domain" --synth-subjects 1 --seed $((rounds % 6 + 1)) --devices 16 --trials 4 \
    --readers 2 --wait-for-server 30 >>"$out/player.log" 2>&1 &
  player=$!
  while kill -0 "$player" 2>/dev/null; do
    sample_rss
    sleep 5
  done
  wait "$player" || fail "the player failed: $(tail -n 3 "$out/player.log")"
  rounds=$((rounds + 1))
done
sample_rss
python3 scripts/recording.py complete "$out/recording.jsonl" --devices 16 --timeout 60 >/dev/null || true
stop_pid "$robot" || fail "the robot failed: $(tail -n 3 "$out/robot.log")"
stop_pid "$logger" || fail "the logger saw gaps: $(grep gap "$out/logger.log" | head -n 3)"
stop_pid "$server" || fail "the server failed: $(tail -n 3 "$out/server.log")"
tail -n 1 "$out/server.log" "$out/logger.log" "$out/robot.log" | grep gazecast-

python3 scripts/recording.py drift "$out/recording.jsonl" --window 60 --json "$out/latency.json"
python3 - "$out" "$warm_up" "$rounds" "${rss[@]}" <<'PY'
import json, sys
out, warm_up, rounds = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
series = [(int(t), int(kb)) for t, kb in (x.split(":") for x in sys.argv[4:] if x.split(":")[1])]
latency = json.load(open(f"{out}/latency.json"))
after = [kb for t, kb in series if t >= warm_up]
base, final = after[0], series[-1][1]
server = open(f"{out}/server.log").read().splitlines()[-1]
logger = open(f"{out}/logger.log").read().splitlines()[-1]
rejected = int(server.split(" rejected")[0].split()[-1])
result = {"player_rounds": rounds, "rss_kb": series, "rss_after_warm_up_kb": base, "rss_final_kb": final,
          "rss_growth": final / base - 1, "rejected": rejected, "logger": logger, "server": server,
          "latency": latency}
checks = {"rss grew at most 5 % after warm-up": final <= 1.05 * base,
          "nothing rejected": rejected == 0,
          "logger saw 0 gaps": " 0 gaps" in logger,
          "last minute p99 <= 1.5 x first + 5 ms":
              latency["last"]["p99_ms"] <= 1.5 * latency["first"]["p99_ms"] + 5}
result["checks"] = checks
json.dump(result, open(f"{out}/soak.json", "w"), indent=2)
print(f"soak: RSS {base / 1024:.1f} MiB after warm-up -> {final / 1024:.1f} MiB ({100 * (final / base - 1):+.1f} %), "
      f"{rejected} rejected, {rounds} player rounds")
for name, ok in checks.items():
    print(("  ok    " if ok else "  FAIL  ") + name)
sys.exit(0 if all(checks.values()) else 1)
PY
