#include "Textures.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <glm/geometric.hpp>

#include "core/Noise.h"
#include "core/Rng.h"

namespace scree {
namespace {

float sat(float x) { return std::clamp(x, 0.f, 1.f); }
glm::vec3 mix(glm::vec3 a, glm::vec3 b, float t) { return a + (b - a) * t; }

void putSrgb(Image& img, int x, int y, glm::vec3 linear) {
    float* p = img.at(x, y);
    p[0] = linearToSrgb(linear.x);
    p[1] = linearToSrgb(linear.y);
    p[2] = linearToSrgb(linear.z);
}
void putNormal(Image& img, int x, int y, glm::vec3 n) {
    n = glm::normalize(n);
    float* p = img.at(x, y);
    p[0] = n.x * 0.5f + 0.5f;
    p[1] = n.y * 0.5f + 0.5f;
    p[2] = n.z * 0.5f + 0.5f;
}

// A tangent-space normal map from a periodic height function h(u, v) on [0,1)^2 (texel units
// for the finite differences; `strength` scales the slopes). +Y (green) is +v, OpenGL style.
Image normalFromHeight(int size, const std::function<float(float, float)>& h, float strength) {
    std::vector<float> hs(size_t(size) * size_t(size));
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) hs[size_t(y) * size_t(size) + size_t(x)] = h((x + 0.5f) / size, 1.f - (y + 0.5f) / size);
    auto H = [&](int x, int y) { return hs[size_t((y + size) % size) * size_t(size) + size_t((x + size) % size)]; };
    Image n(size, size, 3);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            float du = (H(x + 1, y) - H(x - 1, y)) * 0.5f * size;
            float dv = (H(x, y - 1) - H(x, y + 1)) * 0.5f * size;  // image y grows downwards, v upwards
            putNormal(n, x, y, glm::vec3(-du * strength, -dv * strength, 1.f));
        }
    return n;
}

// Sparse rounded stones on a periodic grid of `cells` x `cells`: about `density` of the cells
// hold one stone (a dome of random radius at a random spot). Tiles exactly.
float stones(float u, float v, int cells, float density, uint32_t seed) {
    float x = u * float(cells), y = v * float(cells);
    int cx = int(std::floor(x)), cy = int(std::floor(y));
    float h = 0.f;
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
            int gx = cx + dx, gy = cy + dy;
            uint32_t wx = uint32_t(((gx % cells) + cells) % cells), wy = uint32_t(((gy % cells) + cells) % cells);
            Rng r(seed, (uint64_t(wx) << 32) | wy);
            if (r.uniform() > density) continue;
            float px = float(gx) + r.uniform(0.2f, 0.8f), py = float(gy) + r.uniform(0.2f, 0.8f);
            float radius = r.uniform(0.25f, 0.5f), height = r.uniform(0.5f, 1.f);
            float d = std::hypot(px - x, (py - y) * r.uniform(0.7f, 1.3f)) / radius;
            if (d < 1.f) h = std::max(h, height * std::sqrt(1.f - d * d));
        }
    return h;
}

}  // namespace

