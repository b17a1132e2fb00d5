# Tests of the Python package (cmake/python.cmake), included by tests/CMakeLists.txt:
#   python.<file>            each tests/python/test_*.py, run by pytest with /usr/bin/python3 (Debian's
#                            python3-pytest) against the module in the build tree (PYTHONPATH); they
#                            compare with the lash CLI's outputs (LASH_CLI). Exit 77 (skipped) when
#                            pytest is not installed for that interpreter.
#   python.example.<name>    each examples/python/*.py, with MPLBACKEND=Agg, writing to
#                            <build>/examples/python/<name>/
#   python.install           `cmake --install --component python` into a temporary prefix, then the
#                            installed package imported from there (outside the build tree)
#   python.configure_without_pybind11   the source tree configures with pybind11 hidden (the package
#                            skipped with a message); -DLASH_BUILD_PYTHON=ON then fails naming it
if(NOT TARGET lash_python)
  return()
endif()

set(_lash_py_env
  "PYTHONPATH=${LASH_PYTHON_DIR}"
  "PYTHONDONTWRITEBYTECODE=1"
  "LASH_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
  "LASH_BUILD_DIR=${PROJECT_BINARY_DIR}"
  "LASH_VERSION_HEADER=${LASH_GENERATED_INCLUDE_DIR}/lash/version.hpp"
  "MPLBACKEND=Agg")
if(TARGET lash_cli)
  list(APPEND _lash_py_env "LASH_CLI=$<TARGET_FILE:lash_cli>")
endif()

file(GLOB LASH_PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
foreach(t ${LASH_PYTHON_TESTS})
  get_filename_component(name ${t} NAME_WE)
  add_test(NAME python.${name}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/run_pytest.py ${t}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python.${name} PROPERTIES ENVIRONMENT "${_lash_py_env}" SKIP_RETURN_CODE 77 TIMEOUT 600
                                                 LABELS python)
endforeach()

file(GLOB LASH_PYTHON_EXAMPLES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/python/*.py)
foreach(e ${LASH_PYTHON_EXAMPLES})
  get_filename_component(name ${e} NAME_WE)
  set(_out ${PROJECT_BINARY_DIR}/examples/python/${name})
  add_test(NAME python.example.${name} COMMAND ${Python3_EXECUTABLE} ${e} --out ${_out})
  set_tests_properties(python.example.${name} PROPERTIES ENVIRONMENT "${_lash_py_env}" TIMEOUT 600 LABELS python)
endforeach()

add_test(NAME python.install
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DWORK_ROOT=${CMAKE_CURRENT_BINARY_DIR}
                 -DPYTHON=${Python3_EXECUTABLE} -DINSTALL_DIR=${LASH_PYTHON_INSTALL_DIR}
                 -DEXPECTED_VERSION=${PROJECT_VERSION} -DCONFIG=$<CONFIG>
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/python/install_test.cmake)
set_tests_properties(python.install PROPERTIES TIMEOUT 300 LABELS "python;install")

add_test(NAME python.configure_without_pybind11
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK_ROOT=${CMAKE_CURRENT_BINARY_DIR}
                 -DGENERATOR=${CMAKE_GENERATOR} -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/python/configure_test.cmake)
set_tests_properties(python.configure_without_pybind11 PROPERTIES TIMEOUT 300 LABELS python)
