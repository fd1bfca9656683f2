// The vector table and the reset handler of a Cortex-M4: copy .data from
// flash, clear .bss, enable the FPU (the code is built for -mfloat-abi=hard),
// run the static constructors, call main. The firmware is linked with
// -nostartfiles: this is all of its start-up code.
#include <cstdint>

extern "C" {
// From cortex_m4.ld.
extern std::uint32_t _estack;
extern std::uint32_t _sidata, _sdata, _edata, _sbss, _ebss;
extern void (*__preinit_array_start[])();
extern void (*__preinit_array_end[])();
extern void (*__init_array_start[])();
extern void (*__init_array_end[])();

// Firmware never exits, so static objects are never destroyed; a static
// object with a destructor still names the DSO handle.
void* __dso_handle = nullptr;

[[noreturn]] void Reset_Handler();
[[noreturn]] void Default_Handler();
}

// main itself, by its symbol: C++ does not let a program call ::main.
int application_main() __asm__("main");

namespace {

struct vector_table {
    void* initial_stack;
    void (*handlers[15])();  // Reset .. SysTick; the device's interrupts would follow
};

}  // namespace

// Aligned and placed first in flash by the linker script.
[[gnu::section(".isr_vector"), gnu::used]] const vector_table vectors = {
    &_estack,
    {
        Reset_Handler,    // Reset
        Default_Handler,  // NMI
        Default_Handler,  // HardFault
        Default_Handler,  // MemManage
        Default_Handler,  // BusFault
        Default_Handler,  // UsageFault
        nullptr, nullptr, nullptr, nullptr,
        Default_Handler,  // SVCall
        Default_Handler,  // DebugMonitor
        nullptr,
        Default_Handler,  // PendSV
        Default_Handler,  // SysTick
    },
};

extern "C" void Reset_Handler() {
    for (std::uint32_t *src = &_sidata, *dst = &_sdata; dst < &_edata;) *dst++ = *src++;
    for (std::uint32_t* dst = &_sbss; dst < &_ebss;) *dst++ = 0;

    // CPACR: full access to CP10 and CP11 (the FPU), before any float instruction.
    auto* const cpacr = reinterpret_cast<volatile std::uint32_t*>(0xE000ED88u);
    *cpacr = *cpacr | (0xFu << 20);
    __asm volatile("dsb\n\tisb" ::: "memory");

    for (auto* f = __preinit_array_start; f != __preinit_array_end; ++f) (*f)();
    for (auto* f = __init_array_start; f != __init_array_end; ++f) (*f)();

    (void)application_main();
    for (;;) {
    }
}

extern "C" void Default_Handler() {
    for (;;) {
    }
}
