// The viewport: the engine's picture of the world from the editor's camera (progressive while the
// view moves), navigation, picking and box selection, the selection's highlight and the gizmo,
// all drawn with ImGui's draw lists over the picture.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <imgui.h>

#include "App.h"
#include "Keys.h"
#include "Theme.h"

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
int axisOf(Handle h) {
    switch (h) {
        case Handle::X: case Handle::RX: case Handle::SX: case Handle::YZ: return 0;
        case Handle::Y: case Handle::RY: case Handle::SY: case Handle::XZ: return 1;
        case Handle::Z: case Handle::RZ: case Handle::SZ: case Handle::XY: return 2;
        default: return -1;
    }
}
ImU32 axisColor(int i) { return i == 0 ? kAxisX : i == 1 ? kAxisY : kAxisZ; }
}  // namespace

glm::mat4 App::viewProj() const {
    const Camera c = mCam.toCamera();
    glm::mat4 view = glm::lookAt(c.position, c.target, glm::vec3(0, 1, 0));
    const float aspect = std::max(mViewSize.x, 1.f) / std::max(mViewSize.y, 1.f);
    return glm::perspective(glm::radians(c.fov), aspect, c.nearPlane, c.farPlane) * view;
}

glm::vec2 App::project(glm::vec3 p, bool* inFront) const {
    const glm::vec4 c = viewProj() * glm::vec4(p, 1.f);
    if (inFront) *inFront = c.w > 1e-4f;
    const float w = std::max(c.w, 1e-4f);
    return glm::vec2((c.x / w * 0.5f + 0.5f) * mViewSize.x, (0.5f - c.y / w * 0.5f) * mViewSize.y);
}

void App::ray(glm::vec2 px, glm::vec3& origin, glm::vec3& dir) const {
    const glm::mat4 inv = glm::inverse(viewProj());
    const float x = px.x / std::max(mViewSize.x, 1.f) * 2.f - 1.f, y = 1.f - px.y / std::max(mViewSize.y, 1.f) * 2.f;
    glm::vec4 a = inv * glm::vec4(x, y, -1.f, 1.f), b = inv * glm::vec4(x, y, 1.f, 1.f);
    origin = glm::vec3(a) / a.w;
    dir = glm::normalize(glm::vec3(b) / b.w - origin);
}

void App::updateHiddenRows() {
    if (!mDoc) return;
    const World& w = mDoc->world();
    const InstanceTable& t = w.table();
    std::vector<uint8_t> hidden;
    if (!mHiddenLayers.empty()) {
        hidden.assign(t.size(), 0);
        for (size_t i = 0; i < w.scene().layers.size(); ++i)
            if (mHiddenLayers.count(w.scene().layers[i].id))
                for (size_t r = t.layerBegin[i]; r < t.layerBegin[i + 1]; ++r) hidden[r] = 1;
    }
    mRenderer->setHiddenRows(hidden);
    mDirtyView = true;
}

