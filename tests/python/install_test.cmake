# python.install (tests/python.cmake): install the "python" component of BUILD_DIR into a fresh
# prefix under WORK_ROOT, then import the package from there with PYTHON (PYTHONPATH = the installed
# directory only, working directory outside the build tree) and check its version, that the module
# file is the installed one, and that a simulation runs. Removes the prefix when it passes.
string(RANDOM LENGTH 8 _rnd)
set(_prefix ${WORK_ROOT}/python-install-${_rnd})
file(REMOVE_RECURSE ${_prefix})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --component python --prefix ${_prefix} --config ${CONFIG}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install --component python failed (${rc}):\n${out}\n${err}")
endif()
if(IS_ABSOLUTE "${INSTALL_DIR}")
  set(_site ${INSTALL_DIR})
else()
  set(_site ${_prefix}/${INSTALL_DIR})
endif()
foreach(f __init__.py _lash.pyi py.typed)
  if(NOT EXISTS ${_site}/lash/${f})
    message(FATAL_ERROR "not installed: ${_site}/lash/${f}")
  endif()
endforeach()
set(_code [=[
import os, sys, lash
site = os.path.realpath(sys.argv[1])
assert os.path.realpath(lash.__file__).startswith(site), (lash.__file__, site)
assert os.path.realpath(lash._lash.__file__).startswith(site), lash._lash.__file__
assert lash.__version__ == sys.argv[2], (lash.__version__, sys.argv[2])
sc = lash.Scenario().set("simulation.duration", 0.5)
r = lash.simulate(sc)
assert r.status == "completed" and len(r.t) == 501, (r.status, len(r.t))
print("installed lash", lash.__version__, "imported from", os.path.dirname(lash.__file__))
]=])
execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=PYTHONPATH PYTHONPATH=${_site} PYTHONNOUSERSITE=1
                        ${PYTHON} -c "${_code}" ${_site} ${EXPECTED_VERSION}
                WORKING_DIRECTORY ${_prefix} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "${out}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the installed package does not import or run (${rc}):\n${out}\n${err}\n(prefix kept: ${_prefix})")
endif()
file(REMOVE_RECURSE ${_prefix})
