# A project that uses the simulation and scenario layers of an *installed* lash:
#   cmake -S examples/consumer/full -B build-consumer-full -DCMAKE_PREFIX_PATH=/path/to/lash/prefix
#   cmake --build build-consumer-full && build-consumer-full/lash_consumer_full [scenario.toml]
# Built by the install test (tests/install.cmake) against a temporary prefix; not part of the main build.
cmake_minimum_required(VERSION 3.20)
project(lash_consumer_full LANGUAGES CXX)

find_package(lash 0.1 REQUIRED COMPONENTS lash io)
if(NOT EXISTS "${lash_SCENARIO_DIR}/paper-experiment.toml")
  message(FATAL_ERROR "lash_SCENARIO_DIR=${lash_SCENARIO_DIR} does not hold the installed scenarios")
endif()

add_executable(lash_consumer_full main.cpp)
target_link_libraries(lash_consumer_full PRIVATE lash::io)
target_compile_definitions(lash_consumer_full PRIVATE LASH_PACKAGE_VERSION="${lash_VERSION}")
message(STATUS "lash ${lash_VERSION} (core, lash, io) from ${lash_DIR}; scenarios in ${lash_SCENARIO_DIR}")
