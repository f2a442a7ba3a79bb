// The network side of FoxgloveServer: websocketpp over standalone asio, on
// one thread. Everything protocol-related is in ClientRegistry; this file
// moves bytes between sockets and the registry.
#include "hexswarm/view/foxglove_server.h"

#include <websocketpp/config/asio_no_tls.hpp>
#include <websocketpp/server.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <iostream>
#include <map>
#include <mutex>
#include <thread>
#include <vector>

#include "hexswarm/view/ws_protocol.h"

namespace hexswarm::view {
namespace {

using WsServer = websocketpp::server<websocketpp::config::asio>;
using Hdl = websocketpp::connection_hdl;
namespace frame_op = websocketpp::frame::opcode;

constexpr auto kRetryPeriod = std::chrono::milliseconds(5);
constexpr auto kStopGrace = std::chrono::seconds(2);

ServerInfo MakeServerInfo(const ServerOptions& o) {
  ServerInfo info;
  info.name = o.name;
  info.capabilities = {"time"};
  info.metadata = o.metadata;
  info.session_id = std::to_string(
      std::chrono::system_clock::now().time_since_epoch() / std::chrono::milliseconds(1));
  return info;
}

// The bytes of a frame on the wire and whether they go as a binary message.
std::string Serialize(const OutFrame& f, bool* binary) {
  *binary = f.kind != OutFrame::Kind::kText;
  switch (f.kind) {
    case OutFrame::Kind::kText: return *f.payload;
    case OutFrame::Kind::kTime: return TimeFrame(f.time);
    case OutFrame::Kind::kData: break;
  }
  std::string out;
  AppendMessageData(f.subscription, f.time, *f.payload, &out);
  return out;
}

}  // namespace

class FoxgloveServer::Impl {
 public:
  Impl(ServerOptions options, HttpHandler http)
      : options_(std::move(options)),
        http_(std::move(http)),
        registry_(MakeServerInfo(options_), options_.queue) {}

  void Start();
  void Stop();
  void ScheduleFlush();
  std::uint16_t port() const { return port_; }
  ClientRegistry& registry() { return registry_; }

 private:
  void SetHandlers();
  bool Validate(Hdl hdl);
  void OnOpen(Hdl hdl);
  void OnClose(Hdl hdl);
  void OnMessage(Hdl hdl, const WsServer::message_ptr& msg);
  void OnHttp(Hdl hdl);
  void Flush();
  void ArmRetry();
  void RunLoop();