RockMaps makeRockMaps(const UvRaster& r, const Image& cavity, uint32_t seed) {
    RockMaps m{Image(r.width, r.height, 3), Image(r.width, r.height, 1), Image(r.width, r.height, 3)};
    // Height field on the surface for the normal map: ridged cracks plus fine grain.
    auto height = [&](glm::vec3 p) {
        float cracks = ridged3(p * 3.5f, {.octaves = 4, .seed = seed + 1});
        float grain = fbm3(p * 22.f, {.octaves = 3, .seed = seed + 2});
        return 0.028f * cracks + 0.004f * grain;
    };
    const glm::vec3 stoneA(0.085f, 0.08f, 0.072f), stoneB(0.24f, 0.22f, 0.19f), lichen(0.16f, 0.16f, 0.07f);
    for (int y = 0; y < r.height; ++y)
        for (int x = 0; x < r.width; ++x) {
            size_t i = r.index(x, y);
            if (!r.covered[i]) continue;
            glm::vec3 p = r.position[i], N = r.normal[i];
            glm::vec3 T = glm::vec3(r.tangent[i]);
            glm::vec3 B = glm::cross(N, T) * r.tangent[i].w;
            float cav = cavity.at(x, y)[0];
            // Colour: large blotches, sedimentary bands, dark specks, lichen patches; crevices dirtier.
            float blotch = 0.5f + 0.5f * fbm3(p * 1.8f, {.octaves = 4, .seed = seed + 3});
            float bands = 0.5f + 0.5f * std::sin((p.y + 0.15f * fbm3(p * 2.f, {.seed = seed + 4})) * 26.f);
            float speck = sat((fbm3(p * 40.f, {.octaves = 2, .seed = seed + 5}) - 0.35f) * 4.f);
            float lich = sat((fbm3(p * 3.f, {.octaves = 4, .seed = seed + 6}) - 0.25f) * 3.f);
            float crack = ridged3(p * 3.5f, {.octaves = 4, .seed = seed + 1});
            glm::vec3 c = mix(stoneA, stoneB, sat((blotch - 0.5f) * 1.6f + 0.5f + (bands - 0.5f) * 0.3f));
            c *= 0.75f + 0.5f * sat(crack);
            c = mix(c, lichen, lich * 0.5f);
            c *= 1.f - 0.45f * speck;
            c *= 1.f - 0.55f * sat((cav - 0.5f) * 2.f);
            c *= 1.f + 0.15f * sat((0.5f - cav) * 2.f);  // worn edges are lighter
            putSrgb(m.diffuse, x, y, c);
            m.specular.at(x, y)[0] = sat(0.45f + 0.35f * fbm3(p * 12.f, {.seed = seed + 7}) - 0.4f * sat(cav - 0.5f));
            // Normal: gradient of the height on the surface, expressed in the tangent frame.
            const float e = 0.004f;
            glm::vec3 g((height(p + glm::vec3(e, 0, 0)) - height(p - glm::vec3(e, 0, 0))) / (2 * e),
                        (height(p + glm::vec3(0, e, 0)) - height(p - glm::vec3(0, e, 0))) / (2 * e),
                        (height(p + glm::vec3(0, 0, e)) - height(p - glm::vec3(0, 0, e))) / (2 * e));
            glm::vec3 gt = g - N * glm::dot(g, N);
            putNormal(m.normal, x, y, glm::vec3(-glm::dot(gt, T), -glm::dot(gt, B), 1.f));
        }
    dilate(m.diffuse, r.covered, 16);
    dilate(m.specular, r.covered, 16);
    dilate(m.normal, r.covered, 16);
    return m;
}

Image makeDetailDiffuse(int size, uint32_t seed) {
    Image img(size, size, 1);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            glm::vec2 p((x + 0.5f) / size * 8.f, (y + 0.5f) / size * 8.f);
            float v = 0.5f + 0.3f * fbm2(p, {.octaves = 4, .seed = seed}, 8) - 0.12f * ridged2(p * 2.f, {.octaves = 3, .seed = seed + 1}, 16);
            img.at(x, y)[0] = sat(v + 0.06f);
        }
    return img;
}

Image makeDetailNormal(int size, uint32_t seed) {
    return normalFromHeight(size, [&](float u, float v) {
        glm::vec2 p(u * 8.f, v * 8.f);
        return 0.02f * fbm2(p, {.octaves = 4, .seed = seed}, 8) + 0.015f * ridged2(p * 2.f, {.octaves = 3, .seed = seed + 1}, 16);
    }, 1.f);
}

TileMaps makeSnow(int size, uint32_t seed) {
    TileMaps t{Image(size, size, 3), Image(size, size, 1), Image(), Image(size, size, 1)};
    auto height = [&](float u, float v) {
        glm::vec2 p(u * 4.f, v * 4.f);
        float drifts = fbm2(p, {.octaves = 4, .seed = seed}, 4);
        float ripples = std::sin((u + 0.05f * fbm2(p, {.seed = seed + 1}, 4)) * 6.2831853f * 12.f);
        return 0.02f * drifts + 0.002f * ripples;
    };
    t.normal = normalFromHeight(size, height, 0.6f);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            float u = (x + 0.5f) / size, v = 1.f - (y + 0.5f) / size;
            float h = height(u, v) / 0.022f;  // about [-1, 1]
            float grain = fbm2({u * 32.f, v * 32.f}, {.octaves = 3, .seed = seed + 2}, 32);
            // Hollows are bluish (light scattered through snow), crests pure white.
            glm::vec3 c = mix(glm::vec3(0.62f, 0.70f, 0.82f), glm::vec3(0.86f, 0.88f, 0.9f), sat(0.6f + 0.5f * h));
            c *= 0.96f + 0.04f * grain;
            putSrgb(t.diffuse, x, y, c);
            float sparkle = gradientNoise2({u * 160.f, v * 160.f}, seed + 3, 160);
            t.specular.at(x, y)[0] = sat(0.35f + 0.2f * grain + (sparkle > 0.55f ? 0.6f : 0.f));
            t.cavity.at(x, y)[0] = sat(0.5f - 0.5f * h);
        }
    return t;
}

