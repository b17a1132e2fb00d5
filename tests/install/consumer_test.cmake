# cmake -P script run by the install.consumer test (see tests/install.cmake). Not include()d by
# tests/CMakeLists.txt (it lives in a subdirectory).
#   1. cmake --install --component core into prefix-core: only the lash::core headers, version.hpp and the
#      package files; build examples/consumer (find_package(lash REQUIRED COMPONENTS core), lash::core
#      alone) against it; its compile command has no Eigen/Boost/toml++/nlohmann-json include flag; run it.
#   2. Configuring examples/consumer/full (COMPONENTS lash io) against prefix-core fails, naming the
#      missing component.
#   3. cmake --install (every component) into prefix-full: the headers, libraries and export files of the
#      three components (and bin/lash); examples/consumer again (requesting core from a full installation
#      still looks for no other package), then examples/consumer/full with an installed scenario.
cmake_minimum_required(VERSION 3.20)
foreach(v LASH_BUILD_DIR LASH_SOURCE_DIR WORK_ROOT EXPECTED_VERSION)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "consumer_test.cmake: ${v} not set")
  endif()
endforeach()

string(RANDOM LENGTH 10 ALPHABET "abcdefghijklmnopqrstuvwxyz0123456789" _tag)
set(work "${WORK_ROOT}/install-test-${_tag}")
file(REMOVE_RECURSE "${work}")
file(MAKE_DIRECTORY "${work}")

function(fail)
  string(JOIN "" msg ${ARGN})
  message(FATAL_ERROR "install test: ${msg}\n(work dir kept: ${work})")
endfunction()

