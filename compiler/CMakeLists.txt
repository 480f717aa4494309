# hal_atom_shape: the paper's normalized quartic of each atom kind, shared by
# the synthesis below and the analyzer's fidelity bound (atom_shape.hpp).
add_library(hal_atom_shape atom_shape.cpp)
target_link_libraries(hal_atom_shape PUBLIC hal_grammar)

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
target_link_libraries(hal_compiler PUBLIC hal_atom_shape hal_analyzer hal_metrics hal_runtime hal_grammar Eigen3::Eigen)
