# strapbench::parallel — the ranks of one job (world.hpp): MPI with STRAPBENCH_MPI (src/world_mpi.cpp), one
# rank without it (src/world_serial.cpp); the block decomposition of the vehicles (src/owned.cpp).
if(STRAPBENCH_MPI)
  set(strapbench_world src/world_mpi.cpp)
else()
  set(strapbench_world src/world_serial.cpp)
endif()
add_library(strapbench_parallel STATIC src/owned.cpp ${strapbench_world})
add_library(strapbench::parallel ALIAS strapbench_parallel)
target_include_directories(strapbench_parallel PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(strapbench_parallel PRIVATE strapbench_options)
if(STRAPBENCH_MPI)
  target_link_libraries(strapbench_parallel PRIVATE MPI::MPI_CXX)
endif()

if(STRAPBENCH_BUILD_TESTS)
  add_subdirectory(tests)
endif()
