# SPDX-License-Identifier: Apache-2.0
# Builds the libFuzzer targets (tests/fuzz) with clang, seeds them, replays the regression inputs,
# then fuzzes each for its share of SECONDS and prints the executions and the coverage reached:
# fuzz_loader (the bench's loaders) seeded from scenarios/, fuzz_mechanism (the mechanism loaders,
# with Simbody) from scenarios/mechanisms/ and tests/fuzz/urdf/. Without a Simbody (SIMBODY_ROOT
# empty and none installed) only fuzz_loader is built, for all of SECONDS, and the log says so.
# Fails on any finding (the input is kept in WORK_DIR, named in the message).
#   cmake -DSOURCE_DIR=... -DWORK_DIR=... -DSECONDS=60 [-DCLANGXX=clang++] [-DSIMBODY_ROOT=...]
#         [-DTARGETS=fuzz_loader;fuzz_mechanism] -P run_fuzz.cmake
cmake_minimum_required(VERSION 3.25)
include(${CMAKE_CURRENT_LIST_DIR}/../CheckedRun.cmake)
if(NOT CLANGXX)
  set(CLANGXX clang++)
endif()

set(build "${WORK_DIR}/build")
run(${CMAKE_COMMAND} -S "${SOURCE_DIR}/tests/fuzz" -B "${build}" -DCMAKE_CXX_COMPILER=${CLANGXX}
    -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DHYDROSIM_SIMBODY_ROOT=${SIMBODY_ROOT}"
    -DCMAKE_DISABLE_FIND_PACKAGE_Simbody=OFF) # a work folder's cache from before the mechanism target set it ON
if(NOT TARGETS)
  file(READ "${build}/fuzz_targets.txt" TARGETS)
  if(NOT "fuzz_mechanism" IN_LIST TARGETS)
    message(STATUS "fuzz_mechanism not built: no Simbody, urdfdom or nlohmann_json found for the fuzz build")
  endif()
endif()
run(${CMAKE_COMMAND} --build "${build}" -j2 --target ${TARGETS})

# fuzz_loader's seeds: every scenario ('0'), plant file ('1'), a quantity of every dimension ('2'),
# overrides ('3').
set(seeds "${WORK_DIR}/seeds/fuzz_loader")
file(REMOVE_RECURSE "${WORK_DIR}/seeds")
file(MAKE_DIRECTORY "${seeds}")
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

# fuzz_mechanism's: every mechanism scenario ('0'), URDF ('1'), overrides on the excavator ('2').
set(seeds "${WORK_DIR}/seeds/fuzz_mechanism")
file(MAKE_DIRECTORY "${seeds}")
file(GLOB urdfs "${SOURCE_DIR}/scenarios/mechanisms/*.urdf" "${SOURCE_DIR}/tests/fuzz/urdf/*.urdf")
file(GLOB mechanisms "${SOURCE_DIR}/scenarios/mechanisms/*.xml")
set(n 0)
foreach(f IN LISTS mechanisms urdfs)
  file(READ "${f}" text)
  if(f MATCHES "[.]urdf$")
    file(WRITE "${seeds}/urdf-${n}" "1${text}")
  else()
    file(WRITE "${seeds}/scenario-${n}" "0${text}")
  endif()
  math(EXPR n "${n} + 1")
endforeach()
file(WRITE "${seeds}/set-0" "2actuator[boom].controller.law.k1=100 1/s\nactuator[stick].plant.friction.fs=390 N\n"
                            "simulation.duration=1 s")
file(WRITE "${seeds}/set-1" "2actuator[bucket].plant.cylinder.stroke=30 mm\nactuator[boom].controller.Ts=0.2 ms")

list(LENGTH TARGETS count)
math(EXPR share "${SECONDS} / ${count}")
foreach(target IN LISTS TARGETS)
  set(fuzzer "${build}/${target}")
  file(GLOB regressions "${SOURCE_DIR}/tests/fuzz/regressions/${target}/*")
  if(regressions)
    run("${fuzzer}" ${regressions})
  endif()
  file(MAKE_DIRECTORY "${WORK_DIR}/corpus/${target}")
  execute_process(COMMAND "${fuzzer}" -max_total_time=${share} -timeout=10 -rss_limit_mb=2048 -max_len=65536
                          -print_final_stats=1 -artifact_prefix=${WORK_DIR}/${target}- "${WORK_DIR}/corpus/${target}"
                          "${WORK_DIR}/seeds/${target}"
                  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE out)
  file(WRITE "${WORK_DIR}/${target}.log" "${out}")
  string(REGEX MATCHALL "#[0-9]+[^\n]*cov: [0-9]+ ft: [0-9]+" progress "${out}")
  set(last "no progress line")
  if(progress)
    list(GET progress -1 last)
  endif()
  string(REGEX MATCH "stat::number_of_executed_units: [0-9]+" runs "${out}")
  message(STATUS "${target}, ${share} s: ${last}; ${runs}")
  if(NOT status EQUAL 0)
    string(REGEX MATCH "(crash|leak|timeout|oom|slow-unit)-[0-9a-f]+" artifact "${out}")
    message(FATAL_ERROR "${target} found an input that fails (exit ${status}): ${WORK_DIR}/${target}-${artifact}; "
                        "log: ${WORK_DIR}/${target}.log")
  endif()
endforeach()
