// The UDP ports of a DDS domain, from the RTPS 2.x port mapping both vendors
// use by default: PB + DG * domain + offset, with PB = 7400, DG = 250 and the
// offsets d0 = 0 (discovery multicast), d2 = 1 (user multicast), d1 = 10 +
// PG * participant (discovery unicast), d3 = 11 + PG * participant (user
// unicast), PG = 2. Every port a participant of `domain` listens on lies in
// [7400 + 250 * domain, 7400 + 250 * domain + 249] (up to 119 participants per
// host), so a drill cuts one domain by that range. Senders use ephemeral
// source ports (32768-60999 here): domain ids must stay below 101 so that a
// domain's range never overlaps them (DomainPorts refuses more).
#ifndef HEXSWARM_DRILL_RTPS_PORTS_H_
#define HEXSWARM_DRILL_RTPS_PORTS_H_

#include <string>

namespace hexswarm::drill {

inline constexpr int kRtpsPortBase = 7400;
inline constexpr int kRtpsDomainGain = 250;
inline constexpr int kRtpsParticipantGain = 2;
inline constexpr int kMaxDrillDomain = 100;

struct PortRange {
  int first = 0;
  int last = 0;
  // "first-last", as nftables writes a range.
  std::string ToNft() const;
};

// Throws ConfigError for a domain outside [0, kMaxDrillDomain].
PortRange DomainPorts(int domain);
int DiscoveryMulticastPort(int domain);
int DiscoveryUnicastPort(int domain, int participant);
int UserMulticastPort(int domain);
int UserUnicastPort(int domain, int participant);

}  // namespace hexswarm::drill

#endif  // HEXSWARM_DRILL_RTPS_PORTS_H_
