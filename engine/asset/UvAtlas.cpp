#include "asset/UvAtlas.h"

#include <algorithm>
#include <cmath>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <map>
#include <numeric>

#include "asset/Polygon.h"

namespace scree {
namespace {

struct Chart {
    std::vector<int> faces;
    int axis = 0;  // 0..5: +X -X +Y -Y +Z -Z
    glm::dvec2 lo{0.0}, hi{0.0};
    glm::dvec2 at{0.0};  // packed position of lo (UV units, before the region offset)
};

// Projection axes with cross(u, v) = the axis, so a face counter-clockwise from outside stays so in UV.
void axesOf(int axis, glm::dvec3& u, glm::dvec3& v) {
    static const glm::dvec3 U[6] = {{0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}, {1, 0, 0}, {-1, 0, 0}};
    static const glm::dvec3 V[6] = {{0, 0, 1}, {0, 0, 1}, {1, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 1, 0}};
    u = U[axis];
    v = V[axis];
}

int dominantAxis(const glm::vec3& n) {
    const glm::vec3 a = glm::abs(n);
    int k = a.x >= a.y && a.x >= a.z ? 0 : a.y >= a.z ? 1 : 2;
    return 2 * k + (n[k] < 0.f ? 1 : 0);
}

int findRoot(std::vector<int>& parent, int x) {
    while (parent[size_t(x)] != x) x = parent[size_t(x)] = parent[size_t(parent[size_t(x)])];
    return x;
}

double cross2(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
    return (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
}

// Rasterises triangles (a fan per face) onto a grid over [lo, hi]; calls `cell(i)` for every cell
// centre each triangle covers.
template <class F>
void rasterFan(const std::vector<glm::dvec2>& poly, glm::dvec2 lo, glm::dvec2 hi, int gw, int gh, F&& cell) {
    const glm::dvec2 size = glm::max(hi - lo, glm::dvec2(1e-12));
    for (size_t k = 1; k + 1 < poly.size(); ++k) {
        glm::dvec2 t[3] = {poly[0], poly[k], poly[k + 1]};
        for (glm::dvec2& p : t) p = (p - lo) / size * glm::dvec2(gw, gh);
        double area = cross2(t[0], t[1], t[2]);
        if (std::fabs(area) < 1e-12) continue;
        if (area < 0) std::swap(t[1], t[2]);
        int x0 = std::max(0, int(std::floor(std::min({t[0].x, t[1].x, t[2].x}))));
        int x1 = std::min(gw - 1, int(std::ceil(std::max({t[0].x, t[1].x, t[2].x}))));
        int y0 = std::max(0, int(std::floor(std::min({t[0].y, t[1].y, t[2].y}))));
        int y1 = std::min(gh - 1, int(std::ceil(std::max({t[0].y, t[1].y, t[2].y}))));
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x) {
                glm::dvec2 c(x + 0.5, y + 0.5);
                if (cross2(t[0], t[1], c) > 0 && cross2(t[1], t[2], c) > 0 && cross2(t[2], t[0], c) > 0) cell(y * gw + x);
            }
    }
}

// The largest axis-aligned rectangle of free cells (the histogram method), in [0,1]^2 units.
void largestFreeRect(const std::vector<uint8_t>& used, int g, glm::dvec2& lo, glm::dvec2& hi) {
    std::vector<int> heights(size_t(g), 0);
    long best = 0;
    int bx0 = 0, bx1 = 0, by0 = 0, by1 = 0;
    for (int y = 0; y < g; ++y) {
        for (int x = 0; x < g; ++x) heights[size_t(x)] = used[size_t(y * g + x)] ? 0 : heights[size_t(x)] + 1;
        std::vector<int> stack;
        for (int x = 0; x <= g; ++x) {
            int h = x < g ? heights[size_t(x)] : 0;
            while (!stack.empty() && heights[size_t(stack.back())] >= h) {
                int top = stack.back();
                stack.pop_back();
                int left = stack.empty() ? 0 : stack.back() + 1;
                long area = long(heights[size_t(top)]) * (x - left);
                if (area > best) {
                    best = area;
                    bx0 = left;
                    bx1 = x;
                    by1 = y + 1;
                    by0 = y + 1 - heights[size_t(top)];
                }
            }
            stack.push_back(x);
        }
    }
    lo = glm::dvec2(bx0, by0) / double(g);
    hi = glm::dvec2(bx1, by1) / double(g);
}

// Shelf packing of the charts at `scale` with `margin` around each; true when they fit in `size`.
bool shelfPack(std::vector<Chart>& charts, const std::vector<size_t>& order, double scale, double margin, glm::dvec2 size) {
    double x = 0.0, y = 0.0, shelf = 0.0;
    for (size_t i : order) {
        Chart& c = charts[i];
        const glm::dvec2 s = (c.hi - c.lo) * scale + 2.0 * margin;
        if (s.x > size.x) return false;
        if (x + s.x > size.x) {
            y += shelf;
            x = 0.0;
            shelf = 0.0;
        }
        if (y + s.y > size.y) return false;
        c.at = glm::dvec2(x, y) + margin;
        x += s.x;
        shelf = std::max(shelf, s.y);
    }
    return true;
}

}  // namespace

UvFillReport fillMissingUvs(PolyMesh& m) {
    UvFillReport report;
    const size_t nf = m.faceSizes.size();
    if (m.faceUvIndices.size() != m.faceIndices.size()) m.faceUvIndices.assign(m.faceIndices.size(), -1);
    std::vector<size_t> offset(nf + 1, 0);
    for (size_t f = 0; f < nf; ++f) offset[f + 1] = offset[f] + size_t(m.faceSizes[f]);
    std::vector<uint8_t> need(nf, 0);
    for (size_t f = 0; f < nf; ++f)
        for (size_t k = offset[f]; k < offset[f + 1]; ++k)
            if (m.faceUvIndices[k] < 0 || size_t(m.faceUvIndices[k]) >= m.uvs.size()) need[f] = 1;
    std::vector<int> missing;
    for (size_t f = 0; f < nf; ++f)
        if (need[f]) missing.push_back(int(f));
    if (missing.empty()) return report;
    report.faces = missing.size();

    auto corners = [&](int f) {
        std::vector<glm::vec3> pts;
        for (size_t k = offset[size_t(f)]; k < offset[size_t(f) + 1]; ++k) pts.push_back(m.positions[size_t(m.faceIndices[k])]);
        return pts;
    };
    std::vector<int> axis(nf, 0);
    for (int f : missing) axis[size_t(f)] = dominantAxis(newellNormal(corners(f)));

    // Charts: faces without UVs joined across shared edges when they face the same axis.
    std::vector<int> parent(nf);
    std::iota(parent.begin(), parent.end(), 0);
    std::map<std::pair<int, int>, int> edges;
    for (int f : missing)
        for (size_t k = offset[size_t(f)]; k < offset[size_t(f) + 1]; ++k) {
            size_t k2 = k + 1 == offset[size_t(f) + 1] ? offset[size_t(f)] : k + 1;
            int a = m.faceIndices[k], b = m.faceIndices[k2];
            auto key = std::make_pair(std::min(a, b), std::max(a, b));
            auto [it, fresh] = edges.emplace(key, f);
            if (!fresh && axis[size_t(it->second)] == axis[size_t(f)]) parent[size_t(findRoot(parent, f))] = findRoot(parent, it->second);
        }
    std::map<int, size_t> chartOf;
    std::vector<Chart> charts;
    for (int f : missing) {
        int r = findRoot(parent, f);
        auto [it, fresh] = chartOf.emplace(r, charts.size());
        if (fresh) charts.push_back({.faces = {}, .axis = axis[size_t(f)]});
        charts[it->second].faces.push_back(f);
    }
    // Projection, and charts that would overlap themselves (a surface folding over in the
    // projection) split into single faces.
    std::vector<std::vector<glm::dvec2>> proj(nf);
    auto project = [&](Chart& c) {
        glm::dvec3 u, v;
        axesOf(c.axis, u, v);
        c.lo = glm::dvec2(1e300);
        c.hi = glm::dvec2(-1e300);
        for (int f : c.faces) {
            proj[size_t(f)].clear();
            for (const glm::vec3& p : corners(f)) {
                glm::dvec2 q(glm::dot(glm::dvec3(p), u), glm::dot(glm::dvec3(p), v));
                proj[size_t(f)].push_back(q);
                c.lo = glm::min(c.lo, q);
                c.hi = glm::max(c.hi, q);
            }
        }
    };
    std::vector<Chart> split;
    for (Chart& c : charts) {
        project(c);
        if (c.faces.size() == 1) {
            split.push_back(std::move(c));
            continue;
        }
        const int g = 48;
        std::vector<uint8_t> count(size_t(g * g), 0);
        bool overlaps = false;
        for (int f : c.faces)
            rasterFan(proj[size_t(f)], c.lo, c.hi, g, g, [&](int i) {
                if (++count[size_t(i)] > 1) overlaps = true;
            });
        if (!overlaps) {
            split.push_back(std::move(c));
            continue;
        }
        for (int f : c.faces) {
            Chart one{.faces = {f}, .axis = c.axis};
            project(one);
            split.push_back(std::move(one));
        }
    }
    charts = std::move(split);
    report.charts = charts.size();

    // The region: all of [0,1]^2, or the largest rectangle the faces with UVs leave free.
    glm::dvec2 lo(0.0), hi(1.0);
    if (missing.size() < nf) {
        const int g = 256;
        std::vector<uint8_t> used(size_t(g * g), 0);
        for (size_t f = 0; f < nf; ++f) {
            if (need[f]) continue;
            std::vector<glm::dvec2> poly;
            for (size_t k = offset[f]; k < offset[f + 1]; ++k) poly.push_back(glm::clamp(glm::dvec2(m.uvs[size_t(m.faceUvIndices[k])]), 0.0, 1.0));
            rasterFan(poly, glm::dvec2(0.0), glm::dvec2(1.0), g, g, [&](int i) { used[size_t(i)] = 1; });
            for (const glm::dvec2& p : poly) {  // slivers thinner than a cell still claim their cells
                int x = std::min(g - 1, int(p.x * g)), y = std::min(g - 1, int(p.y * g));
                used[size_t(y * g + x)] = 1;
            }
        }
        // A cell's margin around what is used, so the packed charts keep off the existing ones.
        std::vector<uint8_t> grown = used;
        for (int y = 0; y < g; ++y)
            for (int x = 0; x < g; ++x)
                if (used[size_t(y * g + x)])
                    for (int dy = -1; dy <= 1; ++dy)
                        for (int dx = -1; dx <= 1; ++dx) {
                            int nx = x + dx, ny = y + dy;
                            if (nx >= 0 && ny >= 0 && nx < g && ny < g) grown[size_t(ny * g + nx)] = 1;
                        }
        largestFreeRect(grown, g, lo, hi);
    }
    // The kept UVs leave (almost) no room: the generated charts go to the next UV tile (u 1..2,
    // UDIM 1002), where a repeating texture reads the first tile again; the report says so.
    if ((hi.x - lo.x) * (hi.y - lo.y) < 0.05) {
        lo = glm::dvec2(1.0, 0.0);
        hi = glm::dvec2(2.0, 1.0);
        report.nextTile = true;
    }
    const glm::dvec2 size = hi - lo;
    report.regionArea = float(size.x * size.y);

    std::vector<size_t> order(charts.size());
    std::iota(order.begin(), order.end(), size_t(0));
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return charts[a].hi.y - charts[a].lo.y > charts[b].hi.y - charts[b].lo.y; });
    double biggest = 1e-12;
    for (const Chart& c : charts) biggest = std::max({biggest, c.hi.x - c.lo.x, c.hi.y - c.lo.y});
    double margin = 2.0 / 1024.0;  // two texels of a 1024 map on each side: room for the bake's padding
    double scale = 0.0;
    if (size.x > 0 && size.y > 0) {
        for (int attempt = 0; attempt < 12 && scale == 0.0; ++attempt, margin *= 0.5) {
            double a = 0.0, b = std::min(size.x, size.y) / biggest;
            if (!shelfPack(charts, order, 0.0, margin, size)) continue;
            for (int it = 0; it < 48; ++it) {
                double mid = 0.5 * (a + b);
                if (shelfPack(charts, order, mid, margin, size)) a = mid;
                else b = mid;
            }
            scale = a;
            shelfPack(charts, order, scale, margin, size);
        }
    }
    report.scale = float(scale);
    // Corners that share a vertex inside a chart share its UV value, so the subdivision sees one
    // continuous chart (seams only between charts).
    for (const Chart& c : charts) {
        std::map<int, int> shared;
        for (int f : c.faces) {
            const std::vector<glm::dvec2>& q = proj[size_t(f)];
            for (size_t k = 0; k < q.size(); ++k) {
                auto [it, fresh] = shared.emplace(m.faceIndices[offset[size_t(f)] + k], int(m.uvs.size()));
                if (fresh) {
                    glm::dvec2 uv = lo + c.at + (q[k] - c.lo) * scale;
                    m.uvs.emplace_back(float(uv.x), float(uv.y));
                }
                m.faceUvIndices[offset[size_t(f)] + k] = it->second;
            }
        }
    }
    return report;
}

}  // namespace scree
