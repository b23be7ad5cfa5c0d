# lanegeo with Docker Compose (or podman-compose): the service, and a one-shot demo replay.
#
#   docker compose -f docker/compose.yaml up -d --build          # build + start the service
#   docker compose -f docker/compose.yaml --profile demo run --rm demo   # the demo, once
#   docker compose -f docker/compose.yaml logs -f lanegeo
#   docker compose -f docker/compose.yaml down                   # SIGTERM: clean drain
#
# podman-compose 1.0.3 (Debian 12) ignores `profiles`, `name` and `stop_grace_period`:
#   podman-compose -p lanegeo -f docker/compose.yaml up -d --no-build lanegeo
#   podman-compose -p lanegeo -f docker/compose.yaml run --rm --no-deps -T demo
#   podman-compose -p lanegeo -f docker/compose.yaml down -t 20
# docker/compose-smoke.sh (called by docker/smoke-test.sh) runs this file unchanged that way,
# inside a network namespace of its own.
#
# Maps: the service may load maps only from /maps (maps.allowed_dirs of
# config/lanegeo.yaml). LANEGEO_MAPS chooses what is mounted there: a host directory
# (LANEGEO_MAPS=/srv/maps, mounted read-only into the service) or, by default, the named
# volume "maps" that the demo fills with its generated town-rural map.
#
# DDS between containers (what works, and why):
# - UDP only. Both containers use /etc/lanegeo/fastdds/container-udp.xml (docker/fastdds/):
#   UDPv4 on the container's interfaces, no shared-memory transport. Fast DDS shared memory
#   works only between participants that share /dev/shm (ipc: host, or ipc: "service:x")
#   AND run as the same uid, and a container's default 64 MiB /dev/shm is too small for
#   several participants' segments plus large LaneMarkingArray samples. If you do want
#   it (one host, same uid 10001 everywhere): ipc: host on every container, shm_size: 1gb,
#   and a profile with the SHM transport.
# - Discovery: SIMPLE (multicast 239.255.0.1) on the user-defined bridge network "dds"
#   below; every container on that network sees every other. Where multicast is not
#   allowed (Kubernetes, several hosts), run a discovery server (README "Deploy":
#   `fastdds discovery -i 0` and ROS_DISCOVERY_SERVER=<host>:11811 on every participant; a
#   --fleet shard needs a super-client profile instead: docker/compose.fleet.yaml).
# - ROS_DOMAIN_ID: one value for the service, the demo and your ROS 2 nodes (0 unless you
#   set it); different domains do not see each other. lanegeo-service and the health
#   check take it from the environment (docker/entrypoint.sh, docker/healthcheck.sh).
# - A ROS 2 container on this host sees the topics when it is on the "dds" network
#   (networks: [lanegeo_dds], external) with the same ROS_DOMAIN_ID and
#   RMW_IMPLEMENTATION=rmw_fastrtps_cpp (or any RMW: the wire protocol is standard RTPS)
#   and FASTRTPS_DEFAULT_PROFILES_FILE pointing at a copy of container-udp.xml. Without
#   a profile, stock Fast DDS also offers shared memory; peers on a bridge network have
#   different addresses and normally fall back to UDP, but only a UDP-only profile on
#   both sides makes that certain (a half-working shared memory path loses data silently).
#   Then: ros2 topic echo /georeferenced_pose, ros2 service call /load_map
#   lanegeo_msgs/srv/LoadMap "{map_url: /maps/...}" (lanegeo_msgs from idl/ros2/).
# - Host networking instead (network_mode: host on every container): the loopback profile
#   (/etc/lanegeo/fastdds/loopback.xml, the image's default) keeps all DDS traffic on
#   127.0.0.1 and ROS 2 nodes on the host use FASTRTPS_DEFAULT_PROFILES_FILE=
#   config/fastdds/loopback.xml. docker/smoke-test.sh runs the image this way before it
#   runs this file (docker/compose-smoke.sh).

name: lanegeo

x-dds-environment: &dds-environment
  ROS_DOMAIN_ID: ${ROS_DOMAIN_ID:-0}
  LANEGEO_DDS_PROFILE: /etc/lanegeo/fastdds/container-udp.xml

services:
  lanegeo:
    build:
      context: ..
      dockerfile: docker/Dockerfile
    image: ${LANEGEO_IMAGE:-lanegeo:latest}
    # ENTRYPOINT: lanegeo-service --config /etc/lanegeo/lanegeo.yaml --domain $ROS_DOMAIN_ID
    environment: *dds-environment
    volumes:
      - ${LANEGEO_MAPS:-maps}:/maps:ro
    networks: [dds]
    restart: unless-stopped
    # SIGTERM drains the worker and deletes the DDS entities before exiting 0.
    stop_grace_period: 20s
    # HEALTHCHECK from the image: `lanegeo status` on lanegeo/status (unhealthy when LOST
    # or silent for 5 s).

  demo:
    profiles: [demo]
    image: ${LANEGEO_IMAGE:-lanegeo:latest}
    depends_on:
      lanegeo:
        condition: service_started
    environment: *dds-environment
    volumes:
      - ${LANEGEO_MAPS:-maps}:/maps
    networks: [dds]
    # Simulates the town-rural drive into /maps/demo/town-rural, asks the service to load
    # its map, replays it closed-loop, prints ATE/RPE and fails when ATE exceeds the bound.
    entrypoint: ["lanegeo-demo"]
    command: ["/maps/demo"]
    restart: "no"

networks:
  dds:
    name: lanegeo_dds
    driver: bridge

volumes:
  maps:
