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

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
find_package(nlohmann_json 3 REQUIRED)

# Warnings for our own targets only (not forced on consumers).
add_library(lash_warnings INTERFACE)
target_compile_options(lash_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wno-restrict)

file(GLOB LASH_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/*/*.cpp)
add_library(lash ${LASH_SOURCES})
add_library(lash::lash ALIAS lash)
target_compile_features(lash PUBLIC cxx_std_20)
set_target_properties(lash PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(lash PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(lash PUBLIC Eigen3::Eigen Boost::headers
                           PRIVATE $<BUILD_INTERFACE:PkgConfig::TOMLPP> nlohmann_json::nlohmann_json
                                   $<BUILD_INTERFACE:lash_warnings>)
# Where `lash reproduce` finds the figure script when run from the build tree.
target_compile_definitions(lash PRIVATE
  LASH_SOURCE_FIGURES="${PROJECT_SOURCE_DIR}/python/lash_figures.py"
  LASH_INSTALLED_FIGURES="${CMAKE_INSTALL_FULL_DATADIR}/lash/lash_figures.py"
  LASH_SOURCE_SCENARIOS="${PROJECT_SOURCE_DIR}/scenarios"
  LASH_INSTALLED_SCENARIOS="${CMAKE_INSTALL_FULL_DATADIR}/lash/scenarios")

if(LASH_BUILD_APPS)
  add_subdirectory(apps/lash)
endif()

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
