cmake_minimum_required(VERSION 3.25)
project(hydrosim VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# Debian's Simbody is built without NDEBUG and SimTKcommon's StateImpl.h changes a class layout
# under NDEBUG: CMake's default Release flags (-O3 -DNDEBUG) crash inside realizeTopology().
set(CMAKE_CXX_FLAGS_RELEASE "-O2" CACHE STRING "Release flags (never -DNDEBUG with Simbody)" FORCE)
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O2 -g" CACHE STRING "RelWithDebInfo flags (never -DNDEBUG)" FORCE)
foreach(flags IN ITEMS CMAKE_CXX_FLAGS CMAKE_CXX_FLAGS_RELEASE CMAKE_CXX_FLAGS_RELWITHDEBINFO)
  if(${flags} MATCHES "NDEBUG")
    message(FATAL_ERROR "${flags} contains NDEBUG; Simbody from Debian must not be compiled with it")
  endif()
endforeach()

find_package(Simbody 3.7 REQUIRED CONFIG)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(tinyxml2 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(GTest REQUIRED)

add_compile_options(-Wall -Wextra -Wno-unused-parameter)

# control/: controllers and sensor model, no Simbody. The LuGre curve it shares with the plant is
# the header-only, Simbody-free forces/LuGreFriction.h.
add_library(hydrosim_control STATIC
  control/PIController.cpp
  control/Sensor.cpp
  control/ExactDiscretization.cpp
  control/ExtendedStateObserver.cpp
  control/ESOController.cpp
  control/VelocityObserver.cpp
  control/DualFrictionObserver.cpp
  control/OFALuGreController.cpp
)
target_include_directories(hydrosim_control PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hydrosim_control PUBLIC Eigen3::Eigen)

# forces/: the Simbody force element.
add_library(hydrosim_forces STATIC
  forces/HydraulicActuator.cpp
)
target_include_directories(hydrosim_forces PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hydrosim_forces PUBLIC SimTKsimbody)

# model/: parameters, files, assembly, running, outputs.
add_library(hydrosim_model STATIC
  model/ScenarioSpec.cpp
  model/Units.cpp
  model/XmlSchema.cpp
  model/ScenarioLoader.cpp
  model/AtanSineTrajectory.cpp
  model/ControllerEventHandler.cpp
  model/ScenarioSystem.cpp
  model/Simulation.cpp
  model/Metrics.cpp
  model/OutputFiles.cpp
  model/Comparison.cpp
  model/Plots.cpp
)
target_include_directories(hydrosim_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hydrosim_model PUBLIC hydrosim_forces hydrosim_control tinyxml2::tinyxml2
  nlohmann_json::nlohmann_json)

add_executable(hydrosim scenarios/hydrosim_main.cpp)
target_link_libraries(hydrosim PRIVATE hydrosim_model CLI11::CLI11)
# The default scenario folder of `hydrosim compare`.
target_compile_definitions(hydrosim PRIVATE HYDROSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(hydrosim-bench scenarios/bench_integrators.cpp)
target_link_libraries(hydrosim-bench PRIVATE hydrosim_model)
target_compile_definitions(hydrosim-bench PRIVATE HYDROSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

enable_testing()
add_subdirectory(tests)
