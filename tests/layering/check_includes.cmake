# cmake -P script: the include rules between the layers (docs/packaging.md), run by the layering.includes
# test (tests/layering.cmake). Layers and their folders come from <ROOT>/cmake/layers.cmake.
#   -DROOT=<source tree>  [-DGENERATED_INCLUDE=<dir holding lash/version.hpp>]
# Rules (each violation is printed as "rule (x) <file>: #include <name>: <why>"; any violation fails):
#   (a) a lash::core header (include/lash/<core folders>/**, lash/version.hpp) includes only C++17
#       standard library headers and other lash::core headers;
#   (b) is checked by the layering.standalone.* tests (each core header compiles alone, C++17, no
#       exceptions, no RTTI);
#   (c) nothing of lash::lash (include/lash/<lash folders>/**, src/<lash folders>/**) includes lash::io;
#   (d) no lash::core header includes a header of lash::lash or lash::io;
#   (e) the integrators are generic: include/lash/integrators/** includes nothing of lash but
#       lash/integrators and lash::core;
#   (f) every folder of include/lash/ belongs to a layer, and there is no header directly in include/lash/.
# Angle and quoted includes are treated alike; a quoted include relative to the including file is
# resolved first. Conditional includes count too.
cmake_minimum_required(VERSION 3.20)
if(NOT DEFINED ROOT)
  message(FATAL_ERROR "check_includes.cmake: ROOT not set")
endif()
include(${ROOT}/cmake/layers.cmake)
set(inc "${ROOT}/include")

# The C++17 standard library headers ([headers] in ISO/IEC 14882:2017, tables 16 and 17).
set(std_headers
  algorithm any array atomic bitset chrono charconv codecvt complex condition_variable deque exception
  execution filesystem forward_list fstream functional future initializer_list iomanip ios iosfwd iostream
  istream iterator limits list locale map memory memory_resource mutex new numeric optional ostream queue
  random ratio regex scoped_allocator set shared_mutex sstream stack stdexcept streambuf string string_view
  strstream system_error thread tuple type_traits typeindex typeinfo unordered_map unordered_set utility
  valarray variant vector
  cassert ccomplex cctype cerrno cfenv cfloat cinttypes ciso646 climits clocale cmath csetjmp csignal
  cstdalign cstdarg cstdbool cstddef cstdint cstdio cstdlib cstring ctgmath ctime cwchar cwctype cuchar)

set(violations "")
macro(violation rule file kind name why)
  file(RELATIVE_PATH _rel "${ROOT}" "${file}")
  if("${kind}" STREQUAL "<")
    set(_spelled "<${name}>")
  else()
    set(_spelled "\"${name}\"")
  endif()
  list(APPEND violations "rule (${rule}) ${_rel}: #include ${_spelled}: ${why}")
endmacro()

# include_targets(<file> <out>): the names included by <file>, each as "<kind>|<name>" where kind is
# "<" or "\"".
function(include_targets file out)
  file(STRINGS "${file}" lines REGEX "^[ \t]*#[ \t]*include[ \t]*[<\"]")
  set(result "")
  foreach(l ${lines})
    if(l MATCHES "^[ \t]*#[ \t]*include[ \t]*([<\"])([^>\"]+)[>\"]")
      list(APPEND result "${CMAKE_MATCH_1}|${CMAKE_MATCH_2}")
    endif()
  endforeach()
  set(${out} "${result}" PARENT_SCOPE)
endfunction()

# lash_path(<file> <kind> <name> <out>): the include as a path relative to include/ ("lash/..."), or ""
# when it is not a lash header. A quoted name is first looked up beside the including file.
function(lash_path file kind name out)
  set(p "")
  if(kind STREQUAL "\"")
    get_filename_component(dir "${file}" DIRECTORY)
    get_filename_component(cand "${name}" ABSOLUTE BASE_DIR "${dir}")
    if(EXISTS "${cand}")
      string(FIND "${cand}" "${inc}/" pos)
      if(pos EQUAL 0)
        file(RELATIVE_PATH p "${inc}" "${cand}")
      endif()
      if(p STREQUAL "" AND NOT name MATCHES "^lash/")
        set(${out} "" PARENT_SCOPE)   # a private header beside a source file (src/sim/adaptive_run.hpp)
        return()
      endif()
    endif()
  endif()
  if(p STREQUAL "" AND name MATCHES "^lash/")
    set(p "${name}")
  endif()
  set(${out} "${p}" PARENT_SCOPE)
endfunction()

# The folder of a lash path ("lash/sim/x.hpp" -> "sim"; "lash/version.hpp" -> "").
# One entry "K|name" of include_targets: its kind K, the included name, and the lash/ path it
# resolves to ("" when it is not a lash header).
macro(split_target file entry kind_out name_out path_out)
  string(REGEX MATCH "^(.)\\|(.*)$" _ "${entry}")
  set(${kind_out} "${CMAKE_MATCH_1}")
  set(${name_out} "${CMAKE_MATCH_2}")
  lash_path("${file}" "${${kind_out}}" "${${name_out}}" ${path_out})
