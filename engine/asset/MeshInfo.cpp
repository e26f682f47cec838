#include "asset/MeshInfo.h"

#include <algorithm>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <map>
#include <numeric>

#include "asset/Polygon.h"

namespace scree {

MeshStats analyzeMesh(const PolyMesh& m) {
    MeshStats s;
    s.vertices = m.positions.size();
    s.faces = m.faceSizes.size();
    if (!m.positions.empty()) s.boundsMin = s.boundsMax = m.positions[0];
    for (const glm::vec3& p : m.positions) {
        s.boundsMin = glm::min(s.boundsMin, p);
        s.boundsMax = glm::max(s.boundsMax, p);
    }
    std::map<std::pair<int, int>, int> edgeUse;
    std::vector<uint8_t> used(m.positions.size(), 0);
    std::vector<int> parent(m.positions.size());
    std::iota(parent.begin(), parent.end(), 0);
    auto root = [&](int x) {
        while (parent[size_t(x)] != x) x = parent[size_t(x)] = parent[size_t(parent[size_t(x)])];
        return x;
    };
    const float diag = glm::length(s.boundsMax - s.boundsMin);
    size_t off = 0;
    std::vector<glm::vec3> pts;
    for (int n : m.faceSizes) {
        s.corners += size_t(n);
        s.largestFace = std::max(s.largestFace, size_t(n));
        (n == 3 ? s.triangles : n == 4 ? s.quads : s.ngons)++;
        bool uv = !m.faceUvIndices.empty(), nrm = !m.faceNormalIndices.empty();
        pts.clear();
        for (int k = 0; k < n; ++k) {
            const size_t c = off + size_t(k), c2 = off + size_t((k + 1) % n);
            int a = m.faceIndices[c], b = m.faceIndices[c2];
            used[size_t(a)] = 1;
            edgeUse[{std::min(a, b), std::max(a, b)}]++;
            parent[size_t(root(a))] = root(b);
            if (uv && m.faceUvIndices[c] < 0) uv = false;
            if (nrm && m.faceNormalIndices[c] < 0) nrm = false;
            pts.push_back(m.positions[size_t(a)]);
        }
        s.facesWithUvs += uv;
        s.facesWithNormals += nrm;
        const float area = 0.5f * glm::length(newellNormal(pts));
        if (!(area > 1e-12f * std::max(1e-6f, diag * diag))) ++s.degenerateFaces;
        else if (n > 3 && !isConvexPolygon(pts)) ++s.concaveFaces;
        off += size_t(n);
    }
    s.edges = edgeUse.size();
    for (const auto& [e, count] : edgeUse) {
        s.openEdges += count == 1;
        s.nonManifoldEdges += count > 2;
    }
    for (size_t i = 0; i < used.size(); ++i) {
        s.unusedVertices += !used[i];
        s.shells += used[i] && root(int(i)) == int(i);
    }
    auto add = [&](size_t n, const std::string& what) {
        if (n) s.problems.push_back(std::to_string(n) + " " + what);
    };
    add(s.nonManifoldEdges, "edges shared by more than two faces (non-manifold: the subdivision may refuse the mesh)");
    add(s.degenerateFaces, "faces with no area");
    add(s.openEdges, "open edges (holes or an open surface: the level set closes them, the bake may leak there)");
    if (s.facesWithUvs < s.faces) add(s.faces - s.facesWithUvs, "faces without texture coordinates (generated on import)");
    add(s.concaveFaces, "concave polygons (triangulated on import)");
    add(s.unusedVertices, "vertices used by no face (dropped on import)");
    return s;
}

}  // namespace scree
