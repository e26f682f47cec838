#include "core/Progress.h"

namespace scree {

namespace {
thread_local Progress* tCurrent = nullptr;
}

Progress* currentProgress() { return tCurrent; }

ProgressScope::ProgressScope(Progress* p) : mPrevious(tCurrent) { tCurrent = p; }
ProgressScope::~ProgressScope() { tCurrent = mPrevious; }

}  // namespace scree
