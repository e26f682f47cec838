#include "render/Culling.h"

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

int rockLodForPixels(float px) { return px > 60.f ? 0 : px > 20.f ? 1 : 2; }

}  // namespace scree::gpu
