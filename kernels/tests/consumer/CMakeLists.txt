# A separate project that uses the installed package, as another team's project would.
cmake_minimum_required(VERSION 3.25)
project(strapbench_consumer LANGUAGES CXX)
find_package(strapbench 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE strapbench::kernels)
target_compile_options(consumer PRIVATE -march=native)
