find_package(benchmark REQUIRED)

# Parse + check throughput on a generated 10 MB script (MB/s).
add_executable(hal_bench_front_end front_end_bench.cpp)
target_link_libraries(hal_bench_front_end PRIVATE hal_grammar benchmark::benchmark)

# CTest runs each benchmark once, briefly, so it cannot rot; figures come from
# running the program itself.
if(HAL_BUILD_TESTS)
  add_test(NAME bench.front_end_runs
    COMMAND hal_bench_front_end --benchmark_min_time=0.01 --benchmark_filter=BM_Parse$)
endif()
