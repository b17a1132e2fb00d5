# Install test: install this build into temporary prefixes (the core component alone, then everything),
# then configure, build and run examples/consumer (lash::core alone) and examples/consumer/full (lash::io)
# against them with find_package(lash COMPONENTS ...). Included by tests/CMakeLists.txt.
# The work happens in tests/install/consumer_test.cmake (run with cmake -P); every run uses a fresh
# directory under <build>/tests/install-test-<random>/ so parallel ctest runs do not collide, and removes
# it when it passes (kept on failure for inspection).
if(TARGET lash_cli)
  set(_lash_expect_cli ON)
else()
  set(_lash_expect_cli OFF)
endif()
add_test(NAME install.consumer
  COMMAND ${CMAKE_COMMAND}
    -DLASH_BUILD_DIR=${PROJECT_BINARY_DIR}
    -DLASH_SOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DWORK_ROOT=${CMAKE_CURRENT_BINARY_DIR}
    -DCONFIG=$<CONFIG>
    -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
    -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
    -DGENERATOR=${CMAKE_GENERATOR}
    -DEXPECTED_VERSION=${PROJECT_VERSION}
    -DEXPECT_CLI=${_lash_expect_cli}
    -P ${CMAKE_CURRENT_LIST_DIR}/install/consumer_test.cmake)
set_tests_properties(install.consumer PROPERTIES
  TIMEOUT 600
  LABELS "install")
