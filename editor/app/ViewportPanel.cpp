// The viewport's picture, navigation, picking, selection outlines, gizmo and toolbar. Brushes:
// ViewportBrush.cpp; colours over the rocks: ViewportOverlay.cpp.
//
// [SECTION] index: Picture · Input · Outlines · Gizmo · Toolbar
#include "ViewportPanel.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <glm/gtc/quaternion.hpp>

#include "../core/Menus.h"
#include "Theme.h"

namespace scree::editor {

namespace {
ImU32 axisColor(int i) { return i == 0 ? kAxisX : i == 1 ? kAxisY : kAxisZ; }
bool keyDown(const KeyChord& c) { return c.valid() && !c.mouse() && c.key < 512 && ImGui::GetIO().KeysDown[c.key]; }
}  // namespace

GizmoView ViewportPanel::gizmoView() const { return GizmoView::of(mUi.s.camera, mSize, mUi.scale); }

glm::vec2 ViewportPanel::project(glm::vec3 p, bool* inFront) const { return projectToView(viewProjection(mUi.s.camera, mSize), mSize, p, inFront); }

void ViewportPanel::reset() {
    mStroke.reset();
    mDrag.reset();
    mPressing = mBoxing = mNavigating = false;
    mRefined = false;
    mHiddenRevision = ~0ull;
    mVisibleRevision = 0;
    mUi.s.view.dirty = true;
}

// [SECTION] Picture
void ViewportPanel::render() {
    Session& s = mUi.s;
    const int w = int(mSize.x), h = int(mSize.y);
    if (w < 16 || h < 16) return;
    World& world = s.world();
    if (world.revision() != mSeenRevision) {
        // The document or the time changed: a quick picture in this frame (the answer to the
        // edit, the undo, the drag), the full one once it has rested a tenth of a second.
        mSeenRevision = world.revision();
        s.view.dirty = true;
        s.moved();
        if (!s.view.hiddenLayers.empty()) mHiddenRevision = ~0ull;  // the rows moved: hide them again
    }
    if (mHiddenRevision != s.view.hiddenRevision) {
        mHiddenRevision = s.view.hiddenRevision;
        const InstanceTable& t = world.table();
        std::vector<uint8_t> hidden;
        if (!s.view.hiddenLayers.empty()) {
            hidden.assign(t.size(), 0);
            for (size_t i = 0; i < world.scene().layers.size(); ++i)
                if (s.view.hiddenLayers.count(world.scene().layers[i].id))
                    for (size_t r = t.layerBegin[i]; r < t.layerBegin[i + 1]; ++r) hidden[r] = 1;
        }
        mUi.renderer.setHiddenRows(hidden);
        s.view.dirty = true;
    }
    if (mSize != mLastSize) {
        // A resize (the window, a splitter): quick pictures while it goes on, the full one at
        // the new size as soon as it stops — never the old picture stretched.
        mLastSize = mSize;
        s.view.dirty = true;
        s.moved();
    }
    if (!(mLastCamera == s.camera)) {
        mLastCamera = s.camera;
        s.view.dirty = true;
        s.moved();
    }
    const bool moving = (s.clock - s.view.lastMove) < 0.1 || mDrag || mStroke || s.timeline.play.playing;
    const bool low = moving && s.view.dirty;
    const bool full = !moving && (!mRefined || s.view.dirty);
    if (!low && !full) return;
    mRendered = low ? 1 : 2;
    const auto t0 = std::chrono::steady_clock::now();
    std::unique_ptr<RenderTarget>& target = low ? mLow : mFull;
    const int tw = low ? std::max(16, int(float(w) * s.prefs.interactiveScale)) : w;
    const int th = low ? std::max(16, int(float(h) * s.prefs.interactiveScale)) : h;
    const int samples = low ? 1 : s.view.samples;
    if (!target) {
        Result<std::unique_ptr<RenderTarget>> t = RenderTarget::create(tw, th, samples);
        if (!t) return s.message(t.error(), true);
        target = std::move(*t);
    } else if (target->width() != tw || target->height() != th || target->samples() != samples) {
        if (Status st = target->resize(tw, th, samples); !st) return s.message(st.error(), true);
    }
    RenderOptions opts;
    // While moving: coarser rock and terrain LODs too (llvmpipe is bound by vertices as much as
    // by pixels here), and no rock under two pixels of the smaller picture.
    opts.lodScale = low ? 0.5f : 1.f;
    opts.minPixels = low ? 2.f : 0.f;
    // A quick picture keeps the shadow and shelter maps when only their casters changed (a rock
    // moved, an undo, a stroke's new rocks): rendering them again took ~250 ms of a 300 ms answer
    // on llvmpipe. The full picture, a tenth of a second after it rests, brings them up to date.
    opts.keepDepthMaps = low || mStroke != nullptr;
    // Playing: the shelter maps follow an animated direction in 3 degree steps (re-rendering them
    // every frame took a third of a frame on llvmpipe); the paused picture is exact.
    // They are also rendered at half the size then (1024²: a quarter of the texels to trace; at
    // 2048² a 100 000-rock level's four maps took ~0.5 s whenever a direction stepped).
    if (low && s.timeline.play.playing) {
        opts.shelterAngleStep = 3.f;
        opts.shelterMapSize = 1024;
    }
    if (Status st = mUi.renderer.render(world, s.camera.toCamera(), opts, *target); !st) {
        s.message(st.error(), true);
        s.view.dirty = false;
        return;
    }
    const RenderSettings& rs = world.evaluated().render;
    (void)mUi.renderer.present(*target, rs.exposure, rs.tonemap);
    mUi.renderer.finish();
    mStats = mUi.renderer.lastStats();
    mRenderMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    mShown = target.get();
    ++mRenders;
    mLowShown = low;
    mRefined = full;
    s.view.dirty = false;
}

// [SECTION] Input
void ViewportPanel::input() {
    Session& s = mUi.s;
    ImGuiIO& io = ImGui::GetIO();
    if (mStroke && s.view.tool == Tool::Select) endStroke();  // the tool changed during a stroke
    const glm::vec2 mouse(io.MousePos.x - mPos.x, io.MousePos.y - mPos.y);
    mMouse = mouse;
    const bool inside = mouse.x >= 0 && mouse.y >= 0 && mouse.x < mSize.x && mouse.y < mSize.y;
    const bool popup = ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId);
    mHovered = inside && ImGui::IsWindowHovered() && !ImGui::IsAnyItemHovered() && !popup;
    const NavBindings& nav = s.keymap.nav();
    const int mods = (io.KeyShift ? mods::Shift : 0) | (io.KeyCtrl ? mods::Ctrl : 0) | (io.KeyAlt ? mods::Alt : 0);
    // Navigation starts with a press over the viewport that one of the keymap's chords starts,
    // and lasts while the button is held.
    if (mHovered && !mDrag)
        for (int b = 0; b < 3; ++b)
            if (ImGui::IsMouseClicked(b) && startsNavigation(nav, b, mods)) mNavigating = true;
    if (mNavigating && !io.MouseDown[0] && !io.MouseDown[1] && !io.MouseDown[2]) mNavigating = false;
    NavInput in;
    in.mouseDelta = glm::vec2(io.MouseDelta.x, io.MouseDelta.y);
    if (!std::isfinite(in.mouseDelta.x) || !std::isfinite(in.mouseDelta.y)) in.mouseDelta = glm::vec2(0.f);
    in.wheel = mHovered || mNavigating ? io.MouseWheel : 0.f;
    in.left = io.MouseDown[0];
    in.right = io.MouseDown[1];
    in.middle = io.MouseDown[2];
    in.shift = io.KeyShift;
    in.ctrl = io.KeyCtrl;
    in.alt = io.KeyAlt;
    const bool keys = !io.WantTextInput;
    in.forward = keys && keyDown(nav.fly[0]);
    in.back = keys && keyDown(nav.fly[1]);
    in.leftKey = keys && keyDown(nav.fly[2]);
    in.rightKey = keys && keyDown(nav.fly[3]);
    in.down = keys && keyDown(nav.fly[4]);
    in.up = keys && keyDown(nav.fly[5]);
    in.hovered = mHovered;
    in.dragging = mNavigating;
    in.dt = float(io.DeltaTime);
    in.viewportHeight = mSize.y;
    // Looking (the look chord held): the fly keys move the camera, no command runs on them.
    s.view.flying = mNavigating && nav.look.mouse() && io.MouseDown[nav.look.button()];
    if (navigate(s.camera, nav, in)) s.moved();
    if (mNavigating) return;
    if (s.view.tool != Tool::Select) {
        brushInput(mouse);
        return;
    }
    // Selection and the gizmo: the left button.
    const GizmoView v = gizmoView();
    const GizmoFrame f = gizmoFrame(s.world(), s.selection.rocks(), s.view.local, v);
    if (!mDrag && !mPressing) mHover = mHovered ? hitGizmo(s.view.gizmo, f, v, mouse) : Handle::None;
    if (mHovered && ImGui::IsMouseClicked(0) && !io.KeyAlt) {
        const Handle h = hitGizmo(s.view.gizmo, f, v, mouse);
        if (h != Handle::None) mDrag.emplace(h, mouse, s.world(), s.selection.rocks(), f, v);
        else mPressing = true, mPressAt = mouse, mBoxing = false;
    }
    if (mDrag) {
        if (io.MouseDown[0]) {
            Edit e = mDrag->update(mouse, io.KeyCtrl, s.world(), v);
            if (!std::get<EditBatch>(e.op).edits.empty()) (void)s.tryEdit(e, true);
        } else {
            // Let go where it was grabbed: nothing moved, so no step (and no override made).
            if (mDrag->atStart() && mDrag->applied()) s.document().discardOpen();
            else if (mDrag->applied()) s.document().seal();
            mDrag.reset();
        }
        return;
    }
    if (mPressing && io.MouseDown[0] && glm::length(mouse - mPressAt) > 4.f) mBoxing = true;
    if (mPressing && !io.MouseDown[0]) selectAt(mouse);
}

