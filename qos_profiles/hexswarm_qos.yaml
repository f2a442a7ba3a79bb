# hexswarm's DDS QoS: the one source of truth for endpoint QoS, domain ids and
# partition names, for both vendors. Loaded and validated by
# hexswarm::LoadQosProfiles (unknown keys and bad values are refused); mapped
# onto Fast DDS and Cyclone DDS QoS by the adapters. Transports and discovery
# are in the vendor files beside this one. Reasons: README.md.
#
# Every profile gives every key. Durations are in milliseconds, 0 = infinite.
# Allowed values:
#   reliability: best_effort | reliable
#   durability:  volatile | transient_local
#   history:     keep_last | keep_all   (depth: keep_last depth, >= 1)
#   liveliness:  automatic | manual_by_participant | manual_by_topic
#   partition:   zone (map_delta only) | global

version: 1

domains:            # each < 230 (RTPS port mapping); three distinct domains
  short_range: 10   # map deltas, one partition per zone
  long_range: 11    # intents
  control: 12       # world <-> agents

partitions:
  zone_prefix: "zone_"   # a zone's partition: zone_<zone>
  global: "hexswarm"     # every other topic; give a run its own to isolate it

profiles:
  map_delta:
    reliability: reliable
    durability: transient_local
    history: keep_last
    depth: 64
    deadline_ms: 0
    lifespan_ms: 0
    liveliness: automatic
    liveliness_lease_ms: 0
    heartbeat_period_ms: 100
    partition: zone
  intent:
    reliability: reliable
    durability: transient_local
    history: keep_last
    depth: 16
    deadline_ms: 0
    lifespan_ms: 0
    liveliness: automatic
    liveliness_lease_ms: 0
    heartbeat_period_ms: 100
    partition: global
  tick:
    reliability: reliable
    durability: transient_local
    history: keep_last
    depth: 4
    deadline_ms: 0
    lifespan_ms: 0
    liveliness: automatic
    liveliness_lease_ms: 0
    heartbeat_period_ms: 100
    partition: global
  observation:
    reliability: reliable
    durability: transient_local
    history: keep_last
    depth: 4
    deadline_ms: 0
    lifespan_ms: 0
    liveliness: automatic
    liveliness_lease_ms: 0
    heartbeat_period_ms: 100
    partition: global
  move:
    reliability: reliable
    durability: transient_local
    history: keep_last
    depth: 16
    deadline_ms: 0
    lifespan_ms: 0
    liveliness: automatic
    liveliness_lease_ms: 0
    heartbeat_period_ms: 100
    partition: global
  heartbeat:
    reliability: reliable
    durability: transient_local
    history: keep_last
    depth: 1
    deadline_ms: 0
    lifespan_ms: 0
    liveliness: automatic
    liveliness_lease_ms: 5000
    heartbeat_period_ms: 100
    partition: global
