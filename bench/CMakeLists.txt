# Benchmarks: `make bench` builds lash_bench and writes build/bench.json.
#   bench_controller.cpp  controller step latency: median / p99 / max per call, allocations per call
#   bench_scenarios.cpp   the paper experiment (20 s) and simulation (50 s) end to end, per integrator,
#                         with RHS counts and the final-state accuracy against a much smaller step
#   bench_identify.cpp    identification of a 30 s 1 kHz two-mass log (and a rigid one) by least squares,
#                         validate() on a second log (docs/identification.md, "Cost")
#   bench_python.py       (not compiled; `make bench` runs it after lash_bench when the Python package is
#                         built) lash.RealtimeCompensator.run() per sample against the C++ step's median
find_package(benchmark REQUIRED)
file(GLOB LASH_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(lash_bench ${LASH_BENCH_SOURCES})
target_link_libraries(lash_bench PRIVATE lash::io benchmark::benchmark benchmark::benchmark_main lash_warnings)
target_include_directories(lash_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # tests/support/allocation_counter.hpp
target_compile_definitions(lash_bench PRIVATE LASH_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
