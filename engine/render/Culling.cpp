#include "render/Culling.h"

#include <glm/geometric.hpp>

#include "render/Impostors.h"

#include <algorithm>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

namespace scree::gpu {

Frustum::Frustum(const glm::mat4& m) {
    glm::mat4 t = glm::transpose(m);
    planes[0] = t[3] + t[0];
    planes[1] = t[3] - t[0];
    planes[2] = t[3] + t[1];
    planes[3] = t[3] - t[1];
    planes[4] = t[3] + t[2];
    planes[5] = t[3] - t[2];
    for (glm::vec4& p : planes) p /= glm::length(glm::vec3(p));
}

bool Frustum::sphere(const glm::vec3& c, float r) const {
    for (const glm::vec4& p : planes)
        if (glm::dot(glm::vec3(p), c) + p.w < -r) return false;
    return true;
}

bool Frustum::box(const glm::vec3& lo, const glm::vec3& hi) const {
    for (const glm::vec4& p : planes) {
        glm::vec3 v(p.x >= 0 ? hi.x : lo.x, p.y >= 0 ? hi.y : lo.y, p.z >= 0 ? hi.z : lo.z);
        if (glm::dot(glm::vec3(p), v) + p.w < 0) return false;
    }
    return true;
}

int terrainLodOnScreen(const TerrainChunk& c, const glm::vec3& eye, float pixelsPerRadian, float chunkSize, float lodScale) {
    const float d = glm::length(glm::clamp(eye, c.lo, c.hi) - eye);
    const float px = chunkSize / std::max(d, 1e-3f) * pixelsPerRadian * lodScale;
    int lod = 0;
    while (lod + 1 < kTerrainLodCount && px < 320.f / float(1 << lod)) ++lod;
    return lod;
}

int rockLodOnScreen(const RockLods& lods, const glm::vec4& s, size_t asset, const glm::vec3& eye, float pixelsPerRadian,
                    const RenderOptions& o) {
    const float d = std::max(glm::length(glm::vec3(s) - eye), 1e-3f);
    if (o.minPixels > 0.f && s.w / d * pixelsPerRadian < o.minPixels) return -1;
    if (o.forceRockLod >= 0) return o.forceRockLod;
    const float scale = std::max(o.lodScale, 1e-3f);
    const int mesh = lods.within(asset, s.w, o.rockErrorPixels / scale * d / pixelsPerRadian);
    if (!o.impostors) return mesh;
    // The distance where the impostor's texel (the frame's two radii over kImpostorFrame)
    // projects to the budget; the band around it (fade.glsl's share, a little wider so that the
    // shaders' share is 0 or 1 outside it).
    const float r = d / (impostorSwitchPerMetre(pixelsPerRadian, o) * s.w);
    const float band = std::max(o.impostorFade, 0.f);
    if (band <= 0.f) return r >= 1.f ? kImpostorSlot : mesh;
    const float share = (r - (1.f - 0.5f * band)) / band;
    if (share >= 1.02f) return kImpostorSlot;
    if (share <= -0.02f) return mesh;
    return kBothLods + mesh;
}

float impostorSwitchPerMetre(float pixelsPerRadian, const RenderOptions& o) {
    if (!o.impostors || o.forceRockLod >= 0) return 0.f;
    return 2.f / float(kImpostorFrame) * pixelsPerRadian * std::max(o.lodScale, 1e-3f) / std::max(o.impostorTexelPixels, 1e-6f);
}

int terrainLodForTexel(float spacing, float texel) {
    int lod = 0;
    while (lod + 1 < kTerrainLodCount && spacing * float(2 << lod) <= texel) ++lod;
    return lod;
}

}  // namespace scree::gpu
