find_package(benchmark REQUIRED)

# Parse + check throughput on a generated 10 MB script (MB/s).
add_executable(hal_bench_front_end front_end_bench.cpp)
target_link_libraries(hal_bench_front_end PRIVATE hal_grammar benchmark::benchmark)

# BVH and AMC reading and writing: generated ~20 MB files and the largest
# corpus BVH and AMC (MB/s); forward kinematics of a 31-joint skeleton
# (frames/s).
add_executable(hal_bench_runtime acclaim_bench.cpp bvh_bench.cpp fk_bench.cpp)
target_link_libraries(hal_bench_runtime PRIVATE hal_runtime hal_corpus benchmark::benchmark)

# Analysis of the CMU AMC clips: samples/s (frames × DOFs) for analyze()
# and its steps, files/s end to end.
add_executable(hal_bench_analyzer analyzer_bench.cpp)
target_link_libraries(hal_bench_analyzer PRIVATE hal_analyzer hal_corpus benchmark::benchmark)

# Compilation of a 62-DOF script (the analysis of CMU 16_15, or a generated
# one without the corpus): samples/s (frames × DOFs) for compile_action, the
# synthesis alone and the sampling alone, both methods.
add_executable(hal_bench_compiler compiler_bench.cpp)
target_link_libraries(hal_bench_compiler PRIVATE hal_compiler hal_corpus benchmark::benchmark)

# Composition: expanding a 62-DOF cycle repeated 10,000 times (from CMU
# 16_15's analysis, or generated), plain and mirrored and phased, atoms/s and
# cycles/s; parse + check + expand of a composed file, bytes/s and atoms/s.
add_executable(hal_bench_compose compose_bench.cpp)
target_link_libraries(hal_bench_compose PRIVATE hal_compose hal_analyzer hal_corpus benchmark::benchmark)

# hal lsp: a change to a 5,000-line script through the server (parse, check
# with the skeleton, composition, diagnostics as JSON-RPC), ms per change.
add_executable(hal_bench_lsp lsp_bench.cpp)
target_link_libraries(hal_bench_lsp PRIVATE hal_lsp benchmark::benchmark)
target_compile_definitions(hal_bench_lsp PRIVATE HAL_EXAMPLES_DIR="${CMAKE_SOURCE_DIR}/examples")

# CTest runs each benchmark once, briefly, so it cannot rot; figures come from
# running the program itself.
if(HAL_BUILD_TESTS)
  add_test(NAME bench.lsp_runs
    COMMAND hal_bench_lsp --benchmark_min_time=0.01 --benchmark_filter=BM_LspChangeValid)
  add_test(NAME bench.front_end_runs
    COMMAND hal_bench_front_end --benchmark_min_time=0.01 --benchmark_filter=BM_Parse$)
  add_test(NAME bench.bvh_runs
    COMMAND hal_bench_runtime --benchmark_min_time=0.01 --benchmark_filter=BM_BvhReadGenerated)
  add_test(NAME bench.fk_runs
    COMMAND hal_bench_runtime --benchmark_min_time=0.01 --benchmark_filter=BM_ForwardKinematics)
  add_test(NAME bench.acclaim_runs
    COMMAND hal_bench_runtime --benchmark_min_time=0.01 --benchmark_filter=BM_AmcReadGenerated)
  add_test(NAME bench.analyzer_runs
    COMMAND hal_bench_analyzer --benchmark_min_time=0.01 --benchmark_filter=BM_Segment)
  add_test(NAME bench.compiler_runs
    COMMAND hal_bench_compiler --benchmark_min_time=0.01 --benchmark_filter=BM_CompileAction)
  add_test(NAME bench.compose_runs
    COMMAND hal_bench_compose --benchmark_min_time=0.01 --benchmark_filter=BM_FrontEndComposed)
endif()
