// What every Scree command-line tool shares (docs/ARCHITECTURE.md, "Command-line contracts"): one-line errors on stderr and the
// exit codes 0 (success), 2 (bad input or usage), 1 (internal failure).
//
//   if (std::optional<int> rc = parseArgs(app, argc, argv)) return *rc;
//   if (!scene) return fail(scene.error(), 2);
#pragma once
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <functional>
#include <optional>
#include <string>
#include <thread>

#include "core/Progress.h"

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

// Runs `job` on a worker thread with a core/Progress.h installed: a bar on stderr when it is a
// terminal (and not `quiet`), labelled by `stage()`; `interrupted` (set by the tool's SIGINT and
// SIGTERM handler) cancels the job, which then stops early. Returns what the job returned.
template <class F>
auto runWithProgress(F job, const std::atomic<bool>& interrupted, bool quiet, const std::function<std::string()>& stage) {
    Progress progress;
    std::atomic<bool> finished{false};
    std::optional<decltype(job())> result;
    std::thread worker([&] {
        ProgressScope scope(&progress);
        result.emplace(job());
        finished = true;
    });
    const bool tty = !quiet && isatty(STDERR_FILENO);
    while (!finished.load()) {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        if (interrupted.load()) progress.cancel = true;
        if (tty) {
            const float f = std::clamp(progress.fraction.load(), 0.f, 1.f);
            const int w = 30, fill = int(f * w + 0.5f);
            std::fprintf(stderr, "\r%-28s [%s%s] %3d%%", stage().substr(0, 28).c_str(), std::string(size_t(fill), '#').c_str(),
                         std::string(size_t(w - fill), '.').c_str(), int(f * 100.f + 0.5f));
        }
    }
    worker.join();
    if (tty) std::fprintf(stderr, "\r%*s\r", 70, "");
    return std::move(*result);
}

}  // namespace scree

