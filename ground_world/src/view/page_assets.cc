#include "hexswarm/view/page_assets.h"

#include <string>

#include "view_page_data.h"  // generated from page/ by embed_page.cmake

namespace hexswarm::view {
namespace {

std::string_view ContentType(std::string_view path) {
  const auto ends = [&](std::string_view ext) {
    return path.size() >= ext.size() && path.substr(path.size() - ext.size()) == ext;
  };
  if (ends(".html")) return "text/html; charset=utf-8";
  if (ends(".js")) return "text/javascript; charset=utf-8";
  if (ends(".css")) return "text/css; charset=utf-8";
  if (ends(".svg")) return "image/svg+xml";
  if (ends(".png")) return "image/png";
  return "application/octet-stream";
}

PageAsset Asset(const page_data::File& f) {
  return {f.path, ContentType(f.path),
          std::string_view(reinterpret_cast<const char*>(f.data), f.size)};
}

}  // namespace

std::vector<PageAsset> PageAssets() {
  std::vector<PageAsset> assets;
  for (std::size_t i = 0; i < page_data::kFileCount; ++i) assets.push_back(Asset(page_data::kFiles[i]));
  return assets;
}

std::optional<PageAsset> FindPageAsset(std::string_view path) {
  if (path == "/") path = "/index.html";
  for (std::size_t i = 0; i < page_data::kFileCount; ++i) {
    if (page_data::kFiles[i].path == path) return Asset(page_data::kFiles[i]);
  }
  return std::nullopt;
}

}  // namespace hexswarm::view
