# Measurement programs behind documented choices (docs/analyzer.md).
add_executable(hal_analyzer_defaults analyzer_defaults.cpp)
target_link_libraries(hal_analyzer_defaults PRIVATE hal_analyzer hal_corpus fmt::fmt)

# The compiler's round trip on the paper's Table 2 stand-ins and the 20 walks,
# both synthesis methods (docs/compiler.md).
add_executable(hal_compiler_table compiler_table.cpp)
target_link_libraries(hal_compiler_table PRIVATE hal_compiler hal_corpus fmt::fmt)

# Holds: what each hold speed finds on the same clips, and what it costs the
# round trip (docs/analyzer.md, "Holds").
add_executable(hal_hold_table hold_table.cpp)
target_link_libraries(hal_hold_table PRIVATE hal_compiler hal_corpus fmt::fmt)

# hal analyze --cycles against hal analyze on the 20 walks: size and round-trip
# accuracy (docs/analyzer.md, "Cycles").
add_executable(hal_cycles_table cycles_table.cpp)
target_link_libraries(hal_cycles_table PRIVATE hal_compiler hal_measures hal_corpus hal_metrics fmt::fmt)
