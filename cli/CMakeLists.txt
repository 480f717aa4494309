# The `hal` executable: one subcommand per file.
add_executable(hal main.cpp io.cpp check_command.cpp fmt_command.cpp)
target_link_libraries(hal PRIVATE hal_grammar CLI11::CLI11)
# build/hal, where README's commands call it
set_target_properties(hal PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
