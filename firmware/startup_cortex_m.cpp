// Minimal Cortex-M start-up for the firmware harness under qemu-system-arm -M mps2-an386 (Cortex-M4F):
// vector table, FPU enable (CPACR), .data copy, .bss zero, static constructors, lash_fw_main(), semihosting
// exit. No libc start-up files are used (-nostartfiles); newlib supplies only libm and memcpy/memset.
#include <cstdint>

extern "C" {
extern std::uint32_t _estack, _sidata, _sdata, _edata, _sbss, _ebss;
extern void (*__init_array_start[])();
extern void (*__init_array_end[])();
int lash_fw_main();
[[noreturn]] void lash_fw_exit(int code);
[[noreturn]] void Reset_Handler();
[[noreturn]] void Fault_Handler();
}

extern "C" [[noreturn]] void Fault_Handler() { lash_fw_exit(3); }

// The FPU must be enabled before the first floating-point instruction: done in assembly, then C.
extern "C" [[noreturn]] void lash_fw_start() {
  for (std::uint32_t *s = &_sidata, *d = &_sdata; d < &_edata;) *d++ = *s++;
  for (std::uint32_t* d = &_sbss; d < &_ebss;) *d++ = 0u;
  for (auto f = __init_array_start; f < __init_array_end; ++f) (*f)();
  lash_fw_exit(lash_fw_main());
}

extern "C" __attribute__((naked, noreturn)) void Reset_Handler() {
  asm volatile(
      "ldr r0, =0xE000ED88\n"  // CPACR
      "ldr r1, [r0]\n"
      "orr r1, r1, #(0xF << 20)\n"  // CP10, CP11 full access
      "str r1, [r0]\n"
      "dsb\n"
      "isb\n"
      "b lash_fw_start\n");
}

using Handler = void (*)();
extern "C" __attribute__((section(".isr_vector"), used)) const Handler lash_fw_vectors[16] = {
    reinterpret_cast<Handler>(&_estack), Reset_Handler, Fault_Handler, Fault_Handler, Fault_Handler,
    Fault_Handler, Fault_Handler, nullptr, nullptr, nullptr, nullptr, Fault_Handler, Fault_Handler, nullptr,
    Fault_Handler, Fault_Handler};
