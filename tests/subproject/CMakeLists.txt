# SPDX-License-Identifier: Apache-2.0
# A parent project that takes hydrosim in with add_subdirectory (tests/build_as_subproject.cmake
# configures it): it has its own flags and cache variables and the NDEBUG setting opposite to the
# Simbody's, finds no tinyxml2, nlohmann_json, CLI11 or GTest, and links hydrosim::control and
# hydrosim::forces only. Configuring fails if hydrosim changes any of the parent's cache variables
# or flags, or defines executables or tests. With -DONLY_URDFDOM_MISSING=ON (and urdfdom disabled)
# it only checks that every layer but hydrosim::mechanism, hydrosim::suite and hydrosim::sweep is there.
cmake_minimum_required(VERSION 3.25)
project(hydrosim_as_subproject LANGUAGES CXX)

set(CMAKE_CXX_FLAGS_RELEASE "-O1 -DPARENT_FLAG" CACHE STRING "the parent's own" FORCE)
set(PARENT_SETTING "kept" CACHE STRING "a cache variable of the parent")
if(PARENT_NDEBUG)
  add_compile_definitions(NDEBUG)
endif()

get_cmake_property(before CACHE_VARIABLES)
foreach(v IN LISTS before)
  set(before_${v} "$CACHE{${v}}")
endforeach()
set(flags_before "${CMAKE_CXX_FLAGS}|${CMAKE_CXX_FLAGS_RELEASE}|${CMAKE_CXX_FLAGS_DEBUG}|${CMAKE_BUILD_TYPE}")

add_subdirectory(${HYDROSIM_SOURCE_DIR} hydrosim)

foreach(v IN LISTS before)
  if(NOT "$CACHE{${v}}" STREQUAL "${before_${v}}")
    message(FATAL_ERROR "hydrosim changed the parent's cache variable ${v}: '${before_${v}}' -> '$CACHE{${v}}'")
  endif()
endforeach()
if(NOT "${CMAKE_CXX_FLAGS}|${CMAKE_CXX_FLAGS_RELEASE}|${CMAKE_CXX_FLAGS_DEBUG}|${CMAKE_BUILD_TYPE}" STREQUAL flags_before)
  message(FATAL_ERROR "hydrosim changed the parent's flags")
endif()
if(ONLY_URDFDOM_MISSING)
  # A parent with every dependency but urdfdom: only hydrosim::mechanism, hydrosim::suite and
  # hydrosim::sweep (which run mechanism scenarios too) are missing (configured, not built).
  foreach(t hydrosim::physics hydrosim::control hydrosim::forces hydrosim::model hydrosim::input hydrosim::run
            hydrosim::report hydrosim::hydrosim)
    if(NOT TARGET ${t})
      message(FATAL_ERROR "hydrosim as a subproject without urdfdom lacks ${t}, which does not need it")
    endif()
  endforeach()
  if(TARGET hydrosim::mechanism)
    message(FATAL_ERROR "hydrosim as a subproject defined hydrosim::mechanism without urdfdom")
  endif()
  return()
endif()
foreach(t hydrosim hydrosim-bench hydrosim_tests hydrosim::input hydrosim::mechanism)
  if(TARGET ${t})
    message(FATAL_ERROR "hydrosim as a subproject defined ${t}, which needs what the parent does not have or want")
  endif()
endforeach()

add_executable(app main.cpp)
target_link_libraries(app PRIVATE hydrosim::control hydrosim::forces)