void App::renderViewport() {
    const int w = int(mViewSize.x), h = int(mViewSize.y);
    if (w < 16 || h < 16) return;
    World& world = mDoc->world();
    if (world.revision() != mSeenRevision) {
        mSeenRevision = world.revision();
        mDirtyView = true;
        if (!mHiddenLayers.empty()) updateHiddenRows();
    }
    static ViewCamera last;
    if (!(last == mCam)) {
        last = mCam;
        mDirtyView = true;
        mLastMove = mTime;
    }
    const bool moving = (mTime - mLastMove) < 0.1 || mDrag != Handle::None || mStroke != nullptr || mPlay.playing;
    const bool low = moving && mDirtyView;
    const bool full = !moving && (!mRefined || mDirtyView);
    if (!low && !full) return;
    const auto t0 = std::chrono::steady_clock::now();
    std::unique_ptr<RenderTarget>& target = low ? mLow : mFull;
    const int tw = low ? std::max(16, int(float(w) * mPrefs.interactiveScale)) : w;
    const int th = low ? std::max(16, int(float(h) * mPrefs.interactiveScale)) : h;
    const int samples = low ? 1 : viewportSamples();
    if (!target) {
        Result<std::unique_ptr<RenderTarget>> t = RenderTarget::create(tw, th, samples);
        if (!t) {
            message(t.error(), true);
            return;
        }
        target = std::move(*t);
    } else if (target->width() != tw || target->height() != th || target->samples() != samples) {
        if (Status s = target->resize(tw, th, samples); !s) {
            message(s.error(), true);
            return;
        }
    }
    RenderOptions opts;
    // While moving: coarser rock and terrain LODs too (llvmpipe is bound by vertices as much as
    // by pixels here); the refined picture uses the renderer's own.
    opts.lodScale = low ? 0.5f : 1.f;
    opts.minPixels = low ? 2.f : 0.f;  // and no rock under two pixels of the smaller picture
    opts.keepDepthMaps = mStroke != nullptr;  // a stroke's new rocks cast once it ends
    // Playing: an animated deposit direction would re-render the shelter maps every frame (a
    // third of a frame on llvmpipe); they follow it in 3 degree steps while it plays (the paused
    // picture is exact).
    if (low && mPlay.playing) opts.shelterAngleStep = 3.f;
    if (Status s = mRenderer->render(world, mCam.toCamera(), opts, *target); !s) {
        message(s.error(), true);
        mDirtyView = false;
        return;
    }
    const RenderSettings& rs = world.evaluated().render;
    (void)mRenderer->present(*target, rs.exposure, rs.tonemap);
    mRenderer->finish();
    mFrameStats = mRenderer->lastStats();
    mRenderMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    mShown = target.get();
    ++mRenders;
    mLowShown = low;
    mRefined = full;
    mDirtyView = false;
}

void App::frameSelection() {
    Bounds b = boundsOf(mDoc->world(), mSel.items());
    if (!b.valid) b = worldBounds(mDoc->world());
    mCam.frame(b.center, b.radius);
}

void App::frameAll() {
    const Bounds b = worldBounds(mDoc->world());
    mCam.frame(b.center, b.radius * 0.8f);
}

void App::bookmarkView() {
    Edit e = addCamera(mDoc->scene(), mCam.toCamera(""));
    if (applyEdit(e)) message(e.label + " (saved with the scene as a camera)");
}

// [SECTION] Gizmo
glm::vec3 App::gizmoPivot() const {
    glm::vec3 sum(0.f);
    int n = 0;
    for (const Address& a : mSel.rocks())
        if (Result<Pose> p = poseOf(mDoc->world(), a)) sum += p->position, ++n;
    return n ? sum / float(n) : glm::vec3(0.f);
}

glm::mat3 App::gizmoAxes() const {
    if (!mLocal) return glm::mat3(1.f);
    const std::vector<Address> rocks = mSel.rocks();
    if (rocks.empty()) return glm::mat3(1.f);
    Result<Pose> p = poseOf(mDoc->world(), rocks.front());
    return p ? glm::mat3_cast(p->rotation) : glm::mat3(1.f);
}

float App::gizmoScale() const {
    const glm::vec3 pivot = gizmoPivot();
    const float d = glm::length(mCam.eye() - pivot);
    return d * std::tan(glm::radians(mCam.fov) * 0.5f) * 2.f * (95.f * mScale / std::max(mViewSize.y, 1.f));
}

glm::vec2 App::handlePoint(Handle h) const {
    const glm::vec3 p = gizmoPivot();
    const glm::mat3 ax = gizmoAxes();
    const float L = gizmoScale();
    const int i = axisOf(h);
    switch (h) {
        case Handle::X: case Handle::Y: case Handle::Z: return project(p + ax[i] * L * 0.75f);
        case Handle::SX: case Handle::SY: case Handle::SZ: return project(p + ax[i] * L);
        case Handle::XY: case Handle::XZ: case Handle::YZ: {
            const int u = (i + 1) % 3, v = (i + 2) % 3;
            return project(p + (ax[u] + ax[v]) * L * 0.37f);
        }
        case Handle::RX: case Handle::RY: case Handle::RZ: {
            // The ring's point nearest the viewer's side: the one most facing the camera.
            const int u = (i + 1) % 3, v = (i + 2) % 3;
            glm::vec2 best = project(p + ax[u] * L);
            float bestDepth = 1e30f;
            for (int k = 0; k < 16; ++k) {
                const float t = float(k) / 16.f * 6.2831853f;
                const glm::vec3 q = p + (std::cos(t) * ax[u] + std::sin(t) * ax[v]) * L;
                const float depth = glm::length(q - mCam.eye());
                if (depth < bestDepth) bestDepth = depth, best = project(q);
            }
            return best;
        }
        default: return project(p);
    }
}

