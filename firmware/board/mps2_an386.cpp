// firmware/board/mps2_an386.cpp - board.hpp on QEMU's mps2-an386 (an ARM
// MPS2 board with the AN386 image: a Cortex-M4 with FPU at 25 MHz).
//
//   qemu-system-arm -M mps2-an386 -nographic -monitor none
//       -semihosting-config enable=on,target=native
//       -serial tcp:127.0.0.1:8101 -kernel robot.elf
//
// The start-up code and vector table (linked at address 0 by
// mps2_an386.ld: the core takes its stack pointer and reset vector there),
// SysTick at 1 kHz, the CMSDK APB UART0 at 0x40004000 driven by its
// interrupts (RX: IRQ 0, TX: IRQ 1), and the console and exit by
// semihosting (BORG_BOARD_SEMIHOSTING=1; 0 makes console() a no-op and
// exit() a wait-for-interrupt loop, for a core without a debugger), and so
// is the command line (SYS_GET_CMDLINE: QEMU gives the kernel's file name,
// then the words of -append; command_line() drops the first word; "" with
// semihosting off).
//
// Why interrupts and not polling: the UART has a one-byte receive buffer.
// QEMU holds the next byte back until it is read, so polling would lose
// nothing there but would cap the line at one byte per poll (1 kB/s at a
// 1 ms poll, a SIP cycle's worth of bytes in the worst case); a real UART
// drops the byte instead. The receive interrupt takes every byte as it
// arrives into a ring, the transmit interrupt refills the UART from its
// ring as each byte leaves.
#include <atomic>
#include <cstdint>
#include <cstring>

#include "board.hpp"

#ifndef BORG_BOARD_SEMIHOSTING
#define BORG_BOARD_SEMIHOSTING 1
#endif

extern "C" {
// From mps2_an386.ld.
extern std::uint32_t _estack;
extern std::uint32_t _sidata, _sdata, _edata, _sbss, _ebss;
extern void (*__preinit_array_start[])();
extern void (*__preinit_array_end[])();
extern void (*__init_array_start[])();
extern void (*__init_array_end[])();

// Static objects are never destroyed (main does not return); one with a
// destructor still names the DSO handle.
void* __dso_handle = nullptr;

[[noreturn]] void Reset_Handler();
void Default_Handler();
void HardFault_Handler();
void SysTick_Handler();
void UART0_RX_Handler();
void UART0_TX_Handler();
}

// main itself, by its symbol: C++ does not let a program call ::main.
int application_main() __asm__("main");

