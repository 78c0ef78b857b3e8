find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB HYDROSIM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(hydrosim_tests ${HYDROSIM_TEST_SOURCES})
target_link_libraries(hydrosim_tests PRIVATE hydrosim::hydrosim GTest::gtest GTest::gtest_main)
target_compile_definitions(hydrosim_tests PRIVATE
  HYDROSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  HYDROSIM_EXE="$<TARGET_FILE:hydrosim>")
add_dependencies(hydrosim_tests hydrosim)
gtest_discover_tests(hydrosim_tests
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 300)
