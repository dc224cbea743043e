# strapbench::census: the operation census (a counting scalar that instantiates a kernel step), header-only,
# shared by bench/ (flops per vehicle-step beside the timings) and validate/ (accuracy against cost).
add_library(strapbench_census INTERFACE)
add_library(strapbench::census ALIAS strapbench_census)
target_include_directories(strapbench_census INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(strapbench_census INTERFACE strapbench::kernels)
