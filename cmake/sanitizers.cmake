# Sanitizers and libFuzzer instrumentation for every target of the tree (included before any target).
#
#   LASH_SANITIZE        comma-separated -fsanitize= list, e.g. "address,undefined" (empty: none).
#                        Adds -fsanitize=<list> -fno-sanitize-recover=all -fno-omit-frame-pointer to
#                        compile and link options, so the first finding stops the program (a test fails).
#   LASH_BUILD_FUZZERS   AUTO (default), ON or OFF: the libFuzzer targets of tests/fuzz. AUTO builds them
#                        when the compiler links -fsanitize=fuzzer (clang with libFuzzer, e.g. Debian's
#                        clang-14 + libclang-rt-14-dev) and skips them with a message otherwise; ON makes a
#                        missing libFuzzer an error. When they are built, all code is compiled with
#                        -fsanitize=fuzzer-no-link so the fuzzers see the coverage of the library code too.
#
# The CMake preset "sanitize" (CMakePresets.json) is Debug + ASan + UBSan with clang-14 and the fuzzers.
include(CheckCXXSourceCompiles)

set(LASH_SANITIZE "" CACHE STRING "Sanitizers for all targets, e.g. address,undefined (empty: none)")
set(LASH_BUILD_FUZZERS AUTO CACHE STRING "libFuzzer targets: AUTO, ON or OFF")
set_property(CACHE LASH_BUILD_FUZZERS PROPERTY STRINGS AUTO ON OFF)

if(LASH_SANITIZE)
  set(_lash_san_flags -fsanitize=${LASH_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  set(CMAKE_REQUIRED_FLAGS "-fsanitize=${LASH_SANITIZE}")
  set(CMAKE_REQUIRED_LINK_OPTIONS "-fsanitize=${LASH_SANITIZE}")
  check_cxx_source_compiles("int main() { return 0; }" LASH_SANITIZE_WORKS)
  unset(CMAKE_REQUIRED_FLAGS)
  unset(CMAKE_REQUIRED_LINK_OPTIONS)
  if(NOT LASH_SANITIZE_WORKS)
    message(FATAL_ERROR "LASH_SANITIZE=${LASH_SANITIZE}: ${CMAKE_CXX_COMPILER} cannot build with -fsanitize=${LASH_SANITIZE}")
  endif()
  add_compile_options(${_lash_san_flags})
  add_link_options(${_lash_san_flags})
  message(STATUS "lash: sanitizers ${LASH_SANITIZE} on every target")
endif()

set(LASH_FUZZERS_ENABLED OFF)
if(NOT LASH_BUILD_FUZZERS STREQUAL "OFF")
  set(CMAKE_REQUIRED_FLAGS "-fsanitize=fuzzer")
  set(CMAKE_REQUIRED_LINK_OPTIONS "-fsanitize=fuzzer")
  check_cxx_source_compiles("
    #include <cstddef>
    #include <cstdint>
    extern \"C\" int LLVMFuzzerTestOneInput(const std::uint8_t*, std::size_t) { return 0; }"
    LASH_LIBFUZZER_WORKS)
  unset(CMAKE_REQUIRED_FLAGS)
  unset(CMAKE_REQUIRED_LINK_OPTIONS)
  if(LASH_LIBFUZZER_WORKS)
    set(LASH_FUZZERS_ENABLED ON)
    add_compile_options(-fsanitize=fuzzer-no-link)
    message(STATUS "lash: libFuzzer targets enabled (tests/fuzz)")
  elseif(LASH_BUILD_FUZZERS STREQUAL "ON")
    message(FATAL_ERROR "LASH_BUILD_FUZZERS=ON but ${CMAKE_CXX_COMPILER} cannot link -fsanitize=fuzzer "
                        "(needs clang with libFuzzer: clang-14 libfuzzer-14-dev libclang-rt-14-dev)")
  else()
    message(STATUS "lash: libFuzzer targets skipped (${CMAKE_CXX_COMPILER} cannot link -fsanitize=fuzzer)")
  endif()
endif()
