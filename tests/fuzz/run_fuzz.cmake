# SPDX-License-Identifier: Apache-2.0
# Builds the libFuzzer target (tests/fuzz) with clang, seeds it from scenarios/, replays the
# regression inputs, then fuzzes for SECONDS and prints the executions and the coverage reached.
# Fails on any finding (the input is kept in WORK_DIR, named in the message).
#   cmake -DSOURCE_DIR=... -DWORK_DIR=... -DSECONDS=60 [-DCLANGXX=clang++] -P run_fuzz.cmake
include(${CMAKE_CURRENT_LIST_DIR}/../CheckedRun.cmake)
if(NOT CLANGXX)
  set(CLANGXX clang++)
endif()

set(build "${WORK_DIR}/build")
run(${CMAKE_COMMAND} -S "${SOURCE_DIR}/tests/fuzz" -B "${build}" -DCMAKE_CXX_COMPILER=${CLANGXX}
    -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_DISABLE_FIND_PACKAGE_Simbody=ON)
run(${CMAKE_COMMAND} --build "${build}" -j2 --target fuzz_loader)

# Seeds: every scenario ('0'), plant file ('1'), a quantity of every dimension ('2'), overrides ('3').
set(seeds "${WORK_DIR}/seeds")
file(REMOVE_RECURSE "${seeds}")
file(MAKE_DIRECTORY "${seeds}" "${WORK_DIR}/corpus")
file(GLOB_RECURSE scenarios "${SOURCE_DIR}/scenarios/*.xml")
set(n 0)
foreach(f IN LISTS scenarios)
  file(READ "${f}" text)
  if(f MATCHES "/models/")
    file(WRITE "${seeds}/plant-${n}" "1${text}")
  else()
    file(WRITE "${seeds}/scenario-${n}" "0${text}")
  endif()
  math(EXPR n "${n} + 1")
endforeach()
set(quantities "0.5" "5 mm" "1.2e-3 m2" "30 cm3" "10 l/min" "21 MPa" "0.5 ms" "30 kg" "2 kN" "1e7 N/m"
    "300 N*s/m" "0.01 s/m" "3.14 rad/s" "10 V" "1e-13 m3/(s*Pa)" "5000 1/s" "1000 V/m" "100 V/(m*s)"
    "2 m/s2" "1e4 1/s2" "1e-5 V*s2/m" "30 deg")
set(d 0)
foreach(q IN LISTS quantities)
  math(EXPR code "22 + ${d}")
  string(ASCII ${code} selector)
  file(WRITE "${seeds}/quantity-${d}" "2${selector}${q}")
  math(EXPR d "${d} + 1")
endforeach()
file(WRITE "${seeds}/set-0" "3controller.Ts=0.2 ms\nplant.valve.order=2\nplant.friction.sigma0=1e7 N/m")
file(WRITE "${seeds}/set-1" "3name=x\ntrajectory.frequency=6.28 rad/s\nsensor.noise_std=1 nm")

set(fuzzer "${build}/fuzz_loader")
file(GLOB regressions "${SOURCE_DIR}/tests/fuzz/regressions/*")
list(FILTER regressions EXCLUDE REGEX "README.md$")
if(regressions)
  run("${fuzzer}" ${regressions})
endif()

execute_process(COMMAND "${fuzzer}" -max_total_time=${SECONDS} -timeout=10 -rss_limit_mb=2048 -max_len=65536
                        -print_final_stats=1 -artifact_prefix=${WORK_DIR}/ "${WORK_DIR}/corpus" "${seeds}"
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE out)
file(WRITE "${WORK_DIR}/fuzz.log" "${out}")
string(REGEX MATCHALL "#[0-9]+[^\n]*cov: [0-9]+ ft: [0-9]+" progress "${out}")
list(GET progress -1 last)
string(REGEX MATCH "stat::number_of_executed_units: [0-9]+" runs "${out}")
message(STATUS "fuzz_loader, ${SECONDS} s: ${last}; ${runs}")
if(NOT status EQUAL 0)
  string(REGEX MATCH "(crash|leak|timeout|oom|slow-unit)-[0-9a-f]+" artifact "${out}")
  message(FATAL_ERROR "fuzz_loader found an input that fails (exit ${status}): ${WORK_DIR}/${artifact}; "
                      "log: ${WORK_DIR}/fuzz.log")
endif()
