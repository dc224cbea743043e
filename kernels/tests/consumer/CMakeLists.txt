# A separate project that uses the installed package, as another team's project would.
cmake_minimum_required(VERSION 3.25)
project(strapbench_consumer LANGUAGES CXX)
find_package(strapbench 0.1 REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE strapbench::kernels)
# The README's batch example (run.cmake writes it here from README.md).
add_executable(readme_example readme_example.cpp)
target_link_libraries(readme_example PRIVATE strapbench::kernels OpenMP::OpenMP_CXX)
foreach(t consumer readme_example)
  target_compile_options(${t} PRIVATE -march=native)
  target_compile_features(${t} PRIVATE cxx_std_20)
endforeach()