Handle App::hitGizmo(glm::vec2 m) const {
    if (mSel.rocks().empty()) return Handle::None;
    const glm::vec3 p = gizmoPivot();
    const glm::mat3 ax = gizmoAxes();
    const float L = gizmoScale();
    const float tol = 7.f * mScale;
    const glm::vec2 c = project(p);
    if (mGizmo == GizmoMode::Translate) {
        if (glm::length(m - c) < 10.f * mScale) return Handle::Ground;
        const Handle planes[3] = {Handle::YZ, Handle::XZ, Handle::XY};
        for (int i = 0; i < 3; ++i) {
            const int u = (i + 1) % 3, v = (i + 2) % 3;
            const glm::vec2 q0 = project(p + (ax[u] * 0.25f + ax[v] * 0.25f) * L), q1 = project(p + (ax[u] * 0.5f + ax[v] * 0.5f) * L);
            if (glm::length(m - 0.5f * (q0 + q1)) < glm::length(q1 - q0) * 0.4f) return planes[i];
        }
        const Handle axes[3] = {Handle::X, Handle::Y, Handle::Z};
        for (int i = 0; i < 3; ++i)
            if (segmentDistance(m, c, project(p + ax[i] * L)) < tol && glm::length(m - c) > 8.f) return axes[i];
    } else if (mGizmo == GizmoMode::Rotate) {
        const Handle rings[3] = {Handle::RX, Handle::RY, Handle::RZ};
        float best = tol;
        Handle hit = Handle::None;
        for (int i = 0; i < 3; ++i) {
            const int u = (i + 1) % 3, v = (i + 2) % 3;
            glm::vec2 prev = project(p + ax[u] * L);
            for (int k = 1; k <= 48; ++k) {
                const float t = float(k) / 48.f * 6.2831853f;
                const glm::vec2 q = project(p + (std::cos(t) * ax[u] + std::sin(t) * ax[v]) * L);
                const float d = segmentDistance(m, prev, q);
                if (d < best) best = d, hit = rings[i];
                prev = q;
            }
        }
        return hit;
    } else {
        if (glm::length(m - c) < 10.f * mScale) return Handle::SUniform;
        const Handle axes[3] = {Handle::SX, Handle::SY, Handle::SZ};
        for (int i = 0; i < 3; ++i)
            if (segmentDistance(m, c, project(p + ax[i] * L)) < tol) return axes[i];
    }
    return Handle::None;
}

