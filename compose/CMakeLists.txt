# hal_compose: notation 2's composition stage, between the checker and the
# compiler. Checked scripts and their imports (program) -> names resolved ->
# parts sequenced, repeated, mirrored, phased, scaled, layered (part, bridge)
# -> the flat checked script the compiler takes (expand).
add_library(hal_compose
  bridge.cpp
  expand.cpp
  part.cpp
  program.cpp)
target_link_libraries(hal_compose PUBLIC hal_grammar fmt::fmt)
