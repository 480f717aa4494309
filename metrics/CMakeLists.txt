# hal_metrics: how far a reconstructed motion is from its capture — the
# error metrics every measured figure states (docs/error_metrics.md).
add_library(hal_metrics motion_error.cpp)
target_link_libraries(hal_metrics PUBLIC hal_analyzer hal_runtime)
