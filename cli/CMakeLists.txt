# hal_front_end: a script through the whole front end (script_front_end.hpp)
# and what it needs (file I/O, skeletons): for the commands and for hal lsp.
add_library(hal_front_end STATIC
  io.cpp
  problems.cpp
  json_output.cpp
  load_motion.cpp
  skeleton_channels.cpp
  mirror_rules.cpp
  script_front_end.cpp)
target_link_libraries(hal_front_end PUBLIC hal_compose hal_compiler hal_grammar hal_runtime CLI11::CLI11)

# The `hal` executable: one subcommand per file.
add_executable(hal
  main.cpp
  figure_output.cpp
  motion_input.cpp
  lsp_command.cpp
  expand_command.cpp
  check_command.cpp
  convert_command.cpp
  fmt_command.cpp
  info_command.cpp
  analysis_options.cpp
  analyze_command.cpp
  compile_command.cpp
  roundtrip_command.cpp
  diff_command.cpp
  error_report.cpp
  measure_command.cpp
  measure_tables_command.cpp
  compress_bench_command.cpp
  encode_command.cpp
  decode_command.cpp
  plot_command.cpp
  view_command.cpp
  write_motion.cpp
  batch.cpp
  progress.cpp)
find_package(Threads REQUIRED)
target_link_libraries(hal PRIVATE hal_front_end hal_lsp hal_compose hal_analyzer hal_codec hal_compiler hal_compression hal_figures hal_grammar hal_runtime hal_viewer
  CLI11::CLI11 Threads::Threads)
# build/hal, where README's commands call it
set_target_properties(hal PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
