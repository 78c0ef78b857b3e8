# SPDX-License-Identifier: Apache-2.0
# The libFuzzer build of the loaders: hydrosim's input layer (with what it links) compiled by clang
# with coverage, ASan and UBSan, and the fuzz target. Configured by run_fuzz.cmake:
#   cmake -S tests/fuzz -B build/fuzz -DCMAKE_CXX_COMPILER=clang++
cmake_minimum_required(VERSION 3.25)
project(hydrosim_fuzz LANGUAGES CXX)

set(sanitizers "-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer")
set(CMAKE_CXX_FLAGS "${CMAKE_CXX_FLAGS} -fsanitize=fuzzer-no-link ${sanitizers}")
set(CMAKE_EXE_LINKER_FLAGS "${CMAKE_EXE_LINKER_FLAGS} ${sanitizers}")

get_filename_component(HYDROSIM_ROOT "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
add_subdirectory(${HYDROSIM_ROOT} hydrosim)

add_executable(fuzz_loader fuzz_loader.cpp)
target_link_libraries(fuzz_loader PRIVATE hydrosim::input)
target_link_options(fuzz_loader PRIVATE -fsanitize=fuzzer)
target_compile_definitions(fuzz_loader PRIVATE HYDROSIM_SCENARIO_DIR="${HYDROSIM_ROOT}/scenarios")
