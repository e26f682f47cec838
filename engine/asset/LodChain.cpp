#include "asset/LodChain.h"

#include <meshoptimizer.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <limits>

namespace scree {

namespace {

// Squared distance from p to the triangle abc (Ericson, Real-Time Collision Detection, 5.1.5).
float distanceSquared(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
    const glm::vec3 ab = b - a, ac = c - a, ap = p - a;
    const float d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
    auto sq = [](const glm::vec3& v) { return glm::dot(v, v); };
    if (d1 <= 0.f && d2 <= 0.f) return sq(ap);
    const glm::vec3 bp = p - b;
    const float d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
    if (d3 >= 0.f && d4 <= d3) return sq(bp);
    const float vc = d1 * d4 - d3 * d2;
    if (vc <= 0.f && d1 >= 0.f && d3 <= 0.f) return sq(ap - ab * (d1 / (d1 - d3)));
    const glm::vec3 cp = p - c;
    const float d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
    if (d6 >= 0.f && d5 <= d6) return sq(cp);
    const float vb = d5 * d2 - d1 * d6;
    if (vb <= 0.f && d2 >= 0.f && d6 <= 0.f) return sq(ap - ac * (d2 / (d2 - d6)));
    const float va = d3 * d6 - d5 * d4;
    if (va <= 0.f && (d4 - d3) >= 0.f && (d5 - d6) >= 0.f) return sq(bp - (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6))));
    const float denom = 1.f / (va + vb + vc);
    const float v = vb * denom, w = vc * denom;
    return sq(ap - ab * v - ac * w);
}

TriMesh compact(const TriMesh& src, std::vector<uint32_t> indices) {
    TriMesh m;
    meshopt_optimizeVertexCache(indices.data(), indices.data(), indices.size(), src.vertices.size());
    std::vector<Vertex> vertices(src.vertices.size());
    const size_t used = meshopt_optimizeVertexFetch(vertices.data(), indices.data(), indices.size(), src.vertices.data(),
                                                    src.vertices.size(), sizeof(Vertex));
    vertices.resize(used);
    m.vertices = std::move(vertices);
    m.indices = std::move(indices);
    m.computeBounds();
    return m;
}

}  // namespace

