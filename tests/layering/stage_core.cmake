# cmake -P script (fixture of the layering.standalone.* tests, tests/layering.cmake): copies the lash::core
# headers, and nothing else of include/, into <DEST>/lash/, so that a core header that reaches for
# another layer fails to compile there.
#   -DROOT=<source tree> -DGENERATED_INCLUDE=<dir holding lash/version.hpp> -DDEST=<staging include dir>
cmake_minimum_required(VERSION 3.20)
foreach(v ROOT GENERATED_INCLUDE DEST)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "stage_core.cmake: ${v} not set")
  endif()
endforeach()
include(${ROOT}/cmake/layers.cmake)
file(REMOVE_RECURSE "${DEST}")
file(MAKE_DIRECTORY "${DEST}/lash")
foreach(d ${LASH_LAYER_core_DIRS})
  file(COPY "${ROOT}/include/lash/${d}" DESTINATION "${DEST}/lash")
endforeach()
file(COPY "${GENERATED_INCLUDE}/lash/version.hpp" DESTINATION "${DEST}/lash")
