#include "asset/Polygon.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

namespace scree {

glm::vec3 newellNormal(const std::vector<glm::vec3>& p) {
    glm::dvec3 n(0.0);
    const size_t count = p.size();
    for (size_t i = 0; i < count; ++i) {
        const glm::dvec3 a(p[i]), b(p[(i + 1) % count]);
        n.x += (a.y - b.y) * (a.z + b.z);
        n.y += (a.z - b.z) * (a.x + b.x);
        n.z += (a.x - b.x) * (a.y + b.y);
    }
    return glm::vec3(n);
}

namespace {
// The polygon in its plane: u, v axes perpendicular to the Newell normal (counter-clockwise stays so).
std::vector<glm::dvec2> planar(const std::vector<glm::vec3>& p, glm::dvec3& normal) {
    normal = glm::dvec3(newellNormal(p));
    double len = glm::length(normal);
    normal = len > 0.0 ? normal / len : glm::dvec3(0, 0, 1);
    glm::dvec3 ref = std::fabs(normal.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    glm::dvec3 u = glm::normalize(glm::cross(ref, normal)), v = glm::cross(normal, u);
    std::vector<glm::dvec2> q;
    q.reserve(p.size());
    for (const glm::vec3& x : p) q.emplace_back(glm::dot(glm::dvec3(x), u), glm::dot(glm::dvec3(x), v));
    return q;
}
double cross2(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
    return (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
}
}  // namespace

bool isConvexPolygon(const std::vector<glm::vec3>& p) {
    const size_t n = p.size();
    if (n < 3) return false;
    glm::dvec3 normal;
    std::vector<glm::dvec2> q = planar(p, normal);
    double area = 0.0;
    for (size_t i = 0; i < n; ++i) area += q[i].x * q[(i + 1) % n].y - q[(i + 1) % n].x * q[i].y;
    const double eps = 1e-9 * std::fabs(area);
    for (size_t i = 0; i < n; ++i)
        if (cross2(q[(i + n - 1) % n], q[i], q[(i + 1) % n]) <= eps) return false;  // reflex or flat corner
    return true;
}

bool keepAsNgon(const std::vector<glm::vec3>& p) {
    if (p.size() == 3) return true;
    return int(p.size()) <= kMaxKeptNgonVertices && isConvexPolygon(p);
}

std::vector<std::array<int, 3>> triangulatePolygon(const std::vector<glm::vec3>& p, bool* selfIntersecting) {
    std::vector<std::array<int, 3>> tris;
    const int n = int(p.size());
    if (selfIntersecting) *selfIntersecting = false;
    if (n < 3) return tris;
    tris.reserve(size_t(n - 2));
    glm::dvec3 normal;
    std::vector<glm::dvec2> q = planar(p, normal);
    // Doubly linked ring of the corners left.
    std::vector<int> prev(static_cast<size_t>(n)), next(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) {
        prev[size_t(i)] = (i + n - 1) % n;
        next[size_t(i)] = (i + 1) % n;
    }
    auto convex = [&](int i) { return cross2(q[size_t(prev[size_t(i)])], q[size_t(i)], q[size_t(next[size_t(i)])]) > 0.0; };
    auto inside = [&](const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c, const glm::dvec2& x) {
        return cross2(a, b, x) >= 0.0 && cross2(b, c, x) >= 0.0 && cross2(c, a, x) >= 0.0;
    };
    // An ear: a convex corner whose triangle holds no other remaining reflex corner (a corner at the
    // same position as one of the triangle's, as in a polygon that touches itself, does not count).
    auto isEar = [&](int i) {
        if (!convex(i)) return false;
        const int a = prev[size_t(i)], c = next[size_t(i)];
        for (int j = next[size_t(c)]; j != a; j = next[size_t(j)]) {
            if (convex(j)) continue;
            const glm::dvec2& x = q[size_t(j)];
            if (x == q[size_t(a)] || x == q[size_t(i)] || x == q[size_t(c)]) continue;
            if (inside(q[size_t(a)], q[size_t(i)], q[size_t(c)], x)) return false;
        }
        return true;
    };
    int left = n, cur = 0, sinceEar = 0;
    while (left > 3) {
        if (isEar(cur)) {
            const int a = prev[size_t(cur)], c = next[size_t(cur)];
            tris.push_back({a, cur, c});
            next[size_t(a)] = c;
            prev[size_t(c)] = a;
            --left;
            sinceEar = 0;
            cur = a;  // the neighbours' convexity changed: look there first
            continue;
        }
        cur = next[size_t(cur)];
        if (++sinceEar > left) {
            // No ear in a whole round: the polygon crosses itself (or is degenerate). Fan the rest.
            if (selfIntersecting) *selfIntersecting = true;
            const int a = cur;
            for (int j = next[size_t(a)]; next[size_t(j)] != a; j = next[size_t(j)]) tris.push_back({a, j, next[size_t(j)]});
            return tris;
        }
    }
    tris.push_back({prev[size_t(cur)], cur, next[size_t(cur)]});
    return tris;
}

}  // namespace scree
