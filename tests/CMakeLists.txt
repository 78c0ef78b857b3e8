# SPDX-License-Identifier: Apache-2.0
find_package(GTest REQUIRED)
include(GoogleTest)

# The bottom layers' tests, linked with physics and control alone: that they build and run without
# Simbody is what shows those layers need none (a controller could run on a rig). The check
# after them reads the binary's run-time dependencies.
set(HYDROSIM_CORE_TEST_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/test_control_blocks.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/test_ofalugre.cpp)
add_executable(hydrosim_core_tests ${HYDROSIM_CORE_TEST_SOURCES})
target_link_libraries(hydrosim_core_tests PRIVATE hydrosim::control GTest::gtest GTest::gtest_main)
gtest_discover_tests(hydrosim_core_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
add_test(NAME Core.TheBottomLayersTestsLinkNoSimbody
         COMMAND ${CMAKE_COMMAND} -DBINARY=$<TARGET_FILE:hydrosim_core_tests>
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_no_simbody.cmake)

file(GLOB HYDROSIM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
list(REMOVE_ITEM HYDROSIM_TEST_SOURCES ${HYDROSIM_CORE_TEST_SOURCES})
add_executable(hydrosim_tests ${HYDROSIM_TEST_SOURCES})
target_link_libraries(hydrosim_tests PRIVATE hydrosim::hydrosim GTest::gtest GTest::gtest_main)
target_compile_definitions(hydrosim_tests PRIVATE
  HYDROSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  HYDROSIM_EXE="$<TARGET_FILE:hydrosim>"
  HYDROSIM_BENCH_EXE="$<TARGET_FILE:hydrosim-bench>")
add_dependencies(hydrosim_tests hydrosim hydrosim-bench)
gtest_discover_tests(hydrosim_tests
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 300)

# The installed package as a user sees it: install into a scratch prefix, build examples/boom
# against it with find_package(hydrosim), run it (a fixture), then check its output.
set(HYDROSIM_EXAMPLE_WORK "${CMAKE_CURRENT_BINARY_DIR}/install_example")
add_test(NAME Install.BuildsAndRunsTheBoomExample
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${HYDROSIM_EXAMPLE_WORK} -P ${CMAKE_CURRENT_SOURCE_DIR}/install_and_build_example.cmake)
set_tests_properties(Install.BuildsAndRunsTheBoomExample PROPERTIES FIXTURES_SETUP boom_example TIMEOUT 600)
add_executable(hydrosim_example_tests check_example.cpp)
target_link_libraries(hydrosim_example_tests PRIVATE GTest::gtest GTest::gtest_main)
target_compile_definitions(hydrosim_example_tests PRIVATE HYDROSIM_EXAMPLE_OUTPUT="${HYDROSIM_EXAMPLE_WORK}/boom.out")
add_test(NAME Example.BoomFromTheInstalledPackageHoldsTheReferenceWithItsStaticLoadPressure
         COMMAND hydrosim_example_tests)
set_tests_properties(Example.BoomFromTheInstalledPackageHoldsTheReferenceWithItsStaticLoadPressure
                     PROPERTIES FIXTURES_REQUIRED boom_example)

# hydrosim as a subproject of a parent with its own flags, fewer dependencies and the NDEBUG
# setting opposite to Simbody's.
if(HYDROSIM_SIMBODY_NDEBUG)
  set(parent_ndebug OFF)
else()
  set(parent_ndebug ON)
endif()
add_test(NAME Subproject.BuildsOnlyWhatItLinksAndLeavesTheParentAlone
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/subproject
                 -DPARENT_NDEBUG=${parent_ndebug} -DSIMBODY_ROOT=${HYDROSIM_SIMBODY_ROOT}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/build_as_subproject.cmake)
set_tests_properties(Subproject.BuildsOnlyWhatItLinksAndLeavesTheParentAlone PROPERTIES TIMEOUT 600)

# The loaders under libFuzzer for a bounded time (tests/fuzz), when clang is there (the bootstrap
# installs it): a separate clang build with ASan and UBSan against the same Simbody, its two targets
# (the bench's loaders, the mechanism loaders) half a minute each, seeded from scenarios/.
find_program(HYDROSIM_CLANGXX NAMES clang++ clang++-14 DOC "clang++ for the fuzz test")
if(HYDROSIM_CLANGXX)
  add_test(NAME Fuzz.LoadersSurviveOneMinuteOfLibFuzzer
           COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/fuzz
                   -DSECONDS=60 -DCLANGXX=${HYDROSIM_CLANGXX}
                   -DSIMBODY_ROOT=${HYDROSIM_SIMBODY_ROOT} -P ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/run_fuzz.cmake)
  set_tests_properties(Fuzz.LoadersSurviveOneMinuteOfLibFuzzer PROPERTIES TIMEOUT 900)
endif()

# Every C++ file follows .clang-format (tests/check_format.cmake).
find_program(HYDROSIM_CLANG_FORMAT NAMES clang-format-14 clang-format DOC "clang-format for the layout check")
add_test(NAME Format.EveryCppFileFollowsClangFormat
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DCLANG_FORMAT=${HYDROSIM_CLANG_FORMAT}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_format.cmake)
set_tests_properties(Format.EveryCppFileFollowsClangFormat PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED:")

# The repository uses the feature it offers: every shipped scenario's expectations
# (docs/testing-scenarios.md), with a JUnit report beside the build's test results.
add_test(NAME HydrosimTest.EveryShippedScenarioMeetsItsExpectations
         COMMAND hydrosim test ${PROJECT_SOURCE_DIR}/scenarios --jobs 2
                 --junit ${CMAKE_CURRENT_BINARY_DIR}/scenario-tests.junit.xml)

# The executables run on mimalloc (apps/CMakeLists.txt): its start-up message under MIMALLOC_VERBOSE.
if(HYDROSIM_MIMALLOC)
  add_test(NAME Apps.TheExecutablesRunOnMimalloc
           COMMAND ${CMAKE_COMMAND} -E env MIMALLOC_VERBOSE=1 $<TARGET_FILE:hydrosim> --help)
  set_tests_properties(Apps.TheExecutablesRunOnMimalloc PROPERTIES PASS_REGULAR_EXPRESSION "mimalloc: process init")
endif()

# The Python module (docs/python.md): pytest against the command-line hydrosim, with the package
# imported from the build tree; and the example notebook executed top to bottom. Neither leaves a
# cache or bytecode in the source tree.
if(TARGET hydrosim_python)
  set(hydrosim_python_env PYTHONPATH=${HYDROSIM_PYTHONPATH} PYTHONDONTWRITEBYTECODE=1 HYDROSIM_EXE=$<TARGET_FILE:hydrosim>
      HYDROSIM_BUILD_DIR=${PROJECT_BINARY_DIR} HYDROSIM_PYTHON=${Python_EXECUTABLE}
      HYDROSIM_PYTHON_INSTALL_DIR=${HYDROSIM_PYTHON_INSTALL_DIR} MPLBACKEND=Agg)
  add_test(NAME Python.TheModuleRunsAsTheCommandDoes
           COMMAND ${CMAKE_COMMAND} -E env ${hydrosim_python_env}
                   ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   --basetemp=${CMAKE_CURRENT_BINARY_DIR}/scratch/python ${CMAKE_CURRENT_SOURCE_DIR}/python)
  add_test(NAME Python.TheExampleNotebookRunsTopToBottom
           COMMAND ${CMAKE_COMMAND} -E env ${hydrosim_python_env}
                   ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/run_notebook.py
                   ${PROJECT_SOURCE_DIR}/examples/python/compare.ipynb ${CMAKE_CURRENT_BINARY_DIR}/notebook)
endif()
