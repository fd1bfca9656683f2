// borg/time.hpp - time as the caller gives it.
#pragma once

#include <limits>

namespace borg {

/// Seconds on the caller's clock: simulated time in tests, a monotonic
/// clock on the robot. borg never reads a clock itself.
using seconds = double;

/// Before any time: the stamp of a key never written.
inline constexpr seconds never = -std::numeric_limits<double>::infinity();

}  // namespace borg
