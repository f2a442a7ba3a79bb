// Where a view's messages come from: a recording played back
// (ReplaySource) or a run in progress (LiveFeed). ViewService drives a
// source: Attach() once the server listens, Run() on a thread of its own
// until RequestStop(), Detach() before the server stops; the page's JSON API
// (GET /api/info, GET /api/frame, POST /api/control) calls the rest from
// the server's network thread. Implementations are thread-safe.
#ifndef HEXSWARM_VIEW_VIEW_SOURCE_H_
#define HEXSWARM_VIEW_VIEW_SOURCE_H_

#include <cstdint>
#include <optional>
#include <string>

namespace hexswarm::view {

class FoxgloveServer;

// POST /api/control: what to change; absent fields stay as they are.
struct ControlRequest {
  std::optional<std::int64_t> step;  // seek to the last step at or before it
  std::optional<bool> playing;
  std::optional<double> rate;        // > 0, x real time
  bool empty() const { return !step && !playing && !rate; }
};

class ViewSource {
 public:
  virtual ~ViewSource() = default;

  // Advertises the source's channels on `server` and publishes into it
  // until Detach().
  virtual void Attach(FoxgloveServer* server) = 0;
  virtual void Detach() = 0;
  // Plays (a replay) or waits (a live feed) until RequestStop().
  virtual void Run() = 0;
  virtual void RequestStop() = 0;

  // GET /api/info: {"mode": "replay"|"live", "step", "first_step",
  // "last_step", "playing", "rate", ...}.
  virtual std::string InfoJson() const = 0;
  // GET /api/frame?step=N: WorldHistory::FrameJson at N (now when nullopt).
  virtual std::string FrameJson(std::optional<std::int64_t> step) const = 0;
  // POST /api/control; returns InfoJson(). Throws ViewError for a request
  // the source cannot follow (a live run cannot seek).
  virtual std::string Control(const ControlRequest& request) = 0;
};

}  // namespace hexswarm::view

#endif  // HEXSWARM_VIEW_VIEW_SOURCE_H_
