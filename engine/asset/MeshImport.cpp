#include "asset/MeshImport.h"

#include "asset/GltfImport.h"
#include "asset/ObjImport.h"
#include "asset/Polygon.h"
#include "asset/UvAtlas.h"
#include "core/FileIO.h"

namespace scree {

bool isMeshPath(const std::string& path) {
    const std::string e = lowerExtension(path);
    return e == ".obj" || e == ".gltf" || e == ".glb";
}

Result<PolyMesh> readMesh(const std::string& path, const MeshImportOptions& options, ImportReport* report) {
    const std::string e = lowerExtension(path);
    if (e == ".obj") return readObj(path, options, report);
    if (e == ".gltf" || e == ".glb") return readGltf(path, options, report);
    return makeError(path + ": not a mesh Scree reads (" + std::string(kMeshExtensions) + ")");
}

Status prepareCage(PolyMesh& m, const MeshImportOptions& options, ImportReport& rep, const std::string& name) {
    const size_t nf = m.faceSizes.size();
    size_t total = 0;
    for (int n : m.faceSizes) total += size_t(n);
    if (total != m.faceIndices.size()) return makeError(name + ": face index count mismatch");
    for (int i : m.faceIndices)
        if (i < 0 || size_t(i) >= m.positions.size()) return makeError(name + ": vertex index out of range");
    const bool uv = !m.faceUvIndices.empty();
    if (uv && m.faceUvIndices.size() != total) return makeError(name + ": uv index count mismatch");
    const bool nrm = !m.faceNormalIndices.empty() && m.faceNormalIndices.size() == total;

    // Unused vertices dropped (a picked object of a bigger file, or strays): the subdivision
    // would otherwise carry isolated vertices.
    std::vector<int> remap(m.positions.size(), -1);
    std::vector<glm::vec3> used;
    for (int& i : m.faceIndices) {
        if (remap[size_t(i)] < 0) {
            remap[size_t(i)] = int(used.size());
            used.push_back(m.positions[size_t(i)]);
        }
        i = remap[size_t(i)];
    }
    if (used.size() < m.positions.size() && options.object.empty())
        rep.note(std::to_string(m.positions.size() - used.size()) + " vertices used by no face dropped");
    m.positions = std::move(used);

    // Polygons the subdivision cannot take as they are.
    PolyMesh out;
    out.positions = m.positions;
    out.uvs = m.uvs;
    out.normals = m.normals;
    size_t triangulated = 0, crossing = 0, bridged = 0, off = 0;
    std::vector<glm::vec3> pts;
    for (size_t f = 0; f < nf; ++f) {
        const int n = m.faceSizes[f];
        pts.clear();
        for (int k = 0; k < n; ++k) pts.push_back(m.positions[size_t(m.faceIndices[off + size_t(k)])]);
        auto corner = [&](int k) {
            out.faceIndices.push_back(m.faceIndices[off + size_t(k)]);
            if (uv) out.faceUvIndices.push_back(m.faceUvIndices[off + size_t(k)]);
            if (nrm) out.faceNormalIndices.push_back(m.faceNormalIndices[off + size_t(k)]);
        };
        bool repeats = false;  // a vertex met twice (a hole's bridge): only triangles can hold it
        for (int a = 0; a < n && !repeats; ++a)
            for (int b = a + 1; b < n && !repeats; ++b) repeats = m.faceIndices[off + size_t(a)] == m.faceIndices[off + size_t(b)];
        if (!repeats && keepAsNgon(pts)) {
            out.faceSizes.push_back(n);
            for (int k = 0; k < n; ++k) corner(k);
        } else {
            bool self = false;
            for (const auto& t : triangulatePolygon(pts, &self)) {
                const int a = m.faceIndices[off + size_t(t[0])], b = m.faceIndices[off + size_t(t[1])], c = m.faceIndices[off + size_t(t[2])];
                if (a == b || b == c || a == c) continue;  // across a bridge: no area
                out.faceSizes.push_back(3);
                for (int k : t) corner(k);
            }
            ++triangulated;
            bridged += repeats;
            crossing += self;
        }
        off += size_t(n);
    }
    if (triangulated)
        rep.note(std::to_string(triangulated) + " concave or large polygons triangulated (OpenSubdiv keeps convex polygons of up to " +
                 std::to_string(kMaxKeptNgonVertices) + " corners)");
    if (bridged) rep.note(std::to_string(bridged) + " polygons that meet themselves at a vertex (a hole bridged in) triangulated");
    if (crossing) rep.note(std::to_string(crossing) + " self-intersecting polygons triangulated as well as they allow");
    if (!nrm) {
        out.normals.clear();
        out.faceNormalIndices.clear();
    }
    if (out.faceSizes.empty()) return makeError(name + ": no faces with an area");
    m = std::move(out);

    if (options.generateUvs) {
        const bool hadAny = !m.faceUvIndices.empty();
        UvFillReport r = fillMissingUvs(m);
        if (r.faces) {
            rep.note(std::string(hadAny ? "texture coordinates generated for " + std::to_string(r.faces) + " faces without"
                                        : "no texture coordinates: generated") +
                     " (box projection, " + std::to_string(r.charts) + (r.charts == 1 ? " chart)" : " charts)"));
            if (r.nextTile)
                rep.note("the kept texture coordinates fill [0,1]: the generated ones are in the next tile (u 1 to 2); bakes cover the first tile only");
            if (r.scale <= 0.f) return makeError(name + ": no room left in the texture layout for the faces without texture coordinates");
        }
    } else {
        bool any = false;
        for (int i : m.faceUvIndices) any = any || i >= 0;
        bool all = any;
        for (int i : m.faceUvIndices) all = all && i >= 0;
        if (!all) {
            m.uvs.clear();
            m.faceUvIndices.clear();
        }
    }
    return okStatus();
}

Result<PolyMesh> importMesh(const std::string& path, const MeshImportOptions& options, ImportReport* report) {
    ImportReport local;
    ImportReport& rep = report ? *report : local;
    Result<PolyMesh> m = readMesh(path, options, &rep);
    if (!m) return m;
    if (Status s = prepareCage(*m, options, rep, path); !s) return s.takeError();
    return m;
}

}  // namespace scree
