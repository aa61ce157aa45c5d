# The live demo across containers, one program each, on one user-defined network (docs/deployment.md):
#   podman build -f docker/Dockerfile -t localhost/gazecast .      (docker/make-base-image.sh first where no
#                                                                  registry is reachable; see the docs)
#   podman-compose -f docker/compose.yaml up -d      or   docker compose -f docker/compose.yaml up -d
#   ... the player plays 3 synthetic grasp trials on each of 2 devices and exits; then:
#   podman-compose -f docker/compose.yaml logs robot;   ... down   (the logger and viz finish their files)
# Recordings land in the volume "recordings", pictures and videos in "pictures".
# DDS goes over UDP on the network (gazecast_qos_udp.xml: multicast discovery). Where the network has no
# multicast: GAZECAST_QOS=gazecast_qos_discovery.xml, and every participant finds the others through the
# Fast DDS Discovery Server in the "gazecast-discovery" service.
name: gazecast

x-gazecast: &gazecast
  image: ${GAZECAST_IMAGE:-localhost/gazecast:latest}
  networks: [dds]
  restart: unless-stopped
x-qos: &qos
  FASTRTPS_DEFAULT_PROFILES_FILE: /opt/gazecast/share/gazecast/config/${GAZECAST_QOS:-gazecast_qos_udp.xml}

services:
  # The Fast DDS Discovery Server (server id 0, port 11811), found by its service name; idle unless the
  # discovery profile is chosen. Its own transport is always the plain UDP one.
  gazecast-discovery:
    <<: *gazecast
    environment:
      FASTRTPS_DEFAULT_PROFILES_FILE: /opt/gazecast/share/gazecast/config/gazecast_qos_udp.xml
    command: ["fastdds", "discovery", "-i", "0", "-p", "11811"]

  server:
    <<: *gazecast
    environment: *qos
    depends_on: [gazecast-discovery]
    command: ["gazecast-server", "--config", "/opt/gazecast/share/gazecast/config/server.json",
              "--domain", "${GAZECAST_DOMAIN:-0}"]
    # Healthy while a status of at most 3 s ago arrives over DDS (the server publishes one a second). A
    # health check is exec'd, not started through the image's entry point, so it names it to get the
    # profile's host names resolved with retries (docker/entrypoint.sh).
    healthcheck:
      test: ["CMD", "gazecast-entrypoint", "gazecast-status-probe", "--domain", "${GAZECAST_DOMAIN:-0}",
             "--timeout", "8", "--max-age", "3"]
      interval: 15s
      timeout: 10s
      retries: 3
      start_period: 30s

  robot:
    <<: *gazecast
    environment: *qos
    depends_on: [server]
    command: ["gazecast-robot", "--domain", "${GAZECAST_DOMAIN:-0}"]

  logger:
    <<: *gazecast
    environment: *qos
    depends_on: [server]
    # A new file at every start, so that a restart does not overwrite the last recording.
    command: ["sh", "-c", "exec gazecast-logger --domain ${GAZECAST_DOMAIN:-0}
              --out recordings/recording-$$(date +%Y%m%d-%H%M%S).jsonl"]
    volumes: ["recordings:/var/lib/gazecast/recordings"]

  viz:
    <<: *gazecast
    environment: *qos
    depends_on: [server]
    command: ["gazecast-viz", "--domain", "${GAZECAST_DOMAIN:-0}", "--out", "pictures", "--every", "2"]
    volumes: ["pictures:/var/lib/gazecast/pictures"]

  # The sensors: synthetic subjects played in real time as 2 pairs of glasses; waits for the server, logger
  # and viz to subscribe, plays, exits.
  player:
    <<: *gazecast
    environment: *qos
    depends_on:
      server: {condition: service_healthy}
      logger: {condition: service_started}
      viz: {condition: service_started}
    command: ["gazecast-player", "--domain", "${GAZECAST_DOMAIN:-0}", "--synth-subjects", "2", "--seed", "7",
              "--devices", "2", "--trials", "3", "--readers", "3", "--wait-for-server", "60"]
    restart: "no"

networks:
  dds:

volumes:
  recordings:
  pictures:
