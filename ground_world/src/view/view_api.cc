#include "hexswarm/view/view_api.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <string>

#include "hexswarm/view/page_assets.h"
#include "hexswarm/view/view_channel.h"

namespace hexswarm::view {
namespace {

// A query parameter refused: names it, its value and what is allowed.
class BadParameter : public ViewError {
 public:
  BadParameter(const std::string& key, const std::string& value, const std::string& allowed)
      : ViewError("bad parameter '" + key + "': '" + value + "' (allowed: " + allowed + ")") {}
};

std::optional<std::int64_t> StepParameter(const HttpRequest& r) {
  const auto it = r.query.find("step");
  if (it == r.query.end()) return std::nullopt;
  errno = 0;
  char* end = nullptr;
  const long long v = std::strtoll(it->second.c_str(), &end, 10);
  if (it->second.empty() || *end != '\0' || errno != 0 || v < 0) {
    throw BadParameter("step", it->second, "an integer >= 0");
  }
  return v;
}

ControlRequest ParseControl(const HttpRequest& r) {
  ControlRequest c;
  c.step = StepParameter(r);
  if (const auto it = r.query.find("play"); it != r.query.end()) {
    if (it->second != "0" && it->second != "1") throw BadParameter("play", it->second, "0 or 1");
    c.playing = it->second == "1";
  }
  if (const auto it = r.query.find("rate"); it != r.query.end()) {
    char* end = nullptr;
    const double v = std::strtod(it->second.c_str(), &end);
    if (it->second.empty() || *end != '\0' || !std::isfinite(v) || v <= 0 || v > 1000) {
      throw BadParameter("rate", it->second, "a number > 0 and <= 1000");
    }
    c.rate = v;
  }
  return c;
}

HttpResponse Json(std::string body) {
  HttpResponse r;
  r.body = std::move(body);
  return r;
}

HttpResponse Api(const HttpRequest& request, ViewSource& source) {
  if (request.path == "/api/info" && request.method == "GET") return Json(source.InfoJson());
  if (request.path == "/api/frame" && request.method == "GET") {
    return Json(source.FrameJson(StepParameter(request)));
  }
  if (request.path == "/api/control") {
    if (request.method != "POST") return JsonError(405, "/api/control takes POST");
    if (request.headers.count(kControlHeader) == 0) {
      return JsonError(403, "/api/control needs the header X-Hexswarm-View: 1");
    }
    return Json(source.Control(ParseControl(request)));
  }
  return JsonError(404, "no such API: " + request.method + " " + request.path);
}

}  // namespace

HttpResponse HandleViewRequest(const HttpRequest& request, ViewSource& source) {
  if (request.path.rfind("/api/", 0) == 0) {
    try {
      return Api(request, source);
    } catch (const ViewError& e) {
      return JsonError(400, e.what());
    }
  }
  if (request.method != "GET" && request.method != "HEAD") {
    return JsonError(405, request.method + " " + request.path + " is not served");
  }
  const std::optional<PageAsset> asset = FindPageAsset(request.path);
  if (!asset) return JsonError(404, "not found: " + request.path);
  HttpResponse r;
  r.content_type = std::string(asset->content_type);
  r.body = std::string(asset->body);
  return r;
}

}  // namespace hexswarm::view
