# reference_bench: how long generating a reference takes (10 min at 1 kHz, every motion).
add_executable(reference_bench reference_bench.cpp)
target_link_libraries(reference_bench PRIVATE strapbench::reference strapbench_options benchmark::benchmark)
