// Reads behaviors.config (TOML) into the model, reporting every problem.
#pragma once

#include <vector>

#include "diagnostics.hpp"
#include "model.hpp"

namespace borg::gen {

/// Reads the TOML of `src` into `cfg`. Conditions are stored as text with
/// their positions; they are parsed and checked by `check_config`.
void load_config(const source_file& src, config& cfg, diagnostics& diag);

/// The same for several files read as one config: the reserved tables of
/// every file first, in order, then the behaviors. Positions say which file.
void load_config(const std::vector<source_file>& files, config& cfg, diagnostics& diag);

}  // namespace borg::gen
