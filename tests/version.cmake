# The version written by the CLI comes from project(VERSION ...) through the configured lash/version.hpp.
#   cli.version             `lash --version` prints "lash <PROJECT_VERSION>" and exits 0
#   cli.version_in_metrics  `lash simulate` writes "lash_version": "<PROJECT_VERSION>" into metrics.json
# Included from tests/CMakeLists.txt; the same file runs the checks when invoked with cmake -P.
if(CMAKE_SCRIPT_MODE_FILE)
  cmake_minimum_required(VERSION 3.20)
  if(MODE STREQUAL "version")
    execute_process(COMMAND "${LASH}" --version RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if(NOT rc EQUAL 0 OR NOT out STREQUAL "lash ${EXPECTED_VERSION}\n")
      message(FATAL_ERROR "lash --version: exit ${rc}, printed '${out}${err}', expected 'lash ${EXPECTED_VERSION}'")
    endif()
  elseif(MODE STREQUAL "metrics")
    file(REMOVE_RECURSE "${WORK}")
    execute_process(COMMAND "${LASH}" simulate "${SOURCE_DIR}/scenarios/paper-experiment.toml" --out "${WORK}"
                            --set simulation.duration=0.05
                    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "lash simulate failed (${rc}):\n${out}\n${err}")
    endif()
    file(READ "${WORK}/metrics.json" json)
    string(JSON v GET "${json}" lash_version)
    if(NOT v STREQUAL EXPECTED_VERSION)
      message(FATAL_ERROR "metrics.json has lash_version '${v}', expected '${EXPECTED_VERSION}'")
    endif()
    file(REMOVE_RECURSE "${WORK}")
  else()
    message(FATAL_ERROR "tests/version.cmake: MODE must be version or metrics")
  endif()
  message(STATUS "version ${EXPECTED_VERSION}: ok")
  return()
endif()

if(TARGET lash_cli)
  add_test(NAME cli.version
           COMMAND ${CMAKE_COMMAND} -DMODE=version -DLASH=$<TARGET_FILE:lash_cli> -DEXPECTED_VERSION=${PROJECT_VERSION}
                   -P ${CMAKE_CURRENT_LIST_FILE})
  add_test(NAME cli.version_in_metrics
           COMMAND ${CMAKE_COMMAND} -DMODE=metrics -DLASH=$<TARGET_FILE:lash_cli> -DEXPECTED_VERSION=${PROJECT_VERSION}
                   -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/version-metrics
                   -P ${CMAKE_CURRENT_LIST_FILE})
endif()
