# hal_plot: figures drawn with cairo (SVG and PNG from one drawing API):
# canvas, axes and ticks, line and bar charts, thinned polylines.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
pkg_check_modules(FONTCONFIG REQUIRED IMPORTED_TARGET fontconfig)  # cairo's fonts; release_caches()
add_library(hal_plot
  axes.cpp
  bar_chart.cpp
  canvas.cpp
  line_chart.cpp
  thin.cpp)
target_link_libraries(hal_plot PUBLIC PkgConfig::CAIRO PRIVATE PkgConfig::FONTCONFIG)
