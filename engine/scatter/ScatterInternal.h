// Internal to scatter/: what Scatter.cpp (placing layers) and PlacementPlan.cpp (a layer's plan,
// kept between re-thins) share — the footprint grid, a candidate's own random attributes, the
// plan itself.
#pragma once
#define GLM_ENABLE_EXPERIMENTAL
#include <algorithm>
#include <cassert>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtx/quaternion.hpp>
#include <memory>
#include <utility>
#include <vector>

#include "core/Rng.h"
#include "scatter/Scatter.h"

namespace scree::scatter_detail {

// Footprints of placed instances on the ground plane, for the no-overlap rule across layers.
// A uniform grid; an instance is linked into every cell its disc's bounding box touches.
class FootprintGrid {
public:
    FootprintGrid(float size, float cell) {
        mHalf = 0.5f * size;
        mN = std::clamp(int(std::ceil(size / cell)), 1, 2048);
        mCell = size / float(mN);
        mHead.assign(size_t(mN) * size_t(mN), -1);
    }
    bool empty() const { return mEntries.empty() && mDeferred.empty(); }
    // Footprints to insert when the grid is next needed (flush()): a re-thin that replays a plan
    // seldom needs the earlier layers' footprints in a grid. `f` must outlive the flush.
    void defer(const glm::vec3* f, size_t n) {
        if (n) mDeferred.push_back({f, n});
    }
    void flush() {
        for (auto [f, n] : mDeferred)
            for (size_t k = 0; k < n; ++k) insert({f[k].x, f[k].y}, f[k].z);
        mDeferred.clear();
    }
    bool overlaps(glm::vec2 p, float r) const {
        assert(mDeferred.empty());
        int x0, x1, y0, y1;
        range(p, r, x0, x1, y0, y1);
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x)
                for (int32_t e = mHead[size_t(y) * size_t(mN) + size_t(x)]; e >= 0; e = mEntries[size_t(e)].next) {
                    const Entry& q = mEntries[size_t(e)];
                    glm::vec2 d = q.p - p;
                    float rr = q.r + r;
                    if (d.x * d.x + d.y * d.y < rr * rr) return true;
                }
        return false;
    }
    void insert(glm::vec2 p, float r) {
        assert(mDeferred.empty());
        int x0, x1, y0, y1;
        range(p, r, x0, x1, y0, y1);
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x) {
                int32_t& head = mHead[size_t(y) * size_t(mN) + size_t(x)];
                mEntries.push_back({p, r, head});
                head = int32_t(mEntries.size() - 1);
            }
    }
    void reserveEntries(size_t n) { mEntries.reserve(mEntries.size() + n); }

private:
    struct Entry {
        glm::vec2 p;
        float r;
        int32_t next;
    };
    void range(glm::vec2 p, float r, int& x0, int& x1, int& y0, int& y1) const {
        auto c = [&](float v) { return std::clamp(int(std::floor((v + mHalf) / mCell)), 0, mN - 1); };
        x0 = c(p.x - r), x1 = c(p.x + r), y0 = c(p.y - r), y1 = c(p.y + r);
    }
    float mHalf = 0.f, mCell = 1.f;
    int mN = 1;
    std::vector<int32_t> mHead;
    std::vector<Entry> mEntries;
    std::vector<std::pair<const glm::vec3*, size_t>> mDeferred;
};

