#include "RockCage.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>
#include <map>
#include <tuple>
#include <vector>

#include "core/Noise.h"
#include "core/Rng.h"

namespace scree {

namespace {
// The stone's proportions scaled so that the cage's half-width along x is `halfWidth` metres
// (deep fracture planes shrink it; the bundled stones keep the size the level was laid out with).
StoneDesc sized(StoneDesc d, float halfWidth) {
    for (int pass = 0; pass < 3; ++pass) {
        const PolyMesh m = generateStoneCage(d);
        float x = 0.f;
        for (const glm::vec3& p : m.positions) x = std::max(x, std::fabs(p.x));
        if (x > 0.f) d.axes *= halfWidth / x;
    }
    return d;
}
}  // namespace

StoneDesc boulderStone(uint32_t seed) {
    StoneDesc d;
    d.seed = seed;
    d.gridPerFace = 8;
    d.axes = {1.15f, 0.8f, 0.95f};
    d.rounding = 0.35f;
    d.cuts = 18;
    d.cutMin = 0.32f, d.cutMax = 0.6f;
    d.bump = 0.06f;
    d.crackDepth = 0.03f, d.crackScale = 2.2f;
    d.strataDepth = 0.008f, d.strataPerMetre = 7.f;
    return sized(d, 1.15f);
}

StoneDesc slabStone(uint32_t seed) {
    StoneDesc d;
    d.seed = seed;
    d.gridPerFace = 8;
    d.axes = {1.5f, 0.3f, 1.05f};
    d.rounding = 0.15f;
    d.cuts = 8;
    d.cutMin = 0.62f, d.cutMax = 0.8f;
    d.cutUpMin = -0.25f;  // its breaks are its edges, not its faces
    d.bump = 0.05f;
    d.crackDepth = 0.022f, d.crackScale = 3.5f;
    d.strataDepth = 0.03f, d.strataPerMetre = 11.f;  // a bedded stone: split along its layers
    d.pitDepth = 0.008f;
    return sized(d, 1.5f);
}

namespace {
struct Plane {
    glm::vec3 n;
    float d;
};
// The fracture planes of a stone (the same for its cage and its high version).
std::vector<Plane> fracturePlanes(const StoneDesc& d) {
    Rng rng(d.seed);
    std::vector<Plane> cuts;
    for (int c = 0; c < d.cuts; ++c) {
        float z = rng.uniform(d.cutUpMin, 1.f), a = rng.uniform(0.f, 6.2831853f);
        float r = std::sqrt(std::max(0.f, 1.f - z * z));
        // The direction on the unit sphere, then scaled to the stone's proportions: a plane whose
        // distance is a fraction of the extent along its normal.
        glm::vec3 u(r * std::cos(a), z, r * std::sin(a));
        u = glm::vec3(u.x, u.y, u.z);
        const glm::vec3 n = glm::normalize(u / d.axes);
        const float extent = glm::length(d.axes * n);  // support of the ellipsoid along n
        cuts.push_back({n, rng.uniform(d.cutMin, d.cutMax) * extent});
    }
    return cuts;
}
// The stone is the intersection of a rounded body and the half-spaces behind its fracture planes,
// all of which hold the centre: a star-shaped body. A point is cut back along its ray from the
// centre (not projected onto the planes, which folds the surface where two planes meet and gives
// the level set patches of inverted sign): every ray meets the surface once, and the facets are
// exactly flat.
glm::vec3 cut(glm::vec3 q, const std::vector<Plane>& cuts) {
    const float r = glm::length(q);
    if (!(r > 0.f)) return q;
    const glm::vec3 s = q / r;
    float rr = r;
    for (const Plane& pl : cuts) {
        const float c = glm::dot(s, pl.n);
        if (c > 1e-4f) rr = std::min(rr, pl.d / c);
    }
    return s * rr;
}
}  // namespace

void detailStone(TriMesh& high, const StoneDesc& d) {
    // The planes a little inside the limit surface's (which lies inside the cage): the high
    // version's facets are flat, with crisp edges.
    std::vector<Plane> cuts = fracturePlanes(d);
    for (Plane& pl : cuts) pl.d -= 0.012f;
    for (Vertex& v : high.vertices) {
        const glm::vec3 p = v.position, n = glm::normalize(v.normal);
        // Ridged noise is 1 on its ridges: cracks are its narrow valleys inverted.
        const float crack = std::pow(std::clamp(ridged3(p * d.crackScale, {.octaves = 3, .seed = d.seed + 21}), 0.f, 1.f), 4.f);
        float strata = 0.f;
        if (d.strataPerMetre > 0.f) {
            const float y = p.y + 0.04f * fbm3(p * 1.3f, {.octaves = 2, .seed = d.seed + 22});
            const float s = 0.5f + 0.5f * std::cos(y * d.strataPerMetre * 6.2831853f);
            strata = std::pow(s, 8.f);  // narrow grooves between broad beds
        }
        const float pits = std::max(0.f, fbm3(p * d.pitScale, {.octaves = 3, .seed = d.seed + 23}) - 0.15f);
        const float grain = fbm3(p * d.grainScale, {.octaves = 2, .seed = d.seed + 24});
        const float large = fbm3(p * 1.1f, {.octaves = 3, .seed = d.seed + 25});
        glm::vec3 q = p + n * (0.015f * large - d.crackDepth * crack - d.strataDepth * strata - d.pitDepth * pits);
        // The planes again: the facets are flat where the cracks do not reach into them.
        glm::vec3 c = cut(q, cuts);
        q = c + n * (d.grainDepth * grain);
        v.position = q;
    }
}

PolyMesh generateStoneCage(const StoneDesc& d) {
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
    // Shape: round the box towards an ellipsoid, stretch it, chip it with planes, roughen it.
    const std::vector<Plane> cuts = fracturePlanes(d);
    for (glm::vec3& p : m.positions) {
        glm::vec3 s = glm::normalize(p);
        glm::vec3 q = glm::mix(p / std::max({std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)}) * 0.85f, s, d.rounding);
        q *= d.axes;
        float bump = fbm3(s * 1.7f, {.octaves = 3, .seed = d.seed + 11});
        q += glm::normalize(q) * bump * d.bump;
        p = cut(q, cuts);  // last: the cage lies inside its planes (the high version cuts again, just inside)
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
