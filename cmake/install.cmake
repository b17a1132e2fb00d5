# Installation and the `lash` CMake package (included by the top-level CMakeLists.txt).
#
#   cmake --install build [--prefix /opt/lash]
#     include/lash/**                      headers
#     lib/liblash.a                        the library (or liblash.so with BUILD_SHARED_LIBS=ON)
#     bin/lash                             the command-line tool (rule in apps/lash/CMakeLists.txt)
#     share/lash/*.py                      figure scripts (python/*.py)
#     share/lash/scenarios/*.toml          the shipped scenarios
#     lib/cmake/lash/lashConfig.cmake, lashConfigVersion.cmake, lashTargets*.cmake
#
# Consumers:  find_package(lash 0.1 REQUIRED)  ->  target_link_libraries(app PRIVATE lash::lash)
#
# Private dependencies. toml++ is used only inside src/ (never in an installed header), so it is not
# part of lash::lash's usage requirements. For a *static* liblash.a the final
# link still needs what the archive's objects reference: toml++ is a compiled shared library on Debian
# (libtomlplusplus.so, TOML_HEADER_ONLY=0), so the exported target carries it as
# $<LINK_ONLY:tomlplusplus::tomlplusplus> (link line only: no include dirs or TOML_* defines leak into
# the consumer) and lashConfig.cmake find_dependency()s tomlplusplus; with a shared liblash.so it is
# not needed and the config skips it. nlohmann_json is header-only but is included by an installed
# header (lash/io/scenario.hpp), so it is a usage requirement of the installed target and always found.
include(CMakePackageConfigHelpers)

set(LASH_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/lash CACHE STRING
    "Where lashConfig.cmake is installed (relative to the prefix)")
set(LASH_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/lash)

# lash/io/scenario.hpp (an installed header) includes <nlohmann/json.hpp>: the installed target needs
# nlohmann_json's usage requirements (header-only) whatever the library type.
target_link_libraries(lash INTERFACE "$<INSTALL_INTERFACE:nlohmann_json::nlohmann_json>")

get_target_property(_lash_type lash TYPE)
if(_lash_type STREQUAL "STATIC_LIBRARY")
  set(LASH_STATIC_LIBRARY ON)
  # The build tree links toml++ through PkgConfig::TOMLPP (BUILD_INTERFACE only); the installed
  # target names the CMake package's imported target instead.
  target_link_libraries(lash INTERFACE "$<INSTALL_INTERFACE:$<LINK_ONLY:tomlplusplus::tomlplusplus>>")
else()
  set(LASH_STATIC_LIBRARY OFF)
endif()
unset(_lash_type)

set_target_properties(lash PROPERTIES EXPORT_NAME lash VERSION ${PROJECT_VERSION}
                                      SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})

install(TARGETS lash EXPORT lashTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/lash DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
  FILES_MATCHING PATTERN "*.hpp" PATTERN "*.h")

# Data: globbed again at build time (CONFIGURE_DEPENDS) so files added later are installed too.
file(GLOB LASH_INSTALL_PY CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/python/*.py)
file(GLOB LASH_INSTALL_SCENARIOS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenarios/*.toml)
if(LASH_INSTALL_PY)
  install(FILES ${LASH_INSTALL_PY} DESTINATION ${LASH_INSTALL_DATADIR})
endif()
if(LASH_INSTALL_SCENARIOS)
  install(FILES ${LASH_INSTALL_SCENARIOS} DESTINATION ${LASH_INSTALL_DATADIR}/scenarios)
endif()

install(EXPORT lashTargets NAMESPACE lash:: DESTINATION ${LASH_INSTALL_CMAKEDIR} FILE lashTargets.cmake)

configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/lashConfig.cmake.in
  ${PROJECT_BINARY_DIR}/lashConfig.cmake
  INSTALL_DESTINATION ${LASH_INSTALL_CMAKEDIR}
  PATH_VARS LASH_INSTALL_DATADIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/lashConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/lashConfig.cmake ${PROJECT_BINARY_DIR}/lashConfigVersion.cmake
  DESTINATION ${LASH_INSTALL_CMAKEDIR})
