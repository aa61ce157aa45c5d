#!/usr/bin/env bash
# The containerised deployment, tested with podman (runc; docker/containers.conf): builds the image
# (docker/Dockerfile, on a base image made with debootstrap unless BASE_IMAGE names one to pull), then runs
# server, robot, logger and player in separate containers on a bridge network, and checks that the
# forecasts reach robot and logger with no gap, that the status (the health check's probe, in the server's
# container) reports both devices, and that no sample was rejected. Then the same with multicast blocked on the bridge
# (nftables) and the Discovery Server profile, after checking that the multicast profile indeed finds
# nothing there. Last, docker/compose.yaml itself with podman-compose: its health check passes, and the
# demo's outputs land in its volumes. Prints how long each step took. Root only (rootful podman, nftables).
# Environment: BASE_IMAGE (default: docker/make-base-image.sh's), IMAGE (default localhost/gazecast:latest).
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/lib/steps.sh
[ "$(id -u)" -eq 0 ] || exec sudo -E "$0" "$@"  # rootful podman and nftables
export CONTAINERS_CONF=$PWD/docker/containers.conf
IMAGE=${IMAGE:-localhost/gazecast:latest}
config=/opt/gazecast/share/gazecast/config
out=$PWD/out/containers
tag=gc$$
rm -rf "$out"
mkdir -p "$out"

cleanup() {
  [ -n "${GAZECAST_IMAGE:-}" ] && podman-compose -p "$tag-compose" -f docker/compose.yaml down -v >/dev/null 2>&1
  podman ps -aq --filter "label=gazecast-test=$tag" | xargs -r podman rm -f -t 0 >/dev/null 2>&1 || true
  podman network ls -q --filter "label=gazecast-test=$tag" | xargs -r podman network rm >/dev/null 2>&1 || true
  nft delete table bridge "$tag" 2>/dev/null || true
}
trap cleanup EXIT

step "install packages" scripts/install-deps.sh --deployment
if [ -z "${BASE_IMAGE:-}" ]; then
  BASE_IMAGE=localhost/gazecast-base:bookworm
  step "base image (debootstrap)" docker/make-base-image.sh "$BASE_IMAGE"
fi
step "image build" nice -n 19 podman build -q --build-arg "BASE_IMAGE=$BASE_IMAGE" --build-arg "JOBS=$(nproc)" \
  -f docker/Dockerfile -t "$IMAGE" .
echo "image $IMAGE: $(podman image inspect --format '{{.Size}}' "$IMAGE" | numfmt --to=iec)"

# container SCENARIO NAME QOS ARGS...: one program in a container of its own on the scenario's network.
container() {
  local scenario=$1 name=$2 qos=$3
  shift 3
  # stderr kept aside: aardvark-dns says "failed to connect to syslog" at every start where no syslog runs.
  podman run -d --name "$tag-$scenario-$name" --label "gazecast-test=$tag" --network "$tag-$scenario" \
    -e "FASTRTPS_DEFAULT_PROFILES_FILE=$config/$qos" -v "$out/$scenario:/var/lib/gazecast/out" \
    "$IMAGE" "$@" >/dev/null 2>"$out/podman-run.err" || fail "podman run $name: $(cat "$out/podman-run.err")"
}
exit_code() { podman inspect --format '{{.State.ExitCode}}' "$tag-$1"; }
# network SCENARIO: a bridge network of its own; prints its subnet.
network() {
  podman network create --label "gazecast-test=$tag" "$tag-$1" >/dev/null
  podman network inspect --format '{{range .Subnets}}{{.Subnet}}{{end}}' "$tag-$1"
  install -d -o 10001 -g 10001 "$out/$1"
}

