# python.configure_without_pybind11 (tests/python.cmake): the Python package is optional.
#   1. configure the source tree with pybind11 hidden (CMAKE_DISABLE_FIND_PACKAGE_pybind11): it must
#      succeed, say that the package is skipped and why, and leave LASH_BUILD_PYTHON OFF;
#   2. the same with -DLASH_BUILD_PYTHON=ON: it must fail, naming what is missing.
# Only the libraries are configured (no tests, apps, benchmarks or examples). Fresh directories under
# WORK_ROOT, removed when the test passes.
string(RANDOM LENGTH 8 _rnd)
set(_work ${WORK_ROOT}/python-configure-${_rnd})
set(_common -G ${GENERATOR} -DCMAKE_CXX_COMPILER=${CXX_COMPILER} -DCMAKE_DISABLE_FIND_PACKAGE_pybind11=ON
            -DLASH_BUILD_TESTS=OFF -DLASH_BUILD_APPS=OFF -DLASH_BUILD_BENCH=OFF -DLASH_BUILD_EXAMPLES=OFF)

execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${_work}/off ${_common}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configure without pybind11 failed (${rc}):\n${out}\n${err}")
endif()
if(NOT out MATCHES "lash: Python package skipped: pybind11 \\(pybind11-dev\\) not found")
  message(FATAL_ERROR "no 'Python package skipped' message:\n${out}")
endif()
file(STRINGS ${_work}/off/CMakeCache.txt _opt REGEX "^LASH_BUILD_PYTHON:")
if(NOT _opt STREQUAL "LASH_BUILD_PYTHON:BOOL=OFF")
  message(FATAL_ERROR "LASH_BUILD_PYTHON is not OFF: ${_opt}")
endif()
message(STATUS "without pybind11: configured, package skipped (${_opt})")

execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${_work}/on ${_common} -DLASH_BUILD_PYTHON=ON
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0)
  message(FATAL_ERROR "-DLASH_BUILD_PYTHON=ON without pybind11 configured:\n${out}")
endif()
if(NOT err MATCHES "LASH_BUILD_PYTHON=ON but pybind11 \\(pybind11-dev\\) was not found")
  message(FATAL_ERROR "-DLASH_BUILD_PYTHON=ON without pybind11: unexpected message:\n${err}")
endif()
message(STATUS "-DLASH_BUILD_PYTHON=ON without pybind11: fails, naming pybind11")
file(REMOVE_RECURSE ${_work})
