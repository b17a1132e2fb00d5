# Fuzz targets of the parsers (tests/fuzz/fuzz_<name>.cpp, docs/reliability.md). Included by
# tests/CMakeLists.txt. Adding a target is one line: lash_fuzz_target(<name>) with its source
# tests/fuzz/fuzz_<name>.cpp and its seed corpus tests/fuzz/corpus/<name>/ (crash reproducers, if any,
# in tests/fuzz/regressions/<name>/).
#
#   fuzz.<name>.replay   every build: the target linked with tests/fuzz/replay_main.cpp runs once on each
#                        seed and regression input (label "fuzz-replay")
#   fuzz.<name>          only with libFuzzer (cmake/sanitizers.cmake: LASH_FUZZERS_ENABLED, e.g. the preset
#                        "sanitize"): libFuzzer for LASH_FUZZ_SECONDS (cache variable, default 30) from the
#                        seed corpus, new inputs kept in <build>/tests/fuzz-work/<name>/ (label "fuzz")
#
# A longer campaign: build/tests/lash_fuzz_<name> -max_total_time=1800 <work dir> tests/fuzz/corpus/<name>
set(LASH_FUZZ_SECONDS 30 CACHE STRING "Seconds each fuzz.<name> test runs libFuzzer")
set(LASH_FUZZ_DIR ${CMAKE_CURRENT_SOURCE_DIR}/fuzz)

function(lash_fuzz_target name)
  set(src ${LASH_FUZZ_DIR}/fuzz_${name}.cpp)
  set(corpus ${LASH_FUZZ_DIR}/corpus/${name})
  set(regressions ${LASH_FUZZ_DIR}/regressions/${name})
  set(inputs ${corpus})
  if(EXISTS ${regressions})
    list(APPEND inputs ${regressions})
  endif()

  add_executable(lash_fuzz_${name}_replay ${src} ${LASH_FUZZ_DIR}/replay_main.cpp)
  target_link_libraries(lash_fuzz_${name}_replay PRIVATE lash::io lash_warnings)
  target_compile_definitions(lash_fuzz_${name}_replay PRIVATE LASH_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
  add_test(NAME fuzz.${name}.replay COMMAND lash_fuzz_${name}_replay ${inputs})
  set_tests_properties(fuzz.${name}.replay PROPERTIES LABELS fuzz-replay TIMEOUT 600)

  if(LASH_FUZZERS_ENABLED)
    add_executable(lash_fuzz_${name} ${src})
    target_link_libraries(lash_fuzz_${name} PRIVATE lash::io lash_warnings)
    target_compile_definitions(lash_fuzz_${name} PRIVATE LASH_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
    target_link_options(lash_fuzz_${name} PRIVATE -fsanitize=fuzzer)
    set(work ${CMAKE_CURRENT_BINARY_DIR}/fuzz-work/${name})
    file(MAKE_DIRECTORY ${work})
    add_test(NAME fuzz.${name}
             COMMAND lash_fuzz_${name} -max_total_time=${LASH_FUZZ_SECONDS} -timeout=20 -rss_limit_mb=2048
                     -print_final_stats=1 ${work} ${inputs})
    math(EXPR timeout "${LASH_FUZZ_SECONDS} + 300")
    set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT ${timeout}
                         FAIL_REGULAR_EXPRESSION "ERROR: (libFuzzer|AddressSanitizer)|runtime error|invariant violated")
  endif()
endfunction()

lash_fuzz_target(scenario_toml)
lash_fuzz_target(override)
lash_fuzz_target(routh_args)
lash_fuzz_target(log_csv)
lash_fuzz_target(sweep)
