# strapbench_bench: Google Benchmark over the whole catalogue, with its baselines (README.md here).
add_executable(strapbench_bench bench_main.cpp limits.cpp targets.cpp io_bench.cpp)
target_link_libraries(strapbench_bench PRIVATE strapbench::kernels strapbench::census strapbench::montecarlo strapbench::validate strapbench::io strapbench_eigen_baseline benchmark::benchmark
                                               OpenMP::OpenMP_CXX strapbench_options)

if(STRAPBENCH_BUILD_TESTS)
  add_subdirectory(tests)
endif()
