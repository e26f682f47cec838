// A layer's placement plan (ScatterCache::LayerPlan, scatter/ScatterInternal.h): what a re-thin
// computes that no override changes, built once and replayed by placeLayer (Scatter.cpp) after
// each override edit.
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "scatter/ScatterInternal.h"

namespace scree::scatter_detail {

// A layer's rules with what placement does not read cleared: a plan is valid while they match.
ScatterLayer planRules(const ScatterLayer& L) {
    // Field by field: copying the layer would copy its overrides (a painted layer holds thousands).
    // A new placement field of ScatterLayer must be added here (ScatterTest's plan test changes
    // each field and expects the re-thin to follow).
    ScatterLayer k;
    k.id = 0;
    k.asset = L.asset;
    k.seed = L.seed;
    k.density = L.density;
    k.count = L.count;
    k.densityMask = L.densityMask;
    k.spacing = L.spacing;
    k.slope = L.slope;
    k.altitude = L.altitude;
    k.scale = L.scale;
    k.scaleJitter = L.scaleJitter;
    k.align = L.align;
    k.rotation = L.rotation;
    k.sink = L.sink;
    k.avoidOverlap = L.avoidOverlap;
    k.poisson = L.poisson;
    return k;
}


// Rest the instance on the terrain's tangent plane: its lowest point along the normal touches the
// ground at the candidate point, then sink a fraction of its height; then the override's
// position, rotation and scale (`ov` >= 0) replace the generated ones.
ScatterInstance instanceAt(const ScatterLayer& L, size_t li, const ScatterInput& in, uint32_t id, glm::vec2 xz, const glm::vec3& n,
                           const Attributes& a, int ov) {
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
    glm::vec3 ground(xz.x, in.terrain->height(xz.x, xz.y), xz.y);
    s.position = ground - n * (lo + L.sink * (hi - lo));
    if (ov >= 0) {
        const InstanceOverride& o = L.overrides[size_t(ov)];
        if (o.position) s.position = *o.position;
        if (o.rotation) {
            glm::vec3 r = glm::radians(*o.rotation);
            s.rotation = glm::angleAxis(r.z, glm::vec3(0, 0, 1)) * glm::angleAxis(r.y, glm::vec3(0, 1, 0)) * glm::angleAxis(r.x, glm::vec3(1, 0, 0));
        }
        if (o.scale) s.scale = *o.scale;
    }
    return s;
}

// The layer's plan: the rules each candidate meets on its own, cheapest first (the density with
// the mask rejects most), per candidate in parallel; the passing ones in the overlap rule's order
// (id order, or by weighted key for an exact count); their footprints.
std::shared_ptr<LayerPlan> buildPlan(const ScatterLayer& L, size_t li, const ScatterInput& in, const std::vector<glm::vec2>& cand, const Image* mask) {
    auto P = std::make_shared<LayerPlan>();
    P->rules = planRules(L);
    P->terrain = in.terrain;
    P->mask = mask;
    P->assetRadius = in.radiusOf(li);
    P->support = in.supportOf(li);
    P->candidates = cand.size();
    const Heightfield& T = *in.terrain;
    const float size = T.size();
    // The slope as the normal's y against the range's cosines.
    const float cosMax = std::cos(glm::radians(L.slope.y)), cosMin = std::cos(glm::radians(L.slope.x));
    const double area = double(size) * double(size);
    const double candPer100 = double(cand.size()) / area * 100.0;
    const double prob = candPer100 > 0 ? double(L.density) / candPer100 : 0.0;
    const bool byCount = L.count >= 0;
    std::vector<uint8_t>& verdict = P->verdict;
    verdict.assign(cand.size(), kPasses);
    std::vector<glm::vec3> normals(cand.size());
    std::vector<float> weight(byCount ? cand.size() : 0);
    tbb::parallel_for(tbb::blocked_range<size_t>(0, cand.size(), 4096), [&](const tbb::blocked_range<size_t>& range) {
        for (size_t id = range.begin(); id != range.end(); ++id) {
            const glm::vec2 p = cand[id];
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
    for (size_t id = 0; id < cand.size(); ++id) {
        P->verdicts[verdict[id]]++;
        if (verdict[id] == kPasses) P->order.push_back(uint32_t(id));
    }
    if (byCount) {
        // Exact count: weighted sampling without replacement (Efraimidis & Spirakis 2006),
        // key = ln(u) / w, largest first; overlap-rejected candidates make room for the next.
        std::vector<std::pair<float, uint32_t>> keys;
        keys.reserve(P->order.size());
        for (uint32_t id : P->order) keys.push_back({std::log(std::max(acceptanceOf(L, id), 1e-9f)) / weight[id], id});
        std::sort(keys.begin(), keys.end(), [](const auto& a, const auto& b) { return a.first != b.first ? a.first > b.first : a.second < b.second; });
        for (size_t i = 0; i < keys.size(); ++i) P->order[i] = keys[i].second;
    }
    const size_t n = P->order.size();
    P->normal.resize(n);
    P->radius.resize(n);
    P->rest.resize(n);
    P->restDone.assign(n, 0);
    tbb::parallel_for(tbb::blocked_range<size_t>(0, n, 2048), [&](const tbb::blocked_range<size_t>& range) {
        for (size_t i = range.begin(); i != range.end(); ++i) {
            const uint32_t id = P->order[i];
            P->normal[i] = normals[id];
            P->radius[i] = footprintRadius(L, attributesOf(L, id).scale, in.radiusOf(li));
        }
    });
    return P;
}

// The plan's passing candidates by grid cell, and per slot the earlier slots it overlaps.
void buildNeighbours(LayerPlan& P, const std::vector<glm::vec2>& cand, float size) {
    const size_t n = P.order.size();
    P.rmax = 0.f;
    for (float r : P.radius) P.rmax = std::max(P.rmax, r);
    P.cells = std::clamp(int(std::ceil(size / std::max(2.f * P.rmax, size / 4096.f))), 1, 4096);
    P.cell = size / float(P.cells);
    const float half = 0.5f * size;
    auto cellOf = [&](float v) { return std::clamp(int(std::floor((v + half) / P.cell)), 0, P.cells - 1); };
    P.cellBegin.assign(size_t(P.cells) * size_t(P.cells) + 1, 0);
    for (size_t i = 0; i < n; ++i) {
        const glm::vec2 p = cand[P.order[i]];
        P.cellBegin[size_t(cellOf(p.y)) * size_t(P.cells) + size_t(cellOf(p.x)) + 1]++;
    }
    for (size_t c = 1; c < P.cellBegin.size(); ++c) P.cellBegin[c] += P.cellBegin[c - 1];
    P.cellSlots.resize(n);
    std::vector<uint32_t> fill(P.cellBegin.begin(), P.cellBegin.end() - 1);
    for (size_t i = 0; i < n; ++i) {
        const glm::vec2 p = cand[P.order[i]];
        P.cellSlots[fill[size_t(cellOf(p.y)) * size_t(P.cells) + size_t(cellOf(p.x))]++] = uint32_t(i);
    }
    // Two passes over the slots in parallel: count, then fill.
    auto visit = [&](size_t i, auto&& f) {
        const glm::vec2 p = cand[P.order[i]];
        const float reach = P.radius[i] + P.rmax;
        const int x0 = cellOf(p.x - reach), x1 = cellOf(p.x + reach), y0 = cellOf(p.y - reach), y1 = cellOf(p.y + reach);
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x) {
                const size_t c = size_t(y) * size_t(P.cells) + size_t(x);
                for (uint32_t k = P.cellBegin[c]; k < P.cellBegin[c + 1]; ++k) {
                    const uint32_t j = P.cellSlots[k];
                    if (j < i && footprintsOverlap(cand[P.order[j]], P.radius[j], p, P.radius[i])) f(j);
                }
            }
    };
    P.neighbourBegin.assign(n + 1, 0);
    tbb::parallel_for(tbb::blocked_range<size_t>(0, n, 1024), [&](const tbb::blocked_range<size_t>& r) {
        for (size_t i = r.begin(); i != r.end(); ++i) {
            uint32_t c = 0;
            visit(i, [&](uint32_t) { ++c; });
            P.neighbourBegin[i + 1] = c;
        }
    });
    for (size_t i = 1; i <= n; ++i) P.neighbourBegin[i] += P.neighbourBegin[i - 1];
    P.neighbours.resize(P.neighbourBegin[n]);
    tbb::parallel_for(tbb::blocked_range<size_t>(0, n, 1024), [&](const tbb::blocked_range<size_t>& r) {
        for (size_t i = r.begin(); i != r.end(); ++i) {
            uint32_t at = P.neighbourBegin[i];
            visit(i, [&](uint32_t j) { P.neighbours[at++] = j; });
        }
    });
    P.neighboursBuilt = true;
}

}  // namespace scree::scatter_detail
