// A view: a FoxgloveServer that serves a ViewSource's channels, the page and
// its JSON API on one port, with the source running on a thread of its own.
//
//   ViewService view(options, source);  // listening when the constructor returns
//   ... view.url() ...
//   view.Stop();                        // or the destructor
//
// ServeView() is the whole of a `view` command: it serves until
// stop_requested() returns true (polled every options.poll).
#ifndef HEXSWARM_VIEW_SERVE_VIEW_H_
#define HEXSWARM_VIEW_SERVE_VIEW_H_

#include <chrono>
#include <functional>
#include <memory>
#include <ostream>
#include <string>
#include <thread>

#include "hexswarm/view/foxglove_server.h"
#include "hexswarm/view/view_source.h"

namespace hexswarm::view {

struct ViewOptions {
  ServerOptions server;  // bind address (127.0.0.1), port (8765), queue bounds
  std::chrono::milliseconds poll{50};
};

class ViewService {
 public:
  // Throws ViewError when the port cannot be bound.
  ViewService(const ViewOptions& options, ViewSource& source);
  ~ViewService();
  ViewService(const ViewService&) = delete;
  ViewService& operator=(const ViewService&) = delete;

  void Stop();  // idempotent
  std::uint16_t port() const { return server_.port(); }
  // "http://127.0.0.1:8765/" (the page); the WebSocket is the same with ws://.
  std::string Url() const;
  ServerStats stats() const { return server_.stats(); }

 private:
  ViewOptions options_;
  ViewSource& source_;
  FoxgloveServer server_;
  std::thread runner_;
  bool stopped_ = false;
};

// Serves until stop_requested(); writes the page's and Foxglove's addresses
// to `log` on start, and what was sent and dropped on stop. Returns 0.
int ServeView(const ViewOptions& options, ViewSource& source,
              const std::function<bool()>& stop_requested, std::ostream& log);

}  // namespace hexswarm::view

#endif  // HEXSWARM_VIEW_SERVE_VIEW_H_
