# hal_grammar: the notation. Text -> AST (parser) -> checked script (checker),
# and AST -> canonical text (printer).
add_library(hal_grammar
  ast.cpp
  channel.cpp
  checker.cpp
  kineteme.cpp
  number.cpp
  parser.cpp
  printer.cpp
  script_writer.cpp
  skeleton_check.cpp
  statement.cpp)
target_link_libraries(hal_grammar PUBLIC hal_diagnostics Boost::headers fmt::fmt)
