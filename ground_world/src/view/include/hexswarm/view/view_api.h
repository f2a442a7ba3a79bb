// The HTTP side of a view: the page's files and its JSON API over a
// ViewSource.
//   GET  /api/info                 the source's state (ViewSource::InfoJson)
//   GET  /api/frame[?step=N]       grid, scene, metrics, coverage curve and
//                                  events at step N (default: now)
//   POST /api/control?step=N&play=0|1&rate=X
//                                  seek, pause/play, rate of a replay; needs
//                                  the header X-Hexswarm-View: 1 (a page of
//                                  another site cannot send it without a
//                                  CORS preflight, which is refused)
// A bad parameter is a 400 reply {"error": "..."} naming it and its value.
#ifndef HEXSWARM_VIEW_VIEW_API_H_
#define HEXSWARM_VIEW_VIEW_API_H_

#include "hexswarm/view/http_types.h"
#include "hexswarm/view/view_source.h"

namespace hexswarm::view {

inline constexpr char kControlHeader[] = "x-hexswarm-view";

HttpResponse HandleViewRequest(const HttpRequest& request, ViewSource& source);

}  // namespace hexswarm::view

#endif  // HEXSWARM_VIEW_VIEW_API_H_
