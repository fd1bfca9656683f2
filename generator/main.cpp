// borg-gen CONFIG [CONFIG...] -o OUT.hpp [--namespace NS] [--dot OUT.dot] [--check]
//
// Reads behaviors.config (and any further config files, read as one: e.g. a
// robot's [memory] fragment) and writes the C++ header of its behaviors. On any
// error it prints every problem as FILE:LINE:COL: error: ..., writes
// nothing, and exits with status 1.
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <sys/stat.h>
#include <unistd.h>

#include "src/generate.hpp"

namespace {

/// A file written next to its destination and renamed over it at commit():
/// a reader sees the old file or the new one, never a part.
class pending_file {
public:
    explicit pending_file(std::string path) : path_(std::move(path)) {}
    pending_file(const pending_file&) = delete;
    pending_file& operator=(const pending_file&) = delete;
    ~pending_file() {
        if (!temp_.empty()) std::remove(temp_.c_str());
    }

    /// Writes the content to a temporary; false with `error` set on failure.
    bool write(const std::string& content, std::string& error) {
        std::string templ = path_ + ".tmp.XXXXXX";
        std::vector<char> name(templ.begin(), templ.end());
        name.push_back('\0');
        const int fd = ::mkstemp(name.data());
        if (fd < 0) {
            error = "cannot create a file beside " + path_ + ": " + std::strerror(errno);
            return false;
        }
        temp_ = name.data();
        std::size_t done = 0;
        while (done < content.size()) {
            const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
            if (n < 0) {
                if (errno == EINTR) continue;
                error = "cannot write " + temp_ + ": " + std::strerror(errno);
                ::close(fd);
                return false;
            }
            done += static_cast<std::size_t>(n);
        }
        if (::fsync(fd) != 0 || ::close(fd) != 0) {
            error = "cannot write " + temp_ + ": " + std::strerror(errno);
            return false;
        }
        ::chmod(temp_.c_str(), 0644);
        return true;
    }

    bool commit(std::string& error) {
        if (std::rename(temp_.c_str(), path_.c_str()) != 0) {
            error = "cannot replace " + path_ + ": " + std::strerror(errno);
            return false;
        }
        temp_.clear();
        return true;
    }

private:
    std::string path_;
    std::string temp_;
};

bool read_file(const std::string& path, std::string& text, std::string& error) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        error = "cannot read " + path + ": " + std::strerror(errno);
        return false;
    }
    std::ostringstream s;
    s << in.rdbuf();
    if (in.bad()) {
        error = "cannot read " + path + ": " + std::strerror(errno);
        return false;
    }
    text = s.str();
    return true;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"borg-gen: turns behaviors.config into the C++ header of its behaviors"};
    std::vector<std::string> config_paths;
    std::string output_path, dot_path;
    borg::gen::generate_options options;
    bool check_only = false;
    app.add_option("CONFIG", config_paths, "the behaviors.config to read, and any more files read with it")->required();
    app.add_option("-o,--output", output_path, "the header to write");
    app.add_option("--namespace", options.namespace_name, "C++ namespace of the generated code (a or a::b)")
        ->default_str(options.namespace_name);
    app.add_option("--dot", dot_path, "also write the behavior graph for Graphviz");
    app.add_flag("--check", check_only, "only check the config; write nothing");
    long long max_errors = static_cast<long long>(options.max_errors);
    app.add_option("--max-errors", max_errors, "print at most this many errors (0: all of them)")
        ->default_str(std::to_string(options.max_errors));
    try {
        app.parse(argc, argv);
        if (!check_only && output_path.empty()) throw CLI::RequiredError("-o,--output");
    } catch (const CLI::ParseError& e) {
        return app.exit(e) == 0 ? 0 : 2;
    }
    if (max_errors < 0) {
        std::cerr << "borg-gen: error: --max-errors is a number of errors to print, 0 (all) or more, not "
                  << max_errors << '\n';
        return 2;
    }
    options.max_errors = static_cast<std::size_t>(max_errors);

    std::string error;
    std::vector<borg::gen::input_file> inputs;
    for (const auto& path : config_paths) {
        std::string text;
        if (!read_file(path, text, error)) {
            std::cerr << "borg-gen: error: " << error << '\n';
            return 1;
        }
        inputs.push_back({path, std::move(text)});
    }
    const auto result = borg::gen::generate(inputs, options);
    if (!result.ok()) {
        std::string names;
        for (std::size_t i = 0; i != config_paths.size(); ++i) names += (i ? ", " : "") + config_paths[i];
        std::cerr << result.errors << result.error_count << (result.error_count == 1 ? " error" : " errors")
                  << " in " << names << "; nothing written\n";
        return 1;
    }
    if (check_only) return 0;

    pending_file header(output_path);
    pending_file dot(dot_path);
    if (!header.write(result.header, error) || (!dot_path.empty() && !dot.write(result.dot, error)) ||
        !header.commit(error) || (!dot_path.empty() && !dot.commit(error))) {
        std::cerr << "borg-gen: error: " << error << '\n';
        return 1;
    }
    return 0;
}
