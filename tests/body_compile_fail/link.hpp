// A connection over a link that takes every byte and answers nothing: enough
// to compile the calls of the cases.
#pragma once

#include <cstddef>
#include <cstdint>

#include "borg/body/body_controller.hpp"
#include "borg/body/in_process_link.hpp"
#include "borg/body/pioneer_connection.hpp"

namespace cf_body {
struct quiet_peer {
    std::size_t write(const std::uint8_t*, std::size_t n) { return n; }
    std::size_t read(std::uint8_t*, std::size_t) { return 0; }
};
using link = borg::body::in_process_link<quiet_peer>;
}  // namespace cf_body
