#!/usr/bin/env bash
# Makes a Debian 12 (bookworm) base image with debootstrap and imports it into podman, for machines that
# reach a Debian mirror but no container registry. Build gazecast on it with
#   podman build --build-arg BASE_IMAGE=localhost/gazecast-base:bookworm -f docker/Dockerfile .
# Usage: docker/make-base-image.sh [IMAGE]   (default localhost/gazecast-base:bookworm; kept if it exists)
# Mirror: $DEBIAN_MIRROR, else the one this machine's apt uses, else http://deb.debian.org/debian.
# Like debian:bookworm-slim: minbase, no docs, man pages or locales, no apt lists left in the image.
set -euo pipefail
cd "$(dirname "$0")/.."
image=${1:-localhost/gazecast-base:bookworm}
export CONTAINERS_CONF=${CONTAINERS_CONF:-$PWD/docker/containers.conf}

if podman image exists "$image"; then
  echo "make-base-image: $image exists"
  exit 0
fi

# The mirror apt uses here (deb822 .sources or one-line .list), so the image gets the packages this machine can.
mirror=${DEBIAN_MIRROR:-$(grep -hoE '^URIs: *http[^ ]*/debian/?$|^deb +http[^ ]*/debian/? ' \
  /etc/apt/sources.list /etc/apt/sources.list.d/* 2>/dev/null | head -n 1 | grep -oE 'http[^ ]*' || true)}
mirror=${mirror:-http://deb.debian.org/debian}
mirror=${mirror%/}
security=${DEBIAN_SECURITY_MIRROR:-${mirror%/debian}/debian-security}
command -v debootstrap >/dev/null || {
  echo "make-base-image: installing debootstrap"
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends debootstrap
}

root=$(mktemp -d /var/tmp/gazecast-rootfs.XXXXXX)
trap 'rm -rf "$root"' EXIT
echo "make-base-image: debootstrap bookworm from $mirror"
nice -n 19 debootstrap --variant=minbase bookworm "$root" "$mirror" >"$root.log" 2>&1 || {
  tail -n 30 "$root.log"
  exit 1
}
rm -f "$root.log"

cat >"$root/etc/apt/sources.list" <<SOURCES
deb $mirror bookworm main
deb $mirror bookworm-updates main
deb $security bookworm-security main
SOURCES
cat >"$root/etc/dpkg/dpkg.cfg.d/excludes" <<'EXCLUDES'
path-exclude /usr/share/doc/*
path-include /usr/share/doc/*/copyright
path-exclude /usr/share/man/*
path-exclude /usr/share/info/*
path-exclude /usr/share/locale/*
path-include /usr/share/locale/locale.alias
EXCLUDES
cat >"$root/etc/apt/apt.conf.d/docker-clean" <<'CLEAN'
DPkg::Post-Invoke { "rm -f /var/cache/apt/archives/*.deb /var/cache/apt/archives/partial/*.deb || true"; };
APT::Update::Post-Invoke { "rm -f /var/cache/apt/archives/*.deb /var/cache/apt/archives/partial/*.deb || true"; };
Dir::Cache::pkgcache ""; Dir::Cache::srcpkgcache "";
CLEAN
echo 'APT::Install-Recommends "false";' >"$root/etc/apt/apt.conf.d/90no-recommends"
find "$root/usr/share/doc" -mindepth 2 ! -name copyright -delete 2>/dev/null || true
rm -rf "$root"/usr/share/man/* "$root"/usr/share/info/* "$root"/var/lib/apt/lists/* "$root"/var/cache/apt/*.bin \
  "$root"/var/cache/apt/archives/*.deb "$root"/var/log/*.log "$root"/tmp/*

echo "make-base-image: importing as $image"
tar -C "$root" --numeric-owner -c . | podman import -q --change 'CMD ["/bin/bash"]' - "$image" >/dev/null
echo "make-base-image: $image, $(podman image inspect --format '{{.Size}}' "$image" | numfmt --to=iec)"
