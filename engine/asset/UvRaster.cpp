#include "asset/UvRaster.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

namespace scree {

UvRaster rasterizeUv(const TriMesh& mesh, int w, int h) {
    UvRaster r;
    r.width = w;
    r.height = h;
    size_t n = size_t(w) * size_t(h);
    r.covered.assign(n, 0);
    r.position.assign(n, glm::vec3(0.f));
    r.normal.assign(n, glm::vec3(0.f, 1.f, 0.f));
    r.tangent.assign(n, glm::vec4(1.f, 0.f, 0.f, 1.f));
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const Vertex& a = mesh.vertices[mesh.indices[t]];
        const Vertex& b = mesh.vertices[mesh.indices[t + 1]];
        const Vertex& c = mesh.vertices[mesh.indices[t + 2]];
        // Texel space, y down.
        auto tx = [&](const Vertex& v) { return glm::vec2(v.uv.x * float(w), (1.f - v.uv.y) * float(h)); };
        glm::vec2 pa = tx(a), pb = tx(b), pc = tx(c);
        float area = (pb.x - pa.x) * (pc.y - pa.y) - (pc.x - pa.x) * (pb.y - pa.y);
        if (std::fabs(area) < 1e-12f) continue;
        int x0 = std::max(0, int(std::floor(std::min({pa.x, pb.x, pc.x}))));
        int x1 = std::min(w - 1, int(std::ceil(std::max({pa.x, pb.x, pc.x}))));
        int y0 = std::max(0, int(std::floor(std::min({pa.y, pb.y, pc.y}))));
        int y1 = std::min(h - 1, int(std::ceil(std::max({pa.y, pb.y, pc.y}))));
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x) {
                glm::vec2 p(float(x) + 0.5f, float(y) + 0.5f);
                float w0 = ((pb.x - p.x) * (pc.y - p.y) - (pc.x - p.x) * (pb.y - p.y)) / area;
                float w1 = ((pc.x - p.x) * (pa.y - p.y) - (pa.x - p.x) * (pc.y - p.y)) / area;
                float w2 = 1.f - w0 - w1;
                const float e = -1e-4f;
                if (w0 < e || w1 < e || w2 < e) continue;
                size_t i = r.index(x, y);
                r.covered[i] = 1;
                r.position[i] = w0 * a.position + w1 * b.position + w2 * c.position;
                r.normal[i] = glm::normalize(w0 * a.normal + w1 * b.normal + w2 * c.normal);
                glm::vec3 tg = w0 * glm::vec3(a.tangent) + w1 * glm::vec3(b.tangent) + w2 * glm::vec3(c.tangent);
                tg -= r.normal[i] * glm::dot(r.normal[i], tg);
                float len = glm::length(tg);
                r.tangent[i] = glm::vec4(len > 1e-8f ? tg / len : glm::vec3(1, 0, 0), a.tangent.w);
            }
    }
    return r;
}

void dilate(Image& img, const std::vector<uint8_t>& coveredIn, int passes) {
    std::vector<uint8_t> covered = coveredIn;
    const int w = img.width, h = img.height, ch = img.channels;
    for (int pass = 0; pass < passes; ++pass) {
        std::vector<uint8_t> next = covered;
        Image src = img;
        bool any = false;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                if (covered[size_t(y) * size_t(w) + size_t(x)]) continue;
                float sum[4] = {0, 0, 0, 0};
                int count = 0;
                for (int dy = -1; dy <= 1; ++dy)
                    for (int dx = -1; dx <= 1; ++dx) {
                        int nx = x + dx, ny = y + dy;
                        if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
                        if (!covered[size_t(ny) * size_t(w) + size_t(nx)]) continue;
                        const float* s = src.at(nx, ny);
                        for (int c = 0; c < ch; ++c) sum[c] += s[c];
                        ++count;
                    }
                if (!count) continue;
                float* d = img.at(x, y);
                for (int c = 0; c < ch; ++c) d[c] = sum[c] / float(count);
                next[size_t(y) * size_t(w) + size_t(x)] = 1;
                any = true;
            }
        covered.swap(next);
        if (!any) break;
    }
}

}  // namespace scree
