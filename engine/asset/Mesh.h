// Mesh data on the CPU. A PolyMesh is a cage as imported (any polygon sizes, optional
// face-varying UVs); a TriMesh is what the GPU draws (indexed triangles with a full tangent frame).
#pragma once
#include <cstdint>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <vector>

namespace scree {

struct PolyMesh {
    std::vector<glm::vec3> positions;
    std::vector<int> faceSizes;        // vertices per face
    std::vector<int> faceIndices;      // position indices, faces concatenated, counter-clockwise
    std::vector<glm::vec2> uvs;        // face-varying values (may be empty)
    std::vector<int> faceUvIndices;    // parallel to faceIndices when uvs is not empty
    std::vector<glm::vec3> normals;    // as read from the file (informational; smoothing recomputes)
    std::vector<int> faceNormalIndices;

    bool hasUvs() const { return !uvs.empty(); }
    size_t faceCount() const { return faceSizes.size(); }
};

struct Vertex {
    glm::vec3 position;
    glm::vec3 normal;
    glm::vec4 tangent;  // xyz: dP/du in the surface plane; w: handedness of the bitangent
    glm::vec2 uv;
};
static_assert(sizeof(Vertex) == 48);

struct TriMesh {
    std::vector<Vertex> vertices;
    std::vector<uint32_t> indices;  // triangles, counter-clockwise seen from outside

    glm::vec3 boundsMin{0.f}, boundsMax{0.f};
    void computeBounds();
    size_t triangleCount() const { return indices.size() / 3; }
};

}  // namespace scree
