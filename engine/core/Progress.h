// Progress and cancellation of a long job on a worker thread (a terrain rebuild in the editor),
// without threading a parameter through every function on the way: the job installs a Progress
// for its thread, and the loops that take long (erosion) report into it and stop early when it
// is cancelled (the result of a cancelled job is incomplete: the caller throws it away).
//
//   Progress p;                          // shared with the UI thread
//   std::thread([&] { ProgressScope scope(&p); Result<Heightfield> h = buildTerrain(copy); ... });
//   ui: bar(p.fraction.load()); if (cancelClicked) p.cancel = true;
#pragma once
#include <atomic>

namespace scree {

struct Progress {
    std::atomic<float> fraction{0.f};  // 0..1
    std::atomic<bool> cancel{false};
};

// The current thread's progress (null: none installed).
Progress* currentProgress();

// Installs `p` for the current thread for the scope's lifetime.
class ProgressScope {
public:
    explicit ProgressScope(Progress* p);
    ~ProgressScope();
    ProgressScope(const ProgressScope&) = delete;
    ProgressScope& operator=(const ProgressScope&) = delete;

private:
    Progress* mPrevious;
};

// For the loops: reports `fraction` (when a progress is installed) and says whether to stop.
inline bool reportProgress(float fraction) {
    Progress* p = currentProgress();
    if (!p) return false;
    p->fraction.store(fraction, std::memory_order_relaxed);
    return p->cancel.load(std::memory_order_relaxed);
}
inline bool progressCancelled() {
    Progress* p = currentProgress();
    return p && p->cancel.load(std::memory_order_relaxed);
}

}  // namespace scree
