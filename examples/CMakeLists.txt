# Examples. Each one lives in its own directory; a directory is built only if it exists, so parts of
# the tree can be developed independently.
#   control_loop/  fixed-rate control loop driving a simulated bench through the RealtimeCompensator API
#   consumer/      built against the *installed* package by a test (see cmake/install.cmake); it is
#                  not part of this build tree unless its own CMakeLists.txt is meant to be.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/control_loop/CMakeLists.txt)
  add_subdirectory(control_loop)
endif()
