# Installs strapbench::kernels (header-only, with the census and the plugin ABI), the CLI and a CMake
# package, so that another project can
#   find_package(strapbench) ... target_link_libraries(app PRIVATE strapbench::kernels)
# or build a kernel plugin (cmake/strapbenchPlugin.cmake: strapbench_add_kernel_plugin) and run
#   ${prefix}/bin/strapbench report --plugin it.so
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

install(TARGETS strapbench_kernels EXPORT strapbenchTargets)
install(DIRECTORY kernels/include/strapbench census/include/strapbench DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS strapbench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
configure_file(cmake/strapbenchPlugin.cmake ${CMAKE_CURRENT_BINARY_DIR}/strapbenchPlugin.cmake @ONLY)
install(EXPORT strapbenchTargets NAMESPACE strapbench:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/strapbench)
configure_package_config_file(cmake/strapbenchConfig.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/strapbenchConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/strapbench
                              PATH_VARS CMAKE_INSTALL_BINDIR)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/strapbenchConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/strapbenchConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/strapbenchConfigVersion.cmake cmake/strapbenchXsimd.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/strapbenchPlugin.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/strapbench)
