# The installed CMake package: find_package(autoland COMPONENTS core [io]).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(AUTOLAND_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/autoland)

install(DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/generated/autoland
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

configure_package_config_file(cmake/autolandConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/autolandConfig.cmake
  INSTALL_DESTINATION ${AUTOLAND_INSTALL_CMAKEDIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/autolandConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/autolandConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/autolandConfigVersion.cmake
              ${CMAKE_CURRENT_SOURCE_DIR}/cmake/OpenCVFromLibraries.cmake
        DESTINATION ${AUTOLAND_INSTALL_CMAKEDIR})
