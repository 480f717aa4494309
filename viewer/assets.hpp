// The files hal view inlines into every page, embedded into the library at
// build time by embed.cmake (viewer/CMakeLists.txt): the viewer's own
// template, style and script from this folder, and three.js's two ES
// modules from the npm package (HAL_THREE_DIR). three's are empty when
// configure did not find it.
#pragma once

#include <string_view>

namespace hal::viewer::assets {

extern const std::string_view view_html;     // viewer/view.html, with @HAL_...@ markers
extern const std::string_view view_css;      // viewer/view.css
extern const std::string_view view_js;       // viewer/view.js (an ES module)
extern const std::string_view three_core;    // three/build/three.core.js
extern const std::string_view three_module;  // three/build/three.module.js (imports ./three.core.js)
extern const std::string_view three_version; // three/package.json's "version"

}  // namespace hal::viewer::assets
