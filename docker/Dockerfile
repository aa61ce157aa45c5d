# gazecast in two stages (docs/deployment.md). From the repository root:
#   podman build -f docker/Dockerfile -t localhost/gazecast .         (or docker build; same file)
# build:   the project's one package list, a Release build of what is installed, cmake --install to
#          /opt/gazecast, the examples built against that install (the health check is one of them), and the
#          Debian packages, whose declared dependencies are the runtime stage's package list.
# runtime: the base image, the shared libraries the programs need and nothing else (plus fastdds-tools for a
#          Discovery Server), the installed prefix, a non-root user. QoS: UDP on the container network.
ARG BASE_IMAGE=debian:bookworm-slim

FROM ${BASE_IMAGE} AS build
ARG JOBS=2
WORKDIR /src
COPY scripts/install-deps.sh scripts/
# fastddsgen pulls in Java, whose post-install script fails where slim images dropped /usr/share/man/man1.
RUN mkdir -p /usr/share/man/man1 && scripts/install-deps.sh && rm -rf /var/lib/apt/lists/*
COPY . .
RUN cmake -S . -B /build -G Ninja -DCMAKE_BUILD_TYPE=Release -DGAZECAST_BUILD_TESTS=OFF >/dev/null \
 && cmake --build /build -j "${JOBS}" --target gazecast_installed \
 && cmake --install /build --prefix /opt/gazecast \
 && cmake -S examples -B /build/examples -G Ninja -DCMAKE_PREFIX_PATH=/opt/gazecast >/dev/null \
 && cmake --build /build/examples -j "${JOBS}" \
 && cmake --install /build/examples --prefix /opt/gazecast \
 && (cd /build && cpack -G DEB -B /packages >/dev/null) \
 && dpkg-deb --field /packages/gazecast_*.deb Depends | tr ',' '\n' | sed 's/(.*)//; s/|.*//; s/ //g' \
      >/packages/runtime-packages \
 && echo "runtime packages: $(tr '\n' ' ' </packages/runtime-packages)"

FROM ${BASE_IMAGE} AS runtime
COPY --from=build /packages/runtime-packages /tmp/runtime-packages
RUN apt-get update -qq \
 && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
      $(cat /tmp/runtime-packages) fastdds-tools >/dev/null \
 && rm -rf /var/lib/apt/lists/* /var/cache/apt/archives/*.deb /tmp/runtime-packages
# Recordings and pictures go to volumes mounted on these folders, which the user owns.
RUN groupadd --system --gid 10001 gazecast \
 && useradd --system --uid 10001 --gid gazecast --home-dir /var/lib/gazecast --create-home gazecast \
 && install -d -o gazecast -g gazecast /var/lib/gazecast/recordings /var/lib/gazecast/pictures
COPY --from=build /opt/gazecast /opt/gazecast
COPY docker/entrypoint.sh /usr/local/bin/gazecast-entrypoint
ENV PATH=/opt/gazecast/bin:/usr/local/bin:/usr/bin:/bin \
    FASTRTPS_DEFAULT_PROFILES_FILE=/opt/gazecast/share/gazecast/config/gazecast_qos_udp.xml
USER gazecast
WORKDIR /var/lib/gazecast
ENTRYPOINT ["gazecast-entrypoint"]
CMD ["gazecast-server", "--config", "/opt/gazecast/share/gazecast/config/server.json"]
