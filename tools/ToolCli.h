// What every Scree command-line tool shares (docs/ARCHITECTURE.md, "Command-line contracts"): one-line errors on stderr and the
// exit codes 0 (success), 2 (bad input or usage), 1 (internal failure).
//
//   if (std::optional<int> rc = parseArgs(app, argc, argv)) return *rc;
//   if (!scene) return fail(scene.error(), 2);
#pragma once
#include <CLI/CLI.hpp>
#include <cstdio>
#include <optional>
#include <string>

namespace scree {

inline int fail(const std::string& msg, int code) {
    std::fprintf(stderr, "error: %s\n", msg.c_str());
    return code;
}

// Parses the command line; returns the exit code when the tool must stop (--help: 0, a usage
// error: 2 — CLI11's own codes are above 100).
// Usage errors keep the one-line contract: "error: <what CLI11 says> (see --help)".
inline std::optional<int> parseArgs(CLI::App& app, int argc, char** argv) {
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);  // prints the help, exit 0
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        std::string what = e.what();
        for (char& c : what)
            if (c == '\n' || c == '\r') c = ' ';
        while (!what.empty() && what.back() == ' ') what.pop_back();
        return fail(what + " (see --help)", 2);
    }
    return std::nullopt;
}

}  // namespace scree
