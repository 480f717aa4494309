# The `hal` executable: one subcommand per file.
add_executable(hal main.cpp io.cpp check_command.cpp fmt_command.cpp)
target_link_libraries(hal PRIVATE hal_grammar CLI11::CLI11)
