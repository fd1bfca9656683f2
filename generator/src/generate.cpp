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
        if (sep == std::string::npos) break;
        start = sep + 2;
    }
    return {};
}

generate_result generate(const std::string& file_name, const std::string& text, const generate_options& options) {
    generate_result result;
    const source_file src(file_name, text);
    diagnostics diag;
    config cfg;
    if (const std::string p = namespace_problem(options.namespace_name); !p.empty()) {
        diag.error({}, "invalid --namespace '" + options.namespace_name + "': " + p);
    } else {
        load_config(src, cfg, diag);
        check_config(cfg, diag);
    }
    diag.sort();
    for (const auto& d : diag.list()) result.errors += src.format(d);
    result.error_count = diag.size();
    if (!result.ok()) return result;
    const std::size_t slash = file_name.find_last_of('/');
    const std::string base = slash == std::string::npos ? file_name : file_name.substr(slash + 1);
    result.header = emit_header(cfg, {options.namespace_name, base});
    result.dot = emit_dot(cfg);
    return result;
}

}  // namespace borg::gen
