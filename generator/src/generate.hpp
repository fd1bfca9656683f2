// borg-gen as a library: behaviors.config text in, header and graph out.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace borg::gen {

struct generate_options {
    std::string namespace_name = "borg_behaviors";
    /// How many errors `errors` spells out, the first ones in file order
    /// (0: all of them); error_count counts them all.
    std::size_t max_errors = 20;
};

struct generate_result {
    std::string header;      // the C++ header, empty on errors
    std::string dot;         // the Graphviz graph, empty on errors
    std::string errors;      // the errors (up to max_errors), formatted as FILE:LINE:COL: error: ...
    std::size_t error_count = 0;
    [[nodiscard]] bool ok() const noexcept { return error_count == 0; }
};

/// One input: its name (used in messages, and its last component in the
/// conditions' places) and its text.
struct input_file {
    std::string name;
    std::string text;
};

/// Reads, checks and emits one config.
[[nodiscard]] generate_result generate(const std::string& file_name, const std::string& text,
                                       const generate_options& options = {});

/// Reads several files as one config (e.g. a robot's fragment and the
/// behaviors that use it): the [types], [memory] and [borg] tables of all of
/// them, then their behaviors.
[[nodiscard]] generate_result generate(const std::vector<input_file>& files, const generate_options& options = {});

/// The line that ends `errors` when `count` errors are left out of it.
[[nodiscard]] std::string errors_not_shown_note(std::size_t count);

/// Why `ns` cannot be a C++ namespace name (a or a::b), or empty.
[[nodiscard]] std::string namespace_problem(const std::string& ns);

}  // namespace borg::gen
