# The lash command-line tool, on top of lash::io. Installed as component "cli".
find_package(CLI11 REQUIRED)
file(GLOB LASH_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(lash_cli ${LASH_APP_SOURCES})
set_target_properties(lash_cli PROPERTIES OUTPUT_NAME lash)
target_link_libraries(lash_cli PRIVATE lash::io CLI11::CLI11 lash_warnings)
if(BUILD_SHARED_LIBS)
  # The installed bin/lash finds the installed liblash*.so of its own prefix.
  set_target_properties(lash_cli PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
endif()
install(TARGETS lash_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT cli)

# `lash sweep` under mpirun (optional: without MPI the tool is built without it and says so when
# launched by mpirun).
find_package(MPI COMPONENTS CXX QUIET)
if(MPI_CXX_FOUND)
  target_sources(lash_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/mpi/sweep_mpi.cpp)
  target_link_libraries(lash_cli PRIVATE MPI::MPI_CXX)
  target_compile_definitions(lash_cli PRIVATE LASH_HAVE_MPI=1)
  set(LASH_CLI_HAS_MPI ON CACHE INTERNAL "lash_cli is built with MPI")
  message(STATUS "lash sweep: MPI found (${MPI_CXX_LIBRARY_VERSION_STRING}), mpirun support on")
else()
  set(LASH_CLI_HAS_MPI OFF CACHE INTERNAL "lash_cli is built with MPI")
  message(STATUS "lash sweep: MPI not found, built without mpirun support")
endif()
