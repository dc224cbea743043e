# Every third-party dependency, each from a Debian package (see README: libeigen3-dev, libxsimd-dev,
# libgtest-dev, libbenchmark-dev, nlohmann-json3-dev, libcli11-dev; OpenMP from GCC's libgomp).
include(strapbenchXsimd)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)
# The gates' baselines (ci/gates): a JSON reader whose errors give the byte offset, and exact number round trips.
find_package(nlohmann_json 3.10 REQUIRED)
# The command lines of strapbench (cli/) and strapbench_bench: CLI11, header-only.
find_package(CLI11 2.1 CONFIG REQUIRED)
if(STRAPBENCH_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(STRAPBENCH_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()
# MPI (Debian's libopenmpi-dev), optional: `propagate` and `montecarlo` over ranks (parallel/). Without it
# parallel/ is one rank and everything else builds and tests the same.
find_package(MPI COMPONENTS CXX QUIET)
option(STRAPBENCH_MPI "propagate and montecarlo over MPI ranks (parallel/)" ${MPI_CXX_FOUND})
if(STRAPBENCH_MPI AND NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "STRAPBENCH_MPI is on but no MPI was found (apt-get install libopenmpi-dev openmpi-bin)")
endif()
message(STATUS "strapbench: MPI ${STRAPBENCH_MPI}")
