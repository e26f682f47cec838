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

// [SECTION] Tables
namespace {
const EnumName kRotations[] = {{"yaw", int(RotationMode::Yaw)}, {"random", int(RotationMode::Random)}};
const EnumName kPoisson[] = {{"sweep", int(PoissonMode::Sweep)}, {"tiles", int(PoissonMode::Tiles)}};
static_assert(sizeof(RotationMode) == sizeof(int) && sizeof(PoissonMode) == sizeof(int));  // Enum properties store the int

#define L(key, type, member, lo, hi, unit, flags, help) \
    Property { key, PropType::type, SCREE_FIELD(ScatterLayer, member), lo, hi, unit, Interp::None, {}, flags, help }
#define LE(key, member, names, help) \
    Property { key, PropType::Enum, SCREE_FIELD(ScatterLayer, member), 0.f, 0.f, "", Interp::None, names, 0, help }
const Property kLayer[] = {
    L("id", UInt, id, 0.f, 0.f, "", 0, "Stable id (what addresses, tracks and the editor name)"),
    L("name", String, name, 0.f, 0.f, "", prop::kRequired, "Unique in the scene"),
    L("asset", String, asset, 0.f, 0.f, "", 0, "The asset placed"),
    L("seed", UInt, seed, 0.f, 0.f, "", 0, "Another seed, another layout; no other layer changes"),
    L("count", Int, count, 0.f, float(kMaxScatterInstances), "", 0, "An exact number of instances (instead of a density)"),
    L("density", Float, density, 0.f, 1e6f, "1/100 m²", 0, "Instances per 100 m² where the mask is 1"),
    L("density_mask", Path, densityMask, 0.f, 0.f, "", prop::kSkipIfEmpty, "Grey image over the terrain square; multiplies the density"),
    L("spacing", Float, spacing, 1e-3f, 1e4f, "m", 0, "Minimum distance between this layer's instances"),
    L("slope", Range, slope, 0.f, 90.f, "deg", 0, "Allowed terrain slope"),
    L("altitude", Range, altitude, -1e6f, 1e6f, "m", 0, "Allowed terrain height"),
    L("scale", Range, scale, 1e-3f, 1e3f, "", 0, "Uniform scale range"),
    L("scale_jitter", ScalarOrVec3, scaleJitter, 0.f, 0.95f, "", 0, "Extra per-axis scale factor 1 +- this"),
    L("align", Float, align, 0.f, 1.f, "", 0, "0: up is world +Y; 1: up is the terrain normal"),
    LE("rotation", rotation, kRotations, "yaw: a turn about the up axis; random: any orientation"),
    L("sink", Float, sink, 0.f, 1.f, "", 0, "Share of the instance's height pushed into the ground"),
    L("avoid_overlap", Bool, avoidOverlap, 0.f, 0.f, "", 0, "No footprint overlaps one placed before"),
    LE("poisson", poisson, kPoisson, "Candidate generator: tiles (parallel) or sweep (scenes up to version 3)"),
};
#undef L
#undef LE
const ScatterLayer kLayerDefaults{};
const PropertyTable kLayerTable{"layer", kLayer, &kLayerDefaults};

#define O(key, type, member, lo, hi, flags, unit, help) \
    Property { key, PropType::type, SCREE_FIELD(InstanceOverride, member), lo, hi, unit, Interp::Linear, {}, flags, help }
const Property kOverride[] = {
    Property{"id", PropType::UInt, SCREE_FIELD(InstanceOverride, id), 0.f, 0.f, "", Interp::None, {}, prop::kRequired, "The instance (candidate id)"},
    Property{"deleted", PropType::Bool, SCREE_FIELD(InstanceOverride, deleted), 0.f, 0.f, "", Interp::None, {}, prop::kSkipIfDefault,
             "Removed; regeneration keeps it removed"},
    Property{"painted", PropType::Bool, SCREE_FIELD(InstanceOverride, painted), 0.f, 0.f, "", Interp::None, {}, prop::kSkipIfDefault,
             "Painted: placed whatever the density; the other rules still hold"},
    Property{"ignore_rules", PropType::Bool, SCREE_FIELD(InstanceOverride, ignoreRules), 0.f, 0.f, "", Interp::None, {}, prop::kSkipIfDefault,
             "Painted with the rules off: no slope, altitude or overlap test"},
    O("position", OptVec3, position, -1e6f, 1e6f, prop::kSkipIfEmpty, "m", "World position (the instance is then pinned)"),
    O("rotation", OptVec3, rotation, -36000.f, 36000.f, prop::kSkipIfEmpty, "deg", "Degrees about X, then Y, then Z"),
    O("scale", OptVec3, scale, 1e-4f, 1e4f, prop::kSkipIfEmpty | prop::kScalarOk, "", "Scale (a number or per axis)"),
};
#undef O
const InstanceOverride kOverrideDefaults{};
const PropertyTable kOverrideTable{"override", kOverride, &kOverrideDefaults};
}  // namespace

