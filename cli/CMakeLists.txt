# The `hal` executable: one subcommand per file.
add_executable(hal
  main.cpp
  io.cpp
  load_motion.cpp
  skeleton_channels.cpp
  check_command.cpp
  convert_command.cpp
  fmt_command.cpp
  info_command.cpp)
target_link_libraries(hal PRIVATE hal_grammar hal_runtime CLI11::CLI11)
# build/hal, where README's commands call it
set_target_properties(hal PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
