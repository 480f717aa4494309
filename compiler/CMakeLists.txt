# hal_compiler: checked script -> track curves (one quartic per atom) ->
# sampled clip -> BVH / AMC (issue 5).
add_library(hal_compiler
  compile.cpp
  roundtrip.cpp
  active_set_qp.cpp
  paper_synthesis.cpp
  smooth_synthesis.cpp
  track_curve.cpp)
# the round trip analyzes first (roundtrip.hpp)
target_link_libraries(hal_compiler PUBLIC hal_analyzer hal_metrics hal_runtime hal_grammar Eigen3::Eigen)
