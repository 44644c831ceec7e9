# The mapcomm pair on one host: the Actor (rover) and the Sensor (drone) in two containers,
# talking over Fast DDS, running the default scenario. docs/deployment.md has the details.
#
#   docker compose up        (or docker-compose up; add --build after a source change)
#   cat results/compose/summary.json          the Actor's results ("reached_goal": true)
#   ls results/compose/sensor/                the Sensor's
#
# Networking: a network of its own with fixed addresses, and the two-host profile
# (config/dds/two-host.xml, the one tests/integration/two_namespaces.sh uses across two network
# namespaces): UDPv4 only, no shared memory (each container has its own IPC namespace and
# /dev/shm, across which Fast DDS's shared-memory transport never matches). Each side also gets
# the other's address as an initial peer (MAPCOMM_DDS_PEERS takes IPv4 addresses only, hence the
# fixed addresses), so discovery does not depend on multicast. DDS traffic stays on this
# network's bridge.
#
# Settings, from the environment or an .env file beside this file (defaults after ":-"):
#   MAPCOMM_DDS_DOMAIN     DDS domain id, 0..232
#   MAPCOMM_DDS_PROFILE    profile file inside the image (config/dds/*.xml; the loopback and SHM
#                          profiles cannot cross between two containers on this network)
#   MAPCOMM_SCENARIO       scenario file, relative to /opt/mapcomm (laid out as the repository)
#   MAPCOMM_FRAMEWORK      as (abstraction selection) or fi (full information)
#   MAPCOMM_SEED           random seed
#   MAPCOMM_HANDSHAKE_TIMEOUT  seconds each side waits for the other at start-up
#   MAPCOMM_SUBNET, MAPCOMM_ACTOR_IP, MAPCOMM_SENSOR_IP   change them together if the subnet
#                          is taken on this host
#   MAPCOMM_IMAGE          image name (built from docker/Dockerfile)

x-mapcomm-service: &mapcomm-service
  image: ${MAPCOMM_IMAGE:-mapcomm:latest}
  build:
    context: .
    dockerfile: docker/Dockerfile
  working_dir: /opt/mapcomm
  volumes:
    - ./scenarios:/opt/mapcomm/scenarios:ro
    - ./results/compose:/opt/mapcomm/results/compose
  restart: "no"
  stop_grace_period: 20s

services:
  actor:
    <<: *mapcomm-service
    command:
      - mapcomm-actor
      - --scenario=${MAPCOMM_SCENARIO:-scenarios/mars/scenario.yaml}
      - --framework=${MAPCOMM_FRAMEWORK:-as}
      - --seed=${MAPCOMM_SEED:-1}
      - --handshake-timeout=${MAPCOMM_HANDSHAKE_TIMEOUT:-60}
      - --out=results/compose
    environment:
      MAPCOMM_DDS_DOMAIN: ${MAPCOMM_DDS_DOMAIN:-0}
      MAPCOMM_DDS_PROFILE: ${MAPCOMM_DDS_PROFILE:-config/dds/two-host.xml}
      MAPCOMM_DDS_PEERS: ${MAPCOMM_SENSOR_IP:-172.28.77.11}
    networks:
      mapcomm:
        ipv4_address: ${MAPCOMM_ACTOR_IP:-172.28.77.10}

  sensor:
    <<: *mapcomm-service
    command:
      - mapcomm-sensor
      - --scenario=${MAPCOMM_SCENARIO:-scenarios/mars/scenario.yaml}
      - --framework=${MAPCOMM_FRAMEWORK:-as}
      - --seed=${MAPCOMM_SEED:-1}
      - --handshake-timeout=${MAPCOMM_HANDSHAKE_TIMEOUT:-60}
      - --out=results/compose/sensor
    environment:
      MAPCOMM_DDS_DOMAIN: ${MAPCOMM_DDS_DOMAIN:-0}
      MAPCOMM_DDS_PROFILE: ${MAPCOMM_DDS_PROFILE:-config/dds/two-host.xml}
      MAPCOMM_DDS_PEERS: ${MAPCOMM_ACTOR_IP:-172.28.77.10}
    networks:
      mapcomm:
        ipv4_address: ${MAPCOMM_SENSOR_IP:-172.28.77.11}

networks:
  mapcomm:
    driver: bridge
    ipam:
      config:
        - subnet: ${MAPCOMM_SUBNET:-172.28.77.0/24}
