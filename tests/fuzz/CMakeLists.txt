# SPDX-License-Identifier: Apache-2.0
# The libFuzzer build of the loaders: hydrosim's layers (with what they link) compiled by clang with
# coverage, ASan and UBSan, and the two fuzz targets: fuzz_loader over the bench's loaders (the input
# layer, no Simbody) and fuzz_mechanism over the mechanism loaders (Simbody and urdfdom, which stay
# uninstrumented: findings are in hydrosim's code and in what it hands them). Configured by
# run_fuzz.cmake:
#   cmake -S tests/fuzz -B build/fuzz -DCMAKE_CXX_COMPILER=clang++ [-DHYDROSIM_SIMBODY_ROOT=...]
cmake_minimum_required(VERSION 3.25)
project(hydrosim_fuzz LANGUAGES CXX)

# UBSan's object-size check is off: Simbody's Mat and Rotation hand out their rows as references
# of a larger type over packed storage (SimTKcommon's Mat.h row()), which it reports at every use
# of a Rotation row in hydrosim's code; the real out-of-bounds accesses it looks for are ASan's.
set(sanitizers "-fsanitize=address,undefined -fno-sanitize=object-size -fno-sanitize-recover=undefined -fno-omit-frame-pointer")
set(CMAKE_CXX_FLAGS "${CMAKE_CXX_FLAGS} -fsanitize=fuzzer-no-link ${sanitizers}")
# Line tables are what a finding's stack trace needs; full debug information doubles the build.
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O1 -gline-tables-only -DNDEBUG")
set(CMAKE_EXE_LINKER_FLAGS "${CMAKE_EXE_LINKER_FLAGS} ${sanitizers}")

get_filename_component(HYDROSIM_ROOT "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
add_subdirectory(${HYDROSIM_ROOT} hydrosim)

add_executable(fuzz_loader fuzz_loader.cpp)
target_link_libraries(fuzz_loader PRIVATE hydrosim::input)
target_link_options(fuzz_loader PRIVATE -fsanitize=fuzzer)
target_compile_definitions(fuzz_loader PRIVATE HYDROSIM_SCENARIO_DIR="${HYDROSIM_ROOT}/scenarios")

if(TARGET hydrosim::mechanism)
  add_executable(fuzz_mechanism fuzz_mechanism.cpp)
  target_link_libraries(fuzz_mechanism PRIVATE hydrosim::mechanism)
  target_link_options(fuzz_mechanism PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(fuzz_mechanism PRIVATE HYDROSIM_MECHANISM_DIR="${HYDROSIM_ROOT}/scenarios/mechanisms")
  set(targets fuzz_loader fuzz_mechanism)
else()
  set(targets fuzz_loader)
endif()
# What this configuration can build, for run_fuzz.cmake.
file(WRITE "${CMAKE_BINARY_DIR}/fuzz_targets.txt" "${targets}")
