# Measurement programs behind documented choices (docs/analyzer.md).
add_executable(hal_analyzer_defaults analyzer_defaults.cpp)
target_link_libraries(hal_analyzer_defaults PRIVATE hal_analyzer hal_corpus fmt::fmt)

# The compiler's round trip on the paper's Table 2 stand-ins and the 20 walks,
# both synthesis methods (docs/compiler.md).
add_executable(hal_compiler_table compiler_table.cpp)
target_link_libraries(hal_compiler_table PRIVATE hal_compiler hal_corpus fmt::fmt)