void ViewportPanel::selectAt(glm::vec2 mouse) {
    Session& s = mUi.s;
    const ImGuiIO& io = ImGui::GetIO();
    mPressing = false;
    const SelectMode mode = io.KeyCtrl ? SelectMode::Toggle : io.KeyShift ? SelectMode::Add : SelectMode::Replace;
    const Camera cam = s.camera.toCamera();
    const int W = int(mSize.x), H = int(mSize.y);
    auto pickable = [&](const Address& a) { return isRock(a) && !(a.kind == ObjectKind::LayerInstance && s.view.lockedLayers.count(a.id)); };
    if (mBoxing) {
        mBoxing = false;
        Result<std::vector<Address>> hits = mUi.renderer.pickRect(s.world(), cam, W, H, int(mPressAt.x), int(mPressAt.y), int(mouse.x), int(mouse.y));
        if (!hits) return s.message(hits.error(), true);
        std::vector<Address> keep;
        for (const Address& a : *hits)
            if (pickable(a)) keep.push_back(a);
        s.selection.apply(keep, mode);
        s.message("Box: " + std::to_string(keep.size()) + " rocks");
    } else {
        Result<PickHit> hit = mUi.renderer.pick(s.world(), cam, W, H, int(mouse.x), int(mouse.y));
        if (!hit) return s.message(hit.error(), true);
        if (hit->hit && pickable(hit->address)) s.selection.apply({hit->address}, mode);
        else if (mode == SelectMode::Replace) s.selection.clear();
    }
    // No new picture: the selection is drawn over the one shown (its outline, the gizmo), so it
    // shows in the frame of the click.
}

