# Installs strapbench::kernels (header-only) and a CMake package, so that another project can
#   find_package(strapbench) ... target_link_libraries(app PRIVATE strapbench::kernels)
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

install(TARGETS strapbench_kernels EXPORT strapbenchTargets)
install(DIRECTORY kernels/include/strapbench DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT strapbenchTargets NAMESPACE strapbench:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/strapbench)
configure_package_config_file(cmake/strapbenchConfig.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/strapbenchConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/strapbench)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/strapbenchConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/strapbenchConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/strapbenchConfigVersion.cmake cmake/strapbenchXsimd.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/strapbench)
