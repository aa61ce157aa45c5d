# Shared by the deployment tests (scripts/test-containers.sh, scripts/test-multihost.sh); source it.
#   step NAME COMMAND...        runs COMMAND, prints how long it took, remembers it for step_summary
#   step_summary                the table of every step's time
#   fail MESSAGE                prints MESSAGE and exits 1
#   number_before WORD FILE     the number in the last "<number> WORD" of FILE ("174 forecasts" -> 174)
#   stop_pid PID [SECONDS]      SIGINT, then SIGKILL after SECONDS (default 15); returns PID's exit code
#   wait_pid PID SECONDS        waits for PID to end by itself (SIGKILL after SECONDS); returns its exit code
STEP_NAMES=()
STEP_MS=()

seconds() {  # milliseconds -> "12.3"
  printf '%d.%d' $(($1 / 1000)) $((($1 % 1000) / 100))
}

step() {
  local name=$1 start
  shift
  echo "== $name"
  start=$(date +%s%3N)
  "$@"
  STEP_NAMES+=("$name")
  STEP_MS+=($(($(date +%s%3N) - start)))
  echo "== $name: $(seconds "${STEP_MS[-1]}") s"
}

step_summary() {
  local i total=0
  echo "== step times"
  for i in "${!STEP_NAMES[@]}"; do
    printf '  %8s s  %s\n' "$(seconds "${STEP_MS[$i]}")" "${STEP_NAMES[$i]}"
    total=$((total + STEP_MS[i]))
  done
  printf '  %8s s  total\n' "$(seconds "$total")"
}

fail() {
  echo "FAIL: $*" >&2
  exit 1
}

number_before() {
  grep -oE "[0-9]+ $1" "$2" | tail -n 1 | cut -d' ' -f1
}

wait_pid() {
  local pid=$1 seconds=$2 waited=0
  while kill -0 "$pid" 2>/dev/null && [ "$waited" -lt $((seconds * 10)) ]; do
    sleep 0.1
    waited=$((waited + 1))
  done
  kill -0 "$pid" 2>/dev/null && kill -KILL "$pid" 2>/dev/null
  local rc=0
  wait "$pid" || rc=$?
  return "$rc"
}

stop_pid() {
  kill -INT "$1" 2>/dev/null || true
  wait_pid "$1" "${2:-15}"
}