// Footprints that do not change, each in the cell of its centre (CSR): the overlap test of the
// grid above, in its arithmetic, over a set that was fixed when it was built.
class DiscIndex {
public:
    DiscIndex() = default;
    DiscIndex(float size, std::vector<glm::vec3> discs) : mDiscs(std::move(discs)) {
        for (const glm::vec3& d : mDiscs) mRmax = std::max(mRmax, d.z);
        mHalf = 0.5f * size;
        mN = std::clamp(int(std::ceil(size / std::max(2.f * mRmax, size / 1024.f))), 1, 1024);
        mCell = size / float(mN);
        std::vector<uint32_t> count(size_t(mN) * size_t(mN) + 1, 0);
        for (const glm::vec3& d : mDiscs) count[cellIndex(d) + 1]++;
        for (size_t c = 1; c < count.size(); ++c) count[c] += count[c - 1];
        mBegin = count;
        std::vector<glm::vec3> sorted(mDiscs.size());
        for (const glm::vec3& d : mDiscs) sorted[count[cellIndex(d)]++] = d;
        mSorted = std::move(sorted);
    }
    const std::vector<glm::vec3>& discs() const { return mDiscs; }
    bool overlaps(glm::vec2 p, float r) const {
        if (mSorted.empty()) return false;
        const float reach = r + mRmax;
        const int x0 = cellOf(p.x - reach), x1 = cellOf(p.x + reach), y0 = cellOf(p.y - reach), y1 = cellOf(p.y + reach);
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x) {
                const size_t c = size_t(y) * size_t(mN) + size_t(x);
                for (uint32_t k = mBegin[c]; k < mBegin[c + 1]; ++k) {
                    const glm::vec3& q = mSorted[k];
                    const glm::vec2 d = glm::vec2(q.x, q.y) - p;
                    const float rr = q.z + r;
                    if (d.x * d.x + d.y * d.y < rr * rr) return true;
                }
            }
        return false;
    }

private:
    int cellOf(float v) const { return std::clamp(int(std::floor((v + mHalf) / mCell)), 0, mN - 1); }
    size_t cellIndex(const glm::vec3& d) const { return size_t(cellOf(d.y)) * size_t(mN) + size_t(cellOf(d.x)); }
    std::vector<glm::vec3> mDiscs, mSorted;
    std::vector<uint32_t> mBegin;
    float mHalf = 0.f, mCell = 1.f, mRmax = 0.f;
    int mN = 1;
};

// Candidate `id`'s acceptance number, uniform in [0, 1): a hash, so the density test (which
// rejects most candidates) costs no generator set-up.
inline float acceptanceOf(const ScatterLayer& L, uint32_t id) {
    return float(splitmix64((uint64_t(L.seed) << 32 | id) ^ 0xACCE97ull) >> 40) * (1.f / 16777216.f);
}

// Everything about candidate `id` that comes from its own random numbers.
struct Attributes {
    glm::vec3 scale;
    float yaw;
    glm::quat random;  // used by RotationMode::Random
};

inline Attributes attributesOf(const ScatterLayer& L, uint32_t id) {
    Rng rng((uint64_t(L.seed) << 32) | id, 0x5CA77E125CA77E12ull);
    Attributes a;
    float s = L.scale.x + (L.scale.y - L.scale.x) * rng.uniform();
    a.scale = glm::vec3(s);
    for (int c = 0; c < 3; ++c) a.scale[c] *= 1.f + L.scaleJitter[c] * (2.f * rng.uniform() - 1.f);
    a.yaw = rng.uniform(0.f, 6.28318531f);
    // Shoemake's uniform random rotation from three uniforms.
    float u1 = rng.uniform(), u2 = rng.uniform() * 6.28318531f, u3 = rng.uniform() * 6.28318531f;
    float s1 = std::sqrt(1.f - u1), s2 = std::sqrt(u1);
    a.random = glm::normalize(glm::quat(s2 * std::cos(u3), s1 * std::sin(u2), s1 * std::cos(u2), s2 * std::sin(u3)));
    return a;
}

inline glm::quat orientation(const ScatterLayer& L, const Attributes& a, const glm::vec3& normal) {
    if (L.rotation == RotationMode::Random) return a.random;
    const glm::vec3 up(0.f, 1.f, 0.f);
    glm::vec3 target = glm::normalize(glm::mix(up, normal, std::clamp(L.align, 0.f, 1.f)));
    glm::quat align = glm::rotation(up, target);
    return align * glm::angleAxis(a.yaw, up);
}

