// A minimal blocking WebSocket and HTTP client over a loopback TCP socket,
// for the server tests: the opening handshake, masked text frames out,
// unmasked frames in; and one-shot HTTP requests. It can also stop reading
// altogether, as a stalled browser tab does.
#ifndef HEXSWARM_TESTS_VIEW_RAW_WS_CLIENT_H_
#define HEXSWARM_TESTS_VIEW_RAW_WS_CLIENT_H_

#include <cstdint>
#include <optional>
#include <string>

namespace hexswarm::view_test {

struct HttpReply {
  int status = 0;
  std::string headers;
  std::string body;
};

// Sends `method target` with `extra_headers` ("Name: value\r\n"...) and
// reads the reply to the end (the server closes plain HTTP connections).
HttpReply HttpRequestTo(std::uint16_t port, const std::string& method, const std::string& target,
                        const std::string& extra_headers = "");

struct WsFrame {
  int opcode = 0;  // 1 text, 2 binary, 8 close
  std::string payload;
};

class RawWsClient {
 public:
  // Connects and sends the upgrade request offering `subprotocol` (none when
  // empty); handshake_status() is the reply's status (101 when accepted).
  RawWsClient(std::uint16_t port, const std::string& subprotocol);
  ~RawWsClient();
  RawWsClient(const RawWsClient&) = delete;
  RawWsClient& operator=(const RawWsClient&) = delete;

  int handshake_status() const { return status_; }
  const std::string& handshake_headers() const { return headers_; }
  // Shrinks the socket's receive buffer (before reading stalls).
  void SetReceiveBuffer(int bytes);
  void SendText(const std::string& text);
  // The next frame, or nullopt after `timeout_ms` without one.
  std::optional<WsFrame> Read(int timeout_ms);

 private:
  bool Fill(std::size_t n, int timeout_ms);
  int fd_ = -1;
  int status_ = 0;
  std::string headers_;
  std::string buffer_;  // bytes read, not yet consumed
};

}  // namespace hexswarm::view_test

#endif  // HEXSWARM_TESTS_VIEW_RAW_WS_CLIENT_H_
