// What --discovery reads off the machine: routes and interface addresses,
// and the rendered vendor files it writes under $TMPDIR.
#include <arpa/inet.h>
#include <ifaddrs.h>
#include <net/if.h>
#include <netdb.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "hexswarm/core/errors.h"
#include "hexswarm/node/discovery.h"
#include "hexswarm/transport/vendor_registry.h"

namespace hexswarm {
namespace {

constexpr char kFlag[] = "discovery";

std::string Ipv4Text(const in_addr& a) {
  char buf[INET_ADDRSTRLEN] = {};
  inet_ntop(AF_INET, &a, buf, sizeof(buf));
  return buf;
}

std::string InterfaceAddress(const std::string& name) {
  ifaddrs* list = nullptr;
  if (getifaddrs(&list) != 0) return "";
  std::string found;
  for (ifaddrs* i = list; i != nullptr && found.empty(); i = i->ifa_next) {
    if (i->ifa_addr == nullptr || i->ifa_addr->sa_family != AF_INET) continue;
    if (name == i->ifa_name) found = Ipv4Text(reinterpret_cast<sockaddr_in*>(i->ifa_addr)->sin_addr);
  }
  freeifaddrs(list);
  return found;
}

std::uint64_t Fnv1a(const std::string& text) {
  std::uint64_t h = 1469598103934665603ULL;
  for (const unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  return h;
}

std::string ReadFile(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(kFlag, path.string(), "a readable discovery template");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Written once under a name of its content; a temporary file renamed into
// place, so that processes starting together never read half a file.
std::string WriteShared(const std::string& file, const std::string& text) {
  const char* tmp = std::getenv("TMPDIR");
  const std::filesystem::path root =
      std::filesystem::path(tmp != nullptr && *tmp != '\0' ? tmp : "/tmp") /
      ("hexswarm-discovery-" + std::to_string(geteuid()));
  char hash[17];
  std::snprintf(hash, sizeof(hash), "%016llx", static_cast<unsigned long long>(Fnv1a(file + text)));
  const std::filesystem::path dir = root / hash;
  const std::filesystem::path path = dir / file;
  if (std::filesystem::exists(path)) return path.string();
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  const std::filesystem::path part = dir / (file + ".part" + std::to_string(getpid()));
  {
    std::ofstream out(part);
    out << text;
    if (!out) throw ConfigError(kFlag, dir.string(), "a writable folder for the rendered DDS files (set TMPDIR)");
  }
  std::filesystem::rename(part, path, ec);
  if (ec) throw ConfigError(kFlag, path.string(), "a writable file (" + ec.message() + ")");
  return path.string();
}

}  // namespace

std::string DefaultRouteAddress() {
  std::ifstream routes("/proc/net/route");
  std::string line;
  std::getline(routes, line);  // the header
  while (std::getline(routes, line)) {
    std::istringstream fields(line);
    std::string iface, destination, gateway, flags;
    fields >> iface >> destination >> gateway >> flags;
    if (destination != "00000000") continue;
    const std::string address = InterfaceAddress(iface);
    if (address.empty()) {
      throw ConfigError(kFlag, "subnet", "a default route whose interface (" + iface +
                                             ") has an IPv4 address; use peers:HOST,HOST");
    }
    return address;
  }
  throw ConfigError(kFlag, "subnet",
                    "a machine with a default route (this one has none, /proc/net/route); "
                    "use peers:HOST,HOST");
}

std::string ResolveIpv4(const std::string& host) {
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_DGRAM;
  addrinfo* found = nullptr;
  const int rc = getaddrinfo(host.c_str(), nullptr, &hints, &found);
  if (rc != 0 || found == nullptr) {
    throw ConfigError(kFlag, "'" + host + "'",
                      std::string("a host with an IPv4 address (") + gai_strerror(rc) + ")");
  }
  const std::string address = Ipv4Text(reinterpret_cast<sockaddr_in*>(found->ai_addr)->sin_addr);
  freeaddrinfo(found);
  return address;
}

std::string AddressToward(const std::string& host) {
  sockaddr_in peer{};
  peer.sin_family = AF_INET;
  peer.sin_port = htons(7400);
  inet_pton(AF_INET, ResolveIpv4(host).c_str(), &peer.sin_addr);
  const int fd = socket(AF_INET, SOCK_DGRAM, 0);
  if (fd < 0) throw ConfigError(kFlag, "'" + host + "'", "a UDP socket to find the route");
  sockaddr_in local{};
  socklen_t len = sizeof(local);
  const bool ok = connect(fd, reinterpret_cast<sockaddr*>(&peer), sizeof(peer)) == 0 &&
                  getsockname(fd, reinterpret_cast<sockaddr*>(&local), &len) == 0;
  close(fd);
  if (!ok) throw ConfigError(kFlag, "'" + host + "'", "a host this machine has a route to");
  return Ipv4Text(local.sin_addr);
}

DiscoveryValues DiscoveryValuesFor(const Discovery& discovery) {
  DiscoveryValues v;
  char name[256] = {};
  gethostname(name, sizeof(name) - 1);
  v.host = name;
  if (discovery.range == DiscoveryRange::kSubnet) {
    v.address = DefaultRouteAddress();
    return v;
  }
  v.address = AddressToward(discovery.peers.front());
  v.peers.push_back(v.address);
  for (const std::string& host : discovery.peers) {
    const std::string a = ResolveIpv4(host);
    if (std::find(v.peers.begin(), v.peers.end(), a) == v.peers.end()) v.peers.push_back(a);
  }
  return v;
}

std::map<std::string, std::string> DiscoveryVendorFiles(const std::string& qos_dir,
                                                        const Discovery& discovery) {
  if (discovery.range == DiscoveryRange::kLocalhost) return VendorFiles(qos_dir);
  const DiscoveryValues values = DiscoveryValuesFor(discovery);
  std::map<std::string, std::string> files;
  for (const VendorInfo& v : Vendors()) {
    const std::filesystem::path t = std::filesystem::path(qos_dir) / "discovery" /
                                    v.DiscoveryTemplate(DiscoveryTemplateKind(discovery.range));
    if (!std::filesystem::exists(t)) continue;
    files[v.name] = WriteShared(v.config_file, RenderDiscoveryTemplate(ReadFile(t), values));
  }
  return files;
}

}  // namespace hexswarm
