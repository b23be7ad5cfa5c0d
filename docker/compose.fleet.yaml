# lanegeo as a fleet: a Fast DDS discovery server and two `lanegeo-service --fleet` shards,
# all from the one lanegeo image, on a bridge network of their own. Vehicles (plain ROS 2
# nodes, one namespace each: /car17/odometry, /car17/lane_markings -> /car17/georeferenced_pose)
# join as clients of the server; each vehicle is served by one shard (rendezvous hashing),
# and a shard's vehicles move to the other within ~2 s when it dies (README "Deploy",
# "A fleet"). The same topology, in network namespaces, is tests/netns/fleet-hosts.sh.
#
#   docker compose -f docker/compose.fleet.yaml up -d --build
#   docker compose -f docker/compose.fleet.yaml logs -f shard-a shard-b
#   docker compose -f docker/compose.fleet.yaml down
# podman-compose 1.0.3 (Debian 12; ignores `name`; its CNI bridge resolves no container
# names, so the shards get the server's address; dict-form `networks:` with ipv4_address
# is not supported by 1.0.3):
#   export LANEGEO_IMAGE=localhost/lanegeo
#   podman-compose -p lanegeo-fleet -f docker/compose.fleet.yaml up -d --no-build discovery
#   export LANEGEO_DISCOVERY_ADDRESS=$(podman inspect -f '{{range .NetworkSettings.Networks}}{{.IPAddress}}{{end}}' lanegeo-fleet_discovery_1)
#   podman-compose -p lanegeo-fleet -f docker/compose.fleet.yaml up -d --no-build shard-a shard-b
#   podman-compose -p lanegeo-fleet -f docker/compose.fleet.yaml down -t 20
#
# Discovery: no multicast. `discovery` runs fast-discovery-server (Debian fastdds-tools,
# copied into the image) as server 0 on port 11811. The shards get
# LANEGEO_DISCOVERY_SERVER=discovery:11811 (or LANEGEO_DISCOVERY_ADDRESS:11811): the entry
# point (docker/discovery-env.sh) resolves it and writes /etc/lanegeo/fastdds/discovery-super-client.xml with the
# server's and the container's addresses (UDPv4 on that interface, no shared memory).
# A shard must be a SUPER_CLIENT: it finds vehicles by their lane_markings writers, on
# topics it has no reader on yet, and a plain client only learns endpoints of its own
# topics. ROS_DISCOVERY_SERVER alone is not enough with Fast DDS 2.9 (it makes plain
# clients, and ROS_SUPER_CLIENT is new in Fast DDS 2.11.3 per its release notes).
# Vehicles and ROS 2 tools: on this network (networks: [lanegeo_fleet], external) with
# ROS_DISCOVERY_SERVER=<discovery's address>:11811 (a SIMPLE profile such as
# container-udp.xml becomes a client of it), or the lanegeo image with
# LANEGEO_DISCOVERY_SERVER=<discovery's address>:11811 and LANEGEO_DISCOVERY_ROLE=client
# (docker/compose-fleet-smoke.sh runs such a vehicle container). Tools that list
# every topic (ros2 topic list) must be super clients: a discovery-super-client.xml profile.
#
# Maps: every shard loads the same map (maps.startup in the config, or `lanegeo load-map`
# at the fleet's namespace, which each shard answers for itself): mount it at /maps.
# Health: the image's HEALTHCHECK asks for /lanegeo/status, which a --fleet shard does not
# publish (its vehicles' statuses are /<ns>/lanegeo/status): off here; watch /diagnostics
# (`lanegeo echo diagnostics`: shard_id, shards_live, vehicles per shard).

name: lanegeo-fleet

x-shard: &shard
  image: ${LANEGEO_IMAGE:-lanegeo:latest}
  # ENTRYPOINT: lanegeo-service --config /etc/lanegeo/lanegeo.yaml --domain $ROS_DOMAIN_ID
  command: ["--fleet"]
  depends_on: [discovery]
  volumes:
    - ${LANEGEO_MAPS:-maps}:/maps:ro
  networks: [fleet]
  restart: unless-stopped
  stop_grace_period: 20s
  healthcheck:
    disable: true

services:
  discovery:
    build:
      context: ..
      dockerfile: docker/Dockerfile
    image: ${LANEGEO_IMAGE:-lanegeo:latest}
    entrypoint: ["fast-discovery-server", "-i", "0", "-l", "0.0.0.0", "-p", "11811"]
    # SIGINT is its clean shutdown (SIGTERM kills it, exit 143).
    stop_signal: SIGINT
    networks: [fleet]
    restart: unless-stopped
    healthcheck:
      disable: true

  # Two shards of one image; each takes the shard id <container hostname>-<pid> (a restarted
  # container is a new shard: the old id's lease expires after service.fleet.shard_lease_s).
  shard-a:
    <<: *shard
    environment: &shard-environment
      ROS_DOMAIN_ID: ${ROS_DOMAIN_ID:-0}
      # Docker's network resolves the service name; podman's CNI bridge (Debian 12, no dnsname
      # plugin) does not: start `discovery` first and pass its address (see the top).
      LANEGEO_DISCOVERY_SERVER: ${LANEGEO_DISCOVERY_ADDRESS:-discovery}:11811
      LANEGEO_DISCOVERY_ROLE: super-client
  shard-b:
    <<: *shard
    environment: *shard-environment

networks:
  fleet:
    name: lanegeo_fleet
    driver: bridge

volumes:
  maps:
