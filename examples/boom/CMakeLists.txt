# SPDX-License-Identifier: Apache-2.0
# A hinged boom under gravity lifted by one hydraulic cylinder under PI control, built against an
# installed hydrosim (cmake -S examples/boom -B build-boom -DCMAKE_PREFIX_PATH=<hydrosim prefix>).
cmake_minimum_required(VERSION 3.25)
project(hydrosim_boom_example LANGUAGES CXX)

find_package(hydrosim CONFIG REQUIRED)

add_executable(boom boom.cpp)
target_link_libraries(boom PRIVATE hydrosim::hydrosim)