TileMaps makeMoss(int size, uint32_t seed) {
    TileMaps t{Image(size, size, 3), Image(size, size, 1), Image(), Image(size, size, 1)};
    // Cushions of moss: rounded clumps (cellular domes) with fuzzy fine strands on top.
    auto height = [&](float u, float v) {
        float clumps = stones(u, v, 14, 0.9f, seed) + 0.6f * stones(u, v, 28, 0.8f, seed + 1);
        float fuzz = fbm2({u * 96.f, v * 96.f}, {.octaves = 2, .seed = seed + 2}, 96);
        return 0.02f * clumps + 0.004f * fuzz;
    };
    t.normal = normalFromHeight(size, height, 0.8f);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            float u = (x + 0.5f) / size, v = 1.f - (y + 0.5f) / size;
            float h = sat(height(u, v) / 0.03f);
            float patch = 0.5f + 0.5f * fbm2({u * 5.f, v * 5.f}, {.octaves = 3, .seed = seed + 3}, 5);
            float fuzz = fbm2({u * 96.f, v * 96.f}, {.octaves = 2, .seed = seed + 2}, 96);
            // Deep green in the hollows between cushions, yellow-green on their sunlit tops, a
            // few brown dead patches.
            glm::vec3 c = mix(glm::vec3(0.012f, 0.02f, 0.006f), glm::vec3(0.055f, 0.075f, 0.02f), h);
            c = mix(c, glm::vec3(0.10f, 0.10f, 0.03f), sat((patch - 0.6f) * 3.f) * 0.6f);
            c = mix(c, glm::vec3(0.05f, 0.035f, 0.015f), sat((0.3f - patch) * 4.f) * 0.5f);
            c *= 0.85f + 0.3f * (0.5f + 0.5f * fuzz);
            putSrgb(t.diffuse, x, y, c);
            t.specular.at(x, y)[0] = sat(0.08f + 0.1f * h);  // damp but matte
            t.cavity.at(x, y)[0] = sat(0.3f + 0.7f * h);
        }
    return t;
}

TileMaps makeSand(int size, uint32_t seed) {
    TileMaps t{Image(size, size, 3), Image(size, size, 1), Image(), Image(size, size, 1)};
    // Wind ripples (a warped sine across the tile) over fine grain.
    auto height = [&](float u, float v) {
        float warp = 0.06f * fbm2({u * 3.f, v * 3.f}, {.octaves = 3, .seed = seed}, 3);
        float ripple = std::sin((v + warp) * 6.2831853f * 9.f + 1.3f * std::sin(u * 6.2831853f * 2.f));
        float grain = fbm2({u * 128.f, v * 128.f}, {.octaves = 2, .seed = seed + 1}, 128);
        return 0.006f * ripple + 0.0015f * grain;
    };
    t.normal = normalFromHeight(size, height, 1.f);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            float u = (x + 0.5f) / size, v = 1.f - (y + 0.5f) / size;
            float h = height(u, v) / 0.0075f;
            float grain = fbm2({u * 128.f, v * 128.f}, {.octaves = 2, .seed = seed + 1}, 128);
            float tone = fbm2({u * 4.f, v * 4.f}, {.octaves = 3, .seed = seed + 2}, 4);
            glm::vec3 c = mix(glm::vec3(0.36f, 0.26f, 0.15f), glm::vec3(0.52f, 0.40f, 0.25f), sat(0.55f + 0.3f * h + 0.3f * tone));
            c *= 0.9f + 0.2f * (0.5f + 0.5f * grain);
            float dark = gradientNoise2({u * 200.f, v * 200.f}, seed + 3, 200);
            if (dark > 0.55f) c *= 0.6f;  // darker mineral grains
            putSrgb(t.diffuse, x, y, c);
            t.specular.at(x, y)[0] = sat(0.12f + 0.08f * grain);
            t.cavity.at(x, y)[0] = sat(0.5f + 0.4f * h);
        }
    return t;
}

TileMaps makeDust(int size, uint32_t seed) {
    TileMaps t{Image(size, size, 3), Image(size, size, 1), Image(), Image(size, size, 1)};
    // A powdery film: almost flat, soft blotches of thicker dust, a faint fine speckle.
    auto height = [&](float u, float v) {
        return 0.002f * fbm2({u * 6.f, v * 6.f}, {.octaves = 4, .seed = seed}, 6) +
               0.0005f * fbm2({u * 160.f, v * 160.f}, {.octaves = 1, .seed = seed + 1}, 160);
    };
    t.normal = normalFromHeight(size, height, 1.f);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            float u = (x + 0.5f) / size, v = 1.f - (y + 0.5f) / size;
            float blot = 0.5f + 0.5f * fbm2({u * 6.f, v * 6.f}, {.octaves = 4, .seed = seed}, 6);
            float speck = fbm2({u * 160.f, v * 160.f}, {.octaves = 1, .seed = seed + 1}, 160);
            glm::vec3 c = mix(glm::vec3(0.30f, 0.28f, 0.25f), glm::vec3(0.44f, 0.42f, 0.38f), blot);
            c *= 0.95f + 0.1f * speck;
            putSrgb(t.diffuse, x, y, c);
            t.specular.at(x, y)[0] = 0.05f;  // matte
            t.cavity.at(x, y)[0] = sat(0.4f + 0.6f * blot);
        }
    return t;
}

