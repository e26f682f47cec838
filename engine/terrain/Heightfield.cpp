#include "terrain/Heightfield.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "core/Log.h"
#include "core/Noise.h"
#include "core/Progress.h"

namespace scree {

namespace {
#define T(key, type, member, lo, hi, unit, help) \
    Property { key, PropType::type, SCREE_FIELD(TerrainDesc, member), lo, hi, unit, Interp::None, {}, 0, help }
const Property kTerrain[] = {
    T("size", Float, size, 1.f, 100000.f, "m", "Side of the terrain square"),
    T("resolution", Int, resolution, 2.f, float(kMaxTerrainResolution), "posts", "Height posts along each side"),
    T("height", Float, height, 0.f, 10000.f, "m", "From the lowest to the highest possible point"),
    T("seed", UInt, seed, 0.f, 0.f, "", "Another seed, another terrain"),
    T("octaves", Int, octaves, 1.f, 16.f, "", "Noise octaves"),
    T("frequency", Float, frequency, 1e-6f, 100.f, "1/m", "Base noise frequency (cycles per metre)"),
    T("ridged", Float, ridged, 0.f, 1.f, "", "0: fBm hills; 1: ridged multifractal mountains"),
    T("warp", Float, warp, 0.f, 10000.f, "m", "Domain warp amplitude"),
    T("texture_tiling", Float, textureTiling, 1e-4f, 1000.f, "1/m", "Ground texture repeats per metre"),
};
#undef T
const TerrainDesc kTerrainDefaults{};
const PropertyTable kTerrainTable{"terrain", kTerrain, &kTerrainDefaults};
}  // namespace

const PropertyTable& terrainProperties() { return kTerrainTable; }

Heightfield Heightfield::generate(const TerrainDesc& d) {
    Heightfield h;
    h.mRes = std::max(2, d.resolution);
    h.mSize = d.size;
    h.mHeights.resize(size_t(h.mRes) * size_t(h.mRes));
    const float step = d.size / float(h.mRes - 1);
    FractalDesc f{.octaves = d.octaves, .seed = d.seed};
    FractalDesc warpDesc{.octaves = 3, .seed = d.seed ^ 0xA511E9B3u};
    for (int j = 0; j < h.mRes; ++j) {
        if ((j & 31) == 0) reportProgress(0.2f * float(j) / float(h.mRes));  // a worker's job (core/Progress.h)
        for (int i = 0; i < h.mRes; ++i) {
            glm::vec2 p(-0.5f * d.size + float(i) * step, -0.5f * d.size + float(j) * step);
            // Domain warp: offset the lookup by a low-frequency vector noise.
            glm::vec2 q = p * d.frequency * 0.5f;
            glm::vec2 w(fbm2(q, warpDesc), fbm2(q + glm::vec2(5.2f, 1.3f), warpDesc));
            glm::vec2 s = (p + w * d.warp) * d.frequency;
            float base = 0.5f + 0.5f * fbm2(s, f);
            float ridge = ridged2(s * 0.7f, f);
            float v = (1.f - d.ridged) * base + d.ridged * ridge;
            h.mHeights[size_t(j) * size_t(h.mRes) + size_t(i)] = (v - 0.5f) * d.height;
        }
    }
    if (d.erosion.droplets > 0 || d.erosion.thermalIterations > 0) {
        ErosionDesc e = d.erosion;
        e.seed = mixedErosionSeed(d.seed, d.erosion.seed);
        erodeHydraulic(h.mHeights, h.mRes, step, e);
        erodeThermal(h.mHeights, h.mRes, step, e);
    }
    h.updateRange();
    return h;
}

Heightfield Heightfield::fromPosts(int res, float size, std::vector<float> heights) {
    Heightfield h;
    bool finite = std::all_of(heights.begin(), heights.end(), [](float v) { return std::isfinite(v); });
    if (res < 2 || res > kMaxTerrainResolution || heights.size() != size_t(res) * size_t(res) || !(size > 0.f) ||
        !std::isfinite(size) || !finite) {
        SCREE_LOG_ERROR("Heightfield::fromPosts: bad input (res %d, %zu heights, size %g%s); using a flat field", res,
                        heights.size(), double(size), finite ? "" : ", non-finite heights");
        h.mRes = 2;
        h.mSize = size > 0.f && std::isfinite(size) ? size : 1.f;
        h.mHeights.assign(4, 0.f);
    } else {
        h.mRes = res;
        h.mSize = size;
        h.mHeights = std::move(heights);
    }
    h.updateRange();
    return h;
}

void Heightfield::updateRange() {
    auto [lo, hi] = std::minmax_element(mHeights.begin(), mHeights.end());
    mMin = lo == mHeights.end() ? 0.f : *lo;
    mMax = hi == mHeights.end() ? 0.f : *hi;
}

float Heightfield::height(float x, float z) const {
    float fx = std::clamp((x / mSize + 0.5f) * float(mRes - 1), 0.f, float(mRes - 1));
    float fz = std::clamp((z / mSize + 0.5f) * float(mRes - 1), 0.f, float(mRes - 1));
    int i = std::min(int(fx), mRes - 2), j = std::min(int(fz), mRes - 2);
    float u = fx - float(i), v = fz - float(j);
    float a = post(i, j), b = post(i + 1, j), c = post(i, j + 1), e = post(i + 1, j + 1);
    return (a * (1 - u) + b * u) * (1 - v) + (c * (1 - u) + e * u) * v;
}

glm::vec3 Heightfield::normal(float x, float z) const {
    // Central differences one post apart, one-sided at the borders (height() clamps there).
    const float e = spacing(), half = 0.5f * mSize;
    float x0 = std::max(x - e, -half), x1 = std::min(x + e, half);
    float z0 = std::max(z - e, -half), z1 = std::min(z + e, half);
    float gx = x1 > x0 ? (height(x1, z) - height(x0, z)) / (x1 - x0) : 0.f;
    float gz = z1 > z0 ? (height(x, z1) - height(x, z0)) / (z1 - z0) : 0.f;
    return glm::normalize(glm::vec3(-gx, 1.f, -gz));
}

float Heightfield::slopeDegrees(float x, float z) const {
    return std::acos(std::clamp(normal(x, z).y, -1.f, 1.f)) * 57.2957795f;
}

TriMesh Heightfield::buildMesh(float tiling) const {
    TriMesh m;
    m.vertices.resize(size_t(mRes) * size_t(mRes));
    const float step = spacing();
    for (int j = 0; j < mRes; ++j)
        for (int i = 0; i < mRes; ++i) {
            float x = -0.5f * mSize + float(i) * step, z = -0.5f * mSize + float(j) * step;
            Vertex& v = m.vertices[size_t(j) * size_t(mRes) + size_t(i)];
            v.position = {x, post(i, j), z};
            float hl = post(std::max(i - 1, 0), j), hr = post(std::min(i + 1, mRes - 1), j);
            float hd = post(i, std::max(j - 1, 0)), hu = post(i, std::min(j + 1, mRes - 1));
            glm::vec3 n = glm::normalize(glm::vec3(-(hr - hl), 2.f * step, -(hu - hd)));
            v.normal = n;
            glm::vec3 t(1.f, (hr - hl) / (2.f * step), 0.f);  // dP/dx along the surface
            t = glm::normalize(t - n * glm::dot(n, t));
            // uv = (x, z) * tiling: dP/dv points along +Z, and cross(n, t) is +Z-ish when n is up
            // (Y up, right-handed: cross(Y, X) = -Z), so the bitangent sign is -1.
            v.tangent = glm::vec4(t, -1.f);
            v.uv = glm::vec2(x, z) * tiling;
        }
    for (int j = 0; j + 1 < mRes; ++j)
        for (int i = 0; i + 1 < mRes; ++i) {
            uint32_t a = uint32_t(j * mRes + i), b = a + 1, c = a + uint32_t(mRes), e = c + 1;
            // Counter-clockwise seen from above (+Y): a(x,z) -> c(x,z+1) -> b(x+1,z).
            m.indices.insert(m.indices.end(), {a, c, b, b, c, e});
        }
    m.computeBounds();
    return m;
}

}  // namespace scree
