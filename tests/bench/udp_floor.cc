// The floor under any DDS lockstep on this machine: N processes on loopback,
// no middleware. Each step every process sends one 100-byte datagram to every
// other (unicast, as DDS does on `lo`) or one to a multicast group (`mc`:
// needs a multicast route, e.g. in a namespace with `ip link set lo
// multicast on`), then blocks in recv() until it has the N-1 datagrams of
// that step -- the intents' all-to-all pattern alone, one wake-up per
// datagram. Prints steps/s and deliveries/s.
// Usage: udp_floor [N=32] [STEPS=500] [mc]
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace {

constexpr std::uint16_t kBasePort = 41000;
constexpr char kGroup[] = "239.255.0.9";

sockaddr_in Address(const char* ip, std::uint16_t port) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(port);
  inet_pton(AF_INET, ip, &a.sin_addr);
  return a;
}

int Send(int s, const char* msg, std::size_t n, const sockaddr_in& to) {
  return static_cast<int>(
      sendto(s, msg, n, 0, reinterpret_cast<const sockaddr*>(&to), sizeof to));
}

// One process: `steps` steps of send-to-all, then wait for all.
[[noreturn]] void Member(int self, int n, int steps, bool mc) {
  const int s = socket(AF_INET, SOCK_DGRAM, 0);
  const int one = 1;
  setsockopt(s, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  const int buf = 4 << 20;
  setsockopt(s, SOL_SOCKET, SO_RCVBUF, &buf, sizeof buf);
  sockaddr_in local = mc ? Address("0.0.0.0", kBasePort)
                         : Address("127.0.0.1", static_cast<std::uint16_t>(kBasePort + self));
  if (bind(s, reinterpret_cast<const sockaddr*>(&local), sizeof local) != 0) {
    std::perror("bind");
    _exit(1);
  }
  if (mc) {
    ip_mreq m{};
    inet_pton(AF_INET, kGroup, &m.imr_multiaddr);
    inet_pton(AF_INET, "127.0.0.1", &m.imr_interface);
    if (setsockopt(s, IPPROTO_IP, IP_ADD_MEMBERSHIP, &m, sizeof m) != 0) {
      std::perror("IP_ADD_MEMBERSHIP");
      _exit(1);
    }
    setsockopt(s, IPPROTO_IP, IP_MULTICAST_IF, &m.imr_interface, sizeof m.imr_interface);
  }
  sleep(1);  // every member bound
  std::vector<int> got(static_cast<std::size_t>(steps), 0);
  char msg[100] = {};
  for (int t = 0; t < steps; ++t) {
    std::memcpy(msg, &t, sizeof t);
    std::memcpy(msg + sizeof t, &self, sizeof self);
    if (mc) {
      Send(s, msg, sizeof msg, Address(kGroup, kBasePort));
    } else {
      for (int j = 0; j < n; ++j) {
        if (j != self) {
          Send(s, msg, sizeof msg, Address("127.0.0.1", static_cast<std::uint16_t>(kBasePort + j)));
        }
      }
    }
    while (got[static_cast<std::size_t>(t)] < n - 1) {
      char r[200];
      if (recv(s, r, sizeof r, 0) < static_cast<ssize_t>(2 * sizeof(int))) continue;
      int step = 0;
      int from = 0;
      std::memcpy(&step, r, sizeof step);
      std::memcpy(&from, r + sizeof step, sizeof from);
      if (from != self && step >= 0 && step < steps) ++got[static_cast<std::size_t>(step)];
    }
  }
  _exit(0);
}

}  // namespace

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::atoi(argv[1]) : 32;
  const int steps = argc > 2 ? std::atoi(argv[2]) : 500;
  const bool mc = argc > 3 && std::string(argv[3]) == "mc";
  if (n < 2 || steps < 1) {
    std::fprintf(stderr, "usage: udp_floor [N>=2] [STEPS>=1] [mc]\n");
    return 2;
  }
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < n; ++i) {
    if (fork() == 0) Member(i, n, steps, mc);
  }
  int failed = 0;
  for (int i = 0; i < n; ++i) {
    int status = 0;
    wait(&status);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) ++failed;
  }
  if (failed > 0) {
    std::fprintf(stderr, "udp_floor: %d members failed\n", failed);
    return 1;
  }
  const double s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() - 1.0;
  std::printf("%d processes, %s: %d steps in %.2f s = %.1f steps/s, %.0f deliveries/s\n", n,
              mc ? "multicast" : "unicast", steps, s, steps / s,
              steps * static_cast<double>(n) * (n - 1) / s);
  return 0;
}
