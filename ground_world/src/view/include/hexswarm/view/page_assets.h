// The page a view serves at http://HOST:PORT/: its HTML, CSS and JavaScript
// files (ground_world/src/view/page/), compiled into the binary at build
// time. Nothing of it comes from anywhere else.
#ifndef HEXSWARM_VIEW_PAGE_ASSETS_H_
#define HEXSWARM_VIEW_PAGE_ASSETS_H_

#include <optional>
#include <string_view>
#include <vector>

namespace hexswarm::view {

struct PageAsset {
  std::string_view path;          // "/index.html", "/js/main.js", ...
  std::string_view content_type;  // from the file's extension
  std::string_view body;
};

// The asset at an HTTP path ("/" is "/index.html"), or nullopt.
std::optional<PageAsset> FindPageAsset(std::string_view path);
std::vector<PageAsset> PageAssets();

}  // namespace hexswarm::view

#endif  // HEXSWARM_VIEW_PAGE_ASSETS_H_
