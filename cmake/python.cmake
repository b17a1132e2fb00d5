# The Python package `lash` (included by the top-level CMakeLists.txt; docs/python.md).
#
#   python/lash/*.py, *.pyi, py.typed   the pure-Python part (re-exports, type stubs)
#   bindings/python/*.cpp               the extension module lash._lash (pybind11, one target: lash_python)
#
# LASH_BUILD_PYTHON (default ON when pybind11, the Python 3 development files and numpy are found for
# the interpreter Python3_EXECUTABLE, which defaults to Debian's /usr/bin/python3, the one Debian's
# python3-numpy and pybind11-dev are for). When something is missing the module is skipped with a
# message and the rest of the build is unaffected; -DLASH_BUILD_PYTHON=ON then makes it an error.
#
# Build tree: <build>/python/lash/ holds the package (PYTHONPATH=<build>/python imports it).
# Install (component "python"): LASH_PYTHON_INSTALL_DIR/lash/, relative to the prefix given at install
# time: lib/python3.X/dist-packages on Debian (Python3_SITEARCH is a dist-packages directory), which
# Debian's /usr/bin/python3 searches under both /usr/local (CMake's default prefix) and /usr;
# lib/python3.X/site-packages elsewhere. Another prefix needs PYTHONPATH=<prefix>/LASH_PYTHON_INSTALL_DIR.
# e.g. sudo cmake --install build --component python     (-> /usr/local/lib/python3.11/dist-packages/lash)
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter of the lash Python package")
endif()

set(_lash_py_missing "")
find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
if(NOT Python3_Development.Module_FOUND)
  set(_lash_py_missing "the Python 3 development files (python3-dev) for ${Python3_EXECUTABLE}")
else()
  find_package(pybind11 2.6 CONFIG QUIET)
  if(NOT pybind11_FOUND)
    set(_lash_py_missing "pybind11 (pybind11-dev)")
  else()
    execute_process(COMMAND ${Python3_EXECUTABLE} -c "import numpy" RESULT_VARIABLE _lash_np_rc OUTPUT_QUIET ERROR_QUIET)
    if(NOT _lash_np_rc EQUAL 0)
      set(_lash_py_missing "numpy for ${Python3_EXECUTABLE} (python3-numpy)")
    endif()
  endif()
endif()

if(_lash_py_missing STREQUAL "")
  option(LASH_BUILD_PYTHON "Build the Python package lash (pybind11)" ON)
else()
  option(LASH_BUILD_PYTHON "Build the Python package lash (pybind11)" OFF)
  if(LASH_BUILD_PYTHON)
    message(FATAL_ERROR "LASH_BUILD_PYTHON=ON but ${_lash_py_missing} was not found")
  endif()
  message(STATUS "lash: Python package skipped: ${_lash_py_missing} not found")
endif()

if(LASH_BUILD_PYTHON)
  # Where the installed package goes (see the header).
  if(NOT DEFINED LASH_PYTHON_INSTALL_DIR)
    set(_lash_py_ver "${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}")
    if(Python3_SITEARCH MATCHES "dist-packages")
      set(_lash_py_dir "lib/python${_lash_py_ver}/dist-packages")
    else()
      set(_lash_py_dir "lib/python${_lash_py_ver}/site-packages")
    endif()
    set(LASH_PYTHON_INSTALL_DIR "${_lash_py_dir}" CACHE STRING
        "Where the Python package lash/ is installed (relative to the prefix, or absolute)")
  endif()

  set(LASH_PYTHON_DIR ${PROJECT_BINARY_DIR}/python)
  file(GLOB LASH_PYTHON_BINDING_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/bindings/python/*.cpp)
  # NO_EXTRAS: no LTO and no stripping (build time; the module links the static libraries as they are).
  pybind11_add_module(lash_python MODULE NO_EXTRAS ${LASH_PYTHON_BINDING_SOURCES})
  set_target_properties(lash_python PROPERTIES OUTPUT_NAME _lash LIBRARY_OUTPUT_DIRECTORY ${LASH_PYTHON_DIR}/lash)
  target_link_libraries(lash_python PRIVATE lash::io lash_warnings)

  # The pure-Python files, copied beside the module.
  file(GLOB LASH_PYTHON_FILES CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}/python/lash
       ${PROJECT_SOURCE_DIR}/python/lash/*.py ${PROJECT_SOURCE_DIR}/python/lash/*.pyi ${PROJECT_SOURCE_DIR}/python/lash/py.typed)
  set(_lash_py_outputs "")
  foreach(_f ${LASH_PYTHON_FILES})
    add_custom_command(OUTPUT ${LASH_PYTHON_DIR}/lash/${_f}
                       COMMAND ${CMAKE_COMMAND} -E copy_if_different ${PROJECT_SOURCE_DIR}/python/lash/${_f} ${LASH_PYTHON_DIR}/lash/${_f}
                       DEPENDS ${PROJECT_SOURCE_DIR}/python/lash/${_f} VERBATIM)
    list(APPEND _lash_py_outputs ${LASH_PYTHON_DIR}/lash/${_f})
  endforeach()
  add_custom_target(lash_python_files ALL DEPENDS ${_lash_py_outputs})
  add_dependencies(lash_python lash_python_files)

  install(TARGETS lash_python LIBRARY DESTINATION ${LASH_PYTHON_INSTALL_DIR}/lash COMPONENT python)
  list(TRANSFORM LASH_PYTHON_FILES PREPEND ${PROJECT_SOURCE_DIR}/python/lash/ OUTPUT_VARIABLE _lash_py_install)
  install(FILES ${_lash_py_install} DESTINATION ${LASH_PYTHON_INSTALL_DIR}/lash COMPONENT python)
  message(STATUS "lash: Python package for ${Python3_EXECUTABLE} (${Python3_VERSION}), installed to "
                 "<prefix>/${LASH_PYTHON_INSTALL_DIR}/lash")
endif()
unset(_lash_py_missing)
