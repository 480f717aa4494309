# hal_compression: the paper's compression baselines and the rate–distortion
# measurement of them and of the kinetology codec (issue 7,
# docs/compression.md).
add_library(hal_compression
  keyed_curve.cpp
  piecewise_linear.cpp
  rate_distortion.cpp
  uniform_keys.cpp)
target_link_libraries(hal_compression PUBLIC hal_codec hal_compiler hal_metrics hal_analyzer hal_runtime PRIVATE fmt::fmt)
