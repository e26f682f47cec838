// Minimal levelled logging to stderr. The level comes from SCREE_LOG (error|warn|info|debug),
// default warn, so tools stay quiet unless something is worth saying.
#pragma once
#include <cstdarg>

namespace scree {

enum class LogLevel { Error = 0, Warn = 1, Info = 2, Debug = 3 };

void setLogLevel(LogLevel level);
LogLevel logLevel();
void logf(LogLevel level, const char* fmt, ...) __attribute__((format(printf, 2, 3)));

#define SCREE_LOG_ERROR(...) ::scree::logf(::scree::LogLevel::Error, __VA_ARGS__)
#define SCREE_LOG_WARN(...) ::scree::logf(::scree::LogLevel::Warn, __VA_ARGS__)
#define SCREE_LOG_INFO(...) ::scree::logf(::scree::LogLevel::Info, __VA_ARGS__)
#define SCREE_LOG_DEBUG(...) ::scree::logf(::scree::LogLevel::Debug, __VA_ARGS__)

}  // namespace scree