# run_step(<what> <command>...): runs the command, fails the test on a non-zero exit; the output is in
# step_output.
function(run_step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    fail("${what} failed (${rc})\n${out}\n${err}")
  endif()
  set(step_output "${out}" PARENT_SCOPE)
endfunction()

set(cfg_args "")
if(CONFIG)
  set(cfg_args --config ${CONFIG})
endif()
set(gen_args "")
if(GENERATOR)
  set(gen_args -G "${GENERATOR}")
endif()
set(bt Release)
if(BUILD_TYPE)
  set(bt ${BUILD_TYPE})
endif()

function(expect_files prefix)
  foreach(f ${ARGN})
    if(NOT EXISTS "${prefix}/${f}")
      fail("${prefix}/${f} was not installed")
    endif()
  endforeach()
endfunction()

# expect_glob(<prefix> <present|absent> <glob>...): files matching each glob under the prefix.
function(expect_glob prefix what)
  foreach(g ${ARGN})
    file(GLOB_RECURSE found LIST_DIRECTORIES false "${prefix}/${g}")
    if(what STREQUAL "present" AND NOT found)
      fail("nothing matching ${g} was installed in ${prefix}")
    elseif(what STREQUAL "absent" AND found)
      fail("${found} should not be installed in ${prefix}")
    endif()
  endforeach()
endfunction()

# configure_consumer(<source> <build> <prefix> [<extra cmake args>...]): configure against <prefix> only
# (no package registry, no build tree) and check that the package came from there.
function(configure_consumer src bdir prefix)
  run_step("configure ${src} against ${prefix}" ${CMAKE_COMMAND} ${gen_args} -S "${src}" -B "${bdir}"
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=${bt} -DCMAKE_CXX_COMPILER=${CXX_COMPILER}
    -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF -DCMAKE_FIND_PACKAGE_NO_PACKAGE_REGISTRY=ON ${ARGN})
  file(STRINGS "${bdir}/CMakeCache.txt" lash_dir REGEX "^lash_DIR:")
  string(REGEX REPLACE "^lash_DIR:[A-Z]+=" "" lash_dir "${lash_dir}")
  file(REAL_PATH "${lash_dir}" lash_dir)
  file(REAL_PATH "${prefix}" prefix_real)
  string(FIND "${lash_dir}" "${prefix_real}/" pos)
  if(NOT pos EQUAL 0)
    fail("lash_DIR=${lash_dir} is not inside the test prefix ${prefix_real}")
  endif()
endfunction()

# check_core_compile_commands(<build> <prefix>): the consumer's compile command names the prefix's
# include directory and no include directory of Eigen, Boost, toml++ or nlohmann-json.
function(check_core_compile_commands bdir prefix)
  set(db "${bdir}/compile_commands.json")
  if(NOT EXISTS "${db}")
    fail("${db} missing (generator '${GENERATOR}' does not export compile commands)")
  endif()
  file(READ "${db}" json)
  string(JSON n LENGTH "${json}")
  if(n EQUAL 0)
    fail("${db} lists no compile command")
  endif()
  math(EXPR last "${n} - 1")
  foreach(i RANGE ${last})
    string(JSON cmd GET "${json}" ${i} command)
    separate_arguments(args UNIX_COMMAND "${cmd}")
    set(include_dirs "")
    set(take_next OFF)
    foreach(a ${args})
      if(take_next)
        list(APPEND include_dirs "${a}")
        set(take_next OFF)
      elseif(a MATCHES "^(-I|-isystem|-iquote|-idirafter)$")
        set(take_next ON)
      elseif(a MATCHES "^(-I|-isystem|-iquote|-idirafter)(.+)$")
        list(APPEND include_dirs "${CMAKE_MATCH_2}")
      endif()
    endforeach()
    list(FIND include_dirs "${prefix}/include" idx)
    if(idx EQUAL -1)
      fail("the consumer's compile command does not use ${prefix}/include:\n${cmd}")
    endif()
    foreach(d ${include_dirs})
      string(TOLOWER "${d}" dl)
      if(dl MATCHES "eigen|boost|toml|nlohmann")
        fail("the lash::core consumer is compiled with include directory ${d}:\n${cmd}")
      endif()
    endforeach()
  endforeach()
endfunction()

function(run_consumer exe regex)
  get_filename_component(dir "${exe}" DIRECTORY)
  get_filename_component(name "${exe}" NAME)
  if(CONFIG AND EXISTS "${dir}/${CONFIG}/${name}")
    set(exe "${dir}/${CONFIG}/${name}")
  endif()
  run_step("run ${name}" "${exe}" ${ARGN})
  message(STATUS "${step_output}")
  if(NOT step_output MATCHES "${regex}")
    fail("unexpected output of ${name}:\n${step_output}")
  endif()
endfunction()

set(core_regex "lash-consumer OK version=${EXPECTED_VERSION} U0=[-+0-9.e]+ theta_s\\(2s\\)=-?[0-9]+\\.[0-9]+ ")
set(core_headers include/lash/realtime/compensator.hpp include/lash/control/compensating_controller.hpp
                 include/lash/model/plant.hpp include/lash/core/math.hpp include/lash/version.hpp)
set(package_files lib/cmake/lash/lashConfig.cmake lib/cmake/lash/lashConfigVersion.cmake
                  lib/cmake/lash/lashCoreTargets.cmake)

# 1. The core component alone.
set(prefix "${work}/prefix-core")
run_step("cmake --install --component core" ${CMAKE_COMMAND} --install "${LASH_BUILD_DIR}" --prefix "${prefix}"
         --component core ${cfg_args})
file(GLOB_RECURSE _cfg RELATIVE "${prefix}" "${prefix}/*/lashConfig.cmake")
get_filename_component(cmakedir "${_cfg}" DIRECTORY)  # lib/cmake/lash, or lib/<multiarch>/cmake/lash
string(REPLACE "lib/cmake/lash" "${cmakedir}" package_files "${package_files}")
expect_files("${prefix}" ${core_headers} ${package_files})
expect_glob("${prefix}" absent "include/lash/sim/*" "include/lash/analysis/*" "include/lash/integrators/*"
            "include/lash/io/*" "*/liblash*" "*/lashLashTargets*.cmake" "*/lashIoTargets*.cmake" "bin/*" "share/*")
file(READ "${prefix}/include/lash/version.hpp" _version_hpp)
if(NOT _version_hpp MATCHES "#define LASH_VERSION_STRING \"${EXPECTED_VERSION}\"")
  fail("installed lash/version.hpp does not define LASH_VERSION_STRING \"${EXPECTED_VERSION}\"")
endif()

set(src_core "${LASH_SOURCE_DIR}/examples/consumer")
set(src_full "${LASH_SOURCE_DIR}/examples/consumer/full")
configure_consumer("${src_core}" "${work}/core-on-core" "${prefix}" -DCMAKE_EXPORT_COMPILE_COMMANDS=ON)
check_core_compile_commands("${work}/core-on-core" "${prefix}")
run_step("build examples/consumer against prefix-core" ${CMAKE_COMMAND} --build "${work}/core-on-core" ${cfg_args})
run_consumer("${work}/core-on-core/lash_consumer" "${core_regex}")

# 2. The upper components are not there: find_package(lash COMPONENTS lash io) must fail and say why.
execute_process(COMMAND ${CMAKE_COMMAND} ${gen_args} -S "${src_full}" -B "${work}/full-on-core"
  -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=${bt} -DCMAKE_CXX_COMPILER=${CXX_COMPILER}
  -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF -DCMAKE_FIND_PACKAGE_NO_PACKAGE_REGISTRY=ON
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0 OR NOT "${out}${err}" MATCHES "component lash is not installed")
  fail("find_package(lash COMPONENTS lash io) against the core-only prefix: exit ${rc}, "
       "expected a failure naming the missing component\n${out}\n${err}")
endif()

# 3. Every component.
set(prefix "${work}/prefix-full")
run_step("cmake --install" ${CMAKE_COMMAND} --install "${LASH_BUILD_DIR}" --prefix "${prefix}" ${cfg_args})
set(expected ${core_headers} ${package_files} include/lash/sim/simulator.hpp include/lash/analysis/routh.hpp
             include/lash/integrators/rodas4.hpp include/lash/io/scenario.hpp share/lash/lash_figures.py
             share/lash/scenarios/paper-experiment.toml)
if(EXPECT_CLI)
  list(APPEND expected bin/lash)
endif()
expect_files("${prefix}" ${expected})
expect_glob("${prefix}" present "*/liblash.*" "*/liblash_io.*" "*/lashLashTargets.cmake" "*/lashIoTargets.cmake")

configure_consumer("${src_core}" "${work}/core-on-full" "${prefix}" -DCMAKE_EXPORT_COMPILE_COMMANDS=ON)
check_core_compile_commands("${work}/core-on-full" "${prefix}")
run_step("build examples/consumer against prefix-full" ${CMAKE_COMMAND} --build "${work}/core-on-full" ${cfg_args})
run_consumer("${work}/core-on-full/lash_consumer" "${core_regex}")

configure_consumer("${src_full}" "${work}/full-on-full" "${prefix}")
run_step("build examples/consumer/full against prefix-full" ${CMAKE_COMMAND} --build "${work}/full-on-full" ${cfg_args})
run_consumer("${work}/full-on-full/lash_consumer_full"
  "lash-consumer-full OK version=${EXPECTED_VERSION} U0=[-+0-9.e]+ theta_s\\(2s\\)=-?[0-9]+\\.[0-9]+ .*lash-consumer-full OK scenario="
  "${prefix}/share/lash/scenarios/paper-experiment.toml")

if(EXPECT_CLI)
  run_step("installed lash --version" "${prefix}/bin/lash" --version)
  if(NOT step_output MATCHES "^lash ${EXPECTED_VERSION}\n?$")
    fail("installed lash --version printed '${step_output}', expected 'lash ${EXPECTED_VERSION}'")
  endif()
endif()

file(REMOVE_RECURSE "${work}")
message(STATUS "install test: passed (components core, lash, io)")
