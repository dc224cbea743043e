# strapbench::validate — kernel output against reference truth: error metrics, the accuracy matrix (every
# kernel × motion case × rate), its analysis (orders, closed forms, Pareto fronts, recommendations) and the
# report's files. `strapbench report` (cli/cmd_report.cpp) drives it; plot_report.py draws its results.json.
add_library(strapbench_validate STATIC
  src/errors.cpp src/nav_metrics.cpp src/reference_set.cpp src/order_fit.cpp src/theory.cpp
  src/kernel_table.cpp src/kernel_table_nav.cpp src/kernel_table_lanes.cpp src/kernel_table_algorithm.cpp
  src/kernel_table_cost.cpp
  src/matrix.cpp src/analysis.cpp src/results_json.cpp src/report_markdown.cpp src/bench_json.cpp
  src/grade_tables.cpp src/polar_table.cpp src/compare.cpp src/plugin.cpp src/program_kernel.cpp src/record_score.cpp
  src/callable_kernel.cpp src/report_job.cpp)
add_library(strapbench::validate ALIAS strapbench_validate)
target_include_directories(strapbench_validate PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(strapbench_validate PUBLIC strapbench::io strapbench::kernels strapbench::reference
                      PRIVATE strapbench::census strapbench::errorstate strapbench::engine strapbench_options OpenMP::OpenMP_CXX
                              nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})

if(STRAPBENCH_BUILD_TESTS)
  add_subdirectory(tests)
endif()
