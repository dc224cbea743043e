strapbench_add_test(NAME bench_counting_test SOURCES counting_test.cpp LIBS strapbench::census LABELS unit)

# The binary end to end, and Google Benchmark's compare.py on its JSON. compare.py is Debian's
# libbenchmark-tools; it imports scipy, which Debian installs for its own /usr/bin/python3.
find_file(STRAPBENCH_GBENCH_COMPARE compare.py PATHS /usr/share/benchmark NO_DEFAULT_PATH)
find_program(STRAPBENCH_SYSTEM_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
foreach(var STRAPBENCH_GBENCH_COMPARE STRAPBENCH_SYSTEM_PYTHON3)
  if(NOT ${var})
    message(WARNING "${var} not found: BenchJson.GoogleBenchmarksCompareToolReadsIt will fail (scripts/setup.sh)")
    set(${var} "")
  endif()
endforeach()
strapbench_add_test(NAME bench_json_test SOURCES bench_json_test.cpp LIBS strapbench::kernels LABELS unit)
target_compile_definitions(bench_json_test PRIVATE STRAPBENCH_BENCH_EXE="$<TARGET_FILE:strapbench_bench>"
                           STRAPBENCH_GBENCH_COMPARE="${STRAPBENCH_GBENCH_COMPARE}"
                           STRAPBENCH_SYSTEM_PYTHON3="${STRAPBENCH_SYSTEM_PYTHON3}")
add_dependencies(bench_json_test strapbench_bench)
