# cmake -P script (layering.rules_fail, tests/layering.cmake): check_includes.cmake must reject a tree
# that breaks each of its rules, naming the rule and the file, and accept the same tree without them.
#   -DROOT=<source tree> (for cmake/layers.cmake and the checker) -DWORK=<scratch directory>
cmake_minimum_required(VERSION 3.20)
foreach(v ROOT WORK)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "self_test.cmake: ${v} not set")
  endif()
endforeach()
set(checker "${CMAKE_CURRENT_LIST_DIR}/check_includes.cmake")

function(write_tree tree)
  file(REMOVE_RECURSE "${tree}")
  file(COPY "${ROOT}/cmake/layers.cmake" DESTINATION "${tree}/cmake")
  # A clean tree: every layer includes only what it may.
  file(WRITE "${tree}/include/lash/core/a.hpp" "#pragma once\n#include <cmath>\n#include <cstdint>\n#include \"lash/model/b.hpp\"\n")
  file(WRITE "${tree}/include/lash/model/b.hpp" "#pragma once\n#  include <array>\n#include \"../core/a.hpp\"\n")
  file(WRITE "${tree}/include/lash/control/c.hpp" "#pragma once\n#include \"lash/version.hpp\"\n#include <lash/realtime/d.hpp>\n")
  file(WRITE "${tree}/include/lash/realtime/d.hpp" "#pragma once\n#include \"lash/core/a.hpp\"\n")
  file(WRITE "${tree}/include/lash/integrators/e.hpp" "#pragma once\n#include <Eigen/Core>\n#include <boost/numeric/odeint.hpp>\n#include \"lash/core/a.hpp\"\n")
  file(WRITE "${tree}/include/lash/sim/f.hpp" "#pragma once\n#include \"lash/integrators/e.hpp\"\n#include \"lash/control/c.hpp\"\n")
  file(WRITE "${tree}/include/lash/io/g.hpp" "#pragma once\n#include <nlohmann/json.hpp>\n#include \"lash/sim/f.hpp\"\n")
  file(WRITE "${tree}/src/sim/private.hpp" "#pragma once\n")
  file(WRITE "${tree}/src/sim/f.cpp" "#include \"lash/sim/f.hpp\"\n#include \"private.hpp\"\n")
  file(WRITE "${tree}/gen/lash/version.hpp" "#pragma once\n")
endfunction()

function(run_checker tree out_rc out_text)
  execute_process(COMMAND ${CMAKE_COMMAND} -DROOT=${tree} -DGENERATED_INCLUDE=${tree}/gen -P ${checker}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  set(${out_rc} "${rc}" PARENT_SCOPE)
  set(${out_text} "${out}${err}" PARENT_SCOPE)
endfunction()

set(tree "${WORK}/tree")
write_tree("${tree}")
run_checker("${tree}" rc text)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the checker rejects a clean tree:\n${text}")
endif()

# One violation per rule; each must be reported with its rule letter and file.
file(APPEND "${tree}/include/lash/core/a.hpp" "#include <Eigen/Core>\n")
file(APPEND "${tree}/include/lash/model/b.hpp" "#include <boost/math/constants/constants.hpp>\n")
file(WRITE "${tree}/include/lash/realtime/nested/h.hpp" "#pragma once\n#include <toml++/toml.h>\n")
file(APPEND "${tree}/include/lash/realtime/d.hpp" "#include <nlohmann/json.hpp>\n")
file(APPEND "${tree}/include/lash/control/c.hpp" "#include \"lash/sim/f.hpp\"\n")
file(WRITE "${tree}/include/lash/realtime/i.hpp" "#pragma once\n#include \"../io/g.hpp\"\n")
file(WRITE "${tree}/include/lash/core/j.hpp" "#pragma once\n#include \"lash/integrators/e.hpp\"\n")
file(APPEND "${tree}/include/lash/sim/f.hpp" "#include \"lash/io/g.hpp\"\n")
file(WRITE "${tree}/src/analysis/k.cpp" "#include <lash/io/g.hpp>\n")
file(WRITE "${tree}/include/lash/integrators/l.hpp" "#pragma once\n#include \"lash/sim/f.hpp\"\n")
file(WRITE "${tree}/include/lash/unassigned/m.hpp" "#pragma once\n")
file(WRITE "${tree}/include/lash/loose.hpp" "#pragma once\n")
file(APPEND "${tree}/gen/lash/version.hpp" "#include <Eigen/Core>\n")
run_checker("${tree}" rc text)
if(rc EQUAL 0)
  message(FATAL_ERROR "the checker accepts a tree that breaks every rule:\n${text}")
endif()
set(missing "")
foreach(expect
    "rule (a) include/lash/core/a.hpp: #include <Eigen/Core>"
    "rule (a) include/lash/model/b.hpp: #include <boost/math/constants/constants.hpp>"
    "rule (a) include/lash/realtime/nested/h.hpp: #include <toml++/toml.h>"
    "rule (a) include/lash/realtime/d.hpp: #include <nlohmann/json.hpp>"
    "rule (a) gen/lash/version.hpp: #include <Eigen/Core>"
    "rule (d) include/lash/control/c.hpp: #include \"lash/sim/f.hpp\""
    "rule (d) include/lash/realtime/i.hpp: #include \"../io/g.hpp\""
    "rule (d) include/lash/core/j.hpp: #include \"lash/integrators/e.hpp\""
    "rule (c) include/lash/sim/f.hpp: #include \"lash/io/g.hpp\""
    "rule (c) src/analysis/k.cpp: #include <lash/io/g.hpp>"
    "rule (e) include/lash/integrators/l.hpp: #include \"lash/sim/f.hpp\""
    "rule (f) include/lash/unassigned/"
    "rule (f) include/lash/loose.hpp")
  string(FIND "${text}" "${expect}" pos)
  if(pos EQUAL -1)
    list(APPEND missing "${expect}")
  endif()
endforeach()
if(missing)
  string(REPLACE ";" "\n  " m "${missing}")
  message(FATAL_ERROR "the checker did not report:\n  ${m}\nits output:\n${text}")
endif()
if(NOT text MATCHES "13 violation")
  message(FATAL_ERROR "expected exactly 13 violations:\n${text}")
endif()
file(REMOVE_RECURSE "${WORK}")
message(STATUS "layering self-test: 13 violations found, clean tree accepted")
