# hal_corpus: where the shared motion-capture corpus is (never copied into
# the repository) and the named sets of ../shared/mocap/README.md, for the
# tests, the benchmarks and the measurement tools.
add_library(hal_corpus corpus.cpp)
target_link_libraries(hal_corpus PUBLIC hal_runtime)
target_compile_definitions(hal_corpus PRIVATE HAL_MOCAP_DIR="${HAL_MOCAP_DIR}")
