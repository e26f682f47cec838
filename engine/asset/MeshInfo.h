// What a mesh file holds and what is wrong with it, before anything is repaired (scree-asset info,
// the editor's Assets tab): counts, bounds, which attributes are present, and the topology
// problems a subdivision or a bake will trip over (open edges, edges shared by more than two
// faces, degenerate faces, isolated vertices).
//
//   MeshStats s = analyzeMesh(raw);   // raw: readMesh(), not importMesh()
//   for (const std::string& p : s.problems) std::puts(p.c_str());
#pragma once
#include <cstddef>
#include <glm/vec3.hpp>
#include <string>
#include <vector>

#include "asset/Mesh.h"

namespace scree {

struct MeshStats {
    size_t vertices = 0, faces = 0, triangles = 0, quads = 0, ngons = 0, largestFace = 0;
    size_t corners = 0;
    size_t facesWithUvs = 0, facesWithNormals = 0;
    size_t edges = 0, openEdges = 0, nonManifoldEdges = 0, degenerateFaces = 0, unusedVertices = 0, concaveFaces = 0;
    size_t shells = 0;  // connected pieces
    glm::vec3 boundsMin{0.f}, boundsMax{0.f};
    std::vector<std::string> problems;  // one line each, worst first
};

MeshStats analyzeMesh(const PolyMesh& mesh);

}  // namespace scree
