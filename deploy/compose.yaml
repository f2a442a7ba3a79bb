# A world and N agents in containers, one vendor per service (podman-compose
# or docker compose; docker compose names containers <project>-world-1).
# Build the image first, then run:
#   podman build -f deploy/Containerfile -t hexswarm .
#   podman-compose -f deploy/compose.yaml up -d && podman wait <project>_world_1 && podman logs <project>_world_1
# (not --abort-on-container-exit: an agent leaving a moment before the world
# would get the world stopped mid-exit).
# Add agents by copying a service (ids 0 .. drones-1; the scenario flags of
# every service must agree). The world prints the run's JSON metrics.
#
# DDS in containers (docs/DRILLS.md): the QoS dir baked into the image,
# /usr/local/share/hexswarm/qos_container (deploy/container_qos/), is UDP
# only (no shared memory across containers), lets each vendor use the
# container's one interface, discovers by multicast on the network (Cyclone:
# multicast for discovery only) and keeps Cyclone's participant index on
# auto, so domains 10, 11, 12 use UDP ports 9900-10649 (7400 + 250 * domain +
# ...). The network has a default route, which multicast needs; on an
# `internal: true` network add a 224.0.0.0/4 route in each container.

networks:
  swarm: {}

services:
  world:
    image: localhost/hexswarm:latest
    entrypoint: ["/usr/local/bin/ground_world", "world", "--dds", "cyclonedds", "--mode", "realtime", "--rate", "5", "--timeout", "120", "--qos-dir", "/usr/local/share/hexswarm/qos_container", "--json", "--drones", "4", "--width", "16", "--height", "16", "--seed", "3"]
    networks: [swarm]
  a0:
    image: localhost/hexswarm:latest
    entrypoint: ["/usr/local/bin/drone_agent", "--id", "0", "--dds", "fastdds", "--mode", "realtime", "--qos-dir", "/usr/local/share/hexswarm/qos_container", "--drones", "4", "--width", "16", "--height", "16", "--seed", "3"]
    networks: [swarm]
  a1:
    image: localhost/hexswarm:latest
    entrypoint: ["/usr/local/bin/drone_agent", "--id", "1", "--dds", "cyclonedds", "--mode", "realtime", "--qos-dir", "/usr/local/share/hexswarm/qos_container", "--drones", "4", "--width", "16", "--height", "16", "--seed", "3"]
    networks: [swarm]
  a2:
    image: localhost/hexswarm:latest
    entrypoint: ["/usr/local/bin/drone_agent", "--id", "2", "--dds", "fastdds", "--mode", "realtime", "--qos-dir", "/usr/local/share/hexswarm/qos_container", "--drones", "4", "--width", "16", "--height", "16", "--seed", "3"]
    networks: [swarm]
  a3:
    image: localhost/hexswarm:latest
    entrypoint: ["/usr/local/bin/drone_agent", "--id", "3", "--dds", "cyclonedds", "--mode", "realtime", "--qos-dir", "/usr/local/share/hexswarm/qos_container", "--drones", "4", "--width", "16", "--height", "16", "--seed", "3"]
    networks: [swarm]
