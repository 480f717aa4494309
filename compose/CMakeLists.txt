# hal_compose: notation 2's composition stage, between the checker and the
# compiler. Checked scripts and their imports (program) -> names resolved ->
# parts sequenced, repeated, mirrored, phased, scaled, layered (part, bridge)
# -> the flat checked script the compiler takes (expand). skeleton_facts:
# rest values and mirror rules from a runtime skeleton (runtime/mirror.hpp).
# cycles: a periodic capture's flat script as one cycle and its repetition
# (hal analyze --cycles).
add_library(hal_compose
  bridge.cpp
  cycles.cpp
  expand.cpp
  part.cpp
  program.cpp
  skeleton_facts.cpp)
target_link_libraries(hal_compose PUBLIC hal_grammar hal_runtime fmt::fmt)
