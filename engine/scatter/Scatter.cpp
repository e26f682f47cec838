#define GLM_ENABLE_EXPERIMENTAL
#include "scatter/Scatter.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtx/quaternion.hpp>
#include <numeric>

#include "core/Rng.h"

namespace scree {

const InstanceOverride* ScatterLayer::findOverride(uint32_t id) const {
    for (const InstanceOverride& o : overrides)
        if (o.id == id) return &o;
    return nullptr;
}

InstanceOverride& ScatterLayer::overrideFor(uint32_t id) {
    for (InstanceOverride& o : overrides)
        if (o.id == id) return o;
    InstanceOverride o;
    o.id = id;
    overrides.push_back(o);
    return overrides.back();
}

glm::mat4 ScatterInstance::matrix() const {
    glm::mat4 m = glm::mat4_cast(rotation);
    m[0] *= scale.x;
    m[1] *= scale.y;
    m[2] *= scale.z;
    m[3] = glm::vec4(position, 1.f);
    return m;
}

float boundingRadiusOf(const std::vector<glm::vec3>& positions) {
    float r2 = 0.f;
    for (const glm::vec3& p : positions) r2 = std::max(r2, glm::dot(p, p));
    return std::sqrt(r2);
}

std::vector<glm::vec3> supportPointsOf(const std::vector<glm::vec3>& positions, int directions) {
    // Directions on a Fibonacci sphere; keep each direction's extreme point once.
    std::vector<glm::vec3> out;
    if (positions.empty()) return out;
    std::vector<size_t> picked;
    for (int d = 0; d < directions; ++d) {
        float y = 1.f - 2.f * (float(d) + 0.5f) / float(directions);
        float r = std::sqrt(std::max(0.f, 1.f - y * y));
        float phi = float(d) * 2.39996323f;
        glm::vec3 dir(r * std::cos(phi), y, r * std::sin(phi));
        size_t best = 0;
        float bestDot = -1e30f;
        for (size_t i = 0; i < positions.size(); ++i)
            if (float v = glm::dot(positions[i], dir); v > bestDot) bestDot = v, best = i;
        if (std::find(picked.begin(), picked.end(), best) == picked.end()) picked.push_back(best);
    }
    std::sort(picked.begin(), picked.end());
    for (size_t i : picked) out.push_back(positions[i]);
    return out;
}

float sampleMask(const Image& mask, float size, float x, float z) {
    if (mask.empty()) return 1.f;
    float fx = std::clamp((x / size + 0.5f) * float(mask.width) - 0.5f, 0.f, float(mask.width - 1));
    float fy = std::clamp((z / size + 0.5f) * float(mask.height) - 0.5f, 0.f, float(mask.height - 1));
    int x0 = int(fx), y0 = int(fy);
    int x1 = std::min(x0 + 1, mask.width - 1), y1 = std::min(y0 + 1, mask.height - 1);
    float u = fx - float(x0), v = fy - float(y0);
    auto at = [&](int px, int py) { return mask.at(px, py)[0]; };
    return (at(x0, y0) * (1 - u) + at(x1, y0) * u) * (1 - v) + (at(x0, y1) * (1 - u) + at(x1, y1) * u) * v;
}

// [SECTION] Poisson disk
Result<std::vector<glm::vec2>> poissonDisk(float size, float r, uint32_t seed, int k) {
    if (!(size > 0.f) || !std::isfinite(size)) return makeError("poisson disk: size must be positive");
    if (!(r > 0.f) || !std::isfinite(r)) return makeError("poisson disk: spacing must be positive");
    // A maximal Poisson-disk set holds about 0.7 / r² points per unit area.
    const double expected = 0.7 * double(size) * double(size) / (double(r) * double(r));
    if (expected > double(kMaxScatterCandidates))
        return makeError("spacing " + std::to_string(r) + " m over a " + std::to_string(int(size)) + " m square needs about " +
                         std::to_string(size_t(expected)) + " candidates, over the limit of " +
                         std::to_string(kMaxScatterCandidates) + "; raise the spacing");
    const float half = 0.5f * size;
    const float cell = r / std::sqrt(2.f);
    const int n = std::max(1, int(std::ceil(size / cell)));
    // Each cell holds at most one point; the grid stores the point itself (x = +inf: empty), which
    // saves an indirection per test: the test is the hot loop. (8 bytes per cell, ~19 per point.)
    std::vector<glm::vec2> grid(size_t(n) * size_t(n), glm::vec2(INFINITY, 0.f));
    std::vector<glm::vec2> pts;
    pts.reserve(size_t(expected * 1.1) + 16);
    // Active points are taken from the lowest grid row that has one (a bucket per row) rather than
    // at random: the result is as valid a maximal Poisson-disk set, but the front sweeps the square
    // row by row, so the grid rows it tests stay in cache (random picks missed the cache on large
    // squares and took 3x longer).
    std::vector<std::vector<uint32_t>> buckets(static_cast<size_t>(n));
    int minRow = n;
    Rng rng(seed, 0x9015501DDull);
    const float r2 = r * r;
    const float dist = r * 1.0001f;
    const float stepAngle = 6.28318531f / float(k);
    const float cs = std::cos(stepAngle), sn = std::sin(stepAngle);

    const float invCell = 1.f / cell;
    auto cellIndex = [&](float v) { return std::clamp(int((v + half) * invCell), 0, n - 1); };
    // Any point within r of p lies in the 5x5 cells around p's cell (corners excluded). The 3x3
    // core, where a conflict is most likely, is tested first; failures are the common case.
    auto occupied = [&](int x, int y, glm::vec2 p) {
        glm::vec2 d = grid[size_t(y) * size_t(n) + size_t(x)] - p;
        return d.x * d.x + d.y * d.y < r2;  // false for an empty cell (inf)
    };
    auto fits = [&](glm::vec2 p) {
        if (p.x < -half || p.x >= half || p.y < -half || p.y >= half) return false;
        int cx = cellIndex(p.x), cy = cellIndex(p.y);
        if (occupied(cx, cy, p)) return false;  // the likeliest conflict, one load
        if (cx >= 2 && cy >= 2 && cx < n - 2 && cy < n - 2) {
            // Branch-free over the 5x5 block (the corners are further than r, harmless). This
            // loop is ~40% of the time: about 0.6 us per point on this machine's EPYC core.
            float m = r2;
            for (int y = cy - 2; y <= cy + 2; ++y) {
                const glm::vec2* row = &grid[size_t(y) * size_t(n) + size_t(cx - 2)];
                for (int x = 0; x < 5; ++x) {
                    float dx = row[x].x - p.x, dy = row[x].y - p.y;
                    m = std::min(m, dx * dx + dy * dy);
                }
            }
            return m >= r2;
        }
        int x0 = std::max(cx - 2, 0), x1 = std::min(cx + 2, n - 1);
        int y0 = std::max(cy - 2, 0), y1 = std::min(cy + 2, n - 1);
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x)
                if (occupied(x, y, p)) return false;
        return true;
    };
    auto add = [&](glm::vec2 p) {
        int row = cellIndex(p.y);
        grid[size_t(row) * size_t(n) + size_t(cellIndex(p.x))] = p;
        buckets[size_t(row)].push_back(uint32_t(pts.size()));
        minRow = std::min(minRow, row);
        pts.push_back(p);
    };
    add({rng.uniform(-half, half), -half + rng.uniform(0.f, cell)});
    // Each active point is visited once: all k candidates around it are tried (a candidate is
    // tested against the ones accepted before it), then the point is retired. This is Roberts'
    // formulation; k fits per point instead of Bridson's retry rounds.
    while (true) {
        while (minRow < n && buckets[size_t(minRow)].empty()) ++minRow;
        if (minRow >= n) break;
        std::vector<uint32_t>& bucket = buckets[size_t(minRow)];
        const uint32_t current = bucket.back();
        bucket.pop_back();
        const glm::vec2 p = pts[current];
        float a = rng.uniform(0.f, 6.28318531f);
        glm::vec2 dir(std::cos(a), std::sin(a));
        for (int j = 0; j < k; ++j) {
            glm::vec2 c = p + dir * dist;
            if (fits(c)) add(c);
            dir = glm::vec2(dir.x * cs - dir.y * sn, dir.x * sn + dir.y * cs);
        }
    }
    return pts;
}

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
    size_t bytes() const { return mHead.size() * sizeof(int32_t) + mEntries.capacity() * sizeof(Entry); }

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

}  // namespace

