# Google Benchmark timings of the solver's hot paths (docs/performance.md). Not run by
# ctest: `build/bin/sedisph_bench [--threads=N] [--benchmark_filter=...]`.
# The option lives here so the top-level CMakeLists.txt needs one add_subdirectory line.
option(SEDISPH_BUILD_BENCHMARKS "Build the Google Benchmark timings (benchmarks/)" ON)
if(NOT SEDISPH_BUILD_BENCHMARKS)
  return()
endif()
find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  message(STATUS "Google Benchmark not found (libbenchmark-dev): benchmarks/ skipped")
  return()
endif()
add_executable(sedisph_bench bench_solver.cpp)
target_link_libraries(sedisph_bench PRIVATE sedisph_solver benchmark::benchmark)
target_compile_options(sedisph_bench PRIVATE ${SEDISPH_WARNINGS})
