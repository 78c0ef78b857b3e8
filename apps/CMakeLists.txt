# The executables.
find_package(CLI11 REQUIRED)

add_executable(hydrosim hydrosim_main.cpp)
target_link_libraries(hydrosim PRIVATE hydrosim::hydrosim CLI11::CLI11)
# The default scenario folder of `hydrosim compare`.
target_compile_definitions(hydrosim PRIVATE HYDROSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(hydrosim-bench bench_integrators.cpp)
target_link_libraries(hydrosim-bench PRIVATE hydrosim::hydrosim CLI11::CLI11)
target_compile_definitions(hydrosim-bench PRIVATE HYDROSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Executables land at the top of the build folder, where the README's commands run them.
set_target_properties(hydrosim hydrosim-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}")
