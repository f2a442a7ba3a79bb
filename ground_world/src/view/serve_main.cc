// hexswarm_view_serve: serves a recording to a browser and to Foxglove.
//   hexswarm_view_serve --file RUN.mcap [--port 8765] [--bind 127.0.0.1]
//                       [--rate 1] [--loop] [--paused]
// Until `ground_world view` takes its place; Ctrl-C stops it.
#include <CLI/CLI.hpp>

#include <iostream>

#include "hexswarm/app/cli_main.h"
#include "hexswarm/app/stop_token.h"
#include "hexswarm/record/mcap_error.h"
#include "hexswarm/view/replay_source.h"
#include "hexswarm/view/serve_view.h"

namespace hexswarm::view {
namespace {

// A refused file is an McapError, which carries its exit code (2).
int Serve(const std::string& file, const ViewOptions& options, const ReplayOptions& replay,
          const StopToken& stop) {
  ReplaySource source(file, replay);
  for (const std::string& w : source.warnings()) std::cerr << "hexswarm_view_serve: " << w << "\n";
  std::cout << "replay: " << file << ": " << source.channels().size() << " channels, "
            << source.message_count() << " messages, steps " << source.first_step() << ".."
            << source.last_step() << std::endl;
  return ServeView(options, source, [&stop] { return stop.stopped(); }, std::cout);
}

}  // namespace
}  // namespace hexswarm::view

int main(int argc, char** argv) {
  const hexswarm::StopToken stop;  // before any thread starts
  hexswarm::view::ViewOptions options;
  hexswarm::view::ReplayOptions replay;
  std::string file;
  CLI::App app("Serves an MCAP recording as a live view: a page at http://HOST:PORT/ and the "
               "Foxglove WebSocket protocol on the same port");
  app.add_option("--file", file, "the recording")->required()->check(CLI::ExistingFile);
  app.add_option("--port", options.server.port, "port (0: any free one)")->capture_default_str();
  app.add_option("--bind", options.server.bind_address, "address to listen on")->capture_default_str();
  app.add_option("--rate", replay.rate, "playback rate, x the recorded pace")
      ->check(CLI::Range(0.001, 1000.0))->capture_default_str();
  app.add_flag("--loop", replay.loop, "start again at the end");
  app.add_flag("--paused", replay.start_paused, "start paused at the first step");
  return hexswarm::cli::ParseAndRun("hexswarm_view_serve", &app, argc, argv, [&] {
    return hexswarm::view::Serve(file, options, replay, stop);
  });
}