std::vector<TriMesh> simplifiedLods(const TriMesh& finest, size_t fromTriangles, size_t minTriangles) {
    std::vector<TriMesh> out;
    const size_t nv = finest.vertices.size();
    if (finest.indices.empty() || nv == 0) return out;
    // The subdivided rock's UV charts split its vertices at every seam (the cage's faces are charts
    // of their own), and meshoptimizer keeps seams: it could not go below a few thousand triangles.
    // So the shape is simplified on vertices welded by position, and each output triangle then
    // takes, per corner, the vertex of a chart that all three corners (else two) share.
    // Limit positions of neighbouring faces agree to rounding, not to the bit: welded on a grid of
    // 1e-5 of the mesh's extent.
    glm::vec3 lo = finest.vertices[0].position, hi = lo;
    for (const Vertex& v : finest.vertices) lo = glm::min(lo, v.position), hi = glm::max(hi, v.position);
    const float cell = std::max(std::max(hi.x - lo.x, hi.y - lo.y), std::max(hi.z - lo.z, 1e-12f)) * 1e-5f;
    std::vector<glm::ivec3> grid(nv);
    for (size_t i = 0; i < nv; ++i) grid[i] = glm::ivec3(glm::round((finest.vertices[i].position - lo) / cell));
    std::vector<uint32_t> welded(finest.indices.size());
    meshopt_generateShadowIndexBuffer(welded.data(), finest.indices.data(), finest.indices.size(), grid.data(), nv, sizeof(glm::ivec3),
                                      sizeof(glm::ivec3));
    // The simplifier gets the welded vertices only: a vertex buffer that still held the other
    // copies at a seam would make it lock those vertices (it finds them by position).
    std::vector<uint32_t> slot(nv, UINT32_MAX), original;
    std::vector<glm::vec3> positions;
    for (uint32_t& w : welded) {
        if (slot[w] == UINT32_MAX) {
            slot[w] = uint32_t(positions.size());
            positions.push_back(finest.vertices[w].position);
            original.push_back(w);
        }
        w = slot[w];
    }
    std::vector<uint32_t> chart(nv);
    for (uint32_t i = 0; i < nv; ++i) chart[i] = i;
    auto find = [&](uint32_t x) {
        while (chart[x] != x) x = chart[x] = chart[chart[x]];
        return x;
    };
    for (size_t t = 0; t + 2 < finest.indices.size(); t += 3)
        for (int k = 1; k < 3; ++k) {
            const uint32_t a = find(finest.indices[t]), b = find(finest.indices[t + size_t(k)]);
            if (a != b) chart[std::max(a, b)] = std::min(a, b);
        }
    std::vector<std::vector<uint32_t>> wedges(nv);  // welded vertex -> the vertices at its position
    {
        std::vector<uint8_t> seen(nv, 0);
        for (size_t i = 0; i < finest.indices.size(); ++i) {
            const uint32_t v = finest.indices[i];
            if (seen[v]) continue;
            seen[v] = 1;
            wedges[original[welded[i]]].push_back(v);
        }
    }
    auto unweld = [&](const std::vector<uint32_t>& tri) {
        std::vector<uint32_t> r(tri.size());
        for (size_t t = 0; t + 2 < tri.size(); t += 3) {
            const std::vector<uint32_t>* w[3] = {&wedges[original[tri[t]]], &wedges[original[tri[t + 1]]], &wedges[original[tri[t + 2]]]};
            uint32_t best[3] = {w[0]->front(), w[1]->front(), w[2]->front()};
            int bestShared = 0;
            for (uint32_t a : *w[0]) {  // a chart of corner 0 that the others reach
                uint32_t pick[3] = {a, w[1]->front(), w[2]->front()};
                int shared = 1;
                for (int k = 1; k < 3; ++k)
                    for (uint32_t b : *w[k])
                        if (find(b) == find(a)) {
                            pick[k] = b;
                            ++shared;
                            break;
                        }
                if (shared > bestShared) {
                    bestShared = shared;
                    std::copy(pick, pick + 3, best);
                }
                if (shared == 3) break;
            }
            std::copy(best, best + 3, r.begin() + std::ptrdiff_t(t));
        }
        return r;
    };
    std::vector<uint32_t> current = welded;
    size_t target = fromTriangles / 2;
    while (target >= std::max<size_t>(minTriangles, 1)) {
        std::vector<uint32_t> next(current.size());
        float error = 0.f;
        // Simplify the previous level (fast: its index list is already short); no error bound,
        // the triangle count is the target: lodErrors() measures the result against the finest.
        const size_t n = meshopt_simplify(next.data(), current.data(), current.size(), &positions[0].x, positions.size(),
                                          sizeof(glm::vec3), target * 3, 1.f, 0, &error);
        next.resize(n);
        if (n < 3 || n * 5 > current.size() * 4) break;  // it cannot go much further
        out.push_back(compact(finest, unweld(next)));
        current = std::move(next);
        target = n / 3 / 2;
    }
    return out;
}

std::vector<float> lodErrors(const std::vector<TriMesh>& levels, size_t samples) {
    std::vector<float> err(levels.size(), 0.f);
    if (levels.empty() || levels[0].vertices.empty()) return err;
    const std::vector<Vertex>& ref = levels[0].vertices;
    const size_t step = std::max<size_t>(1, ref.size() / std::max<size_t>(samples, 1));
    for (size_t l = 1; l < levels.size(); ++l) {
        const TriMesh& m = levels[l];
        float worst = 0.f;
        for (size_t i = 0; i < ref.size(); i += step) {
            const glm::vec3& p = ref[i].position;
            float best = std::numeric_limits<float>::max();
            for (size_t t = 0; t + 2 < m.indices.size() && best > 0.f; t += 3)
                best = std::min(best, distanceSquared(p, m.vertices[m.indices[t]].position, m.vertices[m.indices[t + 1]].position,
                                                      m.vertices[m.indices[t + 2]].position));
            worst = std::max(worst, best);
        }
        err[l] = std::max(err[l - 1], std::sqrt(worst));
    }
    return err;
}

}  // namespace scree
