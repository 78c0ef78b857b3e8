# SPDX-License-Identifier: Apache-2.0
cmake_minimum_required(VERSION 3.25)
project(hydrosim VERSION 0.3.0 LANGUAGES CXX)

# As a subproject (add_subdirectory, FetchContent) hydrosim builds only the libraries that are
# linked, finds only their dependencies, and sets none of the parent's cache variables or flags.
option(HYDROSIM_BUILD_APPS "Build the hydrosim and hydrosim-bench executables" ${PROJECT_IS_TOP_LEVEL})
option(HYDROSIM_BUILD_TESTS "Build hydrosim's tests (needs the executables)" ${PROJECT_IS_TOP_LEVEL})
option(HYDROSIM_INSTALL "Generate hydrosim's install rules and package config" ${PROJECT_IS_TOP_LEVEL})
option(HYDROSIM_BUILD_PYTHON "Build the Python module hydrosim (pybind11-dev, python3-dev, python3-numpy)"
       ${PROJECT_IS_TOP_LEVEL})
set(HYDROSIM_SIMBODY_ROOT "" CACHE PATH
    "Install prefix of the Simbody to build against (tools/bootstrap's Release build); empty: the system's")

if(PROJECT_IS_TOP_LEVEL)
  if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  endif()
  set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
endif()

include(cmake/hydrosimSimbody.cmake)
include(GNUInstallDirs)

# A missing dependency stops a top-level configure; in a subproject it only removes the layers
# that need it (a parent that links hydrosim::control needs Eigen and nothing else).
macro(hydrosim_find package)
  if(PROJECT_IS_TOP_LEVEL)
    find_package(${package} ${ARGN} REQUIRED)
  else()
    find_package(${package} ${ARGN} QUIET)
  endif()
endmacro()

hydrosim_find(Eigen3 3.3 NO_MODULE)
# A changed choice of Simbody must not keep finding the previous one through the cached Simbody_DIR.
if(DEFINED CACHE{HYDROSIM_SIMBODY_ROOT_IN_USE} AND NOT "${HYDROSIM_SIMBODY_ROOT_IN_USE}" STREQUAL "${HYDROSIM_SIMBODY_ROOT}")
  unset(Simbody_DIR CACHE)
endif()
set(HYDROSIM_SIMBODY_ROOT_IN_USE "${HYDROSIM_SIMBODY_ROOT}" CACHE INTERNAL "HYDROSIM_SIMBODY_ROOT of the last configure")
if(HYDROSIM_SIMBODY_ROOT)
  find_package(Simbody 3.7 CONFIG REQUIRED PATHS "${HYDROSIM_SIMBODY_ROOT}" NO_DEFAULT_PATH)
else()
  hydrosim_find(Simbody 3.7 CONFIG)
endif()
hydrosim_find(tinyxml2)
hydrosim_find(nlohmann_json 3)
hydrosim_find(urdfdom)   # Debian's liburdfdom-dev, for mechanism/ (URDF files)

# Headers are included as <hydrosim/LAYER/NAME.h> inside the project as outside it: the build
# tree's include folder holds hydrosim/LAYER as links to the source folders, and config.h.
set(HYDROSIM_BUILD_INCLUDE_DIR "${PROJECT_BINARY_DIR}/include")
set(HYDROSIM_LAYERS physics control forces model input run report mechanism suite sweep)
file(MAKE_DIRECTORY "${HYDROSIM_BUILD_INCLUDE_DIR}/hydrosim")
foreach(layer IN LISTS HYDROSIM_LAYERS)
  file(CREATE_LINK "${PROJECT_SOURCE_DIR}/${layer}" "${HYDROSIM_BUILD_INCLUDE_DIR}/hydrosim/${layer}" SYMBOLIC)
endforeach()
file(CREATE_LINK "${PROJECT_SOURCE_DIR}/hydrosim.h" "${HYDROSIM_BUILD_INCLUDE_DIR}/hydrosim/hydrosim.h" SYMBOLIC)

# Warnings for hydrosim's own code only (a directory property: the parent's is untouched).
add_compile_options(-Wall -Wextra -Wno-unused-parameter)

