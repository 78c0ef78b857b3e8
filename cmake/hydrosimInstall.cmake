# SPDX-License-Identifier: Apache-2.0
# Install rules: headers under include/hydrosim/LAYER, the libraries, and a package config with
# a version file, so that an out-of-tree project needs only
#   find_package(hydrosim CONFIG REQUIRED)
#   target_link_libraries(app PRIVATE hydrosim::hydrosim)
include(CMakePackageConfigHelpers)

get_property(targets GLOBAL PROPERTY HYDROSIM_TARGETS)
install(TARGETS ${targets} EXPORT hydrosimTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
foreach(layer IN LISTS HYDROSIM_LAYERS)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${layer}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/hydrosim/${layer}
          FILES_MATCHING PATTERN "*.h")
endforeach()
install(FILES ${PROJECT_SOURCE_DIR}/hydrosim.h ${HYDROSIM_BUILD_INCLUDE_DIR}/hydrosim/config.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/hydrosim)

set(HYDROSIM_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/hydrosim)
install(EXPORT hydrosimTargets NAMESPACE hydrosim:: DESTINATION ${HYDROSIM_CMAKE_DIR})
# What the config must find again, exactly as found here.
set(HYDROSIM_FOUND_SIMBODY_DIR "${Simbody_DIR}")
set(HYDROSIM_FOUND_SIMBODY_VERSION "${Simbody_VERSION}")
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/hydrosimConfig.cmake.in
  ${PROJECT_BINARY_DIR}/hydrosimConfig.cmake INSTALL_DESTINATION ${HYDROSIM_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/hydrosimConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/hydrosimConfig.cmake ${PROJECT_BINARY_DIR}/hydrosimConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/hydrosimSimbody.cmake
        DESTINATION ${HYDROSIM_CMAKE_DIR})
