// An array key and an int key for the array compile-fail cases.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "borg/condition.hpp"
#include "borg/memory.hpp"

namespace cfa {
namespace keys {
struct sonar {
    static constexpr std::string_view name = "robot.sonar";
    using type = double;
    static constexpr std::size_t extent = 4;
    static constexpr double freshness = 0.5;
    static constexpr std::size_t index = 0;
};
struct which {
    static constexpr std::string_view name = "which";
    using type = std::int64_t;
    static constexpr double freshness = 5.0;
    static constexpr std::size_t index = 1;
};
}  // namespace keys
struct schema {
    using keys = borg::type_list<keys::sonar, keys::which>;
};
namespace mem {
inline constexpr borg::expr::memory_key<keys::sonar> sonar{};
inline constexpr borg::expr::memory_key<keys::which> which{};
}  // namespace mem
}  // namespace cfa