Result<ScatterResult> scatterLayers(const std::vector<ScatterLayer>& layers, const ScatterInput& in) {
    ScatterResult out;
    if (layers.empty()) return out;
    if (!in.terrain) return makeError("$.layers: scatter layers need a terrain");
    if (layers.size() > kMaxScatterLayers)
        return makeError("$.layers: " + std::to_string(layers.size()) + " layers, over the limit of " + std::to_string(kMaxScatterLayers));
    const Heightfield& T = *in.terrain;
    const float size = T.size();

    // Footprint grid cell: about the diameter of the smallest instance, bounded to 2048² cells.
    float minRadius = 1e30f;
    for (size_t i = 0; i < layers.size(); ++i) {
        if (Status s = validate(layers[i], i); !s) return s.takeError();
        float smin = layers[i].scale.x * (1.f - std::max({layers[i].scaleJitter.x, layers[i].scaleJitter.z, 0.f}));
        minRadius = std::min(minRadius, in.assetRadius * std::max(smin, 1e-3f));
    }
    FootprintGrid grid(size, std::max(2.f * minRadius, size / 2048.f));

    out.stats.resize(layers.size());
    std::vector<ScatterCache::Key> used;
    for (size_t li = 0; li < layers.size(); ++li) {
        const ScatterLayer& L = layers[li];
        ScatterLayerStats& st = out.stats[li];
        const Image* mask = li < in.masks.size() ? in.masks[li] : nullptr;
        Result<std::vector<glm::vec2>> fresh = std::vector<glm::vec2>{};
        const std::vector<glm::vec2>* cand = nullptr;
        const ScatterCache::Key key{L.seed, L.spacing, size};
        used.push_back(key);
        if (in.cache) {
            auto it = in.cache->candidates.find(key);
            if (it != in.cache->candidates.end()) cand = &it->second;
        }
        if (!cand) {
            fresh = poissonDisk(size, L.spacing, L.seed);
            if (!fresh) return makeError(layerPath(li) + ".spacing: " + fresh.error());
            cand = in.cache ? &(in.cache->candidates[key] = std::move(*fresh)) : &*fresh;
        }
        st.candidates = cand->size();
        const size_t layerBegin = out.instances.size();
        {
            const double expect = L.count >= 0 ? double(L.count)
                                               : std::min(1.0, double(L.density) / 100.0 * double(size) * double(size) / double(std::max<size_t>(cand->size(), 1))) * double(cand->size());
            out.instances.reserve(layerBegin + size_t(expect * 1.05) + L.overrides.size() + 16);
            grid.reserveEntries(size_t(expect * 2.0));
        }

        // Overrides by id (a sorted index), and pinned (moved) instances placed first so that
        // generated instances keep clear of them.
        std::vector<std::pair<uint32_t, int>> byId;
        for (size_t o = 0; o < L.overrides.size(); ++o) byId.push_back({L.overrides[o].id, int(o)});
        std::sort(byId.begin(), byId.end());
        auto overrideOf = [&](uint32_t id) -> int {
            auto it = std::lower_bound(byId.begin(), byId.end(), std::pair<uint32_t, int>{id, -1});
            return it != byId.end() && it->first == id ? it->second : -1;
        };

        auto place = [&](uint32_t id, glm::vec2 xz, const glm::vec3& n, const Attributes& a, int ov) {
            ScatterInstance s;
            s.id = id;
            s.layer = uint16_t(li);
            s.overrideIndex = int16_t(ov);
            s.scale = a.scale;
            s.rotation = orientation(L, a, n);
            // Rest the instance on the terrain's tangent plane: its lowest point along the
            // normal touches the ground at the candidate point, then sink a fraction of its height.
            // dot(R (s * v), n) = dot(v, s * (R^T n)): one rotation per instance, a dot per point.
            const glm::vec3 m = a.scale * (glm::conjugate(s.rotation) * n);
            float lo = 1e30f, hi = -1e30f;
            for (const glm::vec3& v : in.supportPoints) {
                float d = v.x * m.x + v.y * m.y + v.z * m.z;
                lo = std::min(lo, d);
                hi = std::max(hi, d);
            }
            if (in.supportPoints.empty()) lo = hi = 0.f;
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
            out.instances.push_back(s);
        };

        std::vector<uint8_t> pinned(cand->size(), 0);
        for (const InstanceOverride& o : L.overrides) {
            if (o.deleted || !o.position || o.id >= cand->size()) continue;
            Attributes a = attributesOf(L, o.id);
            glm::vec3 sc = o.scale ? *o.scale : a.scale;
            grid.insert({o.position->x, o.position->z}, footprintRadius(L, sc, in.assetRadius));
            glm::vec2 c = (*cand)[o.id];
            place(o.id, c, T.normal(c.x, c.y), a, overrideOf(o.id));
            pinned[o.id] = 1;
        }

        // The terrain rules; slope as the normal's y against the cosines of the range.
        const float cosMax = std::cos(glm::radians(L.slope.y)), cosMin = std::cos(glm::radians(L.slope.x));
        auto terrainOk = [&](uint32_t id, glm::vec3& n) {
            glm::vec2 p = (*cand)[id];
            float h = T.height(p.x, p.y);
            if (h < L.altitude.x || h > L.altitude.y) return st.rejectedAltitude++, false;
            n = T.normal(p.x, p.y);
            if (n.y < cosMax || n.y > cosMin) return st.rejectedSlope++, false;
            return true;
        };
        auto maskAt = [&](uint32_t id) {
            glm::vec2 p = (*cand)[id];
            return mask ? std::clamp(sampleMask(*mask, size, p.x, p.y), 0.f, 1.f) : 1.f;
        };
        auto tryPlace = [&](uint32_t id, const glm::vec3& n, const Attributes& a) {
            glm::vec2 p = (*cand)[id];
            int ov = overrideOf(id);
            if (ov >= 0 && L.overrides[size_t(ov)].deleted) return st.deleted++, false;
            float r = footprintRadius(L, ov >= 0 && L.overrides[size_t(ov)].scale ? *L.overrides[size_t(ov)].scale : a.scale,
                                      in.assetRadius);
            if (L.avoidOverlap && grid.overlaps(p, r)) return st.rejectedOverlap++, false;
            grid.insert(p, r);
            place(id, p, n, a, ov);
            return true;
        };

        if (L.count < 0) {
            const double area = double(size) * double(size);
            const double candPer100 = double(cand->size()) / area * 100.0;
            const double prob = candPer100 > 0 ? double(L.density) / candPer100 : 0.0;
            st.saturated = prob > 1.0;
            // Cheapest test first: the density (with the mask) rejects most candidates.
            for (uint32_t id = 0; id < cand->size(); ++id) {
                if (pinned[id]) continue;
                if (double(acceptanceOf(L, id)) >= prob * double(maskAt(id))) {
                    st.rejectedDensity++;
                    continue;
                }
                glm::vec3 n;
                if (!terrainOk(id, n)) continue;
                tryPlace(id, n, attributesOf(L, id));
            }
        } else {
            // Exact count: weighted sampling without replacement (Efraimidis & Spirakis 2006),
            // key = ln(u) / w, largest first; overlap-rejected candidates make room for the next.
            std::vector<std::pair<float, uint32_t>> keys;
            for (uint32_t id = 0; id < cand->size(); ++id) {
                if (pinned[id]) continue;
                float w = maskAt(id);
                glm::vec3 n;
                if (w <= 0.f) {
                    st.rejectedDensity++;
                    continue;
                }
                if (!terrainOk(id, n)) continue;
                float u = std::max(acceptanceOf(L, id), 1e-9f);
                keys.push_back({std::log(u) / w, id});
            }
            std::sort(keys.begin(), keys.end(), [](const auto& a, const auto& b) {
                return a.first != b.first ? a.first > b.first : a.second < b.second;
            });
            size_t placed = size_t(std::count(pinned.begin(), pinned.end(), 1));
            for (const auto& [key, id] : keys) {
                if (placed >= size_t(L.count)) {
                    st.rejectedDensity++;
                    continue;
                }
                glm::vec2 p = (*cand)[id];
                if (tryPlace(id, T.normal(p.x, p.y), attributesOf(L, id))) ++placed;
            }
            st.saturated = placed < size_t(L.count);
        }
        std::sort(out.instances.begin() + std::ptrdiff_t(layerBegin), out.instances.end(),
                  [](const ScatterInstance& a, const ScatterInstance& b) { return a.id < b.id; });
        st.placed = out.instances.size() - layerBegin;
        if (out.instances.size() > kMaxScatterInstances)
            return makeError(layerPath(li) + ": the layers place " + std::to_string(out.instances.size()) +
                             " instances, over the limit of " + std::to_string(kMaxScatterInstances));
    }
    out.instances.shrink_to_fit();
    if (in.cache)  // keep only what the current layers use: memory stays bounded
        std::erase_if(in.cache->candidates, [&](const auto& e) { return std::find(used.begin(), used.end(), e.first) == used.end(); });
    return out;
}

}  // namespace scree