void App::drawGizmo(ImDrawList* dl) {
    if (mSel.rocks().empty()) return;
    const glm::vec3 p = mDrag != Handle::None && mGizmo == GizmoMode::Rotate ? mDragPivot : gizmoPivot();
    const glm::mat3 ax = mDrag != Handle::None ? mDragAxes : gizmoAxes();
    const float L = gizmoScale();
    const ImVec2 o(mViewPos.x, mViewPos.y);
    auto P = [&](glm::vec3 q) { const glm::vec2 s = project(q); return ImVec2(o.x + s.x, o.y + s.y); };
    const Handle active = mDrag != Handle::None ? mDrag : mHover;
    const float thick = 2.5f * mScale;
    const ImVec2 c = P(p);
    if (mGizmo == GizmoMode::Translate) {
        const Handle planes[3] = {Handle::YZ, Handle::XZ, Handle::XY};
        for (int i = 0; i < 3; ++i) {
            const int u = (i + 1) % 3, v = (i + 2) % 3;
            const ImVec2 q[4] = {P(p + (ax[u] * 0.25f + ax[v] * 0.25f) * L), P(p + (ax[u] * 0.5f + ax[v] * 0.25f) * L), P(p + (ax[u] * 0.5f + ax[v] * 0.5f) * L),
                                 P(p + (ax[u] * 0.25f + ax[v] * 0.5f) * L)};
            const ImU32 col = active == planes[i] ? kAccent : (axisColor(i) & 0x00FFFFFF) | 0x70000000;
            dl->AddQuadFilled(q[0], q[1], q[2], q[3], col);
        }
        const Handle axes[3] = {Handle::X, Handle::Y, Handle::Z};
        for (int i = 0; i < 3; ++i) {
            const ImU32 col = active == axes[i] ? kAccent : axisColor(i);
            const glm::vec2 a = project(p), b = project(p + ax[i] * L);
            dl->AddLine(c, P(p + ax[i] * L), col, active == axes[i] ? thick * 1.6f : thick);
            glm::vec2 dir = b - a;
            const float len = glm::length(dir);
            if (len > 1.f) {
                dir /= len;
                const glm::vec2 n(-dir.y, dir.x);
                const glm::vec2 tip = b + dir * 12.f * mScale, l = b + n * 5.f * mScale, r = b - n * 5.f * mScale;
                dl->AddTriangleFilled(ImVec2(o.x + tip.x, o.y + tip.y), ImVec2(o.x + l.x, o.y + l.y), ImVec2(o.x + r.x, o.y + r.y), col);
            }
        }
        dl->AddCircleFilled(c, 8.f * mScale, active == Handle::Ground ? kAccent : IM_COL32(235, 235, 235, 170));
        dl->AddCircle(c, 8.f * mScale, IM_COL32(20, 20, 20, 220), 0, 1.5f);
    } else if (mGizmo == GizmoMode::Rotate) {
        const Handle rings[3] = {Handle::RX, Handle::RY, Handle::RZ};
        for (int i = 0; i < 3; ++i) {
            const int u = (i + 1) % 3, v = (i + 2) % 3;
            ImVec2 pts[64];
            for (int k = 0; k < 64; ++k) {
                const float t = float(k) / 64.f * 6.2831853f;
                pts[k] = P(p + (std::cos(t) * ax[u] + std::sin(t) * ax[v]) * L);
            }
            dl->AddPolyline(pts, 64, active == rings[i] ? kAccent : axisColor(i), ImDrawFlags_Closed, active == rings[i] ? thick * 1.6f : thick);
        }
        dl->AddCircleFilled(c, 3.f * mScale, IM_COL32(235, 235, 235, 200));
    } else {
        const Handle axes[3] = {Handle::SX, Handle::SY, Handle::SZ};
        for (int i = 0; i < 3; ++i) {
            const ImU32 col = active == axes[i] ? kAccent : axisColor(i);
            const ImVec2 e = P(p + ax[i] * L);
            dl->AddLine(c, e, col, active == axes[i] ? thick * 1.6f : thick);
            const float s = 5.f * mScale;
            dl->AddRectFilled(ImVec2(e.x - s, e.y - s), ImVec2(e.x + s, e.y + s), col);
        }
        const float s = 7.f * mScale;
        dl->AddRectFilled(ImVec2(c.x - s, c.y - s), ImVec2(c.x + s, c.y + s), active == Handle::SUniform ? kAccent : IM_COL32(235, 235, 235, 190));
    }
}

