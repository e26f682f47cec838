#include "RockCage.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>
#include <map>
#include <tuple>

#include "core/Noise.h"
#include "core/Rng.h"

namespace scree {

PolyMesh generateRockCage(const RockCageDesc& d) {
    const int k = d.gridPerFace;
    PolyMesh m;
    std::map<std::tuple<int, int, int>, int> weld;  // integer lattice coordinates -> vertex
    // Cube faces: normal axis, sign, and the (u, v) axes chosen so faces are counter-clockwise
    // seen from outside.
    struct Face { glm::ivec3 n, u, v; };
    const Face faces[6] = {
        {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}},  {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
        {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}},  {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
        {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},   {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},
    };
    // 3 x 2 atlas cells with a margin so charts never touch (dilation fills the gap).
    const float cellW = 1.f / 3.f, cellH = 0.5f, margin = 0.02f;
    for (int f = 0; f < 6; ++f) {
        const Face& F = faces[f];
        int cx = f % 3, cy = f / 3;
        int uvBase = int(m.uvs.size());
        for (int j = 0; j <= k; ++j)
            for (int i = 0; i <= k; ++i)
                m.uvs.push_back({float(cx) * cellW + margin + (cellW - 2 * margin) * float(i) / float(k),
                                 float(cy) * cellH + margin + (cellH - 2 * margin) * float(j) / float(k)});
        auto vertexAt = [&](int i, int j) {
            glm::ivec3 p = F.n * k + F.u * (2 * i - k) + F.v * (2 * j - k);  // lattice in [-k, k]^3
            auto key = std::make_tuple(p.x, p.y, p.z);
            auto it = weld.find(key);
            if (it != weld.end()) return it->second;
            int id = int(m.positions.size());
            m.positions.push_back(glm::vec3(p) / float(k));
            weld.emplace(key, id);
            return id;
        };
        for (int j = 0; j < k; ++j)
            for (int i = 0; i < k; ++i) {
                int corners[4][2] = {{i, j}, {i + 1, j}, {i + 1, j + 1}, {i, j + 1}};
                m.faceSizes.push_back(4);
                for (auto& c : corners) {
                    m.faceIndices.push_back(vertexAt(c[0], c[1]));
                    m.faceUvIndices.push_back(uvBase + c[1] * (k + 1) + c[0]);
                }
            }
    }
    // Shape: round the cube towards a sphere, squash it, chip it with planes, roughen it.
    Rng rng(d.seed);
    glm::vec3 axes(1.15f, 0.72f, 0.95f);
    struct Plane { glm::vec3 n; float d; };
    std::vector<Plane> cuts;
    for (int c = 0; c < 9; ++c) {
        float z = rng.uniform(-0.6f, 1.f), a = rng.uniform(0.f, 6.2831853f);
        float r = std::sqrt(std::max(0.f, 1.f - z * z));
        cuts.push_back({glm::normalize(glm::vec3(r * std::cos(a), z, r * std::sin(a))), rng.uniform(0.55f, 0.75f)});
    }
    for (glm::vec3& p : m.positions) {
        glm::vec3 s = glm::normalize(p);
        glm::vec3 q = glm::mix(p / std::max({std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)}) * 0.8f, s, 0.5f);
        q *= axes;
        for (const Plane& pl : cuts) {
            float h = glm::dot(q, pl.n) - pl.d;
            if (h > 0.f) q -= pl.n * h;
        }
        float bump = fbm3(s * 1.7f, {.octaves = 3, .seed = d.seed + 11});
        q += s * bump * 0.12f;
        p = q;
    }
    return m;
}

std::string writeObj(const PolyMesh& m, const std::string& header) {
    std::string out = header;
    char buf[128];
    for (const glm::vec3& p : m.positions) {
        std::snprintf(buf, sizeof buf, "v %.6f %.6f %.6f\n", p.x, p.y, p.z);
        out += buf;
    }
    for (const glm::vec2& t : m.uvs) {
        std::snprintf(buf, sizeof buf, "vt %.6f %.6f\n", t.x, t.y);
        out += buf;
    }
    size_t off = 0;
    for (int n : m.faceSizes) {
        out += "f";
        for (int i = 0; i < n; ++i) {
            std::snprintf(buf, sizeof buf, " %d/%d", m.faceIndices[off + size_t(i)] + 1, m.faceUvIndices[off + size_t(i)] + 1);
            out += buf;
        }
        out += "\n";
        off += size_t(n);
    }
    return out;
}

}  // namespace scree