void ViewportPanel::draw() {
    Session& s = mUi.s;
    const ImVec2 pos = ImGui::GetCursorScreenPos();
    const ImVec2 size = ImGui::GetContentRegionAvail();
    mPos = glm::vec2(pos.x, pos.y);
    mSize = glm::vec2(size.x, size.y);
    s.view.size = mSize;
    mRendered = 0;
    input();
    render();
    ImDrawList* dl = ImGui::GetWindowDrawList();
    if (mShown) dl->AddImage((ImTextureID)(intptr_t)mShown->uiTexture(), pos, ImVec2(pos.x + size.x, pos.y + size.y), ImVec2(0, 1), ImVec2(1, 0));  // GL rows run bottom-up
    drawRockOverlay(dl);
    drawHighlights(dl);
    mGizmoDrawn = false;
    if (s.view.tool == Tool::Select) drawGizmo(dl);
    drawBrushCursor(dl);
    if (mBoxing) {
        const ImVec2 a(pos.x + mPressAt.x, pos.y + mPressAt.y), b(pos.x + mMouse.x, pos.y + mMouse.y);
        dl->AddRectFilled(a, b, IM_COL32(255, 160, 40, 40));
        dl->AddRect(a, b, kAccent, 0.f, 0, 1.5f);
    }
    drawToolbar();
    drawInfo(dl);
    if (mUi.probe && mUi.probe->active()) probe();
}

