# Firmware-ready core (docs/realtime.md). Included from tests/CMakeLists.txt.
#   firmware.cxx17_strict_{host,freestanding}  the compensator headers in a C++17 TU, float and double
#       instantiated, -fno-exceptions -fno-rtti -Wall -Wextra -Wpedantic -Wdouble-promotion -Wconversion
#       -Wsign-conversion -Werror (firmware/compile_check.cpp), hosted and -ffreestanding; and with clang++
#       (firmware.cxx17_strict_clang) when it is installed.
#   firmware.host_harness      the float harness (firmware/harness.cpp: the compensator's closed loop and
#                              the friction RLS on a deterministic sequence) built for the host, run.
#   firmware.cortex_m4f_build  cross-compiled with arm-none-eabi-g++ for Cortex-M4F; prints the code size
#                              of the step and of the RLS update. SKIPPED (exit 77) when the toolchain is missing.
#   firmware.cortex_m4f_step_cost  instructions and stack per step under qemu -icount, against a budget (below).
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
# qemu -icount (firmware/step_cost.hpp), checked against the budgets below. Measured (docs/realtime.md,
# "Cost per step"): worst step 984 instructions (the first, which starts the estimators; 687 after it),
# mean 535, stack 632 B (the step's frame grew from 160 to 232 B with the slots of the alternative
# compensators). Budgets: +22 % on the instructions, +27 % on the stack.
set(LASH_FW_STEP_INSN_BUDGET 1200)
set(LASH_FW_STEP_STACK_BUDGET 800)
add_test(NAME firmware.cortex_m4f_step_cost
         COMMAND bash ${PROJECT_SOURCE_DIR}/firmware/run_firmware_test.sh cost ${PROJECT_SOURCE_DIR} ${LASH_FW_OUT}
                 ${LASH_FW_STEP_INSN_BUDGET} ${LASH_FW_STEP_STACK_BUDGET})
set_tests_properties(firmware.cortex_m4f_step_cost PROPERTIES SKIP_RETURN_CODE 77 FIXTURES_REQUIRED lash_fw_elf TIMEOUT 900)
