// Fuzzes OBJ import (parse, then the cage preparation: triangulation and generated UVs) and, for
// small cages that import, the OpenSubdiv smoothing of them.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "asset/MeshImport.h"
#include "asset/ObjImport.h"
#include "asset/Subdivision.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    std::string text(reinterpret_cast<const char*>(data), size);
    scree::Result<scree::PolyMesh> m = scree::parseObj(text, "fuzz.obj");
    if (!m) {
        if (m.error().find('\n') != std::string::npos) std::abort();
        return 0;
    }
    scree::ImportReport report;
    if (scree::Status s = scree::prepareCage(*m, {}, report, "fuzz.obj"); !s) {
        if (s.error().find('\n') != std::string::npos) std::abort();
        return 0;
    }
    // Every face has UVs now, each index in range.
    if (m->faceUvIndices.size() != m->faceIndices.size()) std::abort();
    for (int i : m->faceUvIndices)
        if (i < 0 || size_t(i) >= m->uvs.size()) std::abort();
    if (m->faceCount() > 256) return 0;  // keep each run fast
    scree::Result<scree::TriMesh> t = scree::subdivide(*m, {.level = 1}, "fuzz.obj");
    if (t) {
        // Every component of every attribute is finite, and normals have unit length.
        for (const scree::Vertex& v : t->vertices) {
            const float* f = &v.position.x;  // position, normal, tangent, uv: 12 floats in a row
            for (int k = 0; k < 12; ++k)
                if (!std::isfinite(f[k])) std::abort();
            const float n = v.normal.x * v.normal.x + v.normal.y * v.normal.y + v.normal.z * v.normal.z;
            if (std::fabs(n - 1.f) > 1e-2f) std::abort();
        }
        for (uint32_t i : t->indices)
            if (i >= t->vertices.size()) std::abort();
    }
    return 0;
}