const PropertyTable& layerProperties() { return kLayerTable; }
const PropertyTable& overrideProperties() { return kOverrideTable; }

bool isPlacementProperty(const Property& p) {
    const std::string_view n = p.name;
    return !(n == "id" || n == "name" || n == "asset");
}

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
namespace {

// The background grid of Bridson's algorithm: cells of r/sqrt(2), at most one point each; a cell
// stores the point itself (x = +inf: empty), which saves an indirection per test, the hot loop.
class PoissonGrid {
public:
    PoissonGrid(float size, float r) : half(0.5f * size), cell(r / std::sqrt(2.f)), r2(r * r) {
        n = std::max(1, int(std::ceil(size / cell)));
        invCell = 1.f / cell;
        cells.assign(size_t(n) * size_t(n), glm::vec2(INFINITY, 0.f));
    }
    int cellIndex(float v) const { return std::clamp(int((v + half) * invCell), 0, n - 1); }
    bool occupied(int x, int y, glm::vec2 p) const {
        glm::vec2 d = cells[size_t(y) * size_t(n) + size_t(x)] - p;
        return d.x * d.x + d.y * d.y < r2;  // false for an empty cell (inf)
    }
    // Any point within r of p lies in the 5x5 cells around p's cell (corners excluded). The 3x3
    // core, where a conflict is most likely, is tested first; failures are the common case.
    bool fits(glm::vec2 p) const {
        if (p.x < -half || p.x >= half || p.y < -half || p.y >= half) return false;
        int cx = cellIndex(p.x), cy = cellIndex(p.y);
        if (occupied(cx, cy, p)) return false;  // the likeliest conflict, one load
        if (cx >= 2 && cy >= 2 && cx < n - 2 && cy < n - 2) {
            // Branch-free over the 5x5 block (the corners are further than r, harmless). This
            // loop is ~40% of the time: about 0.6 us per point on this machine's EPYC core.
            float m = r2;
            for (int y = cy - 2; y <= cy + 2; ++y) {
                const glm::vec2* row = &cells[size_t(y) * size_t(n) + size_t(cx - 2)];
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
    }
    void set(glm::vec2 p) { cells[size_t(cellIndex(p.y)) * size_t(n) + size_t(cellIndex(p.x))] = p; }

    float half, cell, r2, invCell;
    int n;
    std::vector<glm::vec2> cells;
};

Status checkPoisson(float size, float r, double& expected) {
    if (!(size > 0.f) || !std::isfinite(size)) return makeError("poisson disk: size must be positive");
    if (!(r > 0.f) || !std::isfinite(r)) return makeError("poisson disk: spacing must be positive");
    // A maximal Poisson-disk set holds about 0.7 / r² points per unit area.
    expected = 0.7 * double(size) * double(size) / (double(r) * double(r));
    if (expected > double(kMaxScatterCandidates))
        return makeError("spacing " + std::to_string(r) + " m over a " + std::to_string(int(size)) + " m square needs about " +
                         std::to_string(size_t(expected)) + " candidates, over the limit of " +
                         std::to_string(kMaxScatterCandidates) + "; raise the spacing");
    return okStatus();
}

// One front over the whole square (the layouts of scenes up to version 3).
std::vector<glm::vec2> poissonSweep(float size, float r, uint32_t seed, int k, double expected) {
    PoissonGrid grid(size, r);
    const int n = grid.n;
    const float half = grid.half, cell = grid.cell;
    std::vector<glm::vec2> pts;
    pts.reserve(size_t(expected * 1.1) + 16);
    // Active points are taken from the lowest grid row that has one (a bucket per row) rather than
    // at random: the result is as valid a maximal Poisson-disk set, but the front sweeps the square
    // row by row, so the grid rows it tests stay in cache (random picks missed the cache on large
    // squares and took 3x longer).
    std::vector<std::vector<uint32_t>> buckets(static_cast<size_t>(n));
    int minRow = n;
    Rng rng(seed, 0x9015501DDull);
    const float dist = r * 1.0001f;
    const float stepAngle = 6.28318531f / float(k);
    const float cs = std::cos(stepAngle), sn = std::sin(stepAngle);
    auto add = [&](glm::vec2 p) {
        int row = grid.cellIndex(p.y);
        grid.set(p);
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
            if (grid.fits(c)) add(c);
            dir = glm::vec2(dir.x * cs - dir.y * sn, dir.x * sn + dir.y * cs);
        }
    }
    return pts;
}

// Tiles of kTileCells² grid cells, filled in four passes (a 2x2 colouring: tiles of one pass
// never touch, not even at a corner), the tiles of a pass in parallel. A tile's points stay in
// the tile and are tested against the grid, where the tiles of earlier passes are complete and
// those of later passes empty, so the result does not depend on which thread fills which tile or
// when. Each tile has its own generator; within a tile, a sweep over its cells starts a front
// wherever a cell can still take a point, so the set is maximal. Candidate ids: tile by tile in
// row-major order, then in the order the tile made them.
constexpr int kTileCells = 32;

std::vector<glm::vec2> poissonTiles(float size, float r, uint32_t seed, int k, double expected) {
    PoissonGrid grid(size, r);
    const int n = grid.n, tiles = (n + kTileCells - 1) / kTileCells;
    const float half = grid.half, cell = grid.cell;
    const float dist = r * 1.0001f;
    const float stepAngle = 6.28318531f / float(k);
    const float cs = std::cos(stepAngle), sn = std::sin(stepAngle);
    std::vector<std::vector<glm::vec2>> perTile(size_t(tiles) * size_t(tiles));
    auto fillTile = [&](int tx, int ty) {
        std::vector<glm::vec2>& pts = perTile[size_t(ty) * size_t(tiles) + size_t(tx)];
        pts.reserve(size_t(expected / (double(tiles) * tiles) * 1.2) + 8);
        Rng rng(splitmix64((uint64_t(seed) << 32) ^ uint64_t(ty * tiles + tx)), 0x711E5EEDull);
        const int cx0 = tx * kTileCells, cy0 = ty * kTileCells;
        const int cx1 = std::min(n, cx0 + kTileCells), cy1 = std::min(n, cy0 + kTileCells);
        // A point belongs to the tile that holds its grid cell. Membership is decided by the same
        // cellIndex() that set() writes with, never by comparing world coordinates with the
        // tile's edges: on a kilometre square the two roundings disagree for points on an edge,
        // and a point then landed in a row outside its tile's buckets (a crash at 10^6).
        auto inside = [&](glm::vec2 p) {
            const int ix = grid.cellIndex(p.x), iy = grid.cellIndex(p.y);
            return ix >= cx0 && ix < cx1 && iy >= cy0 && iy < cy1;
        };
        std::vector<std::vector<uint32_t>> buckets(size_t(cy1 - cy0));
        int minRow = cy1 - cy0;
        auto add = [&](glm::vec2 p) {
            const int row = grid.cellIndex(p.y) - cy0;
            grid.set(p);
            buckets[size_t(row)].push_back(uint32_t(pts.size()));
            minRow = std::min(minRow, row);
            pts.push_back(p);
        };
        auto front = [&] {
            while (true) {
                while (minRow < cy1 - cy0 && buckets[size_t(minRow)].empty()) ++minRow;
                if (minRow >= cy1 - cy0) return;
                std::vector<uint32_t>& bucket = buckets[size_t(minRow)];
                const uint32_t current = bucket.back();
                bucket.pop_back();
                const glm::vec2 p = pts[current];
                float a = rng.uniform(0.f, 6.28318531f);
                glm::vec2 dir(std::cos(a), std::sin(a));
                for (int j = 0; j < k; ++j) {
                    glm::vec2 c = p + dir * dist;
                    if (inside(c) && grid.fits(c)) add(c);
                    dir = glm::vec2(dir.x * cs - dir.y * sn, dir.x * sn + dir.y * cs);
                }
            }
        };
        for (int cy = cy0; cy < cy1; ++cy)
            for (int cx = cx0; cx < cx1; ++cx) {
                if (grid.cells[size_t(cy) * size_t(n) + size_t(cx)].x != INFINITY) continue;
                for (int attempt = 0; attempt < 4; ++attempt) {
                    glm::vec2 p(-half + (float(cx) + rng.uniform()) * cell, -half + (float(cy) + rng.uniform()) * cell);
                    if (!inside(p) || !grid.fits(p)) continue;
                    add(p);
                    front();
                    break;
                }
            }
    };
    for (int pass = 0; pass < 4; ++pass) {
        const int ox = pass & 1, oy = pass >> 1;
        const int across = (tiles - ox + 1) / 2, down = (tiles - oy + 1) / 2;
        tbb::parallel_for(tbb::blocked_range<int>(0, across * down), [&](const tbb::blocked_range<int>& range) {
            for (int t = range.begin(); t != range.end(); ++t) fillTile(ox + 2 * (t % across), oy + 2 * (t / across));
        });
    }
    std::vector<glm::vec2> pts;
    size_t total = 0;
    for (const auto& t : perTile) total += t.size();
    pts.reserve(total);
    for (const auto& t : perTile) pts.insert(pts.end(), t.begin(), t.end());
    return pts;
}

}  // namespace

Result<std::vector<glm::vec2>> poissonDisk(float size, float r, uint32_t seed, PoissonMode mode, int k) {
    double expected = 0;
    if (Status s = checkPoisson(size, r, expected); !s) return s.takeError();
    return mode == PoissonMode::Sweep ? poissonSweep(size, r, seed, k, expected) : poissonTiles(size, r, seed, k, expected);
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
        const float r = footprintRadius(L, sc, in.assetRadius);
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
                radius[i] = footprintRadius(L, o && o->scale ? *o->scale : attrs[i].scale, in.assetRadius);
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
float candidateFootprint(const ScatterLayer& layer, uint32_t id, float assetRadius) {
    const InstanceOverride* o = layer.findOverride(id);
    return footprintRadius(layer, o && o->scale ? *o->scale : attributesOf(layer, id).scale, assetRadius);
}

namespace {

// The footprint grid's cell: about the diameter of the smallest instance, bounded to 2048² cells.
// (Its size changes only how fast the no-overlap test runs, never its answer.)
FootprintGrid makeGrid(const std::vector<ScatterLayer>& layers, const ScatterInput& in) {
    float minRadius = 1e30f;
    for (const ScatterLayer& L : layers) {
        float smin = L.scale.x * (1.f - std::max({L.scaleJitter.x, L.scaleJitter.z, 0.f}));
        minRadius = std::min(minRadius, in.assetRadius * std::max(smin, 1e-3f));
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
