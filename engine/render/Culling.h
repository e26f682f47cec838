// Internal to render/: frustum culling and LOD selection, on the CPU. A rock is a bounding sphere
// (InstanceBuffer::spheres), a terrain chunk a box; both sort into LOD groups for one instanced
// draw per LOD.
#pragma once
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <algorithm>
#include <cstdint>
#include <vector>

#include "render/Renderer.h"

namespace scree::gpu {

struct Frustum {
    glm::vec4 planes[6];  // inside: dot(plane.xyz, p) + plane.w >= 0
    explicit Frustum(const glm::mat4& viewProj);
    bool sphere(const glm::vec3& c, float r) const;  // false only when wholly outside a plane
    bool box(const glm::vec3& lo, const glm::vec3& hi) const;
};

struct TerrainChunk {
    glm::ivec2 firstPost;
    glm::vec3 lo, hi;  // world bounds (skirts included)
};

// LOD by projected radius: above 60 px the finest (L), above 20 px L-1, else the cage's.
int rockLodForPixels(float radiusPixels);

// Rock rows grouped for one instanced draw per asset and LOD: group asset * 3 + lod, asset-major.
struct RockGroups {
    std::vector<size_t> counts;  // per group
    size_t assets() const { return counts.size() / 3; }
    size_t count(size_t asset, int lod) const { return counts[asset * 3 + size_t(lod)]; }
    size_t lodTotal(int lod) const {
        size_t n = 0;
        for (size_t a = 0; a < assets(); ++a) n += count(a, lod);
        return n;
    }
};

// Rock instances inside `frustum`, grouped by asset (assetOf[row]) and LOD (lodOf: sphere -> LOD,
// clamped to the asset's lods[asset]). `out` gets the rows, group by group. Rows flagged in
// `hidden` are left out.
template <class LodOf>
void selectInstances(const std::vector<glm::vec4>& spheres, const std::vector<uint16_t>& assetOf, const std::vector<int>& lods,
                     const Frustum& frustum, bool cull, LodOf lodOf, std::vector<uint32_t>& out, RockGroups& groups,
                     const std::vector<uint8_t>* hidden = nullptr) {
    const size_t assets = std::max<size_t>(lods.size(), 1);
    std::vector<std::vector<uint32_t>> byGroup(assets * 3);
    for (size_t i = 0; i < spheres.size(); ++i) {
        if (hidden && i < hidden->size() && (*hidden)[i]) continue;
        const glm::vec4& s = spheres[i];
        if (cull && !frustum.sphere(glm::vec3(s), s.w)) continue;
        int lod = cull ? lodOf(s) : 0;
        if (lod < 0) continue;  // lodOf's way of leaving an instance out (too small to draw)
        const size_t a = i < assetOf.size() && assetOf[i] < assets ? assetOf[i] : 0;
        lod = std::min(lod, (a < lods.size() ? lods[a] : 1) - 1);
        byGroup[a * 3 + size_t(std::max(lod, 0))].push_back(uint32_t(i));
    }
    out.clear();
    groups.counts.assign(assets * 3, 0);
    for (size_t g = 0; g < byGroup.size(); ++g) {
        groups.counts[g] = byGroup[g].size();
        out.insert(out.end(), byGroup[g].begin(), byGroup[g].end());
    }
}

// Terrain chunks inside `frustum` by LOD; `out` gets (first post, stride) per chunk.
template <class LodOf>
void selectChunks(const std::vector<TerrainChunk>& chunks, const Frustum& frustum, bool cull, LodOf lodOf, std::vector<glm::ivec4>& out,
                  size_t counts[kTerrainLodCount]) {
    std::vector<glm::ivec4> byLod[kTerrainLodCount];
    for (const TerrainChunk& c : chunks) {
        if (cull && !frustum.box(c.lo, c.hi)) continue;
        int lod = cull ? std::clamp(lodOf(c), 0, kTerrainLodCount - 1) : 0;
        byLod[lod].push_back(glm::ivec4(c.firstPost, 1 << lod, 0));
    }
    out.clear();
    for (int l = 0; l < kTerrainLodCount; ++l) {
        counts[l] = byLod[l].size();
        out.insert(out.end(), byLod[l].begin(), byLod[l].end());
    }
}

}  // namespace scree::gpu
