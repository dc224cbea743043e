# The `strapbench` executable: one subcommand per cmd_*.cpp, dispatched from main.cpp.
# The command lines: CLI11, with the option groups the subcommands share (options.hpp).
add_library(strapbench_cli_options STATIC options.cpp)
target_link_libraries(strapbench_cli_options PUBLIC CLI11::CLI11 strapbench::io strapbench::kernels
                      PRIVATE strapbench_options)

add_executable(strapbench main.cpp memory.cpp cmd_report.cpp cmd_kernels.cpp cmd_mechanize.cpp cmd_reference.cpp
                          cmd_gate.cpp)
target_link_libraries(strapbench PRIVATE strapbench_cli_options strapbench::io strapbench::kernels strapbench::reference
                                         strapbench::validate strapbench::sensors strapbench_gates strapbench::parallel
                                         strapbench_options)
# propagate: the batch engine, threaded with OpenMP.
target_sources(strapbench PRIVATE cmd_propagate.cpp)
set_source_files_properties(cmd_propagate.cpp PROPERTIES COMPILE_OPTIONS "${STRAPBENCH_ENGINE_SCHED_FLAGS}")
target_link_libraries(strapbench PRIVATE strapbench::engine OpenMP::OpenMP_CXX)
# report: the build it states, and the plotting script it runs (with Debian's python3, which has matplotlib).
target_compile_definitions(strapbench PRIVATE STRAPBENCH_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
                           STRAPBENCH_PLOT_SCRIPT="${PROJECT_SOURCE_DIR}/validate/plot_report.py"
                           STRAPBENCH_SYSTEM_PYTHON3="/usr/bin/python3"
                           STRAPBENCH_SPEED_GATE_SCRIPT="${PROJECT_SOURCE_DIR}/ci/gates/speed_gate.py")
# montecarlo: the Monte Carlo against the error-state model, and its plot.
target_sources(strapbench PRIVATE cmd_montecarlo.cpp)
target_link_libraries(strapbench PRIVATE strapbench::montecarlo)
target_compile_definitions(strapbench PRIVATE
                           STRAPBENCH_MONTECARLO_PLOT_SCRIPT="${PROJECT_SOURCE_DIR}/montecarlo/plot_montecarlo.py")
# compare: a navigation file against a truth file, and its plot.
target_sources(strapbench PRIVATE cmd_compare.cpp)
target_compile_definitions(strapbench PRIVATE
                           STRAPBENCH_COMPARE_PLOT_SCRIPT="${PROJECT_SOURCE_DIR}/validate/plot_compare.py")
# --version: the project's version and the build's instruction set.
target_sources(strapbench PRIVATE version.cpp)
target_compile_definitions(strapbench PRIVATE STRAPBENCH_VERSION="${PROJECT_VERSION}"
                           STRAPBENCH_MARCH="${STRAPBENCH_ARCH}")
install(TARGETS strapbench)

if(STRAPBENCH_BUILD_TESTS)
  add_subdirectory(tests)
endif()
