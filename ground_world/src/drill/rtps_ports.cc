#include "hexswarm/drill/rtps_ports.h"

#include "hexswarm/core/errors.h"

namespace hexswarm::drill {

std::string PortRange::ToNft() const {
  return std::to_string(first) + "-" + std::to_string(last);
}

PortRange DomainPorts(int domain) {
  if (domain < 0 || domain > kMaxDrillDomain) {
    throw ConfigError("domain", "'" + std::to_string(domain) + "'",
                      "0.." + std::to_string(kMaxDrillDomain) +
                          ", so that the domain's ports stay below the ephemeral range");
  }
  const int first = kRtpsPortBase + kRtpsDomainGain * domain;
  return {first, first + kRtpsDomainGain - 1};
}

int DiscoveryMulticastPort(int domain) { return DomainPorts(domain).first; }
int UserMulticastPort(int domain) { return DomainPorts(domain).first + 1; }
int DiscoveryUnicastPort(int domain, int participant) {
  return DomainPorts(domain).first + 10 + kRtpsParticipantGain * participant;
}
int UserUnicastPort(int domain, int participant) {
  return DomainPorts(domain).first + 11 + kRtpsParticipantGain * participant;
}

}  // namespace hexswarm::drill
