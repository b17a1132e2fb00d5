# Firmware-ready core (docs/realtime.md). Included from tests/CMakeLists.txt.
#   firmware.cxx17_strict_{host,freestanding}  the compensator headers in a C++17 TU, float and double
#       instantiated, -fno-exceptions -fno-rtti -Wall -Wextra -Wpedantic -Wdouble-promotion -Wconversion
#       -Wsign-conversion -Werror (firmware/compile_check.cpp), hosted and -ffreestanding; and with clang++
#       (firmware.cxx17_strict_clang) when it is installed.
#   firmware.host_harness      the float harness (firmware/harness.cpp: the compensator's closed loop and
#                              the friction RLS on a deterministic sequence) built for the host, run.
#   firmware.cortex_m4f_build  cross-compiled with arm-none-eabi-g++ for Cortex-M4F; prints the code size
#                              of the step and of the RLS update. SKIPPED (exit 77) when the toolchain is missing.
#   firmware.cortex_m4f_step_cost  instructions and stack per step under qemu -icount, the default law and
#                              every alternative compensator, each against its budgets (below).
#   firmware.cortex_m4f_qemu   run under qemu-system-arm -M mps2-an386 with semihosting; the float
#                              checksum of the compensator must match the host run, and the RLS estimates
#                              (theta_hex) must be bit-identical to it. SKIPPED when qemu is missing.
set(LASH_FW_STRICT -std=c++17 -fno-exceptions -fno-rtti -Wall -Wextra -Wpedantic -Wdouble-promotion
    -Wconversion -Wsign-conversion -Wshadow -Werror -O2 -I${PROJECT_SOURCE_DIR}/include -I${LASH_GENERATED_INCLUDE_DIR})
add_test(NAME firmware.cxx17_strict_host
         COMMAND ${CMAKE_CXX_COMPILER} ${LASH_FW_STRICT} -c ${PROJECT_SOURCE_DIR}/firmware/compile_check.cpp
                 -o ${CMAKE_CURRENT_BINARY_DIR}/fw_compile_check.o)
add_test(NAME firmware.cxx17_strict_freestanding
         COMMAND ${CMAKE_CXX_COMPILER} ${LASH_FW_STRICT} -ffreestanding -c
                 ${PROJECT_SOURCE_DIR}/firmware/compile_check.cpp -o ${CMAKE_CURRENT_BINARY_DIR}/fw_compile_check_fs.o)

# The same with clang when it is installed (skipped otherwise).
find_program(LASH_CLANGXX NAMES clang++ clang++-16 clang++-15 clang++-14)
if(LASH_CLANGXX)
  add_test(NAME firmware.cxx17_strict_clang
           COMMAND ${LASH_CLANGXX} ${LASH_FW_STRICT} -Wimplicit-float-conversion -ffreestanding -c
                   ${PROJECT_SOURCE_DIR}/firmware/compile_check.cpp -o ${CMAKE_CURRENT_BINARY_DIR}/fw_compile_check_clang.o)
else()
  add_test(NAME firmware.cxx17_strict_clang COMMAND sh -c "echo 'SKIP: clang++ not found'; exit 77")
  set_tests_properties(firmware.cxx17_strict_clang PROPERTIES SKIP_RETURN_CODE 77)
endif()