# save_logs SCENARIO: every container's log of the scenario into its folder.
save_logs() {
  local name
  for name in $(podman ps -a --filter "label=gazecast-test=$tag" --filter "name=$tag-$1-" --format '{{.Names}}'); do
    podman logs "$name" >"$out/$1/${name#"$tag-$1-"}.log" 2>&1 || true
  done
}
# scenario_fail SCENARIO MESSAGE: fails with the end of every log of the scenario printed.
scenario_fail() {
  save_logs "$1"
  tail -n 5 "$out/$1"/*.log >&2 || true
  fail "$1: $2"
}

# serve SCENARIO QOS: server, robot, logger, player (2 devices); checks what arrived.
serve() {
  local s=$1 qos=$2 dir=$out/$1
  container "$s" server "$qos" gazecast-server --config "$config/server.json"
  container "$s" robot "$qos" gazecast-robot
  container "$s" logger "$qos" gazecast-logger --out out/recording.jsonl
  container "$s" player "$qos" gazecast-player --synth-subjects 2 --seed 7 --devices 2 --trials 2 --speed 2 \
    --readers 2 --wait-for-server 60
  [ "$(podman wait "$tag-$s-player")" -eq 0 ] || scenario_fail "$s" "the player failed"
  python3 scripts/recording.py complete "$dir/recording.jsonl" --devices 2 --timeout 60 ||
    scenario_fail "$s" "the logger did not get every forecast"
  # The health check's probe (docker/compose.yaml), in the server's container, asked for both devices too;
  # exec'd through the entry point like the health check, which resolves the profile's names with retries.
  podman exec "$tag-$s-server" gazecast-entrypoint gazecast-status-probe --timeout 8 --max-age 3 --device glasses-01 \
    --device glasses-02 | tee "$dir/status.txt" || scenario_fail "$s" "no fresh status listing both devices"
  podman stop -t 15 "$tag-$s-robot" "$tag-$s-logger" "$tag-$s-server" >/dev/null
  save_logs "$s"
  [ "$(exit_code "$s-logger")" -eq 0 ] || fail "$s: the logger saw gaps: $(grep gap "$dir/logger.log" | head -n 3)"
  [ "$(exit_code "$s-server")" -eq 0 ] || fail "$s: the server failed: $(tail -n 3 "$dir/server.log")"
  [ "$(exit_code "$s-robot")" -eq 0 ] || fail "$s: the robot failed: $(tail -n 3 "$dir/robot.log")"
  local published robot_got
  published=$(number_before forecasts "$dir/server.log")
  robot_got=$(number_before forecasts "$dir/robot.log")
  tail -n 1 "$dir/server.log" "$dir/robot.log" "$dir/logger.log" | grep gazecast-
  grep -q "0 rejected" "$dir/server.log" || fail "$s: the server rejected samples"
  grep -q "2 device(s)" "$dir/robot.log" || fail "$s: the robot did not hear both devices"
  [ "$robot_got" -eq "$published" ] || fail "$s: the robot got $robot_got of $published forecasts"
}

multicast() {
  network multicast >/dev/null
  serve multicast gazecast_qos_udp.xml
}
step "bridge network, multicast discovery: server, robot, logger, player" multicast

# No multicast on the second network: the bridges drop every IPv4 multicast frame its containers send.
block_multicast() {
  local subnet
  subnet=$(network discovery)
  nft -f - <<NFT
table bridge $tag {
  chain forward {
    type filter hook forward priority 0; policy accept;
    ip saddr $subnet ip daddr 224.0.0.0/4 counter drop
  }
}
NFT
  # The control: with the multicast profile the participants never meet there.
  container discovery control-server gazecast_qos_udp.xml gazecast-server --config "$config/server.json"
  if podman run --rm --label "gazecast-test=$tag" --network "$tag-discovery" \
    -e "FASTRTPS_DEFAULT_PROFILES_FILE=$config/gazecast_qos_udp.xml" "$IMAGE" \
    gazecast-status-probe --timeout 10 >/dev/null 2>&1; then
    fail "multicast is not blocked: the multicast profile still found the server"
  fi
  podman rm -f -t 5 "$tag-discovery-control-server" >/dev/null
  echo "multicast blocked on $subnet ($(nft list table bridge "$tag" | grep -oE 'packets [0-9]+') dropped);" \
    "the multicast profile finds no server in 10 s"
}
step "multicast off on a second network (control: multicast discovery finds nothing)" block_multicast

discovery() {
  podman run -d --name "$tag-discovery-ds" --label "gazecast-test=$tag" --network "$tag-discovery" \
    --network-alias gazecast-discovery -e "FASTRTPS_DEFAULT_PROFILES_FILE=$config/gazecast_qos_udp.xml" \
    "$IMAGE" fastdds discovery -i 0 >/dev/null 2>"$out/podman-run.err" || fail "discovery: $(cat "$out/podman-run.err")"
  serve discovery gazecast_qos_discovery.xml
}
step "no multicast, Discovery Server: server, robot, logger, player" discovery

compose() {
  local project=$tag-compose volume
  export GAZECAST_IMAGE=$IMAGE
  podman-compose -p "$project" -f docker/compose.yaml up -d >"$out/compose-up.log" 2>&1 ||
    fail "podman-compose up: $(tail -n 5 "$out/compose-up.log")"
  [ "$(podman wait "${project}_player_1")" -eq 0 ] || fail "compose: the player failed"
  podman healthcheck run "${project}_server_1" >/dev/null || fail "compose: the server's health check failed"
  echo "compose: the server's health check passes"
  volume=$(podman volume inspect --format '{{.Mountpoint}}' "${project}_recordings")
  python3 scripts/recording.py complete "$(ls "$volume"/recording-*.jsonl | head -n 1)" --devices 2 --timeout 60 ||
    fail "compose: the logger did not get every forecast"
  podman-compose -p "$project" -f docker/compose.yaml down >"$out/compose-down.log" 2>&1
  volume=$(podman volume inspect --format '{{.Mountpoint}}' "${project}_pictures")
  echo "compose: $(find "$volume" -name '*.png' | wc -l) pictures, $(find "$volume" -name '*.mp4' | wc -l) videos"
  [ -n "$(find "$volume" -name '*.mp4' -size +1k)" ] || fail "compose: gazecast-viz wrote no video"
  podman volume rm "${project}_recordings" "${project}_pictures" >/dev/null
}
step "docker/compose.yaml with podman-compose: the demo" compose
step_summary