namespace {

constexpr std::uint32_t core_hz = 25'000'000;  // SYSCLK of the MPS2 FPGA images
constexpr std::uint32_t systick_reload = core_hz / 1000 - 1;

// ------------------------------------------------------------ registers
// A 32-bit register at a fixed address; constant, so usable before the
// static constructors ran (the reset handler enables the FPU with one).
template <std::uintptr_t Address>
struct reg {
    static volatile std::uint32_t& at() { return *reinterpret_cast<volatile std::uint32_t*>(Address); }
    void operator=(std::uint32_t v) const { at() = v; }  // NOLINT: a register write
    operator std::uint32_t() const { return at(); }     // NOLINT: a register read
};

// SysTick and the NVIC (ARMv7-M system control space).
constexpr reg<0xE000E010u> syst_csr{};
constexpr reg<0xE000E014u> syst_rvr{};
constexpr reg<0xE000E018u> syst_cvr{};
constexpr reg<0xE000E100u> nvic_iser0{};
constexpr reg<0xE000ED88u> scb_cpacr{};
constexpr reg<0xE000ED04u> scb_icsr{};
constexpr std::uint32_t icsr_pendstset = 1u << 26;  // the SysTick exception is pending
constexpr reg<0xE000ED20u> scb_shpr3{};

// CMSDK APB UART0.
constexpr std::uintptr_t uart0 = 0x40004000u;
constexpr reg<uart0 + 0x00> uart_data{};
constexpr reg<uart0 + 0x04> uart_state{};
constexpr reg<uart0 + 0x08> uart_ctrl{};
constexpr reg<uart0 + 0x0C> uart_intclear{};
constexpr reg<uart0 + 0x10> uart_bauddiv{};
constexpr std::uint32_t state_tx_full = 1u << 0, state_rx_full = 1u << 1;
constexpr std::uint32_t ctrl_tx_en = 1u << 0, ctrl_rx_en = 1u << 1, ctrl_tx_int = 1u << 2, ctrl_rx_int = 1u << 3;
constexpr std::uint32_t int_tx = 1u << 0, int_rx = 1u << 1;
constexpr unsigned irq_uart0_rx = 0, irq_uart0_tx = 1;
constexpr std::uint32_t baud = 115200;  // the line to the simulator; a real Pioneer: 9600 or 115200

// ------------------------------------------------------------ state
// Interrupts and the main loop share these: each ring has one producer and
// one consumer, indices counted freely (wrap at 2^32) and masked.
struct ring {
    std::uint8_t bytes[board::serial_capacity];
    std::atomic<std::uint32_t> head{0};  // written by the producer
    std::atomic<std::uint32_t> tail{0};  // written by the consumer
};
static_assert((board::serial_capacity & (board::serial_capacity - 1)) == 0, "the ring's capacity is a power of two");
static_assert(std::atomic<std::uint32_t>::is_always_lock_free);

ring rx_ring;  // producer: the RX interrupt
ring tx_ring;  // producer: serial_write; consumer: the TX interrupt (and serial_write, interrupts masked)
std::atomic<std::uint32_t> rx_dropped{0};
std::atomic<std::uint32_t> tx_bytes{0};
std::atomic<std::uint32_t> ms_count{0};  // SysTick interrupts taken: whole milliseconds since init()
std::uint64_t idle{0};

constexpr std::uint32_t mask = board::serial_capacity - 1;

// What Reset_Handler writes over the free stack (any word the program wrote since is not it, but by chance).
constexpr std::uint32_t stack_paint = 0x57AC57ACu;

inline std::uint32_t irq_save() {
    std::uint32_t primask;
    __asm volatile("mrs %0, primask\n\tcpsid i" : "=r"(primask)::"memory");
    return primask;
}
inline void irq_restore(std::uint32_t primask) { __asm volatile("msr primask, %0" ::"r"(primask) : "memory"); }

/// Moves bytes from the TX ring into the UART while it takes them (interrupts masked or in the handler).
void tx_pump() {
    std::uint32_t tail = tx_ring.tail.load(std::memory_order_relaxed);
    const std::uint32_t head = tx_ring.head.load(std::memory_order_acquire);
    while (tail != head && (uart_state & state_tx_full) == 0) {
        uart_data = tx_ring.bytes[tail & mask];
        ++tail;
        tx_bytes.fetch_add(1, std::memory_order_relaxed);
    }
    tx_ring.tail.store(tail, std::memory_order_release);
}

// ------------------------------------------------------------ semihosting
#if BORG_BOARD_SEMIHOSTING
constexpr std::uint32_t sys_write0 = 0x04, sys_get_cmdline = 0x15, sys_exit_extended = 0x20;
constexpr std::uint32_t adp_stopped_application_exit = 0x20026;

std::uint32_t semihost(std::uint32_t op, const void* arg) {
    register std::uint32_t r0 __asm("r0") = op;
    register const void* r1 __asm("r1") = arg;
    __asm volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
    return r0;
}
#endif

struct vector_table {
    void* initial_stack;
    void (*exceptions[15])();  // Reset .. SysTick
    void (*irqs[2])();         // the device's interrupts 0 (UART0 RX) and 1 (UART0 TX)
};

}  // namespace

