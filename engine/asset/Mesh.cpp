#include "asset/Mesh.h"

#include <glm/common.hpp>

namespace scree {
void TriMesh::computeBounds() {
    if (vertices.empty()) {
        boundsMin = boundsMax = glm::vec3(0.f);
        return;
    }
    boundsMin = boundsMax = vertices[0].position;
    for (const Vertex& v : vertices) {
        boundsMin = glm::min(boundsMin, v.position);
        boundsMax = glm::max(boundsMax, v.position);
    }
}
}  // namespace scree
