// Fuzzes OBJ import and, for small cages that import, the OpenSubdiv smoothing of them.
#include <cmath>
#include <cstdlib>
#include <string>

#include "asset/ObjImport.h"
#include "asset/Subdivision.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    std::string text(reinterpret_cast<const char*>(data), size);
    scree::Result<scree::PolyMesh> m = scree::parseObj(text, "fuzz.obj");
    if (!m) {
        if (m.error().find('\n') != std::string::npos) std::abort();
        return 0;
    }
    if (m->faceCount() > 256) return 0;  // keep each run fast
    scree::Result<scree::TriMesh> t = scree::subdivide(*m, {.level = 1}, "fuzz.obj");
    if (t) {
        for (const scree::Vertex& v : t->vertices)
            if (!std::isfinite(v.position.x) || !std::isfinite(v.normal.x)) std::abort();
    }
    return 0;
}
