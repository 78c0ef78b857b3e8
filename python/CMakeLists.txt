# SPDX-License-Identifier: Apache-2.0
# The Python module (docs/python.md): the package hydrosim, its C++ part hydrosim/_hydrosim*.so
# beside links to its .py files in BUILD/python/hydrosim, so that PYTHONPATH=BUILD/python imports
# it from the build tree; `cmake --install` puts it into the interpreter's site-packages under the
# install prefix (HYDROSIM_PYTHON_INSTALL_DIR).
pybind11_add_module(hydrosim_python MODULE Module.cpp PythonObject.h LoadedScenario.cpp ColumnRecorder.cpp PythonController.cpp
                    PythonStateEstimator.cpp PythonAdaptation.cpp)
set(HYDROSIM_PYTHON_PACKAGE_DIR "${PROJECT_BINARY_DIR}/python/hydrosim")
set_target_properties(hydrosim_python PROPERTIES OUTPUT_NAME _hydrosim LIBRARY_OUTPUT_DIRECTORY
                                                 "${HYDROSIM_PYTHON_PACKAGE_DIR}")
target_link_libraries(hydrosim_python PRIVATE hydrosim::hydrosim)
# Installed, it must still find the Simbody it was built against (tools/bootstrap's Release build,
# whose ABI differs from Debian's libsimbody-dev in the same system path).
set_target_properties(hydrosim_python PROPERTIES INSTALL_RPATH_USE_LINK_PATH TRUE)
target_compile_definitions(hydrosim_python PRIVATE HYDROSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

set(HYDROSIM_PYTHON_FILES __init__.py)
file(MAKE_DIRECTORY "${HYDROSIM_PYTHON_PACKAGE_DIR}")
foreach(f IN LISTS HYDROSIM_PYTHON_FILES)
  file(CREATE_LINK "${CMAKE_CURRENT_SOURCE_DIR}/hydrosim/${f}" "${HYDROSIM_PYTHON_PACKAGE_DIR}/${f}" SYMBOLIC)
endforeach()
set(HYDROSIM_PYTHONPATH "${PROJECT_BINARY_DIR}/python" PARENT_SCOPE)

if(HYDROSIM_INSTALL)
  # The interpreter's platlib relative to a prefix: lib/python3.X/dist-packages for Debian's, whose
  # /usr/local/... is on its path; lib/python3.X/site-packages for others.
  execute_process(
    COMMAND "${Python_EXECUTABLE}" -c
            "import sysconfig as s; n = s.get_default_scheme() if hasattr(s, 'get_default_scheme') else 'posix_prefix'; p = s.get_path('platlib', n, vars={'platbase': '/P', 'base': '/P'}); print(p.replace('/P/local/', '', 1).replace('/P/', '', 1))"
    OUTPUT_VARIABLE platlib OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(HYDROSIM_PYTHON_INSTALL_DIR "${platlib}" CACHE STRING
      "Where cmake --install puts the Python package hydrosim, relative to the prefix (or absolute)")
  install(TARGETS hydrosim_python LIBRARY DESTINATION "${HYDROSIM_PYTHON_INSTALL_DIR}/hydrosim")
  list(TRANSFORM HYDROSIM_PYTHON_FILES PREPEND "hydrosim/")
  install(FILES ${HYDROSIM_PYTHON_FILES} DESTINATION "${HYDROSIM_PYTHON_INSTALL_DIR}/hydrosim")
endif()
