# Measurement programs behind documented choices (docs/analyzer.md).
add_executable(hal_analyzer_defaults analyzer_defaults.cpp)
target_link_libraries(hal_analyzer_defaults PRIVATE hal_analyzer fmt::fmt)
target_compile_definitions(hal_analyzer_defaults PRIVATE HAL_MOCAP_DIR="${HAL_MOCAP_DIR}")
