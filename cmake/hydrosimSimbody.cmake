# SPDX-License-Identifier: Apache-2.0
# hydrosim_simbody_ndebug(<out>): ON if the Simbody that find_package(Simbody) found was
# compiled with NDEBUG. SimTKcommon's StateImpl.h changes a class layout under NDEBUG, so every
# file that includes Simbody.h must be compiled with the same setting as Simbody itself, or it
# crashes inside realizeTopology(). CMake's Release, RelWithDebInfo and MinSizeRel define NDEBUG;
# Debian's package is built as "None" (no NDEBUG).
function(hydrosim_simbody_ndebug out)
  get_target_property(configs SimTKcommon IMPORTED_CONFIGURATIONS)
  set(ndebug OFF)
  foreach(config IN LISTS configs)
    if(config MATCHES "^(RELEASE|RELWITHDEBINFO|MINSIZEREL)$")
      set(ndebug ON)
    endif()
  endforeach()
  set(${out} ${ndebug} PARENT_SCOPE)
endfunction()

# hydrosim_match_simbody_ndebug(<target> <ndebug>): makes <target> and everything that links it
# compile with Simbody's NDEBUG setting, whatever the consumer's build type says. -UNDEBUG comes
# after CMake's -DNDEBUG on the command line, so it wins.
function(hydrosim_match_simbody_ndebug target ndebug)
  if(ndebug)
    target_compile_definitions(${target} PUBLIC NDEBUG)
  else()
    target_compile_options(${target} PUBLIC -UNDEBUG)
  endif()
endfunction()
