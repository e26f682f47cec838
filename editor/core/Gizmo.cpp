#include "Gizmo.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

namespace scree::editor {

namespace {
float segmentDistance(glm::vec2 p, glm::vec2 a, glm::vec2 b) {
    const glm::vec2 ab = b - a;
    const float t = std::clamp(glm::dot(p - a, ab) / std::max(glm::dot(ab, ab), 1e-6f), 0.f, 1.f);
    return glm::length(p - (a + ab * t));
}
bool rayPlane(glm::vec3 o, glm::vec3 d, glm::vec3 p, glm::vec3 n, glm::vec3& hit) {
    const float den = glm::dot(d, n);
    if (std::fabs(den) < 1e-6f) return false;
    const float t = glm::dot(p - o, n) / den;
    if (t < 0.f) return false;
    hit = o + d * t;
    return true;
}
// The parameter along the line (p, a) closest to the ray (o, d).
float closestOnLine(glm::vec3 o, glm::vec3 d, glm::vec3 p, glm::vec3 a) {
    const glm::vec3 w = p - o;
    const float b = glm::dot(a, d), dd = glm::dot(a, w), e = glm::dot(d, w);
    const float den = 1.f - b * b;
    if (std::fabs(den) < 1e-6f) return 0.f;
    return (b * e - dd) / den;
}
bool isMove(Handle h) { return h == Handle::X || h == Handle::Y || h == Handle::Z || h == Handle::XY || h == Handle::XZ || h == Handle::YZ || h == Handle::Ground; }
bool isRotate(Handle h) { return h == Handle::RX || h == Handle::RY || h == Handle::RZ; }
}  // namespace

Handle handleNamed(std::string_view n) {
    static const std::pair<const char*, Handle> names[] = {{"x", Handle::X},   {"y", Handle::Y},   {"z", Handle::Z},   {"xy", Handle::XY}, {"xz", Handle::XZ},
                                                           {"yz", Handle::YZ}, {"ground", Handle::Ground}, {"rx", Handle::RX}, {"ry", Handle::RY}, {"rz", Handle::RZ},
                                                           {"sx", Handle::SX}, {"sy", Handle::SY}, {"sz", Handle::SZ}, {"s", Handle::SUniform}};
    for (const auto& [k, h] : names)
        if (n == k) return h;
    return Handle::None;
}

int axisOf(Handle h) {
    switch (h) {
        case Handle::X: case Handle::RX: case Handle::SX: case Handle::YZ: return 0;
        case Handle::Y: case Handle::RY: case Handle::SY: case Handle::XZ: return 1;
        case Handle::Z: case Handle::RZ: case Handle::SZ: case Handle::XY: return 2;
        default: return -1;
    }
}

GizmoView GizmoView::of(const ViewCamera& cam, glm::vec2 size, float uiScale) {
    GizmoView v;
    v.size = glm::max(size, glm::vec2(1.f));
    v.viewProj = viewProjection(cam, v.size);
    v.eye = cam.eye();
    v.fov = cam.fov;
    v.uiScale = uiScale;
    return v;
}

GizmoFrame gizmoFrame(const World& w, const std::vector<Address>& rocks, bool local, const GizmoView& v) {
    GizmoFrame f;
    glm::vec3 sum(0.f);
    int n = 0;
    for (const Address& a : rocks)
        if (Result<Pose> p = poseOf(w, a)) sum += p->position, ++n;
    if (!n) return f;
    f.valid = true;
    f.pivot = sum / float(n);
    if (local)
        if (Result<Pose> p = poseOf(w, rocks.front())) f.axes = glm::mat3_cast(p->rotation);
    const float d = glm::length(v.eye - f.pivot);
    f.length = d * std::tan(glm::radians(v.fov) * 0.5f) * 2.f * (95.f * v.uiScale / std::max(v.size.y, 1.f));
    return f;
}

glm::vec2 handlePoint(Handle h, const GizmoFrame& f, const GizmoView& v) {
    const glm::vec3 p = f.pivot;
    const glm::mat3& ax = f.axes;
    const float L = f.length;
    const int i = axisOf(h);
    switch (h) {
        case Handle::X: case Handle::Y: case Handle::Z: return v.project(p + ax[i] * L * 0.75f);
        case Handle::SX: case Handle::SY: case Handle::SZ: return v.project(p + ax[i] * L);
        case Handle::XY: case Handle::XZ: case Handle::YZ: {
            const int u = (i + 1) % 3, w = (i + 2) % 3;
            return v.project(p + (ax[u] + ax[w]) * L * 0.37f);
        }
        case Handle::RX: case Handle::RY: case Handle::RZ: {
            // The ring's point nearest the viewer's side: the one most facing the camera.
            const int u = (i + 1) % 3, w = (i + 2) % 3;
            glm::vec2 best = v.project(p + ax[u] * L);
            float bestDepth = 1e30f;
            for (int k = 0; k < 16; ++k) {
                const float t = float(k) / 16.f * 6.2831853f;
                const glm::vec3 q = p + (std::cos(t) * ax[u] + std::sin(t) * ax[w]) * L;
                const float depth = glm::length(q - v.eye);
                if (depth < bestDepth) bestDepth = depth, best = v.project(q);
            }
            return best;
        }
        default: return v.project(p);
    }
}

Handle hitGizmo(GizmoMode mode, const GizmoFrame& f, const GizmoView& v, glm::vec2 m) {
    if (!f.valid) return Handle::None;
    const glm::vec3 p = f.pivot;
    const glm::mat3& ax = f.axes;
    const float L = f.length;
    const float tol = 7.f * v.uiScale;
    const glm::vec2 c = v.project(p);
    if (mode == GizmoMode::Translate) {
        if (glm::length(m - c) < 10.f * v.uiScale) return Handle::Ground;
        const Handle planes[3] = {Handle::YZ, Handle::XZ, Handle::XY};
        for (int i = 0; i < 3; ++i) {
            const int u = (i + 1) % 3, w = (i + 2) % 3;
            const glm::vec2 q0 = v.project(p + (ax[u] * 0.25f + ax[w] * 0.25f) * L), q1 = v.project(p + (ax[u] * 0.5f + ax[w] * 0.5f) * L);
            if (glm::length(m - 0.5f * (q0 + q1)) < glm::length(q1 - q0) * 0.4f) return planes[i];
        }
        const Handle axes[3] = {Handle::X, Handle::Y, Handle::Z};
        for (int i = 0; i < 3; ++i)
            if (segmentDistance(m, c, v.project(p + ax[i] * L)) < tol && glm::length(m - c) > 8.f) return axes[i];
    } else if (mode == GizmoMode::Rotate) {
        const Handle rings[3] = {Handle::RX, Handle::RY, Handle::RZ};
        float best = tol;
        Handle hit = Handle::None;
        for (int i = 0; i < 3; ++i) {
            const int u = (i + 1) % 3, w = (i + 2) % 3;
            glm::vec2 prev = v.project(p + ax[u] * L);
            for (int k = 1; k <= 48; ++k) {
                const float t = float(k) / 48.f * 6.2831853f;
                const glm::vec2 q = v.project(p + (std::cos(t) * ax[u] + std::sin(t) * ax[w]) * L);
                const float d = segmentDistance(m, prev, q);
                if (d < best) best = d, hit = rings[i];
                prev = q;
            }
        }
        return hit;
    } else {
        if (glm::length(m - c) < 10.f * v.uiScale) return Handle::SUniform;
        const Handle axes[3] = {Handle::SX, Handle::SY, Handle::SZ};
        for (int i = 0; i < 3; ++i)
            if (segmentDistance(m, c, v.project(p + ax[i] * L)) < tol) return axes[i];
    }
    return Handle::None;
}

GizmoDrag::GizmoDrag(Handle h, glm::vec2 mouse, const World& w, const std::vector<Address>& rocks, const GizmoFrame& f, const GizmoView& v)
    : mHandle(h), mFrame(f), mMouse0(mouse) {
    for (const Address& a : rocks)
        if (Result<Pose> p = poseOf(w, a)) mStart.emplace_back(a, *p);
    glm::vec3 o, d;
    v.ray(mouse, o, d);
    const int i = axisOf(h);
    if (h == Handle::X || h == Handle::Y || h == Handle::Z) {
        mAxis = f.axes[i];
        mT0 = closestOnLine(o, d, f.pivot, mAxis);
    } else if (h == Handle::XY || h == Handle::XZ || h == Handle::YZ) {
        mAxis = f.axes[i];
        if (!rayPlane(o, d, f.pivot, mAxis, mHit0)) mHit0 = f.pivot;
    } else if (h == Handle::Ground) {
        std::optional<glm::vec3> hit = w.terrain() ? raycastTerrain(*w.terrain(), o, d) : std::nullopt;
        if (!hit) {
            glm::vec3 q;
            if (rayPlane(o, d, f.pivot, glm::vec3(0, 1, 0), q)) hit = q;
        }
        mHit0 = hit ? *hit : f.pivot;
    } else if (isRotate(h)) {
        mAxis = f.axes[i];
        if (!rayPlane(o, d, f.pivot, mAxis, mHit0)) mHit0 = f.pivot + f.axes[(i + 1) % 3];
    } else {
        mAxis = i >= 0 ? f.axes[i] : glm::vec3(1.f);
    }
}

Edit GizmoDrag::update(glm::vec2 mouse, bool snap, const World& w, const GizmoView& v) {
    glm::vec3 o, d;
    v.ray(mouse, o, d);
    std::vector<std::pair<Address, Pose>> poses = mStart;
    std::string label;
    unsigned fields = 0;
    const Handle h = mHandle;
    const size_t n = poses.size();
    const std::string what = n == 1 ? "rock" : std::to_string(n) + " rocks";
    const Edit none = batch({}, "");
    if (isMove(h)) {
        glm::vec3 delta(0.f);
        if (h == Handle::X || h == Handle::Y || h == Handle::Z) {
            float t = closestOnLine(o, d, mFrame.pivot, mAxis) - mT0;
            if (snap) t = std::round(t * 2.f) / 2.f;  // half metres
            delta = mAxis * t;
        } else if (h == Handle::Ground) {
            std::optional<glm::vec3> hit = w.terrain() ? raycastTerrain(*w.terrain(), o, d) : std::nullopt;
            if (!hit) return none;
            delta = *hit - mHit0;
        } else {
            glm::vec3 hit;
            if (!rayPlane(o, d, mFrame.pivot, mAxis, hit)) return none;
            delta = hit - mHit0;
            if (snap) delta = glm::round(delta * 2.f) / 2.f;
        }
        for (auto& [a, p] : poses) {
            if (h == Handle::Ground && w.terrain()) {
                // Along the ground: the rock keeps its height above the terrain.
                const float above = p.position.y - w.terrain()->height(p.position.x, p.position.z);
                p.position.x += delta.x;
                p.position.z += delta.z;
                p.position.y = w.terrain()->height(p.position.x, p.position.z) + above;
            } else {
                p.position += delta;
            }
        }
        label = "Move " + what + (h == Handle::Ground ? " along the ground" : "");
        fields = posefield::kPosition;
    } else if (isRotate(h)) {
        glm::vec3 hit;
        if (!rayPlane(o, d, mFrame.pivot, mAxis, hit)) return none;
        const glm::vec3 a0 = mHit0 - mFrame.pivot, a1 = hit - mFrame.pivot;
        float angle = std::atan2(glm::dot(glm::cross(a0, a1), mAxis), glm::dot(a0, a1));
        if (snap) angle = glm::radians(std::round(glm::degrees(angle) / 15.f) * 15.f);
        const glm::quat q = glm::angleAxis(angle, mAxis);
        for (auto& [a, p] : poses) {
            p.position = mFrame.pivot + q * (p.position - mFrame.pivot);
            p.rotation = glm::normalize(q * p.rotation);
        }
        label = "Rotate " + what;
        fields = posefield::kRotation | (n > 1 ? posefield::kPosition : 0u);
    } else {
        // Scale: the mouse's travel along the handle's direction on screen (or up-right for the
        // uniform handle), 100 points doubling.
        glm::vec2 dir(0.7071f, -0.7071f);
        if (h != Handle::SUniform) {
            const glm::vec2 a = v.project(mFrame.pivot), b = v.project(mFrame.pivot + mAxis * mFrame.length);
            if (glm::length(b - a) > 1.f) dir = glm::normalize(b - a);
        }
        float f = std::pow(2.f, glm::dot(mouse - mMouse0, dir) / (100.f * v.uiScale));
        if (snap) f = std::max(0.1f, std::round(f * 10.f) / 10.f);
        f = std::clamp(f, 0.01f, 100.f);
        const int i = axisOf(h);
        for (auto& [a, p] : poses) {
            if (h == Handle::SUniform) {
                p.scale *= f;
                p.position = mFrame.pivot + (p.position - mFrame.pivot) * f;
            } else {
                p.scale[i] *= f;  // along the rock's own axis
            }
        }
        label = "Scale " + what;
        fields = posefield::kScale | (h == Handle::SUniform && n > 1 ? posefield::kPosition : 0u);
    }
    // Where it began, before anything moved: no edit (a click on a handle changes nothing).
    mAtStart = poses == mStart;
    if (mAtStart && !mApplied) return none;
    mApplied = true;
    return setPoses(w, poses, label, fields);
}

}  // namespace scree::editor
