#!/usr/bin/env bash
# Multi-host test without containers: three network namespaces as hosts on one switched LAN (veth pairs to
# a bridge in a fourth), the server on one, the sensors (gazecast-player) on another, the clients
# (gazecast-robot, gazecast-logger) on the third, DDS over UDP with multicast discovery
# (gazecast_qos_udp.xml). Run twice: on a clean link, then on a lossy and narrow one (every host drops 1 % of
# the UDP datagrams it sends, nftables numgen random, and sends at most $RATE, tc tbf). Both times the
# reliable topics must lose nothing: every sample the player sent is accepted by the server, the loggers
# see no gap, and the clients get every forecast the server published. A lost datagram must cost one repair,
# not a stalled stream: on both links the forecast latency's p99, end to end, stays under MAX_P99_MS (with
# under 100 forecasts, the p99 is the slowest), and on the lossy one the server publishes at least 90 % as
# many forecasts as on the clean one (a stalled stream's forecasts are superseded by the inputs that arrive
# together after it). Prints the latency of both runs (docs/deployment.md). Root only (namespaces); builds
# build/release if needed.
# Environment: RATE (default 20mbit), LOSS_PERCENT (default 1), TRIALS per device (default 3), MAX_P99_MS
# (default 500).
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/lib/steps.sh
[ "$(id -u)" -eq 0 ] || exec sudo -E "$0" "$@"  # ip netns
RATE=${RATE:-20mbit}
LOSS_PERCENT=${LOSS_PERCENT:-1}
TRIALS=${TRIALS:-3}
MAX_P99_MS=${MAX_P99_MS:-500}
step "install packages" scripts/install-deps.sh --deployment
build() {
  nice -n 19 cmake -S . -B build/release -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
  nice -n 19 cmake --build build/release -j "$(nproc)" --target gazecast_installed
}
step "build" build

bin=$PWD/build/release/bin
export FASTRTPS_DEFAULT_PROFILES_FILE=$PWD/build/release/share/gazecast/config/gazecast_qos_udp.xml
out=$PWD/out/multihost
rm -rf "$out"
mkdir -p "$out"
tag=gm$$
lan=$tag-lan
pids=()

cleanup() {
  local pid
  for pid in "${pids[@]}"; do kill -KILL "$pid" 2>/dev/null || true; done
  for ns in server sensors clients lan; do ip netns del "$tag-$ns" 2>/dev/null || true; done
}
trap cleanup EXIT

# host NAME ADDRESS: a namespace with eth0 on the LAN's bridge.
host() {
  ip netns add "$tag-$1"
  ip link add "${tag}a" type veth peer name "${tag}b"
  ip link set "${tag}a" netns "$tag-$1" name eth0
  ip link set "${tag}b" netns "$lan" name "$1"
  ip -n "$lan" link set "$1" master br0 up
  ip -n "$tag-$1" addr add "$2/24" dev eth0
  ip -n "$tag-$1" link set eth0 up
  ip -n "$tag-$1" link set lo up
  ip -n "$tag-$1" route add 224.0.0.0/4 dev eth0  # multicast discovery leaves by the LAN
}
make_lan() {
  ip netns add "$lan"
  ip -n "$lan" link add br0 type bridge
  ip -n "$lan" link set br0 up
  host server 10.203.0.1
  host sensors 10.203.0.2
  host clients 10.203.0.3
}
step "make the LAN (4 namespaces, 3 veth pairs, a bridge)" make_lan

impair() {  # every host drops LOSS_PERCENT % of the UDP datagrams it sends on the LAN, and sends at most RATE
  local h
  for h in server sensors clients; do
    ip netns exec "$tag-$h" nft -f - <<NFT
table inet gazecast_lossy {
  chain out {
    type filter hook output priority 0; policy accept;
    oifname "eth0" meta l4proto udp numgen random mod 100 < $LOSS_PERCENT counter drop
  }
}
NFT
    ip netns exec "$tag-$h" tc qdisc add dev eth0 root tbf rate "$RATE" burst 256kb latency 200ms
  done
}

