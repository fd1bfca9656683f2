// A firmware-like main loop for walk_and_grab: at 10 Hz of a fake clock,
// read the sensor registers into the executive's memory, tick, and write the
// actuator commands to the motor and gripper registers. No heap: the
// executive is a static object (the link refuses malloc and operator new).
#include <cstdint>

#include "firmware.hpp"

// Sensor and actuator registers: volatile globals standing in for
// memory-mapped peripherals.
namespace regs {
volatile std::uint8_t location;       // 0 kitchen, 1 living room, 2 hallway
volatile std::uint8_t cup_flags;      // bit 0: visible, bit 1: in the gripper
volatile float cup_distance = 1.0f;   // m
volatile std::uint8_t table_empty;
volatile float battery = 12.4f;       // V
volatile std::uint8_t stalled;
volatile std::uint8_t person_visible;

volatile float motor_forward;         // m/s
volatile float motor_turn;            // rad/s
volatile std::uint8_t gripper_close;
volatile std::uint8_t drive_target;
}  // namespace regs

namespace firmware {

body robot_body;
executive exec{robot_body};

static_assert(sizeof(executive) == sizeof exec);

namespace {

robot::location to_location(std::uint8_t r) {
    switch (r) {
        case 0: return robot::location::kitchen;
        case 1: return robot::location::living_room;
        default: return robot::location::hallway;
    }
}

/// Reads the sensor registers into memory, stamped at t.
void perceive(executive::memory_type& m, double t) {
    const std::uint8_t cup = regs::cup_flags;
    m.write(robot::mem::locations, to_location(regs::location), t);
    m.write(robot::mem::cup_visible, (cup & 1u) != 0, t);
    m.write(robot::mem::cup_holding, (cup & 2u) != 0, t);
    m.write(robot::mem::cup_distance, static_cast<double>(regs::cup_distance), t);
    m.write(robot::mem::emptytable, regs::table_empty != 0, t);
    m.write(robot::mem::robot_battery, static_cast<double>(regs::battery), t);
    m.write(robot::mem::robot_stalled, regs::stalled != 0, t);
    m.write(robot::mem::person_visible, regs::person_visible != 0, t);
}

/// Writes the tick's actuator commands.
void actuate(const body& b) {
    regs::motor_forward = b.forward_speed;
    regs::motor_turn = b.turn_rate;
    regs::gripper_close = b.gripper_closed ? 1u : 0u;
    regs::drive_target = static_cast<std::uint8_t>(b.drive_target);
}

}  // namespace
}  // namespace firmware

int main() {
    using namespace firmware;
    firmware_start();
    // The fake clock: 100 ms per iteration (a timer interrupt would pace it).
    for (std::uint32_t tick = 0;; ++tick) {
        const double now = tick * 0.1;
        perceive(exec.memory(), now);
        firmware_tick(now);
        actuate(robot_body);
        if (exec.status() != borg::status::running) {  // finished or failed: start over
            robot_body = body{};
            firmware_start();
        }
    }
}
