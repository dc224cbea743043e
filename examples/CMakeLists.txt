# The plugin examples (examples/README.md), a project of their own built as another team builds its plugins:
# against the installed package, with find_package(strapbench).
cmake_minimum_required(VERSION 3.25)
project(strapbench_examples LANGUAGES CXX)
find_package(strapbench 0.1 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

# A scalar-only kernel in plain Eigen with a state of its own.
strapbench_add_kernel_plugin(eigen_seed SOURCES eigen_seed/plugin.cpp)
target_link_libraries(eigen_seed PRIVATE Eigen3::Eigen)
# The same kernel, same name, its coning term removed: the regression the accuracy gate must catch.
strapbench_add_kernel_plugin(eigen_seed_no_coning SOURCES eigen_seed/plugin.cpp)
target_compile_definitions(eigen_seed_no_coning PRIVATE EIGEN_SEED_CONING=0)
target_link_libraries(eigen_seed_no_coning PRIVATE Eigen3::Eigen)
# A lane-generic kernel: the source file exporting it is written from KERNELS.
strapbench_add_kernel_plugin(lane_seed KERNELS LaneSeed HEADERS lane_seed/lane_seed.hpp)
# The same step as a standalone program on strapbench's text files (`report --program`): nothing of
# strapbench but the formats. -ffp-contract=off as strapbench's own kernels (the floating-point rule,
# kernels/README.md): a fused multiply-add would round differently from the seed it is compared with.
add_executable(eigen_program eigen_program/main.cpp)
target_compile_features(eigen_program PRIVATE cxx_std_20)
target_compile_options(eigen_program PRIVATE -ffp-contract=off)
target_link_libraries(eigen_program PRIVATE Eigen3::Eigen)
