// Internal: the files of the page template (viewer.html, viewer.css, viewer.js), embedded at
// build time by embed_assets.cmake into the generated viewer_assets.cpp.
#pragma once

#include <string_view>

namespace crowdwalk::viewer::assets {

extern const std::string_view kHtml;  ///< viewer.html, with the placeholders /*@CSS@*/, /*@JS@*/, /*@DATA@*/, @TITLE@
extern const std::string_view kCss;   ///< viewer.css
extern const std::string_view kJs;    ///< viewer.js

}  // namespace crowdwalk::viewer::assets