# The harness on the host: same source, same flags as on the target (float, no FMA contraction).
add_executable(lash_fw_harness_host ${PROJECT_SOURCE_DIR}/firmware/harness.cpp)
set_target_properties(lash_fw_harness_host PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_link_libraries(lash_fw_harness_host PRIVATE lash::core)
target_compile_options(lash_fw_harness_host PRIVATE -ffreestanding -fno-exceptions -fno-rtti -ffp-contract=off
                       -Wall -Wextra -Wdouble-promotion -Wconversion -Werror)
add_test(NAME firmware.host_harness COMMAND lash_fw_harness_host)
set_tests_properties(firmware.host_harness PROPERTIES PASS_REGULAR_EXPRESSION
                     "lash-fw steps=4000 [^\n]* other=0\nlash-fw-standstill modes=3 [^\n]* other=0\nlash-fw-rls samples=6000 [^\n]* converged=1\nlash-fw-friction kinds=2 [^\n]* other=0\nlash-fw-drive kinds=3 [^\n]* other=0\nlash-fw-backlash-inverse kinds=2 [^\n]* other=0")

set(LASH_FW_OUT ${CMAKE_CURRENT_BINARY_DIR}/firmware)
add_test(NAME firmware.cortex_m4f_build
         COMMAND bash ${PROJECT_SOURCE_DIR}/firmware/run_firmware_test.sh cross ${PROJECT_SOURCE_DIR} ${LASH_FW_OUT})
set_tests_properties(firmware.cortex_m4f_build PROPERTIES SKIP_RETURN_CODE 77 FIXTURES_SETUP lash_fw_elf TIMEOUT 300)
add_test(NAME firmware.cortex_m4f_qemu
         COMMAND bash ${PROJECT_SOURCE_DIR}/firmware/run_firmware_test.sh qemu ${PROJECT_SOURCE_DIR} ${LASH_FW_OUT}
                 $<TARGET_FILE:lash_fw_harness_host>)
set_tests_properties(firmware.cortex_m4f_qemu PROPERTIES SKIP_RETURN_CODE 77 FIXTURES_REQUIRED lash_fw_elf TIMEOUT 300)

# firmware.cortex_m4f_step_cost: the exact instruction count and the stack of every
# RealtimeCompensator<float>::step over the whole paper experiment (40000 samples, 20 s at 2 kHz) under
# qemu -icount (firmware/step_cost.hpp), for the default law and every alternative compensator, all
# measured by one cost build in one qemu run (firmware/harness.cpp, run_cost_cases; about 15 s), each
# against its budgets below: <config>:<worst-step instructions>:<mean instructions>:<stack bytes>.
# Measured (docs/realtime.md, "Cost per step"; docs/compensators.md, "How costs are measured"):
#   config          worst  mean  stack     the default's worst is the first step, which starts the
#   default           984   535   632 B    estimators (687 after it); the step's frame grew from 160 to
#   none             1758   954   944 B    232 B with the slots of the alternatives. Every alternative
#   integral         1788   978   944 B    runs the generic copy of the step (step_generic, 312 B frame).
#   lugre            2160  1323   944 B    feedforward: from the measured velocity (the regulation's
#   friedland_park   1877   982   944 B    reference velocity is zero). inverse, smooth_inverse: the
#   feedforward      1882   933   944 B    backlash slot, with the paper's friction observer; the
#   karnopp          1802   907   944 B    friction kinds keep the paper's backlash observer.
#   dob              1801   917   944 B
#   inverse          1758   910   944 B
#   smooth_inverse   1833   936   944 B
# Budgets: about +20 % on each figure (the default's +22 % / +21 % / +27 %). A friction kind added to
# the scenario's list is measured automatically and fails the test until it has a budget here.
set(LASH_FW_STEP_BUDGETS
    default:1200:650:800
    none:2100:1150:1150
    integral:2150:1180:1150
    lugre:2600:1600:1150
    friedland_park:2250:1180:1150
    feedforward:2250:1120:1150
    karnopp:2150:1090:1150
    dob:2150:1100:1150
    inverse:2100:1100:1150
    smooth_inverse:2200:1130:1150)
add_test(NAME firmware.cortex_m4f_step_cost
         COMMAND bash ${PROJECT_SOURCE_DIR}/firmware/run_firmware_test.sh cost ${PROJECT_SOURCE_DIR} ${LASH_FW_OUT}
                 ${LASH_FW_STEP_BUDGETS})
set_tests_properties(firmware.cortex_m4f_step_cost PROPERTIES SKIP_RETURN_CODE 77 FIXTURES_REQUIRED lash_fw_elf TIMEOUT 900)
