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
