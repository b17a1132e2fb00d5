# `lash sweep` under mpirun (tests/mpi/test_sweep_mpi.sh): only when lash_cli was built with MPI
# (apps/lash/CMakeLists.txt) and mpirun is found; otherwise no test is added (MPI is optional).
# Included by tests/CMakeLists.txt.
if(TARGET lash_cli AND LASH_CLI_HAS_MPI)
  find_program(LASH_MPIRUN NAMES mpirun mpiexec)
  if(LASH_MPIRUN)
    add_test(NAME cli.sweep_mpi
             COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/mpi/test_sweep_mpi.sh $<TARGET_FILE:lash_cli> ${PROJECT_SOURCE_DIR}
                     ${LASH_MPIRUN})
    # LeakSanitizer off for this test only: Open MPI's libraries and their dlopen'ed components leave
    # allocations behind at MPI_Finalize (not lash's; its own code is leak-checked by the threaded
    # sweep tests). Without a sanitizer the variable is ignored.
    set_tests_properties(cli.sweep_mpi PROPERTIES TIMEOUT 600 LABELS mpi ENVIRONMENT "LSAN_OPTIONS=detect_leaks=0")
  else()
    message(STATUS "lash sweep: mpirun not found, cli.sweep_mpi not added")
  endif()
endif()
