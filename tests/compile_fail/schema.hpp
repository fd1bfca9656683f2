// The small schema the compile-fail cases write their conditions against.
// Each case is a .cpp whose mistake is under #ifdef BORG_EXPECT_FAILURE;
// without the macro the file is a control that must compile.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "borg/condition.hpp"
#include "borg/memory_schema.hpp"
#include "borg/string.hpp"

namespace cf {

namespace keys {
struct holding {
    static constexpr std::string_view name = "cup.holding";
    using type = bool;
    static constexpr double freshness = 5.0;
    static constexpr std::size_t index = 0;
};
struct count {
    static constexpr std::string_view name = "cup.count";
    using type = std::int64_t;
    static constexpr double freshness = 1.0;
    static constexpr std::size_t index = 1;
};
struct label {
    static constexpr std::string_view name = "cup.label";
    using type = borg::string<16>;
    static constexpr double freshness = 1.0;
    static constexpr std::size_t index = 2;
};
}  // namespace keys

struct schema {
    using keys = borg::type_list<keys::holding, keys::count, keys::label>;
};

namespace mem {
inline constexpr auto holding = borg::key<keys::holding>;
inline constexpr auto count = borg::key<keys::count>;
inline constexpr auto label = borg::key<keys::label>;
}  // namespace mem

struct params {
    bool urgent{};
    borg::string<8> object{};
};

}  // namespace cf
