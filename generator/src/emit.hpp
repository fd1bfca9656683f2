// Writes the C++ header and the Graphviz graph of a checked config.
#pragma once

#include <string>
#include <vector>

#include "model.hpp"

namespace borg::gen {

struct emit_options {
    std::string namespace_name;  // a or a::b
    std::vector<std::string> config_names;  // as the conditions' `where` shows them: behaviors.config
};

[[nodiscard]] std::string emit_header(const config& cfg, const emit_options& options);
[[nodiscard]] std::string emit_dot(const config& cfg);

}  // namespace borg::gen