// Placed at address 0 by the linker script.
[[gnu::section(".isr_vector"), gnu::used]] const vector_table vectors = {
    &_estack,
    {
        Reset_Handler,
        Default_Handler,    // NMI
        HardFault_Handler,  // HardFault
        HardFault_Handler,  // MemManage
        HardFault_Handler,  // BusFault
        HardFault_Handler,  // UsageFault
        nullptr, nullptr, nullptr, nullptr,
        Default_Handler,  // SVCall
        Default_Handler,  // DebugMonitor
        nullptr,
        Default_Handler,  // PendSV
        SysTick_Handler,
    },
    {UART0_RX_Handler, UART0_TX_Handler},
};

extern "C" void Reset_Handler() {
    for (std::uint32_t *src = &_sidata, *dst = &_sdata; dst < &_edata;) *dst++ = *src++;
    for (std::uint32_t* dst = &_sbss; dst < &_ebss;) *dst++ = 0;
    // The stack's free part painted, for stack_high_water(): from the end of
    // .bss up to 64 bytes below this function's frame (no call in this loop).
    std::uint32_t* sp = nullptr;
    __asm volatile("mov %0, sp" : "=r"(sp));
    for (std::uint32_t* dst = &_ebss; dst < sp - 16;) *dst++ = stack_paint;
    // CP10 and CP11 (the FPU), before any float instruction.
    scb_cpacr = scb_cpacr | (0xFu << 20);
    __asm volatile("dsb\n\tisb" ::: "memory");
    for (auto* f = __preinit_array_start; f != __preinit_array_end; ++f) (*f)();
    for (auto* f = __init_array_start; f != __init_array_end; ++f) (*f)();
    board::exit(application_main());
}

extern "C" void Default_Handler() {
    board::console("board: unexpected interrupt\n");
    board::exit(4);
}

extern "C" void HardFault_Handler() {
    board::console("board: hard fault\n");
    board::exit(4);
}

extern "C" void SysTick_Handler() { ms_count.fetch_add(1, std::memory_order_relaxed); }

extern "C" void UART0_RX_Handler() {
    uart_intclear = int_rx;
    std::uint32_t head = rx_ring.head.load(std::memory_order_relaxed);
    while ((uart_state & state_rx_full) != 0) {
        const auto b = static_cast<std::uint8_t>(uart_data);
        if (head - rx_ring.tail.load(std::memory_order_acquire) == board::serial_capacity) {
            rx_dropped.fetch_add(1, std::memory_order_relaxed);
            continue;
        }
        rx_ring.bytes[head & mask] = b;
        ++head;
    }
    rx_ring.head.store(head, std::memory_order_release);
}

extern "C" void UART0_TX_Handler() {
    uart_intclear = int_tx;
    tx_pump();
}

