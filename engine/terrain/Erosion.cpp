#include "terrain/Erosion.h"

#include "core/Progress.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "core/Log.h"
#include "core/Progress.h"
#include "core/Rng.h"

// Units: the droplet walks in post units (one post per step); heights stay in metres. Slopes are
// dh / spacing, so the capacity and the speed see the same numbers whatever the grid spacing:
// scaling size and height by k scales every height change by k (up to rounding).
//
// Measured (g++ 12 -O2, one core of the 2-core dev VM, 513² generate() terrains of 64 m / 2 m,
// 256 m / 22 m and 1 km / 110 m of relief, default desc): 100k droplets 0.32-0.38 s; 50 thermal
// iterations 0.23-0.55 s (the time grows with the area steeper than the talus angle).

namespace scree {

namespace {
#define E(key, type, member, lo, hi, unit, help) \
    Property { key, PropType::type, SCREE_FIELD(ErosionDesc, member), lo, hi, unit, Interp::None, {}, 0, help }
const Property kErosion[] = {
    E("droplets", Int, droplets, 0.f, 20000000.f, "", "Simulated rain droplets (hydraulic erosion; 0: off)"),
    E("max_steps", Int, maxSteps, 1.f, 4096.f, "posts", "Lifetime of a droplet"),
    E("inertia", Float, inertia, 0.f, 1.f, "", "0: follows the slope exactly; 1: keeps its direction"),
    E("capacity", Float, capacity, 0.f, 1000.f, "", "Sediment capacity factor"),
    E("min_slope", Float, minSlope, 0.f, 10.f, "", "Lower bound of the slope in the capacity"),
    E("erode_rate", Float, erodeRate, 0.f, 1.f, "", "Share of the free capacity taken per step"),
    E("deposit_rate", Float, depositRate, 0.f, 1.f, "", "Share of the surplus sediment dropped per step"),
    E("evaporation", Float, evaporation, 0.f, 1.f, "", "Share of water lost per step"),
    E("gravity", Float, gravity, 0.f, 1000.f, "", "Acceleration down the slope"),
    E("radius", Int, radius, 1.f, 16.f, "posts", "Erosion brush radius"),
    E("thermal_iterations", Int, thermalIterations, 0.f, 10000.f, "", "Thermal erosion passes (0: off)"),
    E("talus", Float, talusDegrees, 0.f, 89.f, "deg", "Angle of repose"),
    E("thermal_rate", Float, thermalRate, 0.f, 1.f, "", "Share of the excess that slumps per pass"),
    E("seed", UInt, seed, 0.f, 0.f, "", "Where the droplets fall (mixed with the terrain's seed)"),
};
#undef E
const ErosionDesc kErosionDefaults{};
const PropertyTable kErosionTable{"erosion", kErosion, &kErosionDefaults};
}  // namespace

const PropertyTable& erosionProperties() { return kErosionTable; }

namespace {

struct BrushTap {
    int di, dj;
    float weight;
};

// Weights 1 - d / radius inside the radius, normalised to sum 1 (as in Beyer: the erosion is spread
// so a droplet digs a smooth channel, not a one-post hole).
std::vector<BrushTap> makeBrush(int radius) {
    std::vector<BrushTap> taps;
    float sum = 0.f;
    for (int dj = -radius; dj <= radius; ++dj)
        for (int di = -radius; di <= radius; ++di) {
            float w = 1.f - std::sqrt(float(di * di + dj * dj)) / float(radius);
            if (w <= 0.f) continue;
            taps.push_back({di, dj, w});
            sum += w;
        }
    for (BrushTap& t : taps) t.weight /= sum;
    return taps;
}

bool checkGrid(const char* fn, const std::vector<float>& heights, int res, float spacing) {
    if (res < 2 || heights.size() != size_t(res) * size_t(res) || !(spacing > 0.f) || !std::isfinite(spacing)) {
        SCREE_LOG_ERROR("%s: bad grid (res %d, %zu heights, spacing %g); nothing done", fn, res, heights.size(),
                        double(spacing));
        return false;
    }
    return true;
}

}  // namespace

uint32_t mixedErosionSeed(uint32_t terrainSeed, uint32_t erosionSeed) {
    return uint32_t(splitmix64(uint64_t(terrainSeed) << 32 | erosionSeed) >> 32);
}

void erodeHydraulic(std::vector<float>& h, int res, float spacing, const ErosionDesc& d) {
    if (d.droplets <= 0 || d.maxSteps <= 0) return;
    if (!checkGrid("erodeHydraulic", h, res, spacing)) return;

    const int radius = std::clamp(d.radius, 1, std::max(1, (res - 1) / 2));
    const std::vector<BrushTap> brush = makeBrush(radius);
    std::vector<std::ptrdiff_t> tapOffset(brush.size());
    for (size_t t = 0; t < brush.size(); ++t) tapOffset[t] = std::ptrdiff_t(brush[t].dj) * res + brush[t].di;

    // Erosion never digs below the original minimum and deposition never builds above the
    // original maximum: a droplet cannot make new extremes, only move material between them.
    const auto [loIt, hiIt] = std::minmax_element(h.begin(), h.end());
    const float lo = *loIt, hi = *hiIt;

    const float inertia = std::clamp(d.inertia, 0.f, 1.f);
    const float capacity = std::max(0.f, d.capacity), minSlope = std::max(0.f, d.minSlope);
    const float erodeRate = std::clamp(d.erodeRate, 0.f, 1.f), depositRate = std::clamp(d.depositRate, 0.f, 1.f);
    const float keepWater = 1.f - std::clamp(d.evaporation, 0.f, 1.f);
    const float gravity = std::max(0.f, d.gravity);
    const float invSpacing = 1.f / spacing;
    const float maxPos = float(res - 1);
    float* H = h.data();

    Rng rng(d.seed, 0x4879647261756C69ull);  // own stream: "Hydrauli"
    for (int drop = 0; drop < d.droplets; ++drop) {
        // A worker thread's job (core/Progress.h) sees 0.2..0.9 of the terrain build here.
        if ((drop & 4095) == 0 && reportProgress(0.2f + 0.7f * float(drop) / float(d.droplets))) return;
        float x = rng.uniform() * maxPos, y = rng.uniform() * maxPos;
        float dirX = 0.f, dirY = 0.f, speed = 1.f, water = 1.f, sediment = 0.f;
        for (int step = 0; step < d.maxSteps; ++step) {
            const int i = int(x), j = int(y);
            const float u = x - float(i), v = y - float(j);
            const size_t c = size_t(j) * size_t(res) + size_t(i);
            const float a = H[c], b = H[c + 1], e = H[c + size_t(res)], f = H[c + size_t(res) + 1];
            const float hOld = (a * (1 - u) + b * u) * (1 - v) + (e * (1 - u) + f * u) * v;
            const float gx = ((b - a) * (1 - v) + (f - e) * v) * invSpacing;  // slope, metres per metre
            const float gy = ((e - a) * (1 - u) + (f - b) * u) * invSpacing;

            dirX = dirX * inertia - gx * (1 - inertia);
            dirY = dirY * inertia - gy * (1 - inertia);
            const float len = std::sqrt(dirX * dirX + dirY * dirY);
            if (!(len > 1e-20f)) break;  // a flat spot: the droplet soaks in
            dirX /= len;
            dirY /= len;
            const float nx = x + dirX, ny = y + dirY;
            if (!(nx >= 0.f && ny >= 0.f && nx < maxPos && ny < maxPos)) break;  // runs off the map, sediment too

            const int ni = int(nx), nj = int(ny);
            const float nu = nx - float(ni), nv = ny - float(nj);
            const size_t nc = size_t(nj) * size_t(res) + size_t(ni);
            const float hNew = (H[nc] * (1 - nu) + H[nc + 1] * nu) * (1 - nv) +
                               (H[nc + size_t(res)] * (1 - nu) + H[nc + size_t(res) + 1] * nu) * nv;
            const float dh = hNew - hOld;  // metres, negative downhill

            const float carry = std::max(-dh * invSpacing, minSlope) * speed * water * capacity * spacing;
            if (dh > 0.f || sediment > carry) {
                // Climbing: fill the pit behind up to the new height if it can; otherwise drop a
                // share of the surplus. Bilinear onto the cell's four posts, so mass is kept.
                const float amount = dh > 0.f ? std::min(dh, sediment) : (sediment - carry) * depositRate;
                const size_t idx[4] = {c, c + 1, c + size_t(res), c + size_t(res) + 1};
                const float w[4] = {(1 - u) * (1 - v), u * (1 - v), (1 - u) * v, u * v};
                for (int k = 0; k < 4; ++k) {
                    const float add = std::max(0.f, std::min(amount * w[k], hi - H[idx[k]]));
                    H[idx[k]] += add;
                    sediment -= add;
                }
                sediment = std::max(sediment, 0.f);
            } else {
                // Never take more than the drop to the next position, or the droplet digs a pit.
                const float amount = std::min((carry - sediment) * erodeRate, -dh);
                const int ci = int(x + 0.5f), cj = int(y + 0.5f);  // nearest post: no bias toward -X/-Z
                const size_t centre = size_t(cj) * size_t(res) + size_t(ci);
                if (ci >= radius && cj >= radius && ci < res - radius && cj < res - radius) {
                    for (size_t t = 0; t < brush.size(); ++t) {
                        float& p = H[std::ptrdiff_t(centre) + tapOffset[t]];
                        const float take = std::max(0.f, std::min(amount * brush[t].weight, p - lo));
                        p -= take;
                        sediment += take;
                    }
                } else {  // near the edge: renormalise over the taps inside the map
                    float sum = 0.f;
                    for (const BrushTap& t : brush) {
                        const int pi = ci + t.di, pj = cj + t.dj;
                        if (pi >= 0 && pj >= 0 && pi < res && pj < res) sum += t.weight;
                    }
                    for (const BrushTap& t : brush) {
                        const int pi = ci + t.di, pj = cj + t.dj;
                        if (pi < 0 || pj < 0 || pi >= res || pj >= res) continue;
                        float& p = H[size_t(pj) * size_t(res) + size_t(pi)];
                        const float take = std::max(0.f, std::min(amount * t.weight / sum, p - lo));
                        p -= take;
                        sediment += take;
                    }
                }
            }
            // Falling by one spacing adds `gravity` to speed²; climbing takes it away.
            speed = std::sqrt(std::max(0.f, speed * speed - dh * invSpacing * gravity));
            water *= keepWater;
            x = nx;
            y = ny;
        }
    }
}

void erodeThermal(std::vector<float>& h, int res, float spacing, const ErosionDesc& d) {
    if (d.thermalIterations <= 0) return;
    if (!checkGrid("erodeThermal", h, res, spacing)) return;

    const float rate = std::clamp(d.thermalRate, 0.f, 1.f);
    const float talus = std::tan(std::clamp(d.talusDegrees, 0.f, 89.f) * 0.017453292f);
    const float straight = talus * spacing, diagonal = talus * spacing * 1.41421356f;
    constexpr int kDi[8] = {-1, 0, 1, -1, 1, -1, 0, 1}, kDj[8] = {-1, -1, -1, 0, 0, 1, 1, 1};
    // The largest stable height difference to each neighbour, metres.
    const float threshold[8] = {diagonal, straight, diagonal, straight, straight, diagonal, straight, diagonal};
    std::ptrdiff_t offset[8];
    for (int k = 0; k < 8; ++k) offset[k] = std::ptrdiff_t(kDj[k]) * res + kDi[k];

    // Olsen 2004 ("Realtime procedural terrain generation"): a post above the talus slope gives
    // half its largest excess (times the rate), shared among its lower neighbours by excess.
    // Jacobi steps: every transfer of an iteration is computed from the same heights, so the
    // result does not depend on the visiting order, and each amount leaves one post and reaches
    // another (mass kept up to rounding). Jacobi alone would overshoot in pits (eight givers fill a
    // hole at once and raise a spike), so a post's inflow is also capped at half its largest
    // deficit, scaling down what each giver sends it. With both caps no post rises above a
    // giver or sinks below a receiver: heights stay within the original range.
    const size_t n = h.size();
    std::vector<float> give(n), inflow(n), scale(n), next(n);
    const float* H = h.data();
    // Calls f(k, neighbour index) for the in-map neighbours of post (i, j); the bounds checks
    // only on the border rows and columns.
    auto forNeighbours = [&](int i, int j, auto&& f) {
        const size_t c = size_t(j) * size_t(res) + size_t(i);
        if (i > 0 && j > 0 && i < res - 1 && j < res - 1) {
            for (int k = 0; k < 8; ++k) f(k, size_t(std::ptrdiff_t(c) + offset[k]));
        } else {
            for (int k = 0; k < 8; ++k) {
                const int pi = i + kDi[k], pj = j + kDj[k];
                if (pi >= 0 && pj >= 0 && pi < res && pj < res) f(k, size_t(std::ptrdiff_t(c) + offset[k]));
            }
        }
    };
    for (int it = 0; it < d.thermalIterations; ++it) {
        if (reportProgress(0.9f + 0.1f * float(it) / float(d.thermalIterations))) return;
        // Pass 1: each post's outflow per metre of excess (`give`), what each post would
        // receive, and from that the scale of its inflow (`scale`, here its cap first).
        std::fill(inflow.begin(), inflow.end(), 0.f);
        bool moved = false;
        for (int j = 0; j < res; ++j)
            for (int i = 0; i < res; ++i) {
                const size_t c = size_t(j) * size_t(res) + size_t(i);
                const float hc = H[c];
                float total = 0.f, largestOut = 0.f, largestIn = 0.f;
                forNeighbours(i, j, [&](int k, size_t nb) {
                    const float diff = hc - H[nb];
                    largestIn = std::max(largestIn, -diff - threshold[k]);
                    const float e = diff - threshold[k];
                    if (e > 0.f) total += e, largestOut = std::max(largestOut, e);
                });
                scale[c] = 0.5f * rate * largestIn;
                give[c] = total > 0.f ? 0.5f * rate * largestOut / total : 0.f;
                if (total <= 0.f) continue;
                moved = true;
                const float g = give[c];
                forNeighbours(i, j, [&](int k, size_t nb) {
                    const float e = hc - H[nb] - threshold[k];
                    if (e > 0.f) inflow[nb] += g * e;
                });
            }
        if (!moved) break;
        for (size_t k = 0; k < n; ++k) scale[k] = inflow[k] > scale[k] ? scale[k] / inflow[k] : 1.f;
        // Pass 2: the transfers, each scaled by its receiver's cap.
        std::copy(h.begin(), h.end(), next.begin());
        for (int j = 0; j < res; ++j)
            for (int i = 0; i < res; ++i) {
                const size_t c = size_t(j) * size_t(res) + size_t(i);
                const float g = give[c];
                if (g <= 0.f) continue;
                const float hc = H[c];
                float out = 0.f;
                forNeighbours(i, j, [&](int k, size_t nb) {
                    const float e = hc - H[nb] - threshold[k];
                    if (e <= 0.f) return;
                    const float m = g * e * scale[nb];
                    next[nb] += m;
                    out += m;
                });
                next[c] -= out;
            }
        h.swap(next);
        H = h.data();
    }
}

}  // namespace scree
