#include "generate.hpp"

#include "checker.hpp"
#include "config_loader.hpp"
#include "emit.hpp"
#include "names.hpp"

namespace borg::gen {

std::string namespace_problem(const std::string& ns) {
    if (ns.empty()) return "the namespace is empty";
    std::size_t start = 0;
    while (true) {
        const std::size_t sep = ns.find("::", start);
        const std::string part = ns.substr(start, sep == std::string::npos ? std::string::npos : sep - start);
        if (!is_identifier(part)) return "'" + part + "' is not a name";
        if (is_cpp_keyword(part)) return "'" + part + "' is a C++ keyword";
        // A namespace may be m or self, which only the conditions keep for themselves.
        if (const std::string p = identifier_problem(part); !p.empty() && !is_condition_word(part))
            return "'" + part + "' is " + p;
        if (sep == std::string::npos) break;
        start = sep + 2;
    }
    return {};
}

std::string errors_not_shown_note(std::size_t count) {
    return "borg-gen: " + std::to_string(count) + (count == 1 ? " more error" : " more errors") +
           " not shown (--max-errors 0 shows every error)\n";
}

generate_result generate(const std::string& file_name, const std::string& text, const generate_options& options) {
    return generate(std::vector<input_file>{{file_name, text}}, options);
}

generate_result generate(const std::vector<input_file>& files, const generate_options& options) {
    generate_result result;
    std::vector<source_file> sources;
    std::vector<std::string> bases;
    for (std::size_t i = 0; i != files.size(); ++i) {
        sources.emplace_back(files[i].name, files[i].text, static_cast<std::uint16_t>(i));
        const std::size_t slash = files[i].name.find_last_of('/');
        bases.push_back(slash == std::string::npos ? files[i].name : files[i].name.substr(slash + 1));
    }
    diagnostics diag;
    config cfg;
    if (files.empty() || files.size() > 1000) {
        diag.error({}, "expected from 1 to 1000 config files");
    } else if (const std::string p = namespace_problem(options.namespace_name); !p.empty()) {
        diag.error({}, "invalid --namespace '" + options.namespace_name + "': " + p);
    } else {
        load_config(sources, cfg, diag);
        check_config(cfg, diag, options.namespace_name);
    }
    diag.sort();
    std::size_t shown = 0;
    for (const auto& d : diag.list()) {
        if (options.max_errors != 0 && shown == options.max_errors) break;
        result.errors += sources.empty() ? d.message + "\n" : sources[d.where.file < sources.size() ? d.where.file : 0].format(d);
        ++shown;
    }
    result.error_count = diag.size();
    if (shown != result.error_count) result.errors += errors_not_shown_note(result.error_count - shown);
    if (!result.ok()) return result;
    result.header = emit_header(cfg, {options.namespace_name, bases});
    result.dot = emit_dot(cfg);
    return result;
}

}  // namespace borg::gen