  ServerOptions options_;
  HttpHandler http_;
  ClientRegistry registry_;
  WsServer ws_;
  std::thread io_;
  std::uint16_t port_ = 0;
  std::atomic<bool> started_{false};
  std::atomic<bool> flush_posted_{false};
  // Network thread only.
  std::map<Hdl, ClientKey, std::owner_less<Hdl>> keys_;
  std::map<ClientKey, Hdl> hdls_;
  std::unique_ptr<asio::steady_timer> retry_;
  bool retry_armed_ = false;
  // The end of the network thread.
  std::mutex done_mu_;
  std::condition_variable done_cv_;
  bool done_ = false;
};

void FoxgloveServer::Impl::Start() {
  if (started_) return;
  ws_.clear_access_channels(websocketpp::log::alevel::all);
  // websocketpp logs a client that went away as "fatal"; what matters is
  // counted in stats() instead.
  ws_.clear_error_channels(websocketpp::log::elevel::all);
  ws_.init_asio();
  ws_.set_reuse_addr(true);
  ws_.set_max_message_size(1u << 20);
  ws_.set_max_http_body_size(1u << 16);
  ws_.set_close_handshake_timeout(1000);
  SetHandlers();
  asio::error_code ec;
  const asio::ip::address address = asio::ip::make_address(options_.bind_address, ec);
  if (ec) {
    throw ViewError("view: bind address '" + options_.bind_address + "' is not an IP address");
  }
  const std::string where = options_.bind_address + ":" + std::to_string(options_.port);
  ws_.listen(asio::ip::tcp::endpoint(address, options_.port), ec);
  if (ec) throw ViewError("view: cannot listen on " + where + ": " + ec.message());
  ws_.start_accept(ec);
  if (ec) throw ViewError("view: cannot accept on " + where + ": " + ec.message());
  port_ = ws_.get_local_endpoint(ec).port();
  retry_ = std::make_unique<asio::steady_timer>(ws_.get_io_service());
  started_ = true;
  io_ = std::thread([this] { RunLoop(); });
}

void FoxgloveServer::Impl::RunLoop() {
  try {
    ws_.run();
  } catch (const std::exception& e) {
    std::cerr << "view: network thread stopped: " << e.what() << "\n";
  }
  std::lock_guard<std::mutex> lock(done_mu_);
  done_ = true;
  done_cv_.notify_all();
}

void FoxgloveServer::Impl::SetHandlers() {
  ws_.set_validate_handler([this](Hdl h) { return Validate(h); });
  ws_.set_open_handler([this](Hdl h) { OnOpen(h); });
  ws_.set_close_handler([this](Hdl h) { OnClose(h); });
  ws_.set_fail_handler([this](Hdl h) { OnClose(h); });
  ws_.set_message_handler([this](Hdl h, WsServer::message_ptr m) { OnMessage(h, m); });
  ws_.set_http_handler([this](Hdl h) { OnHttp(h); });
  ws_.set_socket_init_handler([](Hdl, asio::ip::tcp::socket& s) {
    asio::error_code ignored;
    s.set_option(asio::ip::tcp::no_delay(true), ignored);
  });
}

void FoxgloveServer::Impl::Stop() {
  if (!started_) return;
  started_ = false;
  asio::post(ws_.get_io_service(), [this] {
    asio::error_code ec;
    ws_.stop_listening(ec);
    if (retry_) retry_->cancel();
    for (const auto& [key, hdl] : hdls_) {
      ws_.close(hdl, websocketpp::close::status::going_away, "server stopping", ec);
    }
  });
  {
    std::unique_lock<std::mutex> lock(done_mu_);
    if (!done_cv_.wait_for(lock, kStopGrace, [this] { return done_; })) ws_.stop();
  }
  io_.join();
}

bool FoxgloveServer::Impl::Validate(Hdl hdl) {
  WsServer::connection_ptr con = ws_.get_con_from_hdl(hdl);
  const std::vector<std::string>& wanted = con->get_requested_subprotocols();
  if (std::find(wanted.begin(), wanted.end(), kSubprotocol) != wanted.end()) {
    con->select_subprotocol(kSubprotocol);
    return true;
  }
  con->set_status(websocketpp::http::status_code::bad_request);
  con->set_body(std::string("this server speaks the WebSocket subprotocol ") + kSubprotocol +
                " only\n");
  return false;
}

void FoxgloveServer::Impl::OnOpen(Hdl hdl) {
  const ClientKey key = registry_.Connect();
  keys_[hdl] = key;
  hdls_[key] = hdl;
  Flush();
}

void FoxgloveServer::Impl::OnClose(Hdl hdl) {
  const auto it = keys_.find(hdl);
  if (it == keys_.end()) return;
  registry_.Disconnect(it->second);
  hdls_.erase(it->second);
  keys_.erase(it);
}

void FoxgloveServer::Impl::OnMessage(Hdl hdl, const WsServer::message_ptr& msg) {
  const auto it = keys_.find(hdl);
  if (it == keys_.end()) return;
  if (msg->get_opcode() == frame_op::text) {
    registry_.HandleText(it->second, msg->get_payload());
  } else {
    registry_.HandleBinary(it->second);
  }
  Flush();
}

void FoxgloveServer::Impl::OnHttp(Hdl hdl) {
  WsServer::connection_ptr con = ws_.get_con_from_hdl(hdl);
  const auto& req = con->get_request();
  HttpRequest request = ParseRequestTarget(req.get_method(), req.get_uri());
  for (const auto& [name, value] : req.get_headers()) {
    std::string lower = name;
    std::transform(lower.begin(), lower.end(), lower.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    request.headers[lower] = value;
  }
  HttpResponse response;
  try {
    response = http_ ? http_(request) : JsonError(404, "no page here");
  } catch (const std::exception& e) {
    response = JsonError(500, e.what());
  }
  con->set_status(static_cast<websocketpp::http::status_code::value>(response.status));
  con->append_header("Content-Type", response.content_type);
  con->append_header("Cache-Control", "no-store");
  con->set_body(response.body);
}

void FoxgloveServer::Impl::ScheduleFlush() {
  if (!started_ || flush_posted_.exchange(true)) return;
  asio::post(ws_.get_io_service(), [this] {
    flush_posted_ = false;
    Flush();
  });
}

void FoxgloveServer::Impl::Flush() {
  bool blocked = false;
  for (ClientKey key : registry_.Pending()) {
    const auto it = hdls_.find(key);
    if (it == hdls_.end()) continue;
    asio::error_code ec;
    WsServer::connection_ptr con = ws_.get_con_from_hdl(it->second, ec);
    if (ec || con->get_state() != websocketpp::session::state::open) continue;
    const std::size_t buffered = con->get_buffered_amount();
    if (buffered >= options_.socket_buffer) {
      blocked = true;
      continue;
    }
    std::size_t frames = 0, bytes = 0;
    for (const OutFrame& f : registry_.Take(key, options_.socket_buffer - buffered)) {
      bool binary = false;
      const std::string wire = Serialize(f, &binary);
      if (con->send(wire, binary ? frame_op::binary : frame_op::text)) break;
      ++frames;
      bytes += wire.size();
    }
    registry_.CountSent(frames, bytes);
    blocked = true;  // look again: more may have been queued, or not all fit
  }
  if (blocked) ArmRetry();
}

void FoxgloveServer::Impl::ArmRetry() {
  if (retry_armed_ || !retry_ || !started_) return;
  retry_armed_ = true;
  retry_->expires_after(kRetryPeriod);
  retry_->async_wait([this](const asio::error_code& ec) {
    retry_armed_ = false;
    if (!ec) Flush();
  });
}

FoxgloveServer::FoxgloveServer(ServerOptions options, HttpHandler http)
    : impl_(std::make_unique<Impl>(std::move(options), std::move(http))) {}

FoxgloveServer::~FoxgloveServer() { Stop(); }

void FoxgloveServer::Start() { impl_->Start(); }
void FoxgloveServer::Stop() { impl_->Stop(); }
std::uint16_t FoxgloveServer::port() const { return impl_->port(); }

ChannelId FoxgloveServer::Advertise(ViewChannel channel) {
  const ChannelId id = impl_->registry().Advertise(std::move(channel));
  impl_->ScheduleFlush();
  return id;
}

void FoxgloveServer::Unadvertise(ChannelId id) {
  impl_->registry().Unadvertise(id);
  impl_->ScheduleFlush();
}

void FoxgloveServer::Publish(ChannelId channel, std::uint64_t log_time, Payload payload) {
  impl_->registry().Publish(channel, log_time, std::move(payload));
  impl_->ScheduleFlush();
}

void FoxgloveServer::PublishTime(std::uint64_t time_ns) {
  impl_->registry().PublishTime(time_ns);
  impl_->ScheduleFlush();
}

ServerStats FoxgloveServer::stats() const { return impl_->registry().stats(); }

}  // namespace hexswarm::view
