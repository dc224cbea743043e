# strapbench_bench: Google Benchmark over the whole catalogue, with its baselines (README.md here).
add_executable(strapbench_bench bench_main.cpp baselines.cpp limits.cpp targets.cpp io_bench.cpp)
# The engine's TU scheduled, the scalar and Eigen baselines' (baselines.cpp) not: bench/README.md, "Build flags".
set_source_files_properties(bench_main.cpp PROPERTIES COMPILE_OPTIONS "${STRAPBENCH_ENGINE_SCHED_FLAGS}")
target_link_libraries(strapbench_bench PRIVATE strapbench::engine strapbench::kernels strapbench::census strapbench::montecarlo_driver strapbench::validate strapbench::io strapbench_eigen_baseline benchmark::benchmark
                                               OpenMP::OpenMP_CXX CLI11::CLI11 strapbench_options)

if(STRAPBENCH_BUILD_TESTS)
  add_subdirectory(tests)
endif()