void App::beginGizmoDrag(Handle h, glm::vec2 mouse) {
    mDrag = h;
    mDragStart.clear();
    for (const Address& a : mSel.rocks())
        if (Result<Pose> p = poseOf(mDoc->world(), a)) mDragStart.emplace_back(a, *p);
    mDragPivot = gizmoPivot();
    mDragAxes = gizmoAxes();
    mDragMouse0 = mouse;
    glm::vec3 o, d;
    ray(mouse, o, d);
    const int i = axisOf(h);
    if (h == Handle::X || h == Handle::Y || h == Handle::Z) {
        mDragAxis = mDragAxes[i];
        mDragT0 = closestOnLine(o, d, mDragPivot, mDragAxis);
    } else if (h == Handle::XY || h == Handle::XZ || h == Handle::YZ) {
        mDragAxis = mDragAxes[i];
        if (!rayPlane(o, d, mDragPivot, mDragAxis, mDragHit0)) mDragHit0 = mDragPivot;
    } else if (h == Handle::Ground) {
        std::optional<glm::vec3> hit = mDoc->world().terrain() ? raycastTerrain(*mDoc->world().terrain(), o, d) : std::nullopt;
        if (!hit) {
            glm::vec3 q;
            if (rayPlane(o, d, mDragPivot, glm::vec3(0, 1, 0), q)) hit = q;
        }
        mDragHit0 = hit ? *hit : mDragPivot;
    } else if (h == Handle::RX || h == Handle::RY || h == Handle::RZ) {
        mDragAxis = mDragAxes[i];
        if (!rayPlane(o, d, mDragPivot, mDragAxis, mDragHit0)) mDragHit0 = mDragPivot + mDragAxes[(i + 1) % 3];
    } else {
        mDragAxis = i >= 0 ? mDragAxes[i] : glm::vec3(1.f);
    }
}