TileMaps makeGround(int size, uint32_t seed) {
    TileMaps t{Image(size, size, 3), Image(size, size, 1), Image(), Image(size, size, 1)};
    // Gravel (cellular noise: a dome per cell, gaps where cells meet) in fine soil, with a few
    // larger stones: the real stones are scattered as instances, so the map stays fine-grained.
    auto height = [&](float u, float v) {
        float big = stones(u, v, 10, 0.1f, seed), small = stones(u, v, 40, 0.35f, seed + 9);
        return 0.025f * big + 0.014f * small + 0.012f * fbm2({u * 12.f, v * 12.f}, {.octaves = 4, .seed = seed + 1}, 12);
    };
    t.normal = normalFromHeight(size, height, 1.f);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            float u = (x + 0.5f) / size, v = 1.f - (y + 0.5f) / size;
            glm::vec2 p(u * 6.f, v * 6.f);
            float h = height(u, v) / 0.04f;
            float patch = 0.5f + 0.5f * fbm2(p * 0.5f, {.octaves = 3, .seed = seed + 2}, 3);
            glm::vec3 soil(0.16f, 0.13f, 0.10f), gravel(0.30f, 0.29f, 0.27f), grass(0.12f, 0.14f, 0.07f);
            glm::vec3 c = mix(soil, gravel, sat(h * 1.4f));
            c = mix(c, grass, sat((patch - 0.55f) * 3.f) * 0.6f);
            c *= 0.9f + 0.2f * fbm2(p * 8.f, {.seed = seed + 3}, 48);
            putSrgb(t.diffuse, x, y, c);
            t.specular.at(x, y)[0] = sat(0.15f + 0.25f * h);
            t.cavity.at(x, y)[0] = sat(0.75f - 0.5f * h);
        }
    return t;
}

// A generic stone surface for meshes that bring no maps of their own (the editor's import): grey
// rock with blotches, veins and specks, exactly periodic so any UV layout may tile it; its
// crevices come from the mesh's own baked cavity and normal, not from this map.
TileMaps makeStone(int size, uint32_t seed) {
    TileMaps t{Image(size, size, 3), Image(size, size, 1), Image(), Image(size, size, 1)};
    const glm::vec3 stoneA(0.09f, 0.085f, 0.078f), stoneB(0.25f, 0.235f, 0.21f), lichen(0.16f, 0.16f, 0.07f);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            float u = (x + 0.5f) / size, v = 1.f - (y + 0.5f) / size;
            glm::vec2 p(u * 4.f, v * 4.f);
            float blotch = 0.5f + 0.5f * fbm2(p, {.octaves = 4, .seed = seed + 1}, 4);
            float vein = 1.f - std::fabs(fbm2(p * 1.5f, {.octaves = 3, .seed = seed + 2}, 6));
            float speck = sat((fbm2(p * 12.f, {.octaves = 2, .seed = seed + 3}, 48) - 0.35f) * 4.f);
            float lich = sat((fbm2(p * 0.75f, {.octaves = 3, .seed = seed + 4}, 3) - 0.3f) * 3.f);
            glm::vec3 c = mix(stoneA, stoneB, sat((blotch - 0.5f) * 1.6f + 0.5f));
            c *= 0.8f + 0.35f * std::pow(sat(vein), 12.f);
            c = mix(c, lichen, lich * 0.45f);
            c *= 1.f - 0.4f * speck;
            putSrgb(t.diffuse, x, y, c);
            t.specular.at(x, y)[0] = sat(0.35f + 0.3f * fbm2(p * 6.f, {.seed = seed + 5}, 24));
            t.cavity.at(x, y)[0] = 0.5f;
        }
    return t;
}

}  // namespace scree

namespace scree {
// Clustered boulder fields: low-frequency noise through a soft threshold, so about a third of the
// square has full density, a third none, with soft borders.
Image makeClusterMask(int size, uint32_t seed) {
    Image img(size, size, 1);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            glm::vec2 p(float(x) / float(size) * 4.f, float(y) / float(size) * 4.f);
            float n = fbm2(p, {.octaves = 3, .seed = seed});
            float t = std::clamp((n + 0.08f) / 0.25f, 0.f, 1.f);
            img.at(x, y)[0] = t * t * (3.f - 2.f * t);
        }
    return img;
}
}  // namespace scree
