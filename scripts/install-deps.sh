#!/usr/bin/env bash
# Installs every Debian package gazecast needs: the one list, used by the README, .ci/run and the Dockerfile.
# scripts/install-deps.sh               build, test and run gazecast
# scripts/install-deps.sh --deployment  also what the deployment tests need (scripts/test-containers.sh,
#                                       scripts/test-multihost.sh): podman with runc, debootstrap, iproute2, nftables
# scripts/install-deps.sh --fuzzing     also clang and libFuzzer (scripts/fuzz.sh)
# scripts/install-deps.sh --stress      also stress (scripts/stress-dds-tests.sh)
# scripts/install-deps.sh --pytorch     also PyTorch for the PyTorch peer (bench/pytorch_peer.py)
# scripts/install-deps.sh --profiling   also heaptrack (bench/allocation_sites.sh)
set -euo pipefail

# file: cpack -G DEB reads the programs' shared libraries with it (dpkg-shlibdeps).
packages=(
  build-essential cmake ninja-build pkg-config clang-format file openssl
  libeigen3-dev nlohmann-json3-dev libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libopencv-dev
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools
  cyclonedds-dev cyclonedds-tools
  rosidl-tools python3-catkin-pkg python3-empy
)
# Deployment tests only (not in the image): podman with runc (docker/containers.conf) and its
# network stack, debootstrap for the base image, namespaces, veth, tc and nftables for the multi-host test,
# python3 for their latency numbers.
deployment=(
  podman runc podman-compose netavark aardvark-dns iptables catatonit debootstrap
  iproute2 nftables python3
)
# Fuzzing only (scripts/fuzz.sh): clang with libFuzzer.
fuzzing=(clang-14 libclang-rt-14-dev)
pytorch=(python3-torch)
for option in "$@"; do
  case "$option" in
    --deployment) packages+=("${deployment[@]}") ;;
    --fuzzing) packages+=("${fuzzing[@]}") ;;
    --stress) packages+=(stress) ;;
    --pytorch) packages+=("${pytorch[@]}") ;;
    --profiling) packages+=(heaptrack) ;;
    *) echo "install-deps.sh: unknown option $option (--deployment, --fuzzing, --stress, --pytorch, --profiling)" >&2; exit 2 ;;
  esac
done

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
