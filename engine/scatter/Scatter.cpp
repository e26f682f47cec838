// Layer placement (scatter/Scatter.h): the rules that thin a layer's Poisson candidates
// (Poisson.cpp), cheapest first, the no-overlap rule across layers, overrides and painted rocks,
// and re-scattering from a layer on with the candidates cached and the layer's plan replayed
// (PlacementPlan.cpp builds it; scatter/ScatterInternal.h holds what the two share).
//
// [SECTION] index: Layers · Footprints and the no-overlap rule · Scattering the layers
#include "scatter/Scatter.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtx/quaternion.hpp>
#include <numeric>
#include <optional>

#include "core/Rng.h"
#include "scatter/ScatterInternal.h"

namespace scree {

using namespace scatter_detail;

// [SECTION] Layers
namespace {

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



// Places one layer: its instances are appended to `out` (in id order), their footprints inserted
// into `grid` when a later layer looks at them (`keepFootprints`) or this layer's own no-overlap
// test needs them. With `keepPlan` and a cache, the layer's plan is taken from the cache when it is
// still valid, and left there.
Status placeLayer(const ScatterLayer& L, size_t li, const ScatterInput& in, const std::vector<glm::vec2>& cand,
                  FootprintGrid& grid, bool keepFootprints, bool keepPlan, ScatterResult& out) {
    const Heightfield& T = *in.terrain;
    ScatterLayerStats& st = out.stats[li];
    st = {};
    st.candidates = cand.size();
    const Image* mask = li < in.masks.size() ? in.masks[li] : nullptr;
    const size_t layerBegin = out.instances.size();

    std::shared_ptr<LayerPlan> plan;
    if (keepPlan && in.cache) {
        auto it = in.cache->plans.find(li);
        if (it != in.cache->plans.end() && it->second->matches(L, in, li, mask, cand.size())) plan = it->second;
    }
    if (!plan) {
        plan = buildPlan(L, li, in, cand, mask);
        if (keepPlan && in.cache) in.cache->plans[li] = plan;
    }
    LayerPlan& P = *plan;
    // With a kept plan the no-overlap rule is replayed from it: the earlier layers' footprints are
    // tested once per plan (while they stay as they were), this layer's generated rocks through
    // the plan's neighbour lists, and only pinned, painted and re-scaled rocks through a grid of
    // their own (`mine`). The same tests in the same arithmetic as the footprint grid's, so the
    // same answers; without a plan to keep, one grid does it all.
    const bool replay = keepPlan && in.cache && L.avoidOverlap;
    std::optional<FootprintGrid> mine;
    if (replay) mine.emplace(T.size(), T.size() / 256.f);
    if (!replay) grid.flush();
    FootprintGrid& pinGrid = replay ? *mine : grid;

    // Overrides by id (a sorted index).
    std::vector<std::pair<uint32_t, int>> byId;
    for (size_t o = 0; o < L.overrides.size(); ++o) byId.push_back({L.overrides[o].id, int(o)});
    std::sort(byId.begin(), byId.end());
    auto overrideOf = [&](uint32_t id) -> int {
        if (byId.empty()) return -1;
        auto it = std::lower_bound(byId.begin(), byId.end(), std::pair<uint32_t, int>{id, -1});
        return it != byId.end() && it->first == id ? it->second : -1;
    };

    // Pinned (moved) instances are placed first, so that generated instances keep clear of them;
    // painted candidates go next, in id order (they are what the designer asked for; no density
    // test, and with ignore_rules no rule at all). Both leave the plan's order.
    enum : uint8_t { kPlanned, kOwnPinned, kOwnPainted };
    std::vector<uint8_t> own(byId.empty() ? 0 : cand.size(), kPlanned);
    auto ownOf = [&](uint32_t id) { return own.empty() ? uint8_t(kPlanned) : own[id]; };
    size_t verdicts[kPasses + 1];
    std::copy(std::begin(P.verdicts), std::end(P.verdicts), verdicts);
    for (const InstanceOverride& o : L.overrides) {
        if (o.deleted || !o.position || o.id >= cand.size() || own[o.id] != kPlanned) continue;
        Attributes a = attributesOf(L, o.id);
        glm::vec3 sc = o.scale ? *o.scale : a.scale;
        const float r = footprintRadius(L, sc, in.radiusOf(li));
        pinGrid.insert({o.position->x, o.position->z}, r);
        glm::vec2 c = cand[o.id];
        const int ov = overrideOf(o.id);
        out.instances.push_back(instanceAt(L, li, in, o.id, c, T.normal(c.x, c.y), a, ov));
        out.footprints.push_back({o.position->x, o.position->z, r});
        own[o.id] = kOwnPinned;
        verdicts[P.verdict[o.id]]--;
    }
    const size_t pinnedCount = out.instances.size() - layerBegin;
    // One entry per candidate the no-overlap rule sees: a plan slot, or -1 - the painted index.
    struct Item {
        uint32_t id;
        int32_t slot;
    };
    std::vector<Item> items;
    std::vector<glm::vec3> paintedNormal;
    if (!byId.empty()) {
        const float cosMax = std::cos(glm::radians(L.slope.y)), cosMin = std::cos(glm::radians(L.slope.x));
        for (const auto& [id, ov] : byId) {
            const InstanceOverride& o = L.overrides[size_t(ov)];
            if (!o.painted || o.deleted || id >= cand.size() || own[id] != kPlanned) continue;
            own[id] = kOwnPainted;
            verdicts[P.verdict[id]]--;
            const glm::vec2 p = cand[id];
            const glm::vec3 n = T.normal(p.x, p.y);
            uint8_t v = kPasses;
            if (!o.ignoreRules) {
                const float h = T.height(p.x, p.y);
                if (h < L.altitude.x || h > L.altitude.y) v = kAltitude;
                else if (n.y < cosMax || n.y > cosMin) v = kSlope;
            }
            verdicts[v]++;
            if (v != kPasses) continue;
            items.push_back({id, -1 - int32_t(paintedNormal.size())});
            paintedNormal.push_back(n);
        }
    }
    st.rejectedDensity = verdicts[kDensity];
    st.rejectedAltitude = verdicts[kAltitude];
    st.rejectedSlope = verdicts[kSlope];
    const size_t paintedCount = items.size();
    items.reserve(paintedCount + P.order.size());
    for (size_t i = 0; i < P.order.size(); ++i)
        if (ownOf(P.order[i]) == kPlanned) items.push_back({P.order[i], int32_t(i)});
    // The footprints, with an override's scale where it has one.
    std::vector<float> radius(items.size());
    std::vector<uint8_t> rescaled(replay ? P.order.size() : 0, 0);  // per slot: an override's scale
    float rmax = 0.f;
    for (size_t i = 0; i < items.size(); ++i) {
        const Item& it = items[i];
        const int ov = overrideOf(it.id);
        const InstanceOverride* o = ov >= 0 ? &L.overrides[size_t(ov)] : nullptr;
        if (it.slot >= 0 && !(o && o->scale)) radius[i] = P.radius[size_t(it.slot)];
        else radius[i] = footprintRadius(L, o && o->scale ? *o->scale : attributesOf(L, it.id).scale, in.radiusOf(li));
        if (replay && it.slot >= 0 && o && o->scale) rescaled[size_t(it.slot)] = 1;
        rmax = std::max(rmax, radius[i]);
    }
    const bool byCount = L.count >= 0;
    // Two of this layer's candidates are at least `spacing` apart (the Poisson grid tests the same
    // squared distance in the same float arithmetic), so when no footprint is wider than half the
    // spacing and the grid is still empty (no earlier layer, no pinned instance), no candidate can
    // overlap: the test is skipped, with the same answer. The common case of a level's first
    // layer; the test was a third of a 10^6 scatter.
    const bool cannotOverlap = !L.avoidOverlap || (grid.empty() && (!mine || mine->empty()) && 2.f * rmax <= L.spacing);
    const bool insert = replay ? false : keepFootprints || !cannotOverlap;
    std::vector<uint8_t> placedSlot;  // replay: per slot, placed (and in no grid)
    if (replay && !cannotOverlap) {
        if (!P.neighboursBuilt) buildNeighbours(P, cand, T.size());
        const std::vector<glm::vec3>& was = P.cross.discs();
        const bool same = P.crossBuilt && was.size() == layerBegin && std::equal(was.begin(), was.end(), out.footprints.begin());
        if (!same) {
            P.cross = DiscIndex(T.size(), std::vector<glm::vec3>(out.footprints.begin(), out.footprints.begin() + std::ptrdiff_t(layerBegin)));
            P.crossBlocked.assign(P.order.size(), 0);
            tbb::parallel_for(tbb::blocked_range<size_t>(0, P.order.size(), 1024), [&](const tbb::blocked_range<size_t>& r) {
                for (size_t i = r.begin(); i != r.end(); ++i) P.crossBlocked[i] = P.cross.overlaps(cand[P.order[i]], P.radius[i]);
            });
            P.crossBuilt = true;
        }
        placedSlot.assign(P.order.size(), 0);
    }
    // Replay: does the footprint of item i (radius r at p) overlap an earlier placed one?
    auto replayOverlaps = [&](const Item& it, glm::vec2 p, float r) {
        if (mine->overlaps(p, r)) return true;
        if (it.slot >= 0 && !rescaled[size_t(it.slot)]) {
            const size_t s = size_t(it.slot);
            if (P.crossBlocked[s]) return true;
            for (uint32_t k = P.neighbourBegin[s]; k < P.neighbourBegin[s + 1]; ++k)
                if (placedSlot[P.neighbours[k]]) return true;
            return false;
        }
        // Painted or re-scaled: the earlier layers, and this layer's placed generated rocks.
        if (P.cross.overlaps(p, r)) return true;
        if (it.slot < 0) return false;  // painted rocks come before every generated one
        const float half = 0.5f * T.size(), reach = r + P.rmax;
        auto cellOf = [&](float v) { return std::clamp(int(std::floor((v + half) / P.cell)), 0, P.cells - 1); };
        for (int y = cellOf(p.y - reach); y <= cellOf(p.y + reach); ++y)
            for (int x = cellOf(p.x - reach); x <= cellOf(p.x + reach); ++x) {
                const size_t c = size_t(y) * size_t(P.cells) + size_t(x);
                for (uint32_t k = P.cellBegin[c]; k < P.cellBegin[c + 1]; ++k) {
                    const uint32_t j = P.cellSlots[k];
                    if (placedSlot[j] && footprintsOverlap(cand[P.order[j]], P.radius[j], p, r)) return true;
                }
            }
        return false;
    };
    // The no-overlap rule, in order (each instance sees the ones placed before it).
    struct Accepted {
        uint32_t item;
        int ov;
    };
    std::vector<Accepted> accepted;
    accepted.reserve(items.size());
    size_t placedCount = pinnedCount;
    for (size_t i = 0; i < items.size(); ++i) {
        const uint32_t id = items[i].id;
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
        if (!cannotOverlap && !free && (replay ? replayOverlaps(items[i], p, r) : grid.overlaps(p, r))) {
            st.rejectedOverlap++;
            continue;
        }
        if (insert) grid.insert(p, r);
        if (replay && !cannotOverlap) {
            if (items[i].slot >= 0 && !rescaled[size_t(items[i].slot)]) placedSlot[size_t(items[i].slot)] = 1;
            else mine->insert(p, r);
        }
        accepted.push_back({uint32_t(i), ov});
        out.footprints.push_back({p.x, p.y, r});
        if (!painted) ++placedCount;
        else st.painted++;
    }
    // Replayed: the layer's footprints (pinned ones too) go into the grid for the later layers.
    if (replay && keepFootprints) grid.flush();
    if (replay && keepFootprints)
        for (size_t k = layerBegin; k < out.footprints.size(); ++k) grid.insert({out.footprints[k].x, out.footprints[k].y}, out.footprints[k].z);
    if (byCount) st.saturated = placedCount < size_t(L.count);
    else {
        const double candPer100 = double(cand.size()) / (double(T.size()) * double(T.size())) * 100.0;
        st.saturated = (candPer100 > 0 ? double(L.density) / candPer100 : 0.0) > 1.0;
    }
    // Where each accepted instance rests, in parallel: the plan's resting transform unless an
    // override moves, turns or scales it.
    const size_t base = out.instances.size();
    out.instances.resize(base + accepted.size());
    tbb::parallel_for(tbb::blocked_range<size_t>(0, accepted.size(), 1024), [&](const tbb::blocked_range<size_t>& range) {
        for (size_t k = range.begin(); k != range.end(); ++k) {
            const Accepted& a = accepted[k];
            const Item& it = items[a.item];
            const InstanceOverride* o = a.ov >= 0 ? &L.overrides[size_t(a.ov)] : nullptr;
            if (it.slot < 0) {
                out.instances[base + k] = instanceAt(L, li, in, it.id, cand[it.id], paintedNormal[size_t(-1 - it.slot)], attributesOf(L, it.id), a.ov);
            } else if (o && (o->position || o->rotation || o->scale)) {
                out.instances[base + k] = instanceAt(L, li, in, it.id, cand[it.id], P.normal[size_t(it.slot)], attributesOf(L, it.id), a.ov);
            } else {
                const size_t slot = size_t(it.slot);
                if (!P.restDone[slot]) {
                    P.rest[slot] = instanceAt(L, li, in, it.id, cand[it.id], P.normal[slot], attributesOf(L, it.id), -1);
                    P.restDone[slot] = 1;
                }
                ScatterInstance s = P.rest[slot];
                s.layer = uint16_t(li);
                s.overrideIndex = int16_t(a.ov);
                out.instances[base + k] = s;
            }
        }
    });
    // Id order within the layer (pinned ones came first, then painted; count mode went by key),
    // the footprints along. In density mode without pinned or painted instances they already are.
    const size_t count = out.instances.size() - layerBegin;
    st.placed = count;
    const auto first = out.instances.begin() + std::ptrdiff_t(layerBegin);
    if (!std::is_sorted(first, out.instances.end(), [](const ScatterInstance& a, const ScatterInstance& b) { return a.id < b.id; })) {
        // Ids are candidate indices, each placed once: a pass over the candidates sorts them.
        std::vector<int32_t> at(cand.size(), -1);
        for (size_t k = 0; k < count; ++k) at[first[k].id] = int32_t(k);
        std::vector<uint32_t> perm;
        perm.reserve(count);
        for (int32_t k : at)
            if (k >= 0) perm.push_back(uint32_t(k));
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
    std::erase_if(in.cache->plans, [&](const auto& e) { return e.first >= layers.size(); });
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
            if (laterLooks[li]) grid.defer(old.footprints.data() + b, e - b);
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
        if (Status s = placeLayer(L, li, in, **cand, grid, laterLooks[li], laterUnchanged, out); !s) return s;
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
