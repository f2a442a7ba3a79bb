#include "hexswarm/node/discovery.h"

#include <sstream>

#include "hexswarm/core/errors.h"

namespace hexswarm {
namespace {

constexpr char kFlag[] = "discovery";
constexpr char kAllowed[] = "localhost, subnet or peers:HOST[,HOST...]";

void ReplaceAll(std::string* text, const std::string& from, const std::string& to) {
  for (std::size_t at = text->find(from); at != std::string::npos; at = text->find(from, at + to.size())) {
    text->replace(at, from.size(), to);
  }
}

bool ValidHost(const std::string& host) {
  if (host.empty() || host.size() > 253) return false;
  for (const char c : host) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '.' || c == '-';
    if (!ok) return false;
  }
  return true;
}

}  // namespace

const char kDiscoveryHelp[] =
    "localhost (this machine, the default) | subnet (multicast on the default route's "
    "interface) | peers:HOST,HOST (unicast to those hosts)";

Discovery ParseDiscovery(const std::string& text) {
  Discovery d;
  if (text.empty() || text == "localhost") return d;
  if (text == "subnet") {
    d.range = DiscoveryRange::kSubnet;
    return d;
  }
  const std::string prefix = "peers:";
  if (text.rfind(prefix, 0) != 0) throw ConfigError(kFlag, "'" + text + "'", kAllowed);
  d.range = DiscoveryRange::kPeers;
  std::stringstream list(text.substr(prefix.size()));
  for (std::string host; std::getline(list, host, ',');) {
    if (!ValidHost(host)) {
      throw ConfigError(kFlag, "'" + text + "'",
                        std::string(kAllowed) + "; '" + host + "' is not a host name or address");
    }
    d.peers.push_back(host);
  }
  if (d.peers.empty()) {
    throw ConfigError(kFlag, "'" + text + "'", std::string(kAllowed) + " with at least one host");
  }
  return d;
}

std::string DiscoveryText(const Discovery& discovery) {
  switch (discovery.range) {
    case DiscoveryRange::kLocalhost:
      return "localhost";
    case DiscoveryRange::kSubnet:
      return "subnet";
    case DiscoveryRange::kPeers:
      break;
  }
  std::string text = "peers:";
  for (std::size_t i = 0; i < discovery.peers.size(); ++i) {
    text += (i == 0 ? "" : ",") + discovery.peers[i];
  }
  return text;
}

const char* DiscoveryTemplateKind(DiscoveryRange range) {
  return range == DiscoveryRange::kPeers ? "peers" : "multicast";
}

std::string RenderDiscoveryTemplate(const std::string& text, const DiscoveryValues& values) {
  std::string out;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    ReplaceAll(&line, "@HOST@", values.host);
    ReplaceAll(&line, "@ADDRESS@", values.address);
    ReplaceAll(&line, "@PARTICIPANTS_PER_HOST@", std::to_string(values.participants_per_host));
    ReplaceAll(&line, "@MAX_PARTICIPANT_INDEX@", std::to_string(values.max_participant_index));
    if (line.find("@PEER@") != std::string::npos) {
      for (const std::string& peer : values.peers) {
        std::string copy = line;
        ReplaceAll(&copy, "@PEER@", peer);
        out += copy + "\n";
      }
      continue;
    }
    const auto at = line.find('@');
    if (at != std::string::npos) {
      const auto end = line.find('@', at + 1);
      if (end != std::string::npos && end > at + 1 &&
          line.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZ_", at + 1) == end) {
        throw ConfigError(kFlag, line.substr(at, end - at + 1),
                          "the placeholders @HOST@, @ADDRESS@, @PEER@, @PARTICIPANTS_PER_HOST@, "
                          "@MAX_PARTICIPANT_INDEX@ of a discovery template");
      }
    }
    out += line + "\n";
  }
  return out;
}

}  // namespace hexswarm
