// Checks a loaded config: names, children, conditions, containment.
#pragma once

#include <string>
#include <vector>

#include "diagnostics.hpp"
#include "model.hpp"

namespace borg::gen {

/// Parses and type-checks every condition, resolves children and their
/// parameters, and reports clashes of generated names (check_generated_names,
/// in the namespace `namespace_name`) and behaviors that contain themselves.
/// Afterwards each valid condition's tree is annotated for the emitter.
void check_config(config& cfg, diagnostics& diag, const std::string& namespace_name);

/// Behaviors ordered so that every child's behavior comes before its parent.
[[nodiscard]] std::vector<std::size_t> children_first_order(const config& cfg);

}  // namespace borg::gen
