# The `strapbench` Python module (pybind11 and numpy from Debian's python3-pybind11 and python3-numpy, for
# Debian's /usr/bin/python3): built when pybind11 is found (option STRAPBENCH_PYTHON), never under the
# sanitizers (an instrumented module cannot load into an uninstrumented interpreter).
set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for (Debian's)")
set(PYTHON_EXECUTABLE ${Python3_EXECUTABLE})
find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
if(Python3_FOUND)
  find_package(pybind11 CONFIG QUIET)
endif()
set(strapbench_python_default OFF)
if(pybind11_FOUND AND NOT STRAPBENCH_SANITIZE)
  set(strapbench_python_default ON)
endif()
option(STRAPBENCH_PYTHON "The strapbench Python module (python/)" ${strapbench_python_default})
message(STATUS "strapbench: Python module ${STRAPBENCH_PYTHON}")
if(NOT STRAPBENCH_PYTHON)
  return()
endif()
if(NOT pybind11_FOUND)
  message(FATAL_ERROR "STRAPBENCH_PYTHON is on but pybind11 was not found (apt-get install python3-pybind11 "
                      "python3-dev)")
endif()

# The static libraries the module links go into a shared object: the engine (runs.cpp takes its
# VehicleBatch<K> from strapbench::engine, catalogue_batches.hpp, instead of compiling the 34 again), the
# validation and the gates (report() and gate_accuracy(), external.cpp).
set_target_properties(strapbench_io strapbench_reference strapbench_engine strapbench_validate strapbench_gates
                      strapbench_sensors PROPERTIES POSITION_INDEPENDENT_CODE ON)

# NO_EXTRAS: no link-time optimization and no stripping, so that the module is compiled as the CLI is.
pybind11_add_module(strapbench_python MODULE NO_EXTRAS src/module.cpp src/runs.cpp src/external.cpp)
target_compile_definitions(strapbench_python PRIVATE STRAPBENCH_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
                           STRAPBENCH_PLOT_SCRIPT="${PROJECT_SOURCE_DIR}/validate/plot_report.py")
set_source_files_properties(src/runs.cpp PROPERTIES COMPILE_OPTIONS "${STRAPBENCH_ENGINE_SCHED_FLAGS}")
set_target_properties(strapbench_python PROPERTIES OUTPUT_NAME strapbench)
target_link_libraries(strapbench_python PRIVATE strapbench::io strapbench::reference strapbench::engine
                                                strapbench::validate strapbench_gates OpenMP::OpenMP_CXX
                                                strapbench_options)

if(STRAPBENCH_BUILD_TESTS)
  # pytest through CTest: the module against the CLI (run from the tests by STRAPBENCH_EXE), and the
  # README's example into a temporary directory.
  add_test(NAME Python.module COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                                      ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(Python.module PROPERTIES LABELS "unit;fast" COST 80 ENVIRONMENT
                       "PYTHONPATH=$<TARGET_FILE_DIR:strapbench_python>;STRAPBENCH_EXE=$<TARGET_FILE:strapbench>;OMP_WAIT_POLICY=passive")
  add_test(NAME Python.example COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/examples/kernel_vs_reference.py
                                       --duration 20 --out ${CMAKE_CURRENT_BINARY_DIR}/example)
  set_tests_properties(Python.example PROPERTIES LABELS "unit;fast" ENVIRONMENT
                       "PYTHONPATH=$<TARGET_FILE_DIR:strapbench_python>;MPLBACKEND=Agg")
endif()
