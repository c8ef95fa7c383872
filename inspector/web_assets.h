// The page's files (inspector/web/), compiled into the binary by embed_web_assets.cmake:
// nothing is served from disk, and the page works offline.
#pragma once

#include <string_view>

namespace teamd::inspector {

struct WebAsset {
  std::string_view path;  // "/index.html"
  std::string_view content_type;
  std::string_view body;
};

// The asset for a request path ("/" is /index.html); null when there is none.
const WebAsset* find_web_asset(std::string_view path);

}  // namespace teamd::inspector
