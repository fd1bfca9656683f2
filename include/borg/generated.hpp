// borg/generated.hpp - everything a header made by borg-gen includes.
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

#include "borg/declaration_list.hpp"

#include "borg/behavior_declaration.hpp"
#include "borg/condition.hpp"
#include "borg/enumeration.hpp"
#include "borg/memory_schema.hpp"
#include "borg/string.hpp"
