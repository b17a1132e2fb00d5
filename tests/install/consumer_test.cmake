# cmake -P script run by the install.consumer test (see tests/install.cmake). Not include()d by
# tests/CMakeLists.txt (it lives in a subdirectory).
foreach(v LASH_BUILD_DIR LASH_SOURCE_DIR WORK_ROOT)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "consumer_test.cmake: ${v} not set")
  endif()
endforeach()

string(RANDOM LENGTH 10 ALPHABET "abcdefghijklmnopqrstuvwxyz0123456789" _tag)
set(work "${WORK_ROOT}/install-test-${_tag}")
set(prefix "${work}/prefix")
set(cbuild "${work}/consumer-build")
file(REMOVE_RECURSE "${work}")
file(MAKE_DIRECTORY "${work}")

function(run_step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "install test: ${what} failed (${rc})\n${out}\n${err}\n(work dir kept: ${work})")
  endif()
  set(step_output "${out}" PARENT_SCOPE)
endfunction()

# 1. Install the (already built) project into the private prefix.
set(cfg_args "")
if(CONFIG)
  set(cfg_args --config ${CONFIG})
endif()
run_step("cmake --install" ${CMAKE_COMMAND} --install "${LASH_BUILD_DIR}" --prefix "${prefix}" ${cfg_args})

set(expected_files include/lash/control/compensating_controller.hpp include/lash/sim/simulator.hpp)
if(EXPECT_CLI)
  list(APPEND expected_files bin/lash)
endif()
foreach(f ${expected_files})
  if(NOT EXISTS "${prefix}/${f}")
    message(FATAL_ERROR "install test: ${prefix}/${f} was not installed")
  endif()
endforeach()
file(GLOB_RECURSE _cfg "${prefix}/*/lashConfig.cmake")
file(GLOB_RECURSE _ver "${prefix}/*/lashConfigVersion.cmake")
file(GLOB _figs "${prefix}/share/lash/lash_figures.py")
if(NOT _cfg OR NOT _ver OR NOT _figs)
  message(FATAL_ERROR "install test: package files missing (config='${_cfg}' version='${_ver}' figures='${_figs}')")
endif()

# 2. Configure and build the consumer against the prefix only (no package registry, no build tree).
set(gen_args "")
if(GENERATOR)
  set(gen_args -G "${GENERATOR}")
endif()
set(bt Release)
if(BUILD_TYPE)
  set(bt ${BUILD_TYPE})
endif()
run_step("configure consumer" ${CMAKE_COMMAND} ${gen_args} -S "${LASH_SOURCE_DIR}/examples/consumer" -B "${cbuild}"
  -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=${bt} -DCMAKE_CXX_COMPILER=${CXX_COMPILER}
  -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF -DCMAKE_FIND_PACKAGE_NO_PACKAGE_REGISTRY=ON)

# The package must have come from the prefix, not from a system-wide or build-tree lash.
file(STRINGS "${cbuild}/CMakeCache.txt" _lash_dir REGEX "^lash_DIR:")
string(REGEX REPLACE "^lash_DIR:[A-Z]+=" "" _lash_dir "${_lash_dir}")
file(REAL_PATH "${_lash_dir}" _lash_dir)
file(REAL_PATH "${prefix}" _prefix_real)
string(FIND "${_lash_dir}" "${_prefix_real}/" _pos)
if(NOT _pos EQUAL 0)
  message(FATAL_ERROR "install test: lash_DIR=${_lash_dir} is not inside the test prefix ${_prefix_real}")
endif()

run_step("build consumer" ${CMAKE_COMMAND} --build "${cbuild}" ${cfg_args})

# 3. Run it (with an installed scenario when there is one, to exercise the TOML loader's link).
set(exe "${cbuild}/lash_consumer")
if(CONFIG AND EXISTS "${cbuild}/${CONFIG}/lash_consumer")
  set(exe "${cbuild}/${CONFIG}/lash_consumer")
endif()
set(scn "")
if(EXISTS "${prefix}/share/lash/scenarios/paper-experiment.toml")
  set(scn "${prefix}/share/lash/scenarios/paper-experiment.toml")
endif()
run_step("run consumer" "${exe}" ${scn})
message(STATUS "${step_output}")
if(NOT step_output MATCHES "lash-consumer OK version=${EXPECTED_VERSION} U0=[-+0-9.e]+ theta_s\\(2s\\)=-?[0-9]+\\.[0-9]+ ")
  message(FATAL_ERROR "install test: unexpected consumer output:\n${step_output}")
endif()

file(REMOVE_RECURSE "${work}")
message(STATUS "install test: passed (lash_DIR=${_lash_dir})")
