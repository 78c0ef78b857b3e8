# SPDX-License-Identifier: Apache-2.0
# Configures, builds and runs tests/subproject (hydrosim through add_subdirectory in a parent with
# its own flags, missing dependencies and the opposite NDEBUG setting), then checks that only the
# linked layers were built; then configures it once more with only urdfdom missing.
#   cmake -DSOURCE_DIR=... -DWORK_DIR=... -DPARENT_NDEBUG=ON|OFF [-DSIMBODY_ROOT=...] -P build_as_subproject.cmake
include(${CMAKE_CURRENT_LIST_DIR}/CheckedRun.cmake)

file(REMOVE_RECURSE "${WORK_DIR}")
set(disabled)
foreach(p tinyxml2 nlohmann_json CLI11 GTest)
  list(APPEND disabled -DCMAKE_DISABLE_FIND_PACKAGE_${p}=ON)
endforeach()
run(${CMAKE_COMMAND} -S "${SOURCE_DIR}/tests/subproject" -B "${WORK_DIR}" -DHYDROSIM_SOURCE_DIR=${SOURCE_DIR}
    -DPARENT_NDEBUG=${PARENT_NDEBUG} -DHYDROSIM_SIMBODY_ROOT=${SIMBODY_ROOT} ${disabled})
run(${CMAKE_COMMAND} --build "${WORK_DIR}" -j2)
run("${WORK_DIR}/app")
foreach(layer model input mechanism run report)
  file(GLOB_RECURSE built "${WORK_DIR}/*libhydrosim_${layer}.a")
  if(built)
    message(FATAL_ERROR "hydrosim::${layer} was built though the parent does not link it: ${built}")
  endif()
endforeach()
# Without urdfdom alone, only hydrosim::mechanism, suite and sweep go (a configure suffices).
run(${CMAKE_COMMAND} -S "${SOURCE_DIR}/tests/subproject" -B "${WORK_DIR}/no_urdfdom" -DHYDROSIM_SOURCE_DIR=${SOURCE_DIR}
    -DPARENT_NDEBUG=${PARENT_NDEBUG} -DHYDROSIM_SIMBODY_ROOT=${SIMBODY_ROOT} -DONLY_URDFDOM_MISSING=ON
    -DCMAKE_DISABLE_FIND_PACKAGE_urdfdom=ON)
