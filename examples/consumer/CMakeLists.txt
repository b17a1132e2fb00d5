# A firmware-style project that uses an *installed* lash through find_package(lash COMPONENTS core): the
# header-only, C++17, standard-library-only controller (lash::core), and nothing else.
#   cmake -S examples/consumer -B build-consumer -DCMAKE_PREFIX_PATH=/path/to/lash/prefix
#   cmake --build build-consumer && build-consumer/lash_consumer
# Built by the install test (tests/install.cmake) against a temporary prefix; not part of the main build.
# examples/consumer/full/ is the same for the simulation and scenario layers (lash::lash, lash::io).
cmake_minimum_required(VERSION 3.20)
project(lash_consumer LANGUAGES CXX)

find_package(lash 0.1 REQUIRED COMPONENTS core)

# lash::core must not carry a usage requirement of the upper layers: checked here, at configure time,
# so that any consumer build shows it. The package must not have looked for them either.
foreach(_prop INTERFACE_INCLUDE_DIRECTORIES INTERFACE_LINK_LIBRARIES INTERFACE_COMPILE_DEFINITIONS
              INTERFACE_COMPILE_OPTIONS INTERFACE_SYSTEM_INCLUDE_DIRECTORIES)
  get_target_property(_value lash::core ${_prop})
  if(_value AND _value MATCHES "[Ee]igen|[Bb]oost|toml|nlohmann|lash::lash|lash::io")
    message(FATAL_ERROR "lash::core ${_prop} names an upper-layer dependency: ${_value}")
  endif()
endforeach()
foreach(_pkg Eigen3 Boost nlohmann_json tomlplusplus)
  if(${_pkg}_FOUND OR DEFINED ${_pkg}_DIR)
    message(FATAL_ERROR "find_package(lash COMPONENTS core) looked for ${_pkg}")
  endif()
endforeach()
if(TARGET lash::lash OR TARGET lash::io)
  message(FATAL_ERROR "find_package(lash COMPONENTS core) defined lash::lash or lash::io")
endif()

add_executable(lash_consumer main.cpp)
target_link_libraries(lash_consumer PRIVATE lash::core)
# The controller as firmware builds it: C++17, no exceptions, no RTTI, warnings as errors.
set_target_properties(lash_consumer PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_compile_options(lash_consumer PRIVATE -fno-exceptions -fno-rtti -Wall -Wextra -Werror)
target_compile_definitions(lash_consumer PRIVATE LASH_PACKAGE_VERSION="${lash_VERSION}")
message(STATUS "lash ${lash_VERSION} (core) from ${lash_DIR}")
