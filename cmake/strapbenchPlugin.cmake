# strapbench_add_kernel_plugin(<target> SOURCES <file>... [KERNELS <Type>... HEADERS <header>...])
#
# Builds a kernel plugin: a shared library exporting the plugin ABI (strapbench/plugin/abi.h) that
# `strapbench report|gate accuracy|kernels --plugin <file>` load (kernels/README.md, "Testing your own
# mechanization"). With KERNELS, a source is written that includes HEADERS and exports those kernel types
# (STRAPBENCH_EXPORT_KERNELS, strapbench/plugin/export.hpp); without, one of SOURCES exports them itself.
# The library gets the floating-point rule and the -march of the strapbench it is loaded into (the loader
# checks both), hidden symbols but the ABI's one, and no `lib` prefix; the written source also the
# scheduling flags of strapbench's own batch engine.
set(STRAPBENCH_PLUGIN_ARCH "@STRAPBENCH_ARCH@" CACHE STRING
    "-march of strapbench's own build, which its plugins must share (the loader checks the lane width)")
function(strapbench_add_kernel_plugin target)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "SOURCES;KERNELS;HEADERS")
  if(arg_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "strapbench_add_kernel_plugin(${target}): unknown arguments ${arg_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT arg_SOURCES AND NOT arg_KERNELS)
    message(FATAL_ERROR "strapbench_add_kernel_plugin(${target}): give SOURCES, KERNELS or both")
  endif()
  set(sources ${arg_SOURCES})
  if(arg_KERNELS)
    set(text "// Written by strapbench_add_kernel_plugin(${target}): the plugin's table.\n")
    foreach(header IN LISTS arg_HEADERS)
      string(APPEND text "#include \"${header}\"\n")
    endforeach()
    list(JOIN arg_KERNELS ", " kernels)
    string(APPEND text "#include <strapbench/plugin/export.hpp>\nSTRAPBENCH_EXPORT_KERNELS(${kernels})\n")
    set(exports "${CMAKE_CURRENT_BINARY_DIR}/${target}_exports.cpp")
    file(CONFIGURE OUTPUT "${exports}" CONTENT "${text}" @ONLY)
    list(APPEND sources "${exports}")
    # The batch engine is instantiated in this file: GCC's pre-allocation scheduling, as strapbench's own
    # engine is built (its bench/README.md, "Build flags"). Not on SOURCES: scalar loops run slower with it.
    set_source_files_properties("${exports}" PROPERTIES COMPILE_OPTIONS
                                "$<$<CXX_COMPILER_ID:GNU>:-fschedule-insns;-fsched-pressure>")
  endif()
  add_library(${target} MODULE ${sources})
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  # The batch engine's threads (the loader times it on one; a plugin's own use may want more).
  find_package(OpenMP REQUIRED COMPONENTS CXX)
  target_link_libraries(${target} PRIVATE strapbench::kernels OpenMP::OpenMP_CXX)
  target_compile_features(${target} PRIVATE cxx_std_20)
  if(STRAPBENCH_PLUGIN_ARCH)
    target_compile_options(${target} PRIVATE -march=${STRAPBENCH_PLUGIN_ARCH})
  endif()
  set_target_properties(${target} PROPERTIES PREFIX "" CXX_VISIBILITY_PRESET hidden
                                             VISIBILITY_INLINES_HIDDEN ON)
endfunction()
