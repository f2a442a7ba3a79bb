#include "view_command.h"

#include <iostream>
#include <memory>
#include <string>

#include "hexswarm/view/replay_source.h"
#include "hexswarm/view/serve_view.h"

namespace hexswarm::cli {
namespace {

struct ViewCommandOptions {
  std::string file;
  view::ViewOptions view;
  view::ReplayOptions replay;
  const Log* log = nullptr;  // the program's
};

// A refused file is an McapError, which carries its exit code (2).
int Serve(const ViewCommandOptions& o, const StopToken& stop) {
  view::ReplaySource source(o.file, o.replay);
  for (const std::string& w : source.warnings()) o.log->Warn("ground_world view: " + w);
  std::cout << "replay: " << o.file << ": " << source.channels().size() << " channels, "
            << source.message_count() << " messages, steps " << source.first_step() << ".."
            << source.last_step() << std::endl;
  return view::ServeView(o.view, source, [&stop] { return stop.stopped(); }, std::cout);
}

}  // namespace

Command MakeViewCommand(CLI::App* parent, const Context& context) {
  auto o = std::make_shared<ViewCommandOptions>();
  o->log = &context.log;
  CLI::App* cmd = parent->add_subcommand(
      "view", "Play a recording (FILE.mcap) to a page at http://127.0.0.1:PORT/ and to Foxglove "
              "(open connection ws://127.0.0.1:PORT); a run in progress: run --view");
  cmd->add_option("file", o->file, "the recording")->required()->check(CLI::ExistingFile);
  cmd->add_option("--port", o->view.server.port, "port (0: any free one)")->capture_default_str();
  cmd->add_option("--bind", o->view.server.bind_address,
                  "address to listen on (0.0.0.0 opens it to the network)")
      ->capture_default_str();
  cmd->add_option("--rate", o->replay.rate, "playback rate, x the recorded pace (10 steps/s)")
      ->check(CLI::Range(0.001, 1000.0))
      ->capture_default_str();
  cmd->add_flag("--loop", o->replay.loop, "start again at the end");
  cmd->add_flag("--paused", o->replay.start_paused, "start paused at the first step");
  return {cmd, [o](const StopToken& stop) { return Serve(*o, stop); }};
}

}  // namespace hexswarm::cli
