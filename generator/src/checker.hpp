// Checks a loaded config: names, children, conditions, containment.
#pragma once

#include "diagnostics.hpp"
#include "model.hpp"

namespace borg::gen {

/// Parses and type-checks every condition, resolves children and their
/// parameters, and reports clashes of generated names and behaviors that
/// contain themselves. Afterwards each valid condition's tree is annotated
/// for the emitter.
void check_config(config& cfg, diagnostics& diag);

/// Behaviors ordered so that every child's behavior comes before its parent.
[[nodiscard]] std::vector<std::size_t> children_first_order(const config& cfg);

}  // namespace borg::gen
