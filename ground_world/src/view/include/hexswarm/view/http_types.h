// The plain HTTP requests a view serves beside the WebSocket (the page and
// its JSON API), in the server's own vocabulary.
#ifndef HEXSWARM_VIEW_HTTP_TYPES_H_
#define HEXSWARM_VIEW_HTTP_TYPES_H_

#include <functional>
#include <map>
#include <string>
#include <string_view>

namespace hexswarm::view {

struct HttpRequest {
  std::string method;  // "GET", "POST", ...
  std::string path;    // "/api/frame" (percent-decoded)
  std::map<std::string, std::string> query;    // "step" -> "12" (percent-decoded)
  std::map<std::string, std::string> headers;  // names in lower case
};

struct HttpResponse {
  int status = 200;
  std::string content_type = "application/json";
  std::string body;
};

using HttpHandler = std::function<HttpResponse(const HttpRequest&)>;

// Splits a request target ("/api/frame?step=12") into path and query.
HttpRequest ParseRequestTarget(std::string method, std::string_view target);

// A JSON error reply: {"error": message}.
HttpResponse JsonError(int status, const std::string& message);

}  // namespace hexswarm::view

#endif  // HEXSWARM_VIEW_HTTP_TYPES_H_
