// QoS profiles for the mapping tests, independent of the YAML file.
#ifndef HEXSWARM_TESTS_TRANSPORT_TEST_PROFILES_H_
#define HEXSWARM_TESTS_TRANSPORT_TEST_PROFILES_H_

#include "hexswarm/transport/qos_profile.h"

namespace hexswarm::testing {

inline QosProfile ReliableTransientLocal() {
  QosProfile p;
  p.reliability = Reliability::kReliable;
  p.durability = Durability::kTransientLocal;
  p.history = HistoryKind::kKeepLast;
  p.depth = 7;
  p.deadline_ms = 0;
  p.lifespan_ms = 2500;
  p.liveliness = LivelinessKind::kManualByTopic;
  p.liveliness_lease_ms = 3000;
  p.heartbeat_period_ms = 100;
  return p;
}

inline QosProfile BestEffortKeepAll() {
  QosProfile p;
  p.reliability = Reliability::kBestEffort;
  p.durability = Durability::kVolatile;
  p.history = HistoryKind::kKeepAll;
  p.deadline_ms = 40;
  p.liveliness = LivelinessKind::kAutomatic;
  return p;
}

}  // namespace hexswarm::testing

#endif  // HEXSWARM_TESTS_TRANSPORT_TEST_PROFILES_H_