void App::updateGizmoDrag(glm::vec2 mouse, bool snap) {
    const World& w = mDoc->world();
    glm::vec3 o, d;
    ray(mouse, o, d);
    std::vector<std::pair<Address, Pose>> poses = mDragStart;
    std::string label;
    unsigned fields = 0;
    const Handle h = mDrag;
    const size_t n = poses.size();
    const std::string what = n == 1 ? "rock" : std::to_string(n) + " rocks";
    if (h == Handle::X || h == Handle::Y || h == Handle::Z || h == Handle::XY || h == Handle::XZ || h == Handle::YZ || h == Handle::Ground) {
        glm::vec3 delta(0.f);
        if (h == Handle::X || h == Handle::Y || h == Handle::Z) {
            float t = closestOnLine(o, d, mDragPivot, mDragAxis) - mDragT0;
            if (snap) t = std::round(t * 2.f) / 2.f;  // half metres
            delta = mDragAxis * t;
        } else if (h == Handle::Ground) {
            std::optional<glm::vec3> hit = w.terrain() ? raycastTerrain(*w.terrain(), o, d) : std::nullopt;
            if (!hit) return;
            delta = *hit - mDragHit0;
        } else {
            glm::vec3 hit;
            if (!rayPlane(o, d, mDragPivot, mDragAxis, hit)) return;
            delta = hit - mDragHit0;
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
    } else if (h == Handle::RX || h == Handle::RY || h == Handle::RZ) {
        glm::vec3 hit;
        if (!rayPlane(o, d, mDragPivot, mDragAxis, hit)) return;
        const glm::vec3 a0 = mDragHit0 - mDragPivot, a1 = hit - mDragPivot;
        float angle = std::atan2(glm::dot(glm::cross(a0, a1), mDragAxis), glm::dot(a0, a1));
        if (snap) angle = glm::radians(std::round(glm::degrees(angle) / 15.f) * 15.f);
        const glm::quat q = glm::angleAxis(angle, mDragAxis);
        for (auto& [a, p] : poses) {
            p.position = mDragPivot + q * (p.position - mDragPivot);
            p.rotation = glm::normalize(q * p.rotation);
        }
        label = "Rotate " + what;
        fields = posefield::kRotation | (n > 1 ? posefield::kPosition : 0u);
    } else {
        // Scale: the mouse's travel along the handle's direction on screen (or up-right for the
        // uniform handle), 100 pixels doubling.
        glm::vec2 dir(0.7071f, -0.7071f);
        if (h != Handle::SUniform) {
            const glm::vec2 a = project(mDragPivot), b = project(mDragPivot + mDragAxis * gizmoScale());
            if (glm::length(b - a) > 1.f) dir = glm::normalize(b - a);
        }
        float f = std::pow(2.f, glm::dot(mouse - mDragMouse0, dir) / (100.f * mScale));
        if (snap) f = std::max(0.1f, std::round(f * 10.f) / 10.f);
        f = std::clamp(f, 0.01f, 100.f);
        const int i = axisOf(h);
        for (auto& [a, p] : poses) {
            if (h == Handle::SUniform) {
                p.scale *= f;
                p.position = mDragPivot + (p.position - mDragPivot) * f;
            } else {
                p.scale[i] *= f;  // along the rock's own axis
            }
        }
        label = "Scale " + what;
        fields = posefield::kScale | (h == Handle::SUniform && n > 1 ? posefield::kPosition : 0u);
    }
    Edit e = setPoses(w, poses, label, fields);
    if (!std::get<EditBatch>(e.op).edits.empty()) (void)applyEdit(e, true);
}

void App::endGizmoDrag() {
    mDoc->seal();
    mDrag = Handle::None;
}

std::vector<ImVec2> App::rockOutline(const glm::mat4& M) const {
    // The convex hull of the rock's extreme points (RockAsset::supportPoints, on its surface) as
    // the view projects them, which hugs its silhouette; in window pixels. Empty when any point
    // is behind the eye.
    const std::vector<glm::vec3>& pts = mDoc->world().rock().supportPoints;
    std::vector<glm::vec2> p;
    p.reserve(pts.size());
    for (const glm::vec3& q : pts) {
        bool f = true;
        p.push_back(project(glm::vec3(M * glm::vec4(q, 1.f)), &f));
        if (!f) return {};
    }
    if (p.size() < 3) return {};
    // Andrew's monotone chain.
    std::sort(p.begin(), p.end(), [](const glm::vec2& x, const glm::vec2& y) { return x.x < y.x || (x.x == y.x && x.y < y.y); });
    std::vector<glm::vec2> hull(2 * p.size(), glm::vec2(0.f));
    size_t k = 0;
    auto cross = [](glm::vec2 O, glm::vec2 A, glm::vec2 B) { return (A.x - O.x) * (B.y - O.y) - (A.y - O.y) * (B.x - O.x); };
    for (size_t i = 0; i < p.size(); ++i) {
        while (k >= 2 && cross(hull[k - 2], hull[k - 1], p[i]) <= 0) --k;
        hull[k++] = p[i];
    }
    for (size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
        while (k >= t && cross(hull[k - 2], hull[k - 1], p[i - 1]) <= 0) --k;
        hull[k++] = p[i - 1];
    }
    if (k < 4) return {};
    std::vector<ImVec2> line(k - 1);
    for (size_t i = 0; i + 1 < k; ++i) line[i] = ImVec2(mViewPos.x + hull[i].x, mViewPos.y + hull[i].y);
    return line;
}

void App::drawHighlights(ImDrawList* dl) {
    // Each selected rock outlined (rockOutline).
    const World& w = mDoc->world();
    int drawn = 0;
    for (const Address& a : mSel.items()) {
        if (!isRock(a) || ++drawn > 4000) continue;
        const long r = w.rowOf(a);
        if (r < 0) continue;
        const std::vector<ImVec2> line = rockOutline(w.table().model[size_t(r)]);
        if (line.empty()) continue;
        dl->AddPolyline(line.data(), int(line.size()), IM_COL32(20, 12, 0, 200), ImDrawFlags_Closed, 4.f * mScale);
        dl->AddPolyline(line.data(), int(line.size()), kAccent, ImDrawFlags_Closed, 2.f * mScale);
    }
}

void App::viewportInput() {
    ImGuiIO& io = ImGui::GetIO();
    const glm::vec2 mouse(io.MousePos.x - mViewPos.x, io.MousePos.y - mViewPos.y);
    mMouse = mouse;
    const bool inside = mouse.x >= 0 && mouse.y >= 0 && mouse.x < mViewSize.x && mouse.y < mViewSize.y;
    const bool popup = ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId);
    mViewHovered = inside && ImGui::IsWindowHovered() && !ImGui::IsAnyItemHovered() && !popup;
    const bool unreal = mPrefs.navigation == Navigation::Unreal;
    // Navigation starts with a press over the viewport and lasts while the button is held.
    if (mViewHovered && mDrag == Handle::None) {
        if (unreal && (ImGui::IsMouseClicked(1) || ImGui::IsMouseClicked(2) || (io.KeyAlt && ImGui::IsMouseClicked(0)))) mNavigating = true;
        if (!unreal && ImGui::IsMouseClicked(2)) mNavigating = true;
    }
    if (mNavigating && !io.MouseDown[0] && !io.MouseDown[1] && !io.MouseDown[2]) mNavigating = false;
    NavInput in;
    in.mouseDelta = glm::vec2(io.MouseDelta.x, io.MouseDelta.y);
    if (!std::isfinite(in.mouseDelta.x) || !std::isfinite(in.mouseDelta.y)) in.mouseDelta = glm::vec2(0.f);
    in.wheel = mViewHovered || mNavigating ? io.MouseWheel : 0.f;
    in.left = io.MouseDown[0];
    in.right = io.MouseDown[1];
    in.middle = io.MouseDown[2];
    in.shift = io.KeyShift;
    in.ctrl = io.KeyCtrl;
    in.alt = io.KeyAlt;
    const bool keys = !io.WantTextInput;
    in.forward = keys && io.KeysDown[key::W];
    in.back = keys && io.KeysDown[key::S];
    in.leftKey = keys && io.KeysDown[key::A];
    in.rightKey = keys && io.KeysDown[key::D];
    in.down = keys && io.KeysDown[key::Q];
    in.up = keys && io.KeysDown[key::E];
    in.hovered = mViewHovered;
    in.dragging = mNavigating;
    in.dt = float(mDt);
    in.viewportHeight = mViewSize.y;
    if (navigate(mCam, mPrefs.navigation, in)) mLastMove = mTime;
    if (mNavigating) return;
    if (mTool != Tool::Select) {
        brushInput(mouse);
        return;
    }

    // Selection and the gizmo: the left button.
    if (mDrag == Handle::None && !mPressing) mHover = mViewHovered ? hitGizmo(mouse) : Handle::None;
    if (mViewHovered && ImGui::IsMouseClicked(0) && !io.KeyAlt) {
        const Handle h = hitGizmo(mouse);
        if (h != Handle::None) beginGizmoDrag(h, mouse);
        else mPressing = true, mPressAt = mouse, mBoxing = false;
    }
    if (mDrag != Handle::None) {
        if (io.MouseDown[0]) updateGizmoDrag(mouse, io.KeyCtrl);
        else endGizmoDrag();
        return;
    }
    if (mPressing && io.MouseDown[0] && glm::length(mouse - mPressAt) > 4.f) mBoxing = true;
    if (mPressing && !io.MouseDown[0]) {
        mPressing = false;
        const SelectMode mode = io.KeyCtrl ? SelectMode::Toggle : io.KeyShift ? SelectMode::Add : SelectMode::Replace;
        const Camera cam = mCam.toCamera();
        const int W = int(mViewSize.x), H = int(mViewSize.y);
        auto pickable = [&](const Address& a) { return isRock(a) && !(a.kind == ObjectKind::LayerInstance && mLockedLayers.count(a.id)); };
        if (mBoxing) {
            mBoxing = false;
            Result<std::vector<Address>> hits = mRenderer->pickRect(mDoc->world(), cam, W, H, int(mPressAt.x), int(mPressAt.y), int(mouse.x), int(mouse.y));
            if (!hits) {
                message(hits.error(), true);
                return;
            }
            std::vector<Address> keep;
            for (const Address& a : *hits)
                if (pickable(a)) keep.push_back(a);
            mSel.apply(keep, mode);
            message("Box: " + std::to_string(keep.size()) + " rocks");
        } else {
            Result<PickHit> hit = mRenderer->pick(mDoc->world(), cam, W, H, int(mouse.x), int(mouse.y));
            if (!hit) {
                message(hit.error(), true);
                return;
            }
            if (hit->hit && pickable(hit->address)) mSel.apply({hit->address}, mode);
            else if (mode == SelectMode::Replace) mSel.clear();
        }
        mDirtyView = true;  // the id pass used the renderer's frame state
    }
}

