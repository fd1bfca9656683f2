// Reads behaviors.config (TOML) into the model, reporting every problem.
#pragma once

#include "diagnostics.hpp"
#include "model.hpp"

namespace borg::gen {

/// Reads the TOML of `src` into `cfg`. Conditions are stored as text with
/// their positions; they are parsed and checked by `check_config`.
void load_config(const source_file& src, config& cfg, diagnostics& diag);

}  // namespace borg::gen