endmacro()

function(lash_folder path out)
  set(f "")
  if(path MATCHES "^lash/([^/]+)/")
    set(f "${CMAKE_MATCH_1}")
  endif()
  set(${out} "${f}" PARENT_SCOPE)
endfunction()

function(globbed out)
  set(files "")
  foreach(d ${ARGN})
    if(IS_DIRECTORY "${d}")
      file(GLOB_RECURSE f LIST_DIRECTORIES false "${d}/*.hpp" "${d}/*.h" "${d}/*.cpp" "${d}/*.ipp")
      list(APPEND files ${f})
    endif()
  endforeach()
  list(SORT files)
  set(${out} "${files}" PARENT_SCOPE)
endfunction()

set(upper_dirs ${LASH_LAYER_lash_DIRS} ${LASH_LAYER_io_DIRS})

# (f) every folder belongs to a layer.
file(GLOB entries LIST_DIRECTORIES true "${inc}/lash/*")
foreach(e ${entries})
  get_filename_component(n "${e}" NAME)
  if(IS_DIRECTORY "${e}")
    if(NOT n IN_LIST LASH_LAYER_core_DIRS AND NOT n IN_LIST upper_dirs)
      file(RELATIVE_PATH rel "${ROOT}" "${e}")
      list(APPEND violations "rule (f) ${rel}/: belongs to no layer (add it to cmake/layers.cmake)")
    endif()
  else()
    file(RELATIVE_PATH rel "${ROOT}" "${e}")
    list(APPEND violations "rule (f) ${rel}: a header directly in include/lash/ belongs to no layer")
  endif()
endforeach()

# (a), (d): lash::core.
set(core_roots "")
foreach(d ${LASH_LAYER_core_DIRS})
  list(APPEND core_roots "${inc}/lash/${d}")
endforeach()
globbed(core_files ${core_roots})
if(DEFINED GENERATED_INCLUDE AND EXISTS "${GENERATED_INCLUDE}/lash/version.hpp")
  list(APPEND core_files "${GENERATED_INCLUDE}/lash/version.hpp")
endif()
list(LENGTH core_files n_core)
if(n_core EQUAL 0)
  message(FATAL_ERROR "check_includes.cmake: no lash::core header found under ${inc}/lash")
endif()
foreach(file ${core_files})
  include_targets("${file}" targets)
  foreach(t ${targets})
    split_target("${file}" "${t}" kind name p)
    if(p STREQUAL "")
      if(NOT name IN_LIST std_headers)
        violation(a "${file}" "${kind}" "${name}" "lash::core includes only C++17 standard headers and lash::core")
      endif()
      continue()
    endif()
    lash_folder("${p}" folder)
    if(folder IN_LIST upper_dirs)
      violation(d "${file}" "${kind}" "${name}" "lash::core must not include lash/${folder} (an upper layer)")
    elseif(NOT (p STREQUAL "lash/version.hpp" OR folder IN_LIST LASH_LAYER_core_DIRS))
      violation(a "${file}" "${kind}" "${name}" "not a lash::core header")
    endif()
  endforeach()
endforeach()

# (c), (e): lash::lash.
set(lash_roots "")
foreach(d ${LASH_LAYER_lash_DIRS})
  list(APPEND lash_roots "${inc}/lash/${d}" "${ROOT}/src/${d}")
endforeach()
globbed(lash_files ${lash_roots})
foreach(file ${lash_files})
  include_targets("${file}" targets)
  string(FIND "${file}" "${inc}/lash/integrators/" in_integrators)
  foreach(t ${targets})
    split_target("${file}" "${t}" kind name p)
    if(p STREQUAL "")
      continue()
    endif()
    lash_folder("${p}" folder)
    if(folder IN_LIST LASH_LAYER_io_DIRS)
      violation(c "${file}" "${kind}" "${name}" "lash::lash (simulation, analysis, integrators) must not include lash::io")
    elseif(in_integrators EQUAL 0 AND NOT (folder STREQUAL "integrators" OR folder STREQUAL "core"))
      violation(e "${file}" "${kind}" "${name}" "the integrators include only lash/integrators and lash/core")
    endif()
  endforeach()
endforeach()
list(LENGTH lash_files n_lash)

if(violations)
  list(LENGTH violations n)
  string(REPLACE ";" "\n  " text "${violations}")
  message(FATAL_ERROR "layering: ${n} violation(s):\n  ${text}")
endif()
message(STATUS "layering: ${n_core} lash::core headers and ${n_lash} lash::lash files respect the layers")
