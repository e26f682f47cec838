// Layer placement (scatter/Scatter.h): the rules that thin a layer's Poisson candidates
// (Poisson.cpp), cheapest first, the no-overlap rule across layers, overrides and painted rocks,
// and re-scattering from a layer on with the candidates cached.
//
// [SECTION] index: Layers · Footprints and the no-overlap rule · Scattering the layers
#define GLM_ENABLE_EXPERIMENTAL
#include "scatter/Scatter.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtx/quaternion.hpp>
#include <numeric>

#include "core/Rng.h"

namespace scree {

// [SECTION] Layers
namespace {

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
    bool empty() const { return mEntries.empty(); }
    bool overlaps(glm::vec2 p, float r) const {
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
};

// Candidate `id`'s acceptance number, uniform in [0, 1): a hash, so the density test (which
// rejects most candidates) costs no generator set-up.
float acceptanceOf(const ScatterLayer& L, uint32_t id) {
    return float(splitmix64((uint64_t(L.seed) << 32 | id) ^ 0xACCE97ull) >> 40) * (1.f / 16777216.f);
}

// Everything about candidate `id` that comes from its own random numbers.
struct Attributes {
    glm::vec3 scale;
    float yaw;
    glm::quat random;  // used by RotationMode::Random
};

Attributes attributesOf(const ScatterLayer& L, uint32_t id) {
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

glm::quat orientation(const ScatterLayer& L, const Attributes& a, const glm::vec3& normal) {
    if (L.rotation == RotationMode::Random) return a.random;
    const glm::vec3 up(0.f, 1.f, 0.f);
    glm::vec3 target = glm::normalize(glm::mix(up, normal, std::clamp(L.align, 0.f, 1.f)));
    glm::quat align = glm::rotation(up, target);
    return align * glm::angleAxis(a.yaw, up);
}

float footprintRadius(const ScatterLayer& L, const glm::vec3& scale, float assetRadius) {
    float s = L.rotation == RotationMode::Random ? std::max({scale.x, scale.y, scale.z}) : std::max(scale.x, scale.z);
    return assetRadius * s;
}

std::string layerPath(size_t i) { return "$.layers[" + std::to_string(i) + "]"; }

Status validate(const ScatterLayer& L, size_t i) {
    std::string p = layerPath(i);
    if (!(L.spacing > 0.f)) return makeError(p + ".spacing: must be positive");
    if (L.slope.x > L.slope.y) return makeError(p + ".slope: minimum is above maximum");
    if (L.altitude.x > L.altitude.y) return makeError(p + ".altitude: minimum is above maximum");
    if (L.scale.x > L.scale.y) return makeError(p + ".scale: minimum is above maximum");
    if (L.overrides.size() > kMaxLayerOverrides)
        return makeError(p + ".overrides: " + std::to_string(L.overrides.size()) + " overrides, over the limit of " +
                         std::to_string(kMaxLayerOverrides));
    return okStatus();
}

// What the rules say of a candidate on its own (before the no-overlap rule).
enum Verdict : uint8_t { kPinned, kDensity, kAltitude, kSlope, kPasses };

// Places one layer: its instances are appended to `out` (in id order), their footprints inserted
// into `grid` when a later layer looks at them (`keepFootprints`) or this layer's own no-overlap
// test needs them.
Status placeLayer(const ScatterLayer& L, size_t li, const ScatterInput& in, const std::vector<glm::vec2>& cand,
                  FootprintGrid& grid, bool keepFootprints, ScatterResult& out) {
    const Heightfield& T = *in.terrain;
    const float size = T.size();
    ScatterLayerStats& st = out.stats[li];
    st = {};
    st.candidates = cand.size();
    const Image* mask = li < in.masks.size() ? in.masks[li] : nullptr;
    const size_t layerBegin = out.instances.size();

    // Overrides by id (a sorted index), and pinned (moved) instances placed first so that
    // generated instances keep clear of them.
    std::vector<std::pair<uint32_t, int>> byId;
    for (size_t o = 0; o < L.overrides.size(); ++o) byId.push_back({L.overrides[o].id, int(o)});
    std::sort(byId.begin(), byId.end());
    auto overrideOf = [&](uint32_t id) -> int {
        auto it = std::lower_bound(byId.begin(), byId.end(), std::pair<uint32_t, int>{id, -1});
        return it != byId.end() && it->first == id ? it->second : -1;
    };
    bool anyPainted = false;
    for (const InstanceOverride& o : L.overrides) anyPainted |= o.painted && !o.deleted;
    auto paintedOf = [&](uint32_t id) -> int {
        if (!anyPainted) return -1;
        const int ov = overrideOf(id);
        return ov >= 0 && L.overrides[size_t(ov)].painted && !L.overrides[size_t(ov)].deleted ? ov : -1;
    };

    // Rest the instance on the terrain's tangent plane: its lowest point along the normal touches
    // the ground at the candidate point, then sink a fraction of its height.
    auto instanceAt = [&](uint32_t id, glm::vec2 xz, const glm::vec3& n, const Attributes& a, int ov) {
        ScatterInstance s;
        s.id = id;
        s.layer = uint16_t(li);
        s.overrideIndex = int16_t(ov);
        s.scale = a.scale;
        s.rotation = orientation(L, a, n);
        // dot(R (s * v), n) = dot(v, s * (R^T n)): one rotation per instance, a dot per point.
        const glm::vec3 m = a.scale * (glm::conjugate(s.rotation) * n);
        float lo = 1e30f, hi = -1e30f;
        for (const glm::vec3& v : in.supportOf(li)) {
            float d = v.x * m.x + v.y * m.y + v.z * m.z;
            lo = std::min(lo, d);
            hi = std::max(hi, d);
        }
        if (in.supportOf(li).empty()) lo = hi = 0.f;
        glm::vec3 ground(xz.x, T.height(xz.x, xz.y), xz.y);
        s.position = ground - n * (lo + L.sink * (hi - lo));
        if (ov >= 0) {
            const InstanceOverride& o = L.overrides[size_t(ov)];
            if (o.position) s.position = *o.position;
            if (o.rotation) {
                glm::vec3 r = glm::radians(*o.rotation);
                s.rotation = glm::angleAxis(r.z, glm::vec3(0, 0, 1)) * glm::angleAxis(r.y, glm::vec3(0, 1, 0)) *
                             glm::angleAxis(r.x, glm::vec3(1, 0, 0));
            }
            if (o.scale) s.scale = *o.scale;
        }
        return s;
    };

    std::vector<uint8_t> verdict(cand.size(), kPasses);
    std::vector<glm::vec3> normals(cand.size());
    struct Pinned {
        uint32_t id;
        int ov;
    };
    std::vector<Pinned> pinned;
    for (const InstanceOverride& o : L.overrides) {
        if (o.deleted || !o.position || o.id >= cand.size()) continue;
        Attributes a = attributesOf(L, o.id);
        glm::vec3 sc = o.scale ? *o.scale : a.scale;
        const float r = footprintRadius(L, sc, in.radiusOf(li));
        grid.insert({o.position->x, o.position->z}, r);
        glm::vec2 c = cand[o.id];
        const int ov = overrideOf(o.id);
        out.instances.push_back(instanceAt(o.id, c, T.normal(c.x, c.y), a, ov));
        out.footprints.push_back({o.position->x, o.position->z, r});
        verdict[o.id] = kPinned;
        pinned.push_back({o.id, ov});
    }

    // The rules a candidate meets on its own, cheapest first (the density with the mask rejects
    // most): per candidate, in parallel; the slope as the normal's y against the range's cosines.
    const float cosMax = std::cos(glm::radians(L.slope.y)), cosMin = std::cos(glm::radians(L.slope.x));
    const double area = double(size) * double(size);
    const double candPer100 = double(cand.size()) / area * 100.0;
    const double prob = candPer100 > 0 ? double(L.density) / candPer100 : 0.0;
    const bool byCount = L.count >= 0;
    std::vector<float> weight(byCount ? cand.size() : 0);
    tbb::parallel_for(tbb::blocked_range<size_t>(0, cand.size(), 4096), [&](const tbb::blocked_range<size_t>& range) {
        for (size_t id = range.begin(); id != range.end(); ++id) {
            if (verdict[id] == kPinned) continue;
            const glm::vec2 p = cand[id];
            const int pov = paintedOf(uint32_t(id));
            if (pov >= 0) {  // painted: no density test; with ignore_rules no rule at all
                const InstanceOverride& o = L.overrides[size_t(pov)];
                const glm::vec3 n = T.normal(p.x, p.y);
                normals[id] = n;
                if (o.ignoreRules) continue;
                const float h = T.height(p.x, p.y);
                if (h < L.altitude.x || h > L.altitude.y) verdict[id] = kAltitude;
                else if (n.y < cosMax || n.y > cosMin) verdict[id] = kSlope;
                continue;
            }
            const float m = mask ? std::clamp(sampleMask(*mask, size, p.x, p.y), 0.f, 1.f) : 1.f;
            if (byCount) {
                weight[id] = m;
                if (m <= 0.f) {
                    verdict[id] = kDensity;
                    continue;
                }
            } else if (double(acceptanceOf(L, uint32_t(id))) >= prob * double(m)) {
                verdict[id] = kDensity;
                continue;
            }
            const float h = T.height(p.x, p.y);
            if (h < L.altitude.x || h > L.altitude.y) {
                verdict[id] = kAltitude;
                continue;
            }
            const glm::vec3 n = T.normal(p.x, p.y);
            if (n.y < cosMax || n.y > cosMin) {
                verdict[id] = kSlope;
                continue;
            }
            normals[id] = n;
        }
    });
    std::vector<uint32_t> order;  // the candidates that pass, in the order the overlap rule sees them
    for (size_t id = 0; id < cand.size(); ++id) {
        switch (verdict[id]) {
            case kDensity: st.rejectedDensity++; break;
            case kAltitude: st.rejectedAltitude++; break;
            case kSlope: st.rejectedSlope++; break;
            case kPasses: order.push_back(uint32_t(id)); break;
            default: break;
        }
    }
    // Painted candidates go first (they are what the designer asked for), and do not count
    // against an exact count.
    size_t paintedCount = 0;
    if (anyPainted) {
        std::stable_partition(order.begin(), order.end(), [&](uint32_t id) { return paintedOf(id) >= 0; });
        while (paintedCount < order.size() && paintedOf(order[paintedCount]) >= 0) ++paintedCount;
    }
    if (byCount) {
        // Exact count: weighted sampling without replacement (Efraimidis & Spirakis 2006),
        // key = ln(u) / w, largest first; overlap-rejected candidates make room for the next.
        std::vector<std::pair<float, uint32_t>> keys;
        keys.reserve(order.size());
        for (size_t i = paintedCount; i < order.size(); ++i) {
            const uint32_t id = order[i];
            keys.push_back({std::log(std::max(acceptanceOf(L, id), 1e-9f)) / weight[id], id});
        }
        std::sort(keys.begin(), keys.end(), [](const auto& a, const auto& b) { return a.first != b.first ? a.first > b.first : a.second < b.second; });
        for (size_t i = 0; i < keys.size(); ++i) order[paintedCount + i] = keys[i].second;
    }
    // Their own random attributes and footprints, in parallel.
    std::vector<Attributes> attrs(order.size());
    std::vector<float> radius(order.size());
    const float rmax = tbb::parallel_reduce(
        tbb::blocked_range<size_t>(0, order.size(), 2048), 0.f,
        [&](const tbb::blocked_range<size_t>& range, float m) {
            for (size_t i = range.begin(); i != range.end(); ++i) {
                attrs[i] = attributesOf(L, order[i]);
                const int ov = overrideOf(order[i]);
                const InstanceOverride* o = ov >= 0 ? &L.overrides[size_t(ov)] : nullptr;
                radius[i] = footprintRadius(L, o && o->scale ? *o->scale : attrs[i].scale, in.radiusOf(li));
                m = std::max(m, radius[i]);
            }
            return m;
        },
        [](float a, float b) { return std::max(a, b); });
    // Two of this layer's candidates are at least `spacing` apart (the Poisson grid tests the same
    // squared distance in the same float arithmetic), so when no footprint is wider than half the
    // spacing and the grid is still empty (no earlier layer, no pinned instance), no candidate can
    // overlap: the test is skipped, with the same answer. The common case of a level's first
    // layer; the test was a third of a 10^6 scatter.
    const bool cannotOverlap = !L.avoidOverlap || (grid.empty() && 2.f * rmax <= L.spacing);
    const bool insert = keepFootprints || !cannotOverlap;
    // The no-overlap rule, in order (each instance sees the ones placed before it).
    struct Accepted {
        uint32_t slot;  // into order / attrs
        int ov;
    };
    std::vector<Accepted> accepted;
    accepted.reserve(order.size());
    size_t placedCount = pinned.size();
    for (size_t i = 0; i < order.size(); ++i) {
        const uint32_t id = order[i];
        const bool painted = i < paintedCount;
        if (byCount && !painted && placedCount >= size_t(L.count)) {
            st.rejectedDensity++;
            continue;
        }
        const int ov = overrideOf(id);
        if (ov >= 0 && L.overrides[size_t(ov)].deleted) {
            st.deleted++;
            continue;
        }
        const glm::vec2 p = cand[id];
        const float r = radius[i];
        const bool free = painted && L.overrides[size_t(ov)].ignoreRules;
        if (!cannotOverlap && !free && grid.overlaps(p, r)) {
            st.rejectedOverlap++;
            continue;
        }
        if (insert) grid.insert(p, r);
        accepted.push_back({uint32_t(i), ov});
        out.footprints.push_back({p.x, p.y, r});
        if (!painted) ++placedCount;
        else st.painted++;
    }
    if (byCount) st.saturated = placedCount < size_t(L.count);
    else st.saturated = prob > 1.0;
    // Where each accepted instance rests, in parallel.
    const size_t base = out.instances.size();
    out.instances.resize(base + accepted.size());
    tbb::parallel_for(tbb::blocked_range<size_t>(0, accepted.size(), 1024), [&](const tbb::blocked_range<size_t>& range) {
        for (size_t k = range.begin(); k != range.end(); ++k) {
            const Accepted& a = accepted[k];
            const uint32_t id = order[a.slot];
            out.instances[base + k] = instanceAt(id, cand[id], normals[id], attrs[a.slot], a.ov);
        }
    });
    // Id order within the layer (pinned ones came first; count mode went by key), the footprints
    // along. In density mode without pinned instances they already are.
    const size_t count = out.instances.size() - layerBegin;
    st.placed = count;
    const auto first = out.instances.begin() + std::ptrdiff_t(layerBegin);
    if (!std::is_sorted(first, out.instances.end(), [](const ScatterInstance& a, const ScatterInstance& b) { return a.id < b.id; })) {
        std::vector<uint32_t> perm(count);
        std::iota(perm.begin(), perm.end(), 0u);
        std::sort(perm.begin(), perm.end(), [&](uint32_t a, uint32_t b) { return first[a].id < first[b].id; });
        std::vector<ScatterInstance> sortedI(count);
        std::vector<glm::vec3> sortedF(count);
        for (size_t k = 0; k < count; ++k) {
            sortedI[k] = first[perm[k]];
            sortedF[k] = out.footprints[layerBegin + perm[k]];
        }
        std::copy(sortedI.begin(), sortedI.end(), first);
        std::copy(sortedF.begin(), sortedF.end(), out.footprints.begin() + std::ptrdiff_t(layerBegin));
    }
    if (out.instances.size() > kMaxScatterInstances)
        return makeError(layerPath(li) + ": the layers place " + std::to_string(out.instances.size()) + " instances, over the limit of " +
                         std::to_string(kMaxScatterInstances));
    return okStatus();
}

}  // namespace

float candidateAcceptance(const ScatterLayer& layer, uint32_t id) { return acceptanceOf(layer, id); }
// [SECTION] Footprints and the no-overlap rule
float candidateFootprint(const ScatterLayer& layer, uint32_t id, float assetRadius) {
    const InstanceOverride* o = layer.findOverride(id);
    return footprintRadius(layer, o && o->scale ? *o->scale : attributesOf(layer, id).scale, assetRadius);
}

namespace {

// The footprint grid's cell: about the diameter of the smallest instance, bounded to 2048² cells.
// (Its size changes only how fast the no-overlap test runs, never its answer.)
FootprintGrid makeGrid(const std::vector<ScatterLayer>& layers, const ScatterInput& in) {
    float minRadius = 1e30f;
    for (size_t li = 0; li < layers.size(); ++li) {
        const ScatterLayer& L = layers[li];
        float smin = L.scale.x * (1.f - std::max({L.scaleJitter.x, L.scaleJitter.z, 0.f}));
        minRadius = std::min(minRadius, in.radiusOf(li) * std::max(smin, 1e-3f));
    }
    const float size = in.terrain->size();
    return FootprintGrid(size, std::max(2.f * minRadius, size / 2048.f));
}

Result<const std::vector<glm::vec2>*> candidatesOf(const ScatterLayer& L, size_t li, const ScatterInput& in,
                                                   std::vector<glm::vec2>& fresh) {
    const ScatterCache::Key key{L.seed, L.spacing, in.terrain->size(), int(L.poisson)};
    if (in.cache) {
        auto it = in.cache->candidates.find(key);
        if (it != in.cache->candidates.end()) return &it->second;
    }
    Result<std::vector<glm::vec2>> r = poissonDisk(in.terrain->size(), L.spacing, L.seed, L.poisson);
    if (!r) return makeError(layerPath(li) + ".spacing: " + r.error());
    if (in.cache) return &(in.cache->candidates[key] = std::move(*r));
    fresh = std::move(*r);
    return &fresh;
}

Status checkLayers(const std::vector<ScatterLayer>& layers, const ScatterInput& in) {
    if (!in.terrain) return makeError("$.layers: scatter layers need a terrain");
    if (layers.size() > kMaxScatterLayers)
        return makeError("$.layers: " + std::to_string(layers.size()) + " layers, over the limit of " + std::to_string(kMaxScatterLayers));
    for (size_t i = 0; i < layers.size(); ++i)
        if (Status s = validate(layers[i], i); !s) return s;
    return okStatus();
}

void dropUnusedCandidates(const std::vector<ScatterLayer>& layers, const ScatterInput& in) {
    if (!in.cache) return;  // keep only what the current layers use: memory stays bounded
    std::erase_if(in.cache->candidates, [&](const auto& e) {
        for (const ScatterLayer& L : layers)
            if (e.first == ScatterCache::Key{L.seed, L.spacing, in.terrain->size(), int(L.poisson)}) return false;
        return true;
    });
}

}  // namespace

Status rescatterFrom(const std::vector<ScatterLayer>& layers, const ScatterInput& in, size_t first, ScatterResult& result,
                     std::vector<bool>* changed, bool laterUnchanged) {
    if (layers.empty()) {
        result = {};
        result.layerBegin = {0};
        if (changed) changed->clear();
        return okStatus();
    }
    if (Status s = checkLayers(layers, in); !s) return s;
    first = std::min(first, layers.size());
    // The layers before `first` are kept as they are: their footprints go back into the grid.
    const bool reuse = result.layerBegin.size() >= first + 1 && result.stats.size() >= first;
    if (!reuse) first = 0;
    ScatterResult old = std::move(result);
    ScatterResult& out = result;
    out = {};
    out.stats.resize(layers.size());
    out.layerBegin.assign(1, 0);
    FootprintGrid grid = makeGrid(layers, in);
    if (changed) changed->assign(layers.size(), false);
    bool footprintsChanged = false;  // has any layer before the current one changed its footprints?
    // laterLooks[li]: does a layer after li avoid overlap? If not, li's footprints stay out of the grid.
    std::vector<bool> laterLooks(layers.size(), false);
    for (size_t li = layers.size() - 1; li > 0; --li) laterLooks[li - 1] = laterLooks[li] || layers[li].avoidOverlap;
    out.instances.reserve(old.instances.size());
    out.footprints.reserve(old.footprints.size());
    for (size_t li = 0; li < layers.size(); ++li) {
        const ScatterLayer& L = layers[li];
        // Kept: the layers before `first`; after it, a layer whose inputs did not change (no earlier
        // footprint moved, or it does not look at them).
        const bool inOld = li + 1 < old.layerBegin.size();
        const bool keep = inOld && (li < first || (li > first && laterUnchanged && (!footprintsChanged || !L.avoidOverlap)));
        if (keep) {
            const size_t b = old.layerBegin[li], e = old.layerBegin[li + 1];
            if (laterLooks[li])
                for (size_t k = b; k < e; ++k) grid.insert({old.footprints[k].x, old.footprints[k].y}, old.footprints[k].z);
            const size_t at = out.instances.size();
            out.instances.insert(out.instances.end(), old.instances.begin() + std::ptrdiff_t(b), old.instances.begin() + std::ptrdiff_t(e));
            out.footprints.insert(out.footprints.end(), old.footprints.begin() + std::ptrdiff_t(b), old.footprints.begin() + std::ptrdiff_t(e));
            for (size_t k = at; k < out.instances.size(); ++k) out.instances[k].layer = uint16_t(li);
            out.stats[li] = old.stats[li];
            out.layerBegin.push_back(out.instances.size());
            continue;
        }
        std::vector<glm::vec2> fresh;
        Result<const std::vector<glm::vec2>*> cand = candidatesOf(L, li, in, fresh);
        if (!cand) return cand.takeError();
        const size_t begin = out.instances.size();
        if (Status s = placeLayer(L, li, in, **cand, grid, laterLooks[li], out); !s) return s;
        out.layerBegin.push_back(out.instances.size());
        // Did this layer's instances change? (Then later layers that avoid overlap must follow.)
        bool same = li + 1 < old.layerBegin.size() && old.layerBegin[li + 1] - old.layerBegin[li] == out.instances.size() - begin;
        for (size_t k = 0; same && k < out.instances.size() - begin; ++k) {
            const ScatterInstance& a = out.instances[begin + k];
            const ScatterInstance& b = old.instances[old.layerBegin[li] + k];
            same = a.id == b.id && a.position == b.position && a.rotation == b.rotation && a.scale == b.scale &&
                   a.overrideIndex == b.overrideIndex && out.footprints[begin + k] == old.footprints[old.layerBegin[li] + k];
        }
        if (!same) footprintsChanged = true;
        if (changed) (*changed)[li] = !same;
    }
    out.instances.shrink_to_fit();
    dropUnusedCandidates(layers, in);
    return okStatus();
}

// [SECTION] Scattering the layers
Result<ScatterResult> scatterLayers(const std::vector<ScatterLayer>& layers, const ScatterInput& in) {
    ScatterResult out;
    if (layers.empty()) {
        out.layerBegin = {0};
        return out;
    }
    if (Status s = rescatterFrom(layers, in, 0, out); !s) return s.takeError();
    return out;
}

}  // namespace scree
