// Fuzzes glTF import (.gltf text and .glb, with no folder: every external URI is refused), the
// cage preparation, and for small cages the OpenSubdiv smoothing.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "asset/GltfImport.h"
#include "asset/MeshImport.h"
#include "asset/Subdivision.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    std::string bytes(reinterpret_cast<const char*>(data), size);
    scree::ImportReport report;
    scree::Result<scree::PolyMesh> m = scree::parseGltf(bytes, "fuzz.glb", "", {}, &report);
    if (!m) {
        if (m.error().find('\n') != std::string::npos) std::abort();
        return 0;
    }
    for (const std::string& n : report.notes)
        if (n.find('\n') != std::string::npos) std::abort();
    if (scree::Status s = scree::prepareCage(*m, {}, report, "fuzz.glb"); !s) {
        if (s.error().find('\n') != std::string::npos) std::abort();
        return 0;
    }
    for (int i : m->faceUvIndices)
        if (i < 0 || size_t(i) >= m->uvs.size()) std::abort();
    if (m->faceCount() > 256) return 0;
    scree::Result<scree::TriMesh> t = scree::subdivide(*m, {.level = 1}, "fuzz.glb");
    if (t)
        for (const scree::Vertex& v : t->vertices) {
            const float* f = &v.position.x;
            for (int k = 0; k < 12; ++k)
                if (!std::isfinite(f[k])) std::abort();
        }
    return 0;
}
