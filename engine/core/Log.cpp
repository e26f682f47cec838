#include "core/Log.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace scree {
namespace {
LogLevel initialLevel() {
    const char* env = std::getenv("SCREE_LOG");
    if (!env) return LogLevel::Warn;
    if (!std::strcmp(env, "error")) return LogLevel::Error;
    if (!std::strcmp(env, "info")) return LogLevel::Info;
    if (!std::strcmp(env, "debug")) return LogLevel::Debug;
    return LogLevel::Warn;
}
LogLevel gLevel = initialLevel();
}  // namespace

void setLogLevel(LogLevel level) { gLevel = level; }
LogLevel logLevel() { return gLevel; }

void logf(LogLevel level, const char* fmt, ...) {
    if (level > gLevel) return;
    static const char* names[] = {"error", "warning", "info", "debug"};
    std::fprintf(stderr, "%s: ", names[static_cast<int>(level)]);
    va_list args;
    va_start(args, fmt);
    std::vfprintf(stderr, fmt, args);
    va_end(args);
    std::fputc('\n', stderr);
}
}  // namespace scree
