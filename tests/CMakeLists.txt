find_package(GTest REQUIRED)
include(GoogleTest)

# One executable per test file (a file that fails to compile does not hide the others' results).
file(GLOB LASH_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/scenario/*.cpp)
foreach(src ${LASH_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  get_filename_component(dir ${src} DIRECTORY)
  get_filename_component(kind ${dir} NAME)
  add_executable(${name} ${src})
  # lash::io brings lash::lash and lash::core (and nlohmann-json, named by the io headers).
  target_link_libraries(${name} PRIVATE lash::io GTest::gtest_main GTest::gmock lash_warnings)
  target_compile_definitions(${name} PRIVATE LASH_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios" LASH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  gtest_discover_tests(${name} TEST_PREFIX "${kind}." DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 1200)
endforeach()

# CLI tests: shell scripts run against the built binary.
file(GLOB LASH_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_*.sh)
foreach(t ${LASH_CLI_TESTS})
  get_filename_component(name ${t} NAME_WE)
  add_test(NAME cli.${name} COMMAND bash ${t} $<TARGET_FILE:lash_cli> ${PROJECT_SOURCE_DIR})
endforeach()

# Extra test definitions contributed by other parts of the tree (install/consumer, firmware, ...).
file(GLOB LASH_EXTRA_TEST_CMAKE CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(f ${LASH_EXTRA_TEST_CMAKE})
  include(${f})
endforeach()