# One target per layer; each links only the layers below it (docs/architecture.md).
function(hydrosim_layer name)
  cmake_parse_arguments(L "" "" "SOURCES;PUBLIC" ${ARGN})
  if(L_SOURCES)
    add_library(hydrosim_${name} STATIC ${L_SOURCES})
    set(scope PUBLIC)
  else()
    add_library(hydrosim_${name} INTERFACE)
    set(scope INTERFACE)
  endif()
  add_library(hydrosim::${name} ALIAS hydrosim_${name})
  set_target_properties(hydrosim_${name} PROPERTIES EXPORT_NAME ${name})
  if(L_SOURCES AND NOT PROJECT_IS_TOP_LEVEL)
    set_target_properties(hydrosim_${name} PROPERTIES EXCLUDE_FROM_ALL ON)  # built when linked
  endif()
  target_include_directories(hydrosim_${name} ${scope}
    $<BUILD_INTERFACE:${HYDROSIM_BUILD_INCLUDE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_features(hydrosim_${name} ${scope} cxx_std_17)
  target_link_libraries(hydrosim_${name} ${scope} ${L_PUBLIC})
  set_property(GLOBAL APPEND PROPERTY HYDROSIM_TARGETS hydrosim_${name})
endfunction()

# The Python module is a shared object that links the layers' static libraries, so they are
# compiled position-independent (Debian's g++ makes position-independent executables anyway).
if(HYDROSIM_BUILD_PYTHON)
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    # Debian's interpreter, the one python3-numpy, -pytest and -nbclient are installed for: a
    # python3 first on PATH (pyenv's, a venv's) may have none of them. -DPython_EXECUTABLE=... chooses another.
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  hydrosim_find(Python 3.9 COMPONENTS Interpreter Development.Module)
  set(PYBIND11_FINDPYTHON ON)
  hydrosim_find(pybind11 2.6 CONFIG)
  if(TARGET pybind11::module)
    set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  endif()
endif()

add_subdirectory(physics)
if(TARGET Eigen3::Eigen)
  add_subdirectory(control)
endif()
if(TARGET SimTKsimbody)
  hydrosim_simbody_ndebug(HYDROSIM_SIMBODY_NDEBUG)
  add_subdirectory(forces)
  if(TARGET hydrosim_control)
    add_subdirectory(model)
  endif()
endif()
if(TARGET hydrosim_control AND TARGET tinyxml2::tinyxml2)
  add_subdirectory(input)
endif()
set(HYDROSIM_MECHANISM_TARGET)
if(TARGET hydrosim_model AND TARGET hydrosim_input)
  add_subdirectory(run)
  if(TARGET nlohmann_json::nlohmann_json)
    add_subdirectory(report)
    if(TARGET urdfdom::urdfdom_model)
      add_subdirectory(mechanism)
      add_subdirectory(suite)
      add_subdirectory(sweep)
      set(HYDROSIM_MECHANISM_TARGET hydrosim::sweep hydrosim::suite hydrosim::mechanism)
    endif()
    # Everything a consumer needs: the force element, controllers, the Simbody adapter, scenario
    # loading, running and outputs, URDF mechanisms and what runs them, sweeps and test suites (in
    # a subproject only if urdfdom is there).
    hydrosim_layer(hydrosim PUBLIC ${HYDROSIM_MECHANISM_TARGET} hydrosim::report hydrosim::run hydrosim::input
                   hydrosim::model hydrosim::forces hydrosim::control hydrosim::physics)
  endif()
endif()
set(HYDROSIM_SIMBODY_NDEBUG_VALUE 0)
if(HYDROSIM_SIMBODY_NDEBUG)
  set(HYDROSIM_SIMBODY_NDEBUG_VALUE 1)
endif()
set(HYDROSIM_HAS_MECHANISM_VALUE 0)
if(TARGET hydrosim_mechanism)
  set(HYDROSIM_HAS_MECHANISM_VALUE 1)
endif()
configure_file(cmake/config.h.in "${HYDROSIM_BUILD_INCLUDE_DIR}/hydrosim/config.h" @ONLY)
if(NOT TARGET hydrosim_hydrosim)
  message(STATUS "hydrosim: dependencies missing (Eigen3, Simbody, tinyxml2, nlohmann_json, urdfdom); "
                 "only some layers are available")
endif()

if(HYDROSIM_BUILD_APPS AND TARGET hydrosim_hydrosim AND TARGET hydrosim_mechanism)
  add_subdirectory(apps)
endif()

if(HYDROSIM_BUILD_PYTHON AND TARGET pybind11::module AND TARGET hydrosim_hydrosim AND TARGET hydrosim_mechanism)
  add_subdirectory(python)
endif()

if(HYDROSIM_BUILD_TESTS AND TARGET hydrosim_hydrosim AND TARGET hydrosim_mechanism AND TARGET hydrosim)
  enable_testing()
  add_subdirectory(tests)
endif()

if(HYDROSIM_INSTALL)
  include(cmake/hydrosimInstall.cmake)
endif()
