# Installation and the `lash` CMake package (included by the top-level CMakeLists.txt).
#
#   cmake --install build [--prefix /opt/lash] [--component core|lash|io|cli]
#     component core   include/lash/{core,model,control,realtime}/*.hpp, include/lash/version.hpp,
#                      lib/cmake/lash/{lashConfig,lashConfigVersion,lashCoreTargets}.cmake
#     component lash   include/lash/{integrators,sim,analysis,identify}/*.hpp, lib/liblash.a,
#                      lib/cmake/lash/lashLashTargets*.cmake
#     component io     include/lash/io/*.hpp, lib/liblash_io.a, lib/cmake/lash/lashIoTargets*.cmake,
#                      share/lash/*.py (figure scripts), share/lash/scenarios/*.toml
#     component cli    bin/lash (rule in apps/lash/CMakeLists.txt)
#   (liblash*.so instead of .a with BUILD_SHARED_LIBS=ON). Without --component, everything.
#
# Consumers (docs/packaging.md):
#   find_package(lash 0.1 REQUIRED COMPONENTS core)    -> lash::core; looks for no other package
#   find_package(lash 0.1 REQUIRED COMPONENTS lash io) -> lash::lash, lash::io (+ lash::core)
#   find_package(lash 0.1 REQUIRED)                    -> all three
#
# toml++ is used only inside src/io (never in an installed header), so it is not a usage requirement of
# lash::io. A *static* liblash_io.a still needs the compiled toml++ library at the final link (toml++ is
# a shared library on Debian, TOML_HEADER_ONLY=0): the exported target carries it as
# $<LINK_ONLY:tomlplusplus::tomlplusplus> (link line only, no include dirs or TOML_* defines) and
# lashConfig.cmake find_dependency()s tomlplusplus for the io component; a shared liblash_io.so does not
# need it. nlohmann_json (header-only) is named by the installed io headers: a public dependency.
include(CMakePackageConfigHelpers)
include(${CMAKE_CURRENT_LIST_DIR}/layers.cmake)

set(LASH_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/lash CACHE STRING
    "Where lashConfig.cmake is installed (relative to the prefix)")
set(LASH_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/lash)

get_target_property(_lash_io_type lash_io TYPE)
if(_lash_io_type STREQUAL "STATIC_LIBRARY")
  set(LASH_STATIC_LIBRARY ON)
  # The build tree links toml++ through PkgConfig::TOMLPP (BUILD_INTERFACE only); the installed
  # target names the CMake package's imported target instead.
  target_link_libraries(lash_io INTERFACE "$<INSTALL_INTERFACE:$<LINK_ONLY:tomlplusplus::tomlplusplus>>")
  # SQLite (the sweep database, src/sweep) likewise, by its library name (Debian: libsqlite3-dev).
  target_link_libraries(lash_io INTERFACE "$<INSTALL_INTERFACE:$<LINK_ONLY:sqlite3>>")
else()
  set(LASH_STATIC_LIBRARY OFF)
endif()
unset(_lash_io_type)

set_target_properties(lash_core PROPERTIES EXPORT_NAME core)
set_target_properties(lash PROPERTIES EXPORT_NAME lash VERSION ${PROJECT_VERSION}
                                      SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
set_target_properties(lash_io PROPERTIES EXPORT_NAME io VERSION ${PROJECT_VERSION}
                                         SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})

# Headers, per component. A folder of include/lash/ that no layer claims is installed with lash::lash
# (tests/layering fails until it is assigned in cmake/layers.cmake).
file(GLOB _lash_header_dirs LIST_DIRECTORIES true RELATIVE ${PROJECT_SOURCE_DIR}/include/lash
     ${PROJECT_SOURCE_DIR}/include/lash/*)
foreach(_dir ${_lash_header_dirs})
  if(NOT IS_DIRECTORY ${PROJECT_SOURCE_DIR}/include/lash/${_dir})
    continue()
  endif()
  set(_component lash)
  foreach(_layer core lash io)
    if(_dir IN_LIST LASH_LAYER_${_layer}_DIRS)
      set(_component ${_layer})
    endif()
  endforeach()
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/lash/${_dir} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/lash
          COMPONENT ${_component} FILES_MATCHING PATTERN "*.hpp" PATTERN "*.h")
endforeach()
unset(_lash_header_dirs)
install(FILES ${LASH_GENERATED_INCLUDE_DIR}/lash/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/lash
        COMPONENT core)

# Targets, one export set per component (lashConfig.cmake loads only the requested ones).
install(TARGETS lash_core EXPORT lashCoreTargets COMPONENT core)
install(TARGETS lash EXPORT lashLashTargets COMPONENT lash
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS lash_io EXPORT lashIoTargets COMPONENT io
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT lashCoreTargets NAMESPACE lash:: DESTINATION ${LASH_INSTALL_CMAKEDIR} COMPONENT core)
install(EXPORT lashLashTargets NAMESPACE lash:: DESTINATION ${LASH_INSTALL_CMAKEDIR} COMPONENT lash)
install(EXPORT lashIoTargets NAMESPACE lash:: DESTINATION ${LASH_INSTALL_CMAKEDIR} COMPONENT io)

# Data read by lash::io at run time (figure script, shipped scenarios). Globbed again at build time
# (CONFIGURE_DEPENDS) so files added later are installed too.
file(GLOB LASH_INSTALL_PY CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/python/*.py)
file(GLOB LASH_INSTALL_SCENARIOS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenarios/*.toml)
if(LASH_INSTALL_PY)
  install(FILES ${LASH_INSTALL_PY} DESTINATION ${LASH_INSTALL_DATADIR} COMPONENT io)
endif()
if(LASH_INSTALL_SCENARIOS)
  install(FILES ${LASH_INSTALL_SCENARIOS} DESTINATION ${LASH_INSTALL_DATADIR}/scenarios COMPONENT io)
endif()
# Sweep files (their `base` paths are relative: ../<scenario>.toml).
file(GLOB LASH_INSTALL_SWEEPS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenarios/sweeps/*.toml)
if(LASH_INSTALL_SWEEPS)
  install(FILES ${LASH_INSTALL_SWEEPS} DESTINATION ${LASH_INSTALL_DATADIR}/scenarios/sweeps COMPONENT io)
endif()

# Comparison files (`lash compare`; their `base` paths are relative to the scenarios folder).
file(GLOB LASH_INSTALL_COMPARE CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenarios/compare/*.toml)
if(LASH_INSTALL_COMPARE)
  install(FILES ${LASH_INSTALL_COMPARE} DESTINATION ${LASH_INSTALL_DATADIR}/scenarios/compare COMPONENT io)
endif()

configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/lashConfig.cmake.in
  ${PROJECT_BINARY_DIR}/lashConfig.cmake
  INSTALL_DESTINATION ${LASH_INSTALL_CMAKEDIR}
  PATH_VARS LASH_INSTALL_DATADIR)
# lash::core is header-only and does not depend on the compiler's pointer size; the libraries do, and
# the config file refuses lash/io when the consumer's pointer size differs (see lashConfig.cmake.in).
write_basic_package_version_file(${PROJECT_BINARY_DIR}/lashConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion ARCH_INDEPENDENT)
install(FILES ${PROJECT_BINARY_DIR}/lashConfig.cmake ${PROJECT_BINARY_DIR}/lashConfigVersion.cmake
  DESTINATION ${LASH_INSTALL_CMAKEDIR} COMPONENT core)
