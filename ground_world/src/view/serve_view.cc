#include "hexswarm/view/serve_view.h"

#include "hexswarm/view/view_api.h"

namespace hexswarm::view {

ViewService::ViewService(const ViewOptions& options, ViewSource& source)
    : options_(options),
      source_(source),
      server_(options.server,
              [&source](const HttpRequest& r) { return HandleViewRequest(r, source); }) {
  server_.Start();
  source_.Attach(&server_);
  runner_ = std::thread([this] { source_.Run(); });
}

ViewService::~ViewService() { Stop(); }

void ViewService::Stop() {
  if (stopped_) return;
  stopped_ = true;
  source_.RequestStop();
  runner_.join();
  source_.Detach();
  server_.Stop();
}

std::string ViewService::Url() const {
  const std::string& host = options_.server.bind_address;
  const bool any = host == "0.0.0.0" || host == "::";
  const bool v6 = host.find(':') != std::string::npos;
  const std::string shown = any ? "localhost" : v6 ? "[" + host + "]" : host;
  return "http://" + shown + ":" + std::to_string(port()) + "/";
}

int ServeView(const ViewOptions& options, ViewSource& source,
              const std::function<bool()>& stop_requested, std::ostream& log) {
  ViewService view(options, source);
  const std::string url = view.Url();
  log << "view: page at " << url << " ; Foxglove: open connection ws://"
      << url.substr(7, url.size() - 8) << std::endl;
  while (!stop_requested()) std::this_thread::sleep_for(options.poll);
  view.Stop();
  const ServerStats s = view.stats();
  log << "view: stopped; " << s.messages_published << " messages published, " << s.frames_sent
      << " frames (" << s.bytes_sent << " bytes) sent, " << s.frames_dropped
      << " dropped for slow clients" << std::endl;
  return 0;
}

}  // namespace hexswarm::view
