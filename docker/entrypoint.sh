#!/bin/sh
# The image's entry point: runs its arguments after resolving the host names in the Fast DDS profile.
# Fast DDS 2.9.1 resolves a name in its XML profile (the Discovery Server's gazecast-discovery) once, when it
# loads the profile; a name that does not resolve at that moment leaves the participant without that locator
# for good, and it never discovers anyone. On a container network that moment is racy: the peer's container
# may not be registered yet, and podman's aardvark-dns drops lookups while it reloads for another container
# starting beside it. So every name is looked up here, retried for up to GAZECAST_RESOLVE_SECONDS (60), and
# the program gets a copy of the profile with the addresses written in. A name still unresolved is an error.
set -eu
profile=${FASTRTPS_DEFAULT_PROFILES_FILE:-}
if [ -n "$profile" ] && [ -r "$profile" ]; then
  # Names only: IPv4 and IPv6 addresses (interface white lists, locators written as addresses) stay as they are.
  names=$(sed -n 's:.*<address>[[:space:]]*\([^<[:space:]]*\)[[:space:]]*</address>.*:\1:p' "$profile" |
    grep -Ev '^([0-9.]+|.*:.*)$' | sort -u || true)
  if [ -n "$names" ]; then
    resolved=$(mktemp /tmp/gazecast-profile-XXXXXX)
    cp "$profile" "$resolved"
    deadline=$(($(date +%s) + ${GAZECAST_RESOLVE_SECONDS:-60}))
    for name in $names; do
      while ! address=$(getent ahostsv4 "$name" | awk 'NR == 1 { print $1 }') || [ -z "$address" ]; do
        if [ "$(date +%s)" -ge "$deadline" ]; then
          echo "gazecast-entrypoint: $name (in $profile) does not resolve after" \
            "${GAZECAST_RESOLVE_SECONDS:-60} s" >&2
          exit 1
        fi
        sleep 0.5
      done
      sed -i "s:<address>[[:space:]]*$name[[:space:]]*</address>:<address>$address</address>:" "$resolved"
      echo "gazecast-entrypoint: $name is $address" >&2
    done
    export FASTRTPS_DEFAULT_PROFILES_FILE="$resolved"
  fi
fi
exec "$@"