void App::viewportPanel() {
    const ImVec2 pos = ImGui::GetCursorScreenPos();
    const ImVec2 size = ImGui::GetContentRegionAvail();
    mViewPos = pos;
    mViewSize = size;
    viewportInput();
    renderViewport();
    ImDrawList* dl = ImGui::GetWindowDrawList();
    if (mShown) dl->AddImage((ImTextureID)(intptr_t)mShown->uiTexture(), pos, ImVec2(pos.x + size.x, pos.y + size.y), ImVec2(0, 1), ImVec2(1, 0));  // GL rows run bottom-up
    drawRockOverlay(dl);
    drawHighlights(dl);
    if (mTool == Tool::Select) drawGizmo(dl);
    drawBrushCursor(dl);
    if (mBoxing) {
        const ImVec2 a(pos.x + mPressAt.x, pos.y + mPressAt.y), b(pos.x + mMouse.x, pos.y + mMouse.y);
        dl->AddRectFilled(a, b, IM_COL32(255, 160, 40, 40));
        dl->AddRect(a, b, kAccent, 0.f, 0, 1.5f);
    }
    // The toolbar over the picture's top-left corner.
    ImGui::SetCursorScreenPos(ImVec2(pos.x + 8 * mScale, pos.y + 8 * mScale));
    auto tool = [&](const char* label, bool on, const char* tip) {
        ImGui::PushStyleColor(ImGuiCol_Button, on ? ImVec4(0.78f, 0.47f, 0.12f, 0.95f) : ImVec4(0.12f, 0.12f, 0.13f, 0.85f));
        const bool clicked = ImGui::Button(label);
        ImGui::PopStyleColor();
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tip);
        ImGui::SameLine(0, 3);
        return clicked;
    };
    const bool sel = mTool == Tool::Select;
    if (tool("Move", sel && mGizmo == GizmoMode::Translate, "W: move along an axis, a plane, or the centre disc along the ground")) mGizmo = GizmoMode::Translate, setTool(Tool::Select);
    if (tool("Rotate", sel && mGizmo == GizmoMode::Rotate, "E: rotate about an axis (Ctrl: 15 degree steps)")) mGizmo = GizmoMode::Rotate, setTool(Tool::Select);
    if (tool("Scale", sel && mGizmo == GizmoMode::Scale, "R: scale along an axis, or the centre square uniformly")) mGizmo = GizmoMode::Scale, setTool(Tool::Select);
    ImGui::SameLine(0, 10);
    if (tool("Paint", mTool == Tool::Paint, "B: paint rocks of the current layer ([ ] radius; Ctrl erases)")) setTool(Tool::Paint);
    if (tool("Erase", mTool == Tool::Erase, "X: erase rocks of the current layer (kept erased by id)")) setTool(Tool::Erase);
    if (tool("Deposit", mTool == Tool::Deposit, "G: paint a coverage offset or a preset onto the rocks under the brush")) setTool(Tool::Deposit);
    ImGui::SameLine(0, 10);
    if (tool(mLocal ? "Local" : "World", mLocal, "Q: the gizmo's axes: the world's or the first rock's")) mLocal = !mLocal;
    ImGui::SameLine(0, 10);
    if (tool("Frame", false, "F: frame the selection; Home: everything")) frameSelection();
    if (tool("Ground", false, "End: snap the selection to the ground") && !mSel.rocks().empty()) applyEdit(snapToGround(mDoc->world(), mSel.rocks()));
    ImGui::NewLine();
    // Camera and time, bottom-left.
    const glm::vec3 e = mCam.eye();
    char info[160];
    std::snprintf(info, sizeof info, "eye %.1f %.1f %.1f   fly %.1f m/s   t = %.2f s", e.x, e.y, e.z, mCam.flySpeed, double(mDoc->world().time()));
    const ImVec2 at(pos.x + 10 * mScale, pos.y + size.y - ImGui::GetTextLineHeight() - 8 * mScale);
    const ImVec2 ts = ImGui::CalcTextSize(info);
    dl->AddRectFilled(ImVec2(at.x - 4, at.y - 2), ImVec2(at.x + ts.x + 4, at.y + ts.y + 2), IM_COL32(15, 15, 18, 170), 3.f);
    dl->AddText(at, IM_COL32(235, 235, 235, 230), info);
}

}  // namespace scree::editor
