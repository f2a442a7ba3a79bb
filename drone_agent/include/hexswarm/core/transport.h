// The swarm transport: how one drone's messages reach the others. The core
// depends only on this interface; in-process, Fast DDS and Cyclone DDS are
// adapters behind it.
#ifndef HEXSWARM_CORE_TRANSPORT_H_
#define HEXSWARM_CORE_TRANSPORT_H_

#include <chrono>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "hexswarm/core/messages.h"

namespace hexswarm {

// A short-range neighbourhood: the zone a drone publishes in and the zones it
// listens to. Zones are a coarse filter; the exact radius is enforced by the
// receiver.
//
// The *_ahead zones are those the drone may publish in or listen to within
// the next few moves (near a zone border), beyond the current ones. Nothing
// is published or taken there; a transport whose endpoints must be
// discovered before they carry anything (DDS) sets them up now, so that the
// first message after a zone change does not wait for a late match.
struct Neighbourhood {
  Neighbourhood() = default;
  Neighbourhood(std::int32_t own, std::vector<std::int32_t> listen)
      : own_zone(own), listen_zones(std::move(listen)) {}

  std::int32_t own_zone = 0;
  std::vector<std::int32_t> listen_zones;
  std::vector<std::int32_t> publish_ahead;
  std::vector<std::int32_t> listen_ahead;
  friend bool operator==(const Neighbourhood& a, const Neighbourhood& b) {
    return a.own_zone == b.own_zone && a.listen_zones == b.listen_zones &&
           a.publish_ahead == b.publish_ahead && a.listen_ahead == b.listen_ahead;
  }
};

// One drone's endpoint. Publish* send; Take* return what arrived since the
// last call, in arrival order. Errors are hexswarm::TransportError.
class SwarmTransport {
 public:
  virtual ~SwarmTransport() = default;
  virtual void PublishMapDelta(const MapDelta& delta) = 0;
  virtual void PublishIntent(const Intent& intent) = 0;
  virtual std::vector<MapDelta> TakeMapDeltas() = 0;
  virtual std::vector<Intent> TakeIntents() = 0;
  // Blocks until a message may have arrived since the first Take* after the
  // previous wait, or `timeout` passed (may return early), and returns true.
  // A receiver that needs a given set of messages Takes, and waits here while
  // it is incomplete, instead of polling. Transports whose messages do not
  // arrive on their own (in-process: the bus delivers between steps) cannot
  // wait and return false at once.
  virtual bool WaitForMessages(std::chrono::nanoseconds timeout) {
    (void)timeout;
    return false;
  }
  // Moves this endpoint's short-range traffic to another neighbourhood.
  virtual void SetNeighbourhood(const Neighbourhood& hood) = 0;
  // "inprocess", "fastdds", "cyclonedds".
  virtual std::string Implementation() const = 0;
};

}  // namespace hexswarm

#endif  // HEXSWARM_CORE_TRANSPORT_H_
