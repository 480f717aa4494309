# The binary kineteme codec: checked script <-> .halb bytes (docs/codec.md).
add_library(hal_codec
  binarization.cpp
  crc32.cpp
  decode.cpp
  encode.cpp
  grid.cpp
  payload.cpp
  range_coder.cpp)
target_link_libraries(hal_codec PUBLIC hal_grammar PRIVATE fmt::fmt)
