# realtime.profile_identity: the default-configuration copy of RealtimeCompensator::step and its generic
# copy (step_generic) give bit-identical commands (tests/profile/profile_identity.cpp). The program is
# built twice, the second time with -DLASH_RT_GENERIC_ONLY (step() always runs step_generic), and the
# two outputs must be equal; the first must report the default copy selected.
foreach(variant default generic)
  add_executable(lash_profile_identity_${variant} ${CMAKE_CURRENT_SOURCE_DIR}/profile/profile_identity.cpp)
  target_link_libraries(lash_profile_identity_${variant} PRIVATE lash::core lash_warnings)
endforeach()
target_compile_definitions(lash_profile_identity_generic PRIVATE LASH_RT_GENERIC_ONLY)
add_test(NAME realtime.profile_identity
         COMMAND sh -c "a=$($<TARGET_FILE:lash_profile_identity_default>) && b=$($<TARGET_FILE:lash_profile_identity_generic>) && echo \"$a\" && if [ \"$a\" = \"$b\" ]; then echo IDENTICAL; else echo DIFFERENT; echo \"$b\"; fi")
set_tests_properties(realtime.profile_identity PROPERTIES
                     PASS_REGULAR_EXPRESSION "IDENTICAL"
                     FAIL_REGULAR_EXPRESSION "DIFFERENT;default_profile=0;configure failed")
