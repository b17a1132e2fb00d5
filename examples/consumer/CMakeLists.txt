# A project that uses an *installed* lash through its CMake package, the way a user's project would:
#   cmake -S examples/consumer -B build-consumer -DCMAKE_PREFIX_PATH=/path/to/lash/prefix
#   cmake --build build-consumer && build-consumer/lash_consumer
# Built by the install test (tests/install.cmake) against a temporary prefix; not part of the main build.
cmake_minimum_required(VERSION 3.20)
project(lash_consumer LANGUAGES CXX)

find_package(lash 0.1 REQUIRED)

add_executable(lash_consumer main.cpp)
target_link_libraries(lash_consumer PRIVATE lash::lash)
target_compile_definitions(lash_consumer PRIVATE LASH_PACKAGE_VERSION="${lash_VERSION}")
message(STATUS "lash ${lash_VERSION} from ${lash_DIR}; scenarios in ${lash_SCENARIO_DIR}")
