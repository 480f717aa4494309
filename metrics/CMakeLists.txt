# hal_metrics: how far a reconstructed motion is from its capture — the
# error metrics every measured figure states (docs/error_metrics.md) — and
# two motions of one skeleton compared (motion_diff.hpp: hal diff).
add_library(hal_metrics motion_error.cpp motion_diff.cpp)
target_link_libraries(hal_metrics PUBLIC hal_analyzer hal_runtime)