namespace board {

void init() noexcept {
    // SysTick: the core clock, 1 kHz, its interrupt at the lowest priority.
    scb_shpr3 = (scb_shpr3 & 0x00FFFFFFu) | (0xFFu << 24);
    syst_rvr = systick_reload;
    syst_cvr = 0;
    syst_csr = 0x7;  // enable, interrupt, processor clock

    uart_ctrl = 0;
    uart_bauddiv = core_hz / baud;  // at least 16, or the UART receives nothing
    uart_intclear = int_tx | int_rx;
    uart_ctrl = ctrl_tx_en | ctrl_rx_en | ctrl_tx_int | ctrl_rx_int;
    nvic_iser0 = (1u << irq_uart0_rx) | (1u << irq_uart0_tx);
    __asm volatile("cpsie i" ::: "memory");
}

std::uint32_t milliseconds() noexcept { return ms_count.load(std::memory_order_relaxed); }

double now() noexcept {
    const std::uint64_t c = cycles();
    constexpr double seconds_per_cycle = 1.0 / core_hz;  // a multiply (monotonic): a double divide costs ~500 instructions here
    return static_cast<double>(c) * seconds_per_cycle;
}

std::uint64_t cycles() noexcept {
    std::uint32_t ms = 0, value = 0;
    bool pending = false;
    for (;;) {  // a SysTick handler between the two reads of the count: read again
        ms = ms_count.load(std::memory_order_relaxed);
        value = syst_cvr;
        pending = (scb_icsr & icsr_pendstset) != 0;
        if (ms_count.load(std::memory_order_relaxed) == ms) break;
    }
    // The counter reloaded but its interrupt was not taken yet (it is pending:
    // masked, or not yet taken after the reload): that millisecond is not in
    // `milliseconds`. Without this, a reading just after the reload would be a
    // millisecond early: time would go back. A pending interrupt with a value
    // near zero was raised after the read of the value.
    if (pending && value > systick_reload / 2) ++ms;
    // Never back: QEMU under -icount still shows a reading a millisecond
    // early a few times a run (a reload not yet visible as pending).
    static std::uint64_t last = 0;
    std::uint64_t c = static_cast<std::uint64_t>(ms) * (systick_reload + 1) + (systick_reload - value);
    const std::uint32_t s = irq_save();
    if (c < last) c = last;
    last = c;
    irq_restore(s);
    return c;
}

std::uint64_t idle_cycles() noexcept { return idle; }

std::size_t stack_high_water() noexcept {
    const std::uint32_t* p = &_ebss;
    while (p < &_estack && *p == stack_paint) ++p;
    return static_cast<std::size_t>(reinterpret_cast<std::uintptr_t>(&_estack) - reinterpret_cast<std::uintptr_t>(p));
}

std::size_t stack_capacity() noexcept {
    return static_cast<std::size_t>(reinterpret_cast<std::uintptr_t>(&_estack) - reinterpret_cast<std::uintptr_t>(&_ebss));
}

std::uintptr_t stack_pointer() noexcept {
    std::uintptr_t sp = 0;
    __asm volatile("mov %0, sp" : "=r"(sp));
    return sp;
}

namespace {
constexpr std::uintptr_t paint_margin = 64;  // paint_stack_below's own frame, left alone
/// The lowest word paint_stack_below(bytes) paints under `mark`, within the free stack.
std::uint32_t* painted_bottom(std::uintptr_t mark, std::size_t bytes) {
    const std::uintptr_t low = mark - paint_margin - bytes;
    const auto ebss = reinterpret_cast<std::uintptr_t>(&_ebss);
    return reinterpret_cast<std::uint32_t*>((low < ebss ? ebss : low) & ~std::uintptr_t{3});
}
}  // namespace

std::uintptr_t paint_stack_below(std::size_t bytes) noexcept {
    const std::uintptr_t mark = stack_pointer();
    auto* end = reinterpret_cast<std::uint32_t*>((mark - paint_margin) & ~std::uintptr_t{3});
    for (std::uint32_t* p = painted_bottom(mark, bytes); p < end; ++p) *p = stack_paint;
    return mark;
}

std::size_t stack_depth_since(std::uintptr_t mark, std::size_t bytes) noexcept {
    const std::uint32_t* p = painted_bottom(mark, bytes);
    const auto* end = reinterpret_cast<const std::uint32_t*>((mark - paint_margin) & ~std::uintptr_t{3});
    while (p < end && *p == stack_paint) ++p;
    return mark - reinterpret_cast<std::uintptr_t>(p);
}

std::uint32_t core_clock_hz() noexcept { return core_hz; }

std::size_t serial_read(std::uint8_t* out, std::size_t n) noexcept {
    const std::uint32_t tail = rx_ring.tail.load(std::memory_order_relaxed);
    const std::uint32_t head = rx_ring.head.load(std::memory_order_acquire);
    const std::size_t k = head - tail < n ? head - tail : n;
    const std::size_t at = tail & mask;
    const std::size_t first = k < board::serial_capacity - at ? k : board::serial_capacity - at;  // up to the ring's end
    std::memcpy(out, rx_ring.bytes + at, first);
    std::memcpy(out + first, rx_ring.bytes, k - first);
    rx_ring.tail.store(tail + static_cast<std::uint32_t>(k), std::memory_order_release);
    return k;
}

std::size_t serial_write(const std::uint8_t* data, std::size_t n) noexcept {
    std::uint32_t head = tx_ring.head.load(std::memory_order_relaxed);
    const std::uint32_t tail = tx_ring.tail.load(std::memory_order_acquire);
    std::size_t k = 0;
    while (k != n && head - tail != serial_capacity) tx_ring.bytes[head++ & mask] = data[k++];
    tx_ring.head.store(head, std::memory_order_release);
    const std::uint32_t s = irq_save();  // the TX interrupt may run the pump too
    tx_pump();
    irq_restore(s);
    return k;
}

bool serial_readable() noexcept {
    return rx_ring.head.load(std::memory_order_acquire) != rx_ring.tail.load(std::memory_order_relaxed);
}

std::size_t serial_pending() noexcept {
    return rx_ring.head.load(std::memory_order_acquire) - rx_ring.tail.load(std::memory_order_relaxed);
}

std::string_view serial_name() noexcept { return "UART0"; }

serial_counts serial_stats() noexcept {
    return {rx_ring.head.load(std::memory_order_relaxed), rx_dropped.load(std::memory_order_relaxed),
            tx_bytes.load(std::memory_order_relaxed)};
}

std::optional<std::string_view> command_line() noexcept {
    static char line[command_line_capacity + 1];
    static std::size_t size = 0;
    static int state = 0;  // 0 not read yet, 1 read, -1 could not be read
    if (state == 0) {
        state = -1;
#if BORG_BOARD_SEMIHOSTING
        // The block: the buffer and its size in; the length of the text out (r0 0 on success).
        std::uint32_t block[2] = {static_cast<std::uint32_t>(reinterpret_cast<std::uintptr_t>(line)),
                                  static_cast<std::uint32_t>(sizeof line)};
        if (semihost(sys_get_cmdline, block) == 0 && block[1] <= command_line_capacity) {
            size = block[1];
            state = 1;
        }
#else
        state = 1;  // no host: no arguments
#endif
    }
    if (state < 0) return std::nullopt;
    std::string_view all{line, size};
    // The first word is the program's name (QEMU: the -kernel file).
    const std::size_t space = all.find(' ');
    all = space == std::string_view::npos ? std::string_view{}
                                          : std::string_view{all.data() + space + 1, all.size() - space - 1};
    while (!all.empty() && all.front() == ' ') all.remove_prefix(1);
    return all;
}

void console(std::string_view text) noexcept {
#if BORG_BOARD_SEMIHOSTING
    char chunk[129];
    while (!text.empty()) {
        const std::size_t n = text.size() < sizeof chunk - 1 ? text.size() : sizeof chunk - 1;
        for (std::size_t i = 0; i != n; ++i) chunk[i] = text[i] == '\0' ? '?' : text[i];
        chunk[n] = '\0';
        semihost(sys_write0, chunk);
        text.remove_prefix(n);
    }
#else
    (void)text;
#endif
}

void exit(int status) noexcept {
    // The last commands reach the robot: drain the transmit ring (100 ms at
    // most; not from a fault handler, where SysTick and the UART cannot run).
    std::uint32_t ipsr;
    __asm volatile("mrs %0, ipsr" : "=r"(ipsr));
    const double until = now() + 0.1;
    while (ipsr == 0 && tx_ring.head.load(std::memory_order_acquire) != tx_ring.tail.load(std::memory_order_acquire) &&
           now() < until) {
        wait_for_interrupt();
    }
#if BORG_BOARD_SEMIHOSTING
    const std::uint32_t block[2] = {adp_stopped_application_exit, static_cast<std::uint32_t>(status)};
    semihost(sys_exit_extended, block);
#else
    (void)status;
#endif
    __asm volatile("cpsid i" ::: "memory");
    for (;;) __asm volatile("wfi");
}

void wait_for_interrupt() noexcept {
    const std::uint64_t before = cycles();
    __asm volatile("dsb\n\twfi" ::: "memory");
    idle += cycles() - before;
}

}  // namespace board
