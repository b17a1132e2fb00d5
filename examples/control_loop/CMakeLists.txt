# Fixed-rate control loop over a simulated bench, through the RealtimeCompensator API (docs/realtime.md).
add_executable(lash_control_loop main.cpp)
target_link_libraries(lash_control_loop PRIVATE lash::lash lash_warnings)

if(LASH_BUILD_TESTS)
  # Runs the loop (20 s of simulated time, as fast as possible), checks the exit status and the printed
  # static error (< 0.05 rad; the PD baseline leaves ~0.3 rad).
  add_test(NAME example.control_loop
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:lash_control_loop> -DMAX_STATIC_ERROR=0.05
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_output.cmake)
endif()
