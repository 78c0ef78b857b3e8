# SPDX-License-Identifier: Apache-2.0
# The executables.
find_package(CLI11 REQUIRED)

add_executable(hydrosim hydrosim_main.cpp OutOfMemoryHandler.cpp WallClockWatchdog.cpp)
target_link_libraries(hydrosim PRIVATE hydrosim::hydrosim CLI11::CLI11)
# The default scenario folder of `hydrosim compare`.
target_compile_definitions(hydrosim PRIVATE HYDROSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(hydrosim-bench bench_integrators.cpp)
target_link_libraries(hydrosim-bench PRIVATE hydrosim::hydrosim CLI11::CLI11)
target_compile_definitions(hydrosim-bench PRIVATE HYDROSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Simbody allocates and frees small vectors in every realization; the executables run on mimalloc
# (Debian's libmimalloc-dev), which makes the simulation about 5 % faster than glibc's malloc with
# byte-identical outputs (docs/accuracy-and-performance.md "Speed"). Only the executables: a library leaves the allocator to
# its host. tools/sanitize turns it off, for ASan's own allocator.
option(HYDROSIM_MIMALLOC "Link the hydrosim executables with the mimalloc allocator" ON)
if(HYDROSIM_MIMALLOC)
  find_package(mimalloc 2 CONFIG REQUIRED)
  foreach(exe hydrosim hydrosim-bench)
    # --no-as-needed: nothing calls mimalloc by name; it replaces malloc by being loaded first.
    target_link_options(${exe} PRIVATE "LINKER:--no-as-needed")
    target_link_libraries(${exe} PRIVATE mimalloc)
  endforeach()
  # Its error callback turns memory run out into exit 3 (OutOfMemoryHandler.h).
  target_compile_definitions(hydrosim PRIVATE HYDROSIM_WITH_MIMALLOC=1)
endif()

# Executables land at the top of the build folder, where the README's commands run them.
set_target_properties(hydrosim hydrosim-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}")
