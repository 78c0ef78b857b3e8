# SPDX-License-Identifier: Apache-2.0
# ctest fixture: installs this build of hydrosim into a fresh prefix, then configures, builds and
# runs examples/boom out of tree against it through find_package(hydrosim), exactly as a user would.
#   cmake -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK_DIR=... -P install_and_build_example.cmake
# The example's output lands in WORK_DIR/boom.out for tests/test_example.cpp to check.
foreach(var BUILD_DIR SOURCE_DIR WORK_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "install_and_build_example.cmake: -D${var}=... is required")
  endif()
endforeach()

include(${CMAKE_CURRENT_LIST_DIR}/CheckedRun.cmake)

file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
run(${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${WORK_DIR}/prefix")
foreach(header hydrosim/hydrosim.h hydrosim/config.h hydrosim/forces/HydraulicActuator.h
               hydrosim/control/estimators/ExtendedStateObserver.h)
  if(NOT EXISTS "${WORK_DIR}/prefix/include/${header}")
    message(FATAL_ERROR "the install has no include/${header}")
  endif()
endforeach()
# The parsers and writers are internal: not installed, and no installed header names tinyxml2.
foreach(header hydrosim/input/XmlFile.h hydrosim/input/XmlSchema.h hydrosim/input/ReaderSupport.h
               hydrosim/report/TimeseriesWriter.h hydrosim/run/RunRecorder.h)
  if(EXISTS "${WORK_DIR}/prefix/include/${header}")
    message(FATAL_ERROR "the install has include/${header}, an internal header")
  endif()
endforeach()
file(GLOB_RECURSE installed "${WORK_DIR}/prefix/include/hydrosim/*.h")
list(LENGTH installed installed_count)
if(installed_count LESS 50)
  message(FATAL_ERROR "the install has only ${installed_count} headers")
endif()
foreach(header IN LISTS installed)
  file(STRINGS "${header}" leaks REGEX "#include <tinyxml2.h>")
  if(leaks)
    message(FATAL_ERROR "the installed ${header} includes <tinyxml2.h>: the XML parser leaks into the public API")
  endif()
endforeach()
run(${CMAKE_COMMAND} -S "${SOURCE_DIR}/examples/boom" -B "${WORK_DIR}/build"
    -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix -DCMAKE_BUILD_TYPE=Release)
run(${CMAKE_COMMAND} --build "${WORK_DIR}/build" -j2)
execute_process(COMMAND "${WORK_DIR}/build/boom" RESULT_VARIABLE status
                OUTPUT_FILE "${WORK_DIR}/boom.out" ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "the example exited with ${status}: ${err}")
endif()
