#include "render/Culling.h"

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

int terrainLodForTexel(float spacing, float texel) {
    int lod = 0;
    while (lod + 1 < kTerrainLodCount && spacing * float(2 << lod) <= texel) ++lod;
    return lod;
}

}  // namespace scree::gpu
