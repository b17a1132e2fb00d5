cmake_minimum_required(VERSION 3.20)
project(lash VERSION 0.1.0 LANGUAGES CXX DESCRIPTION "Friction and backlash compensation for geared electrical actuators")

option(LASH_BUILD_TESTS "Build the tests" ON)
option(LASH_BUILD_APPS "Build the lash command-line tool" ON)
option(LASH_BUILD_BENCH "Build the benchmarks" ON)
option(LASH_BUILD_EXAMPLES "Build the examples" ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)
include(${PROJECT_SOURCE_DIR}/cmake/sanitizers.cmake)  # LASH_SANITIZE, LASH_BUILD_FUZZERS

# The layers (docs/packaging.md), each a target and a component of find_package(lash):
#   lash::core  lash_core  INTERFACE, C++17, standard library only: include/lash/{core,model,control,realtime}
#                          and the configured lash/version.hpp. What firmware uses.
#   lash::lash  lash       C++20 library: src/sim, src/analysis (+ the header-only include/lash/integrators);
#                          Eigen and Boost.Odeint in its public headers.
#   lash::io    lash_io    scenarios and outputs: src/io, sweeps: src/sweep (lash/sweep/*.hpp), comparisons: src/compare;
#                          nlohmann-json in its public headers, toml++ and SQLite inside.
#   lash_cli               the command-line tool (apps/lash), on top of lash::io.
# tests/layering checks that the headers respect these boundaries.

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
find_package(nlohmann_json 3 REQUIRED)
find_package(SQLite3 REQUIRED)  # the sweep database (src/sweep/database.cpp); Debian: libsqlite3-dev

# Warnings for our own targets only (not forced on consumers).
add_library(lash_warnings INTERFACE)
target_compile_options(lash_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)

# lash::core ---------------------------------------------------------------------------------------------
set(LASH_GENERATED_INCLUDE_DIR ${PROJECT_BINARY_DIR}/include)
configure_file(${PROJECT_SOURCE_DIR}/cmake/version.hpp.in ${LASH_GENERATED_INCLUDE_DIR}/lash/version.hpp @ONLY)

add_library(lash_core INTERFACE)
add_library(lash::core ALIAS lash_core)
target_compile_features(lash_core INTERFACE cxx_std_17)
target_include_directories(lash_core INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${LASH_GENERATED_INCLUDE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)

# lash::lash ---------------------------------------------------------------------------------------------
file(GLOB LASH_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/sim/*.cpp ${PROJECT_SOURCE_DIR}/src/analysis/*.cpp
                           ${PROJECT_SOURCE_DIR}/src/identify/*.cpp ${PROJECT_SOURCE_DIR}/src/tune/*.cpp)
add_library(lash ${LASH_SOURCES})
add_library(lash::lash ALIAS lash)
target_compile_features(lash PUBLIC cxx_std_20)
set_target_properties(lash PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(lash PUBLIC lash_core Eigen3::Eigen Boost::headers
                           PRIVATE $<BUILD_INTERFACE:lash_warnings>)

# lash::io -----------------------------------------------------------------------------------------------
# nlohmann-json is PUBLIC: lash/io/{scenario,output,run_output}.hpp name nlohmann::json in their API.
# toml++ is used only inside src/io (cmake/install.cmake: how the installed static library links it).
file(GLOB LASH_IO_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/io/*.cpp ${PROJECT_SOURCE_DIR}/src/sweep/*.cpp
                             ${PROJECT_SOURCE_DIR}/src/compare/*.cpp)
add_library(lash_io ${LASH_IO_SOURCES})
add_library(lash::io ALIAS lash_io)
target_compile_features(lash_io PUBLIC cxx_std_20)
set_target_properties(lash_io PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(lash_io PUBLIC lash nlohmann_json::nlohmann_json
                              PRIVATE $<BUILD_INTERFACE:PkgConfig::TOMLPP> $<BUILD_INTERFACE:SQLite::SQLite3>
                                      $<BUILD_INTERFACE:lash_warnings>)
if(BUILD_SHARED_LIBS)
  # An installed liblash_io.so finds liblash.so beside it (RUNPATH applies to direct dependencies only).
  set_target_properties(lash_io PROPERTIES INSTALL_RPATH "$ORIGIN")
endif()
# Where `lash reproduce` finds the figure script and the scenarios, from the source tree or installed
# (src/io/output.cpp).
target_compile_definitions(lash_io PRIVATE
  LASH_SOURCE_FIGURES="${PROJECT_SOURCE_DIR}/python/lash_figures.py"
  LASH_INSTALLED_FIGURES="${CMAKE_INSTALL_FULL_DATADIR}/lash/lash_figures.py"
  LASH_SOURCE_SCENARIOS="${PROJECT_SOURCE_DIR}/scenarios"
  LASH_INSTALLED_SCENARIOS="${CMAKE_INSTALL_FULL_DATADIR}/lash/scenarios")

if(LASH_BUILD_APPS)
  add_subdirectory(apps/lash)
endif()

include(${PROJECT_SOURCE_DIR}/cmake/python.cmake)  # the Python package (optional: LASH_BUILD_PYTHON)

if(LASH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(LASH_BUILD_BENCH AND EXISTS ${PROJECT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()

if(LASH_BUILD_EXAMPLES AND EXISTS ${PROJECT_SOURCE_DIR}/examples/CMakeLists.txt)
  add_subdirectory(examples)
endif()

if(EXISTS ${PROJECT_SOURCE_DIR}/cmake/install.cmake)
  include(${PROJECT_SOURCE_DIR}/cmake/install.cmake)
endif()