// What a test driving the window needs to find and to see (Probe.h).
void ViewportPanel::probe() {
    Probe& p = *mUi.probe;
    const Session& s = mUi.s;
    p.set("viewport.outlines", double(mOutlinesDrawn));
    p.set("viewport.rendered", std::string(mRendered == 0 ? "none" : mRendered == 1 ? "quick" : "full"));
    p.set("viewport.boxing", mBoxing);
    p.set("viewport.dragging", mDrag.has_value());
    p.set("gizmo.mode", std::string(s.view.gizmo == GizmoMode::Translate ? "move" : s.view.gizmo == GizmoMode::Rotate ? "rotate" : "scale"));
    p.set("gizmo.drawn", mGizmoDrawn);
    // The nearest rocks of each layer (and hand-placed ones) whose centre is well inside the view:
    // where a test clicks to pick one.
    const World& w = s.world();
    const InstanceTable& t = w.table();
    const glm::vec3 eye = s.camera.eye();
    auto nearest = [&](size_t begin, size_t end, const std::string& key) {
        std::vector<std::pair<float, size_t>> rows;
        for (size_t r = begin; r < end; ++r) {
            bool front = false;
            const glm::vec2 q = project(glm::vec3(t.model[r][3]), &front);
            if (front && q.x > 40 && q.y > 60 && q.x < mSize.x - 40 && q.y < mSize.y - 40) rows.push_back({glm::length(glm::vec3(t.model[r][3]) - eye), r});
        }
        std::sort(rows.begin(), rows.end());
        for (size_t i = 0; i < rows.size() && i < 6; ++i) {
            const glm::vec2 q = project(glm::vec3(t.model[rows[i].second][3]));
            p.append("rocks." + key, "{\"address\":\"" + w.addressOf(rows[i].second).str() + "\",\"x\":" + std::to_string(mPos.x + q.x) + ",\"y\":" +
                                        std::to_string(mPos.y + q.y) + "}");
        }
    };
    nearest(0, t.placed, "placed");
    for (size_t i = 0; i + 1 < t.layerBegin.size(); ++i) nearest(t.layerBegin[i], t.layerBegin[i + 1], "layer_" + std::to_string(w.scene().layers[i].id));
    if (!mGizmoDrawn) return;
    const GizmoView v = gizmoView();
    const GizmoFrame f = gizmoFrame(s.world(), s.selection.rocks(), s.view.local, v);
    static const char* names[] = {"x", "y", "z", "xy", "xz", "yz", "ground", "rx", "ry", "rz", "sx", "sy", "sz", "s"};
    for (const char* n : names) {
        const Handle h = handleNamed(n);
        const glm::vec2 q = handlePoint(h, f, v);
        if (hitGizmo(s.view.gizmo, f, v, q) == h) p.set(std::string("gizmo.handles.") + n, {double(mPos.x + q.x), double(mPos.y + q.y)});
    }
}

