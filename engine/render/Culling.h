// Internal to render/: frustum culling and LOD selection, on the CPU. A rock is a bounding sphere
// (InstanceBuffer::spheres), a terrain chunk a box; both sort into LOD groups for one instanced
// draw per LOD.
#pragma once
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/common.hpp>
#include <glm/vec4.hpp>
#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <utility>
#include <vector>

#include "render/Renderer.h"
#include "world/AssetCache.h"

namespace scree::gpu {

struct Frustum {
    glm::vec4 planes[6];  // inside: dot(plane.xyz, p) + plane.w >= 0
    explicit Frustum(const glm::mat4& viewProj);
    bool sphere(const glm::vec3& c, float r) const;  // false only when wholly outside a plane
    bool box(const glm::vec3& lo, const glm::vec3& hi) const;
};

struct TerrainChunk {
    glm::ivec2 firstPost;
    glm::ivec2 cell;   // (column, row) in the chunk grid: index = row * side + column
    glm::vec3 lo, hi;  // world bounds (skirts included)
    // Per LOD: the largest vertical distance (m) between the heightfield's posts and the chunk's
    // surface at that post stride (never less than the finer LOD's).
    float error[kTerrainLodCount] = {};
};

// A chunk's LOD on screen: one step per halving of its projected size below 320 pixels (post
// spacing stays near a few pixels). An error-based rule (the coarsest LOD whose height error
// projects within a pixel budget) was tried: on the eroded default terrain it kept finer LODs
// than this one (0.53 M terrain triangles in the orbit frame against 0.19 M) for pictures that
// differ by less than 1/255; the errors set the skirts instead.
int terrainLodOnScreen(const TerrainChunk& c, const glm::vec3& eye, float pixelsPerRadian, float chunkSize, float lodScale);
// A depth map's: the post stride closest to the map's texel.
int terrainLodForTexel(float spacing, float texel);

// Per asset, its LODs' geometric errors relative to its bounding radius (RockAsset::lodErrors /
// radius), for choosing a rock's LOD by the error it would show.
struct RockLods {
    std::vector<std::array<float, kMaxRockLods>> relativeError;
    std::vector<int> count;  // LODs per asset
    size_t assets() const { return count.size(); }
    // The coarsest LOD of `asset` whose error, for a rock of bounding radius `radius`, is at most
    // `metres`.
    int within(size_t asset, float radius, float metres) const {
        if (asset >= count.size()) return 0;
        const float budget = metres / std::max(radius, 1e-9f);
        const auto& e = relativeError[asset];
        int l = 0;
        while (l + 1 < count[asset] && e[size_t(l) + 1] <= budget) ++l;
        return l;
    }
};

// A rock's LOD in a view with options `o`: -1 (not drawn) when its projected radius is under
// o.minPixels, o.forceRockLod when set, the impostor (kImpostorLod) where a texel of its
// impostor projects within o.impostorTexelPixels, else the coarsest LOD whose error projects
// within o.rockErrorPixels (both budgets divided by o.lodScale). In the cross-fade band around
// the impostor's switch (o.impostorFade): kBothLods + the mesh's LOD (drawn both ways).
constexpr int kBothLods = kImpostorLod + 1;
// The mark on a visible-list entry of the cross-fade's band (fade.glsl): only those draws share
// their pixels; a mesh without it owns all of its own, and so does an impostor.
constexpr uint32_t kFadeBit = 0x80000000u;
int rockLodOnScreen(const RockLods& lods, const glm::vec4& sphere, size_t asset, const glm::vec3& eye, float pixelsPerRadian,
                    const RenderOptions& o);
// The impostor's switch distance per metre of bounding radius in a view (0: no impostors), for
// the shaders' cross-fade (fade.glsl's uImpostorFade.x).
float impostorSwitchPerMetre(float pixelsPerRadian, const RenderOptions& o);

// Rock rows grouped for one instanced draw per asset and LOD, and one per asset for its
// impostors: group asset * kRockSlots + lod, the impostors at lod kImpostorSlot.
constexpr int kImpostorSlot = kImpostorLod;
constexpr int kRockSlots = kMaxRockLods + 1;
struct RockGroups {
    std::vector<size_t> counts;  // per group
    size_t both = 0;             // rows in two groups (the cross-fade's band: a mesh LOD and the impostor)
    size_t assets() const { return counts.size() / kRockSlots; }
    size_t count(size_t asset, int lod) const { return counts[asset * kRockSlots + size_t(lod)]; }
    size_t assetTotal(size_t asset) const {
        size_t n = 0;
        for (int l = 0; l < kRockSlots; ++l) n += count(asset, l);
        return n;
    }
    size_t lodTotal(int lod) const {
        size_t n = 0;
        for (size_t a = 0; a < assets(); ++a) n += count(a, lod);
        return n;
    }
};

// Rock instances inside `frustum`, grouped by asset (assetOf[row]) and LOD (lodOf(sphere, asset),
// clamped to the asset's LOD count; kImpostorSlot: an impostor; kBothLods + LOD: both, the rows
// marked with kFadeBit; a negative LOD leaves the rock out). `out` gets the rows, group
// by group. Rows flagged in `hidden` are left out.
template <class LodOf>
void selectInstances(const std::vector<glm::vec4>& spheres, const std::vector<uint16_t>& assetOf, const RockLods& lods,
                     const Frustum& frustum, bool cull, LodOf lodOf, std::vector<uint32_t>& out, RockGroups& groups,
                     const std::vector<uint8_t>* hidden = nullptr) {
    const size_t assets = std::max<size_t>(lods.assets(), 1);
    std::vector<std::vector<uint32_t>> byGroup(assets * kRockSlots);
    size_t both = 0;
    for (size_t i = 0; i < spheres.size(); ++i) {
        if (hidden && i < hidden->size() && (*hidden)[i]) continue;
        const glm::vec4& s = spheres[i];
        if (cull && !frustum.sphere(glm::vec3(s), s.w)) continue;
        const size_t a = i < assetOf.size() && assetOf[i] < assets ? assetOf[i] : 0;
        int lod = cull ? lodOf(s, a) : 0;
        if (lod < 0) continue;  // lodOf's way of leaving an instance out (too small to draw)
        const int lodCount = a < lods.count.size() ? lods.count[a] : 1;
        if (lod >= kBothLods) {  // the cross-fade: the mesh and the impostor, both marked
            byGroup[a * kRockSlots + size_t(std::min(lod - kBothLods, lodCount - 1))].push_back(uint32_t(i) | kFadeBit);
            byGroup[a * kRockSlots + size_t(kImpostorSlot)].push_back(uint32_t(i) | kFadeBit);
            ++both;
            continue;
        }
        if (lod != kImpostorSlot) lod = std::min(lod, lodCount - 1);
        byGroup[a * kRockSlots + size_t(std::max(lod, 0))].push_back(uint32_t(i));
    }
    out.clear();
    groups.counts.assign(assets * kRockSlots, 0);
    groups.both = both;
    for (size_t g = 0; g < byGroup.size(); ++g) {
        groups.counts[g] = byGroup[g].size();
        out.insert(out.end(), byGroup[g].begin(), byGroup[g].end());
    }
}

// Terrain chunks inside `frustum` by LOD; `out` gets (first post, stride, skirt) per chunk, the
// skirt (w, the bits of a float: metres the border hangs down) deep enough to close the widest
// gap its LOD and its neighbours' can open (the sum of their errors). `lodOf` is asked for every
// chunk, seen or not (a neighbour's LOD sets the skirt). With `eye`, each LOD's chunks are sorted
// nearest first: the terrain is the frame's biggest fragment cost and a CPU rasterizer tests
// depth before it shades, so front to back shades fewer hidden pixels.
template <class LodOf>
void selectChunks(const std::vector<TerrainChunk>& chunks, int side, const Frustum& frustum, bool cull, LodOf lodOf,
                  std::vector<glm::ivec4>& out, size_t counts[kTerrainLodCount], const glm::vec3* eye = nullptr) {
    std::vector<int> lod(chunks.size());
    for (size_t k = 0; k < chunks.size(); ++k) lod[k] = cull ? std::clamp(lodOf(chunks[k]), 0, kTerrainLodCount - 1) : 0;
    auto errorOf = [&](int ci, int cj) {
        if (ci < 0 || cj < 0 || ci >= side || cj >= side) return 0.f;
        const size_t k = size_t(cj) * size_t(side) + size_t(ci);
        return k < chunks.size() ? chunks[k].error[lod[k]] : 0.f;
    };
    std::vector<std::pair<float, glm::ivec4>> byLod[kTerrainLodCount];
    for (size_t k = 0; k < chunks.size(); ++k) {
        const TerrainChunk& c = chunks[k];
        if (cull && !frustum.box(c.lo, c.hi)) continue;
        const int l = lod[k];
        const float around = std::max(std::max(errorOf(c.cell.x - 1, c.cell.y), errorOf(c.cell.x + 1, c.cell.y)),
                                      std::max(errorOf(c.cell.x, c.cell.y - 1), errorOf(c.cell.x, c.cell.y + 1)));
        // The sum of the two errors, and a little for the rounding of equal edges.
        const float skirt = c.error[l] + around + 0.01f;
        int bits;
        std::memcpy(&bits, &skirt, sizeof bits);
        float d = 0.f;
        if (eye) {
            const glm::vec3 q = glm::clamp(*eye, c.lo, c.hi) - *eye;
            d = q.x * q.x + q.y * q.y + q.z * q.z;
        }
        byLod[l].push_back({d, glm::ivec4(c.firstPost, 1 << l, bits)});
    }
    out.clear();
    for (int l = 0; l < kTerrainLodCount; ++l) {
        if (eye)  // stable: equal distances keep the grid order, so the list is the same on every run
            std::stable_sort(byLod[l].begin(), byLod[l].end(), [](const auto& a, const auto& b) { return a.first < b.first; });
        counts[l] = byLod[l].size();
        for (const auto& e : byLod[l]) out.push_back(e.second);
    }
}

}  // namespace scree::gpu
