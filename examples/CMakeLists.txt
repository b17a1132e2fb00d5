# Examples. Each one lives in its own directory; a directory is built only if it exists, so parts of
# the tree can be developed independently.
#   control_loop/  fixed-rate control loop driving a simulated bench through the RealtimeCompensator API
#   consumer/      a project using the *installed* lash::core alone (consumer/full/: lash::io); built
#                  against temporary prefixes by the install.consumer test (tests/install.cmake), not
#                  part of this build tree (docs/packaging.md).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/control_loop/CMakeLists.txt)
  add_subdirectory(control_loop)
endif()