// [SECTION] Outlines
std::vector<ImVec2> ViewportPanel::rockOutline(const glm::mat4& M, size_t row) const {
    // The convex hull of the rock's extreme points (RockAsset::supportPoints, on its surface) as
    // the view projects them, which hugs its silhouette; in window pixels. Empty when any point
    // is behind the eye.
    const std::vector<glm::vec3>& pts = mUi.s.world().rockOfRow(row).supportPoints;
    const glm::mat4 vp = viewProjection(mUi.s.camera, mSize);
    std::vector<glm::vec2> p;
    p.reserve(pts.size());
    for (const glm::vec3& q : pts) {
        bool f = true;
        p.push_back(projectToView(vp, mSize, glm::vec3(M * glm::vec4(q, 1.f)), &f));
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
    for (size_t i = 0; i + 1 < k; ++i) line[i] = ImVec2(mPos.x + hull[i].x, mPos.y + hull[i].y);
    return line;
}

void ViewportPanel::drawHighlights(ImDrawList* dl) {
    const World& w = mUi.s.world();
    int drawn = 0;
    mOutlinesDrawn = 0;
    for (const Address& a : mUi.s.selection.items()) {
        if (!isRock(a) || ++drawn > 4000) continue;
        const long r = w.rowOf(a);
        if (r < 0) continue;
        const std::vector<ImVec2> line = rockOutline(w.table().model[size_t(r)], size_t(r));
        if (line.empty()) continue;
        dl->AddPolyline(line.data(), int(line.size()), IM_COL32(20, 12, 0, 200), ImDrawFlags_Closed, 4.f * mUi.scale);
        dl->AddPolyline(line.data(), int(line.size()), kAccent, ImDrawFlags_Closed, 2.f * mUi.scale);
        ++mOutlinesDrawn;
    }
}

// [SECTION] Gizmo
void ViewportPanel::drawGizmo(ImDrawList* dl) {
    const Session& s = mUi.s;
    mGizmoDrawn = false;
    if (s.selection.rocks().empty()) return;
    const GizmoView v = gizmoView();
    GizmoFrame f = gizmoFrame(s.world(), s.selection.rocks(), s.view.local, v);
    if (!f.valid) return;
    mGizmoDrawn = true;
    if (mDrag) {
        f.axes = mDrag->frame().axes;
        if (s.view.gizmo == GizmoMode::Rotate) f.pivot = mDrag->frame().pivot;
    }
    const glm::vec3 p = f.pivot;
    const glm::mat3& ax = f.axes;
    const float L = f.length, sc = mUi.scale;
    auto P = [&](glm::vec3 q) { const glm::vec2 x = v.project(q); return ImVec2(mPos.x + x.x, mPos.y + x.y); };
    const Handle active = mDrag ? mDrag->handle() : mHover;
    const float thick = 2.5f * sc;
    const ImVec2 c = P(p);
    if (s.view.gizmo == GizmoMode::Translate) {
        const Handle planes[3] = {Handle::YZ, Handle::XZ, Handle::XY};
        for (int i = 0; i < 3; ++i) {
            const int u = (i + 1) % 3, w = (i + 2) % 3;
            const ImVec2 q[4] = {P(p + (ax[u] * 0.25f + ax[w] * 0.25f) * L), P(p + (ax[u] * 0.5f + ax[w] * 0.25f) * L), P(p + (ax[u] * 0.5f + ax[w] * 0.5f) * L),
                                 P(p + (ax[u] * 0.25f + ax[w] * 0.5f) * L)};
            dl->AddQuadFilled(q[0], q[1], q[2], q[3], active == planes[i] ? kAccent : (axisColor(i) & 0x00FFFFFF) | 0x70000000);
        }
        const Handle axes[3] = {Handle::X, Handle::Y, Handle::Z};
        for (int i = 0; i < 3; ++i) {
            const ImU32 col = active == axes[i] ? kAccent : axisColor(i);
            const glm::vec2 a = v.project(p), b = v.project(p + ax[i] * L);
            dl->AddLine(c, P(p + ax[i] * L), col, active == axes[i] ? thick * 1.6f : thick);
            glm::vec2 dir = b - a;
            const float len = glm::length(dir);
            if (len > 1.f) {
                dir /= len;
                const glm::vec2 n(-dir.y, dir.x);
                const glm::vec2 tip = b + dir * 12.f * sc, l = b + n * 5.f * sc, r = b - n * 5.f * sc;
                dl->AddTriangleFilled(ImVec2(mPos.x + tip.x, mPos.y + tip.y), ImVec2(mPos.x + l.x, mPos.y + l.y), ImVec2(mPos.x + r.x, mPos.y + r.y), col);
            }
        }
        dl->AddCircleFilled(c, 8.f * sc, active == Handle::Ground ? kAccent : IM_COL32(235, 235, 235, 170));
        dl->AddCircle(c, 8.f * sc, IM_COL32(20, 20, 20, 220), 0, 1.5f);
    } else if (s.view.gizmo == GizmoMode::Rotate) {
        const Handle rings[3] = {Handle::RX, Handle::RY, Handle::RZ};
        for (int i = 0; i < 3; ++i) {
            const int u = (i + 1) % 3, w = (i + 2) % 3;
            ImVec2 pts[64];
            for (int k = 0; k < 64; ++k) {
                const float t = float(k) / 64.f * 6.2831853f;
                pts[k] = P(p + (std::cos(t) * ax[u] + std::sin(t) * ax[w]) * L);
            }
            dl->AddPolyline(pts, 64, active == rings[i] ? kAccent : axisColor(i), ImDrawFlags_Closed, active == rings[i] ? thick * 1.6f : thick);
        }
        dl->AddCircleFilled(c, 3.f * sc, IM_COL32(235, 235, 235, 200));
    } else {
        const Handle axes[3] = {Handle::SX, Handle::SY, Handle::SZ};
        for (int i = 0; i < 3; ++i) {
            const ImU32 col = active == axes[i] ? kAccent : axisColor(i);
            const ImVec2 e = P(p + ax[i] * L);
            dl->AddLine(c, e, col, active == axes[i] ? thick * 1.6f : thick);
            const float h = 5.f * sc;
            dl->AddRectFilled(ImVec2(e.x - h, e.y - h), ImVec2(e.x + h, e.y + h), col);
        }
        const float h = 7.f * sc;
        dl->AddRectFilled(ImVec2(c.x - h, c.y - h), ImVec2(c.x + h, c.y + h), active == Handle::SUniform ? kAccent : IM_COL32(235, 235, 235, 190));
    }
}

// [SECTION] Toolbar
void ViewportPanel::drawToolbar() {
    // Over the picture's top-left corner: the commands of editor/core/Menus.cpp's toolbar.
    static const std::pair<const char*, const char*> labels[] = {{"gizmo.move", "Move"}, {"gizmo.rotate", "Rotate"}, {"gizmo.scale", "Scale"},
                                                                 {"tool.paint", "Paint"}, {"tool.erase", "Erase"}, {"tool.deposit", "Deposit"},
                                                                 {"view.frame_selection", "Frame"}, {"edit.snap_to_ground", "Ground"}};
    ImGui::SetCursorScreenPos(ImVec2(mPos.x + 8 * mUi.scale, mPos.y + 8 * mUi.scale));
    ImGui::PushStyleColor(ImGuiCol_Button, ImVec4(0.12f, 0.12f, 0.13f, 0.85f));
    for (const std::string& id : toolbarCommands()) {
        if (id.empty()) {
            ImGui::SameLine(0, 10);
            continue;
        }
        const char* label = nullptr;
        for (const auto& [k, v] : labels)
            if (id == k) label = v;
        if (id == "gizmo.space") label = mUi.s.view.local ? "Local" : "World";
        mUi.button(id, {}, label);
        ImGui::SameLine(0, 3);
    }
    ImGui::PopStyleColor();
    ImGui::NewLine();
}

void ViewportPanel::drawInfo(ImDrawList* dl) {
    // Camera and time, bottom-left.
    const Session& s = mUi.s;
    const glm::vec3 e = s.camera.eye();
    char info[160];
    std::snprintf(info, sizeof info, "eye %.1f %.1f %.1f   fly %.1f m/s   t = %.2f s", e.x, e.y, e.z, s.camera.flySpeed, double(s.world().time()));
    const ImVec2 at(mPos.x + 10 * mUi.scale, mPos.y + mSize.y - ImGui::GetTextLineHeight() - 8 * mUi.scale);
    const ImVec2 ts = ImGui::CalcTextSize(info);
    dl->AddRectFilled(ImVec2(at.x - 4, at.y - 2), ImVec2(at.x + ts.x + 4, at.y + ts.y + 2), IM_COL32(15, 15, 18, 170), 3.f);
    dl->AddText(at, IM_COL32(235, 235, 235, 230), info);
}

}  // namespace scree::editor
