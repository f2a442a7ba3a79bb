#include "raw_ws_client.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <stdexcept>

namespace hexswarm::view_test {
namespace {

int ConnectLoopback(std::uint16_t port) {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(port);
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (fd < 0 || connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
    if (fd >= 0) close(fd);
    throw std::runtime_error("cannot connect to 127.0.0.1:" + std::to_string(port));
  }
  return fd;
}

void SendAll(int fd, const std::string& bytes) {
  std::size_t sent = 0;
  while (sent < bytes.size()) {
    const ssize_t n = send(fd, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
    if (n <= 0) throw std::runtime_error("send failed");
    sent += static_cast<std::size_t>(n);
  }
}

int StatusOf(const std::string& head) {
  const std::size_t sp = head.find(' ');
  return sp == std::string::npos ? 0 : std::stoi(head.substr(sp + 1, 3));
}

}  // namespace

HttpReply HttpRequestTo(std::uint16_t port, const std::string& method, const std::string& target,
                        const std::string& extra_headers) {
  const int fd = ConnectLoopback(port);
  SendAll(fd, method + " " + target + " HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n" +
                  extra_headers + "\r\n");
  std::string all;
  char buf[65536];
  for (ssize_t n; (n = recv(fd, buf, sizeof buf, 0)) > 0;) all.append(buf, static_cast<std::size_t>(n));
  close(fd);
  HttpReply r;
  const std::size_t end = all.find("\r\n\r\n");
  r.headers = all.substr(0, end);
  r.status = StatusOf(r.headers);
  if (end != std::string::npos) r.body = all.substr(end + 4);
  return r;
}

RawWsClient::RawWsClient(std::uint16_t port, const std::string& subprotocol) {
  fd_ = ConnectLoopback(port);
  std::string request =
      "GET / HTTP/1.1\r\nHost: 127.0.0.1\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
      "Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n";
  if (!subprotocol.empty()) request += "Sec-WebSocket-Protocol: " + subprotocol + "\r\n";
  SendAll(fd_, request + "\r\n");
  std::size_t end = std::string::npos;
  while ((end = buffer_.find("\r\n\r\n")) == std::string::npos) {
    if (!Fill(buffer_.size() + 1, 5000)) throw std::runtime_error("no handshake reply");
  }
  headers_ = buffer_.substr(0, end);
  status_ = StatusOf(headers_);
  buffer_.erase(0, end + 4);
}

RawWsClient::~RawWsClient() {
  if (fd_ >= 0) close(fd_);
}

void RawWsClient::SetReceiveBuffer(int bytes) {
  setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &bytes, sizeof bytes);
}

void RawWsClient::SendText(const std::string& text) {
  std::string frame;
  frame.push_back(static_cast<char>(0x81));  // FIN, text
  const std::uint8_t mask[4] = {0x12, 0x34, 0x56, 0x78};
  if (text.size() < 126) {
    frame.push_back(static_cast<char>(0x80 | text.size()));
  } else {
    frame.push_back(static_cast<char>(0x80 | 126));
    frame.push_back(static_cast<char>(text.size() >> 8));
    frame.push_back(static_cast<char>(text.size() & 0xFF));
  }
  frame.append(reinterpret_cast<const char*>(mask), 4);
  for (std::size_t i = 0; i < text.size(); ++i) frame.push_back(static_cast<char>(text[i] ^ mask[i % 4]));
  SendAll(fd_, frame);
}

bool RawWsClient::Fill(std::size_t n, int timeout_ms) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  char buf[65536];
  while (buffer_.size() < n) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now()).count();
    pollfd p{fd_, POLLIN, 0};
    if (left <= 0 || poll(&p, 1, static_cast<int>(left)) <= 0) return false;
    const ssize_t got = recv(fd_, buf, sizeof buf, 0);
    if (got <= 0) return false;
    buffer_.append(buf, static_cast<std::size_t>(got));
  }
  return true;
}

std::optional<WsFrame> RawWsClient::Read(int timeout_ms) {
  if (!Fill(2, timeout_ms)) return std::nullopt;
  const auto byte = [&](std::size_t i) { return static_cast<std::uint8_t>(buffer_[i]); };
  std::size_t header = 2;
  std::uint64_t length = byte(1) & 0x7F;
  if (length >= 126) {
    header += length == 126 ? 2 : 8;
    if (!Fill(header, timeout_ms)) return std::nullopt;
    const std::size_t bytes = length == 126 ? 2 : 8;
    length = 0;
    for (std::size_t i = 0; i < bytes; ++i) length = (length << 8) | byte(2 + i);
  }
  if (!Fill(header + length, timeout_ms)) return std::nullopt;
  WsFrame f;
  f.opcode = byte(0) & 0x0F;
  f.payload = buffer_.substr(header, length);
  buffer_.erase(0, header + length);
  return f;
}

}  // namespace hexswarm::view_test