inline float footprintRadius(const ScatterLayer& L, const glm::vec3& scale, float assetRadius) {
    float s = L.rotation == RotationMode::Random ? std::max({scale.x, scale.y, scale.z}) : std::max(scale.x, scale.z);
    return assetRadius * s;
}

// What the rules say of a candidate on its own (before the no-overlap rule).
enum Verdict : uint8_t { kPinned, kDensity, kAltitude, kSlope, kPasses };

// A layer's rules with what placement does not read cleared: a plan is valid while they match.
ScatterLayer planRules(const ScatterLayer& L);

// The overlap test of two footprints, in the footprint grid's arithmetic: q placed before p.
inline bool footprintsOverlap(glm::vec2 q, float qr, glm::vec2 p, float r) {
    const glm::vec2 d = q - p;
    const float rr = qr + r;
    return d.x * d.x + d.y * d.y < rr * rr;
}

}  // namespace scree::scatter_detail

namespace scree {

struct ScatterCache::LayerPlan {
    // What it was made from.
    ScatterLayer rules;
    const Heightfield* terrain = nullptr;
    const Image* mask = nullptr;
    float assetRadius = 0.f;
    std::vector<glm::vec3> support;
    size_t candidates = 0;
    // What it holds, none of it touched by an override.
    std::vector<uint8_t> verdict;          // per candidate
    size_t verdicts[scatter_detail::kPasses + 1] = {};     // how many candidates have each verdict
    std::vector<uint32_t> order;           // the passing candidates, in the no-overlap rule's order
    std::vector<glm::vec3> normal;         // per slot of `order`: the terrain's normal there
    std::vector<float> radius;             // per slot: the footprint at the generated scale
    std::vector<ScatterInstance> rest;     // per slot: where it rests; computed when first placed
    std::vector<uint8_t> restDone;
    // For replaying the no-overlap rule (built the first time a kept plan needs it): per slot, the
    // earlier slots whose footprints overlap its own (CSR), and the slots by grid cell.
    bool neighboursBuilt = false;
    std::vector<uint32_t> neighbourBegin, neighbours;
    float cell = 1.f, rmax = 0.f;
    int cells = 1;
    std::vector<uint32_t> cellBegin, cellSlots;
    // Per slot: does its footprint overlap one of the earlier layers' (`cross`, as they were)?
    scatter_detail::DiscIndex cross;
    std::vector<uint8_t> crossBlocked;
    bool crossBuilt = false;

    bool matches(const ScatterLayer& L, const ScatterInput& in, size_t li, const Image* m, size_t n) const {
        return terrain == in.terrain && mask == m && assetRadius == in.radiusOf(li) && candidates == n && support == in.supportOf(li) &&
               rules == scatter_detail::planRules(L);
    }
};


}  // namespace scree

namespace scree::scatter_detail {

using LayerPlan = ScatterCache::LayerPlan;

// Rest the instance on the terrain's tangent plane: its lowest point along the normal touches the
// ground at the candidate point, then sink a fraction of its height; then the override's
// position, rotation and scale (`ov` >= 0) replace the generated ones.
ScatterInstance instanceAt(const ScatterLayer& L, size_t li, const ScatterInput& in, uint32_t id, glm::vec2 xz, const glm::vec3& n,
                           const Attributes& a, int ov);
// The layer's plan: the rules each candidate meets on its own, the passing ones in the overlap
// rule's order, their footprints.
std::shared_ptr<LayerPlan> buildPlan(const ScatterLayer& L, size_t li, const ScatterInput& in, const std::vector<glm::vec2>& cand, const Image* mask);
// The plan's passing candidates by grid cell, and per slot the earlier slots it overlaps.
void buildNeighbours(LayerPlan& P, const std::vector<glm::vec2>& cand, float size);

}  // namespace scree::scatter_detail