on() {  # on HOST LOG COMMAND...: runs COMMAND on HOST in the background; its pid is $last
  local h=$1 log=$2
  shift 2
  ip netns exec "$tag-$h" "$@" >"$log" 2>&1 &
  last=$!
  pids+=("$last")
}

# run NAME: the service across the three hosts; checks that nothing was lost; prints the latency.
run() {
  local name=$1 dir=$out/$1
  mkdir -p "$dir"
  on server "$dir/server.log" "$bin/gazecast-server" --domain 7
  local server=$last
  on clients "$dir/robot.log" "$bin/gazecast-robot" --domain 7
  local robot=$last
  on clients "$dir/clients-logger.log" "$bin/gazecast-logger" --domain 7 --out "$dir/clients.jsonl"
  local clients=$last
  # Beside the player: its arrival times are the publication times the latency is counted from.
  on sensors "$dir/sensors-logger.log" "$bin/gazecast-logger" --domain 7 --out "$dir/sensors.jsonl"
  local sensors=$last
  on sensors "$dir/player.log" "$bin/gazecast-player" --domain 7 --synth-subjects 2 --seed 7 --devices 2 \
    --trials "$TRIALS" --readers 3 --wait-for-server 60
  wait_pid "$last" 300 || fail "$name: the player failed: $(cat "$dir/player.log")"
  python3 scripts/recording.py complete "$dir/clients.jsonl" --devices 2 --timeout 60 ||
    fail "$name: the clients did not get every forecast"
  stop_pid "$robot" || fail "$name: the robot failed: $(tail -n 3 "$dir/robot.log")"
  stop_pid "$clients" || fail "$name: the clients' logger saw gaps: $(grep gap "$dir/clients-logger.log" | head)"
  stop_pid "$sensors" || fail "$name: the sensors' logger saw gaps: $(grep gap "$dir/sensors-logger.log" | head)"
  stop_pid "$server" || fail "$name: the server failed: $(tail -n 3 "$dir/server.log")"

  local sent accepted published robot_got
  sent=$(($(number_before hands "$dir/player.log") + $(number_before gaze "$dir/player.log") +
    $(number_before objects "$dir/player.log")))
  accepted=$(number_before "samples accepted" "$dir/server.log")
  published=$(number_before forecasts "$dir/server.log")
  robot_got=$(number_before forecasts "$dir/robot.log")
  echo "$name: player sent $sent samples, server accepted $accepted, rejected" \
    "$(number_before rejected "$dir/server.log"); $published forecasts published, robot got $robot_got"
  tail -n 1 "$dir/clients-logger.log"
  [ "$sent" -eq "$accepted" ] || fail "$name: the server accepted $accepted of $sent samples"
  [ "$robot_got" -eq "$published" ] || fail "$name: the robot got $robot_got of $published forecasts"
  python3 scripts/recording.py latency --sensors "$dir/sensors.jsonl" --clients "$dir/clients.jsonl" \
    --label "$name" --max-p99-ms "$MAX_P99_MS" >"$dir/latency.txt" || fail "$(cat "$dir/latency.txt")"
  cat "$dir/latency.txt"
  echo "$published" >"$dir/published.txt"
}

step "clean link: server, sensors, clients on 3 hosts" run clean
step "lossy ($LOSS_PERCENT % UDP dropped) and narrow ($RATE) link" impair
step "lossy and narrow link: server, sensors, clients on 3 hosts" run lossy
clean_published=$(cat "$out/clean/published.txt")
lossy_published=$(cat "$out/lossy/published.txt")
[ $((lossy_published * 10)) -ge $((clean_published * 9)) ] ||
  fail "lossy link: $lossy_published forecasts published against $clean_published on the clean link"
for h in server sensors clients; do
  echo "$h: $(ip netns exec "$tag-$h" nft list chain inet gazecast_lossy out | grep -oE 'packets [0-9]+' |
    sed 's/packets/dropped/') datagrams; tc: $(ip netns exec "$tag-$h" tc -s qdisc show dev eth0 |
    grep -oE 'Sent [0-9]+ bytes [0-9]+ pkt \(dropped [0-9]+, overlimits [0-9]+')"
done
echo "== forecast latency, end to end"
cat "$out/clean/latency.txt" "$out/lossy/latency.txt"
step_summary
