# hal_viewer: hal view's page (docs/view.md). The viewer's template, style
# and script (this folder) and three.js (the npm package that
# .ci/install-deps installs, pinned, into HAL_NODE_MODULES) are embedded into
# the library at build time, so that hal view reads nothing at run time and a
# page needs nothing but itself. The build reads three from HAL_THREE_DIR and
# downloads nothing; without it, hal view says how to get it.
set(HAL_THREE_DIR "${HAL_NODE_MODULES}/three" CACHE PATH
    "three.js (the npm package, .ci/install-deps) that hal view inlines into its pages")
set(three_core ${HAL_THREE_DIR}/build/three.core.js)
set(three_module ${HAL_THREE_DIR}/build/three.module.js)
if(EXISTS ${three_core} AND EXISTS ${three_module} AND EXISTS ${HAL_THREE_DIR}/package.json)
  file(READ ${HAL_THREE_DIR}/package.json three_package)
  string(JSON three_version GET "${three_package}" version)
  set(three_files "${three_core}|${three_module}")
  set(three_depends ${three_core} ${three_module} ${HAL_THREE_DIR}/package.json)
  message(STATUS "hal view: three.js ${three_version} from ${HAL_THREE_DIR}")
else()
  set(three_version "")
  set(three_files "-|-")
  set(three_depends)
  message(STATUS "hal view: three.js not found in ${HAL_THREE_DIR}: hal view will say how to install it "
                 "(bash .ci/install-deps, then configure again)")
endif()
set(HAL_VIEW_HAS_THREE "${three_version}" CACHE INTERNAL "three.js's version embedded into hal view (empty: none)")

set(here ${CMAKE_CURRENT_SOURCE_DIR})
set(assets_cpp ${CMAKE_CURRENT_BINARY_DIR}/assets.cpp)
add_custom_command(OUTPUT ${assets_cpp}
  COMMAND ${CMAKE_COMMAND} -DOUT=${assets_cpp}
          "-DNAMES=view_html|view_css|view_js|three_core|three_module"
          "-DFILES=${here}/view.html|${here}/view.css|${here}/view.js|${three_files}"
          -DTHREE_VERSION=${three_version} -P ${here}/embed.cmake
  DEPENDS ${here}/embed.cmake ${here}/view.html ${here}/view.css ${here}/view.js ${three_depends}
  COMMENT "Embedding hal view's page (viewer/, three.js ${three_version})"
  VERBATIM)

add_library(hal_viewer page.cpp ${assets_cpp})
target_link_libraries(hal_viewer PUBLIC hal_compiler hal_metrics hal_runtime hal_grammar hal_diagnostics fmt::fmt)
