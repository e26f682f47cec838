// The timeline panel (TimelinePanel.h); the curve view is TimelineCurves.cpp.
//
// [SECTION] index: Transport · Spread · Ruler · Rows · Interaction
#include "TimelinePanel.h"

#include <algorithm>
#include <cmath>
#include <imgui_stdlib.h>

#include "../core/Menus.h"
#include "Theme.h"
#include "anim/Curve.h"

namespace scree::editor {

namespace {
void diamond(ImDrawList* dl, ImVec2 c, float r, ImU32 fill, ImU32 edge) {
    const ImVec2 p[4] = {ImVec2(c.x, c.y - r), ImVec2(c.x + r, c.y), ImVec2(c.x, c.y + r), ImVec2(c.x - r, c.y)};
    if (fill) dl->AddConvexPolyFilled(p, 4, fill);
    dl->AddPolyline(p, 4, edge, ImDrawFlags_Closed, 1.2f);
}
}  // namespace

void TimelinePanel::reset() {
    mDrag = Drag::None;
    mScroll = 0;
}

KeyId TimelinePanel::idOf(KeyRef r) const {
    const Timeline& tl = mUi.s.scene().timeline;
    if (r.track >= tl.tracks.size() || r.key >= tl.tracks[r.track].keys.size()) return {};
    return {tl.tracks[r.track].target, tl.tracks[r.track].keys[r.key].id};
}

int TimelinePanel::curveTrackIndex() const { return trackIndex(mUi.s.scene().timeline, mUi.s.timeline.curveTrack); }

// [SECTION] Transport
void TimelinePanel::transport() {
    Session& s = mUi.s;
    const Timeline& tl = s.scene().timeline;
    const float fps = std::max(tl.fps, 1.f);
    const float now = s.world().time();
    static const std::pair<const char*, const char*> labels[] = {{"timeline.start", "|<"}, {"timeline.prev_frame", "<"}, {"timeline.next_frame", ">"}, {"timeline.end", ">|"}};
    for (const std::string& id : transportCommands()) {
        const char* label = s.timeline.play.playing ? " Pause " : " Play  ";
        for (const auto& [k, v] : labels)
            if (id == k) label = v;
        mUi.button(id, {}, label);
        ImGui::SameLine(0, 3);
    }
    bool loop = s.timeline.play.loop;
    if (ImGui::Checkbox("Loop", &loop)) mUi.run("timeline.loop", {loop ? "on" : "off"});
    ImGui::SameLine();
    ImGui::SetNextItemWidth(70 * mUi.scale);
    const float speeds[] = {0.25f, 0.5f, 1.f, 2.f, 4.f};
    char sp[16];
    std::snprintf(sp, sizeof sp, "%gx", double(s.timeline.play.speed));
    if (ImGui::BeginCombo("##speed", sp)) {
        for (float v : speeds) {
            std::snprintf(sp, sizeof sp, "%gx", double(v));
            if (ImGui::Selectable(sp, v == s.timeline.play.speed)) mUi.run("timeline.speed", {std::to_string(v)});
        }
        ImGui::EndCombo();
    }
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Playback speed");
    ImGui::SameLine();
    ImGui::SetNextItemWidth(90 * mUi.scale);
    float tnow = now;
    if (ImGui::DragFloat("##time", &tnow, 0.01f, 0.f, tl.duration, "%.2f s")) s.timeline.play.playing = false, s.setPlayhead(tnow);
    ImGui::SameLine();
    ImGui::TextDisabled("frame %d / %d", int(std::lround(now * fps)), int(std::lround(tl.duration * fps)));
    if (s.timeline.play.playing && s.timeline.playClock > 0.5) {
        ImGui::SameLine();
        ImGui::TextDisabled("  %.0f fps shown", s.timeline.playFrames / s.timeline.playClock);
    }
    ImGui::SameLine(0, 14);
    if (ImGui::RadioButton("Selection", !s.timeline.allTracks)) mUi.run("timeline.all_tracks", {"off"});
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("The tracks of what is selected (every track when nothing is)");
    ImGui::SameLine();
    if (ImGui::RadioButton("All", s.timeline.allTracks)) mUi.run("timeline.all_tracks", {"on"});
    ImGui::SameLine(0, 14);
    if (ImGui::RadioButton("Keys", !s.timeline.curves)) mUi.run("timeline.curves", {"off"});
    ImGui::SameLine();
    if (ImGui::RadioButton("Curves", s.timeline.curves)) mUi.run("timeline.curves", {"on"});
    ImGui::SameLine(0, 14);
    // The scene's duration and frame rate: edits of the timeline's settings (a drag is one step).
    const Address timeline = Address::of(ObjectKind::Timeline);
    float d = tl.duration, f = tl.fps;
    ImGui::SetNextItemWidth(70 * mUi.scale);
    if (ImGui::DragFloat("##dur", &d, 0.1f, 0.1f, 3600.f, "%.1f s")) (void)s.tryEdit(setProperty(timeline.with("duration"), std::max(d, 0.1f), "Duration"), true);
    if (ImGui::IsItemDeactivatedAfterEdit()) s.document().seal();
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("The scene's duration");
    ImGui::SameLine();
    ImGui::SetNextItemWidth(60 * mUi.scale);
    if (ImGui::DragFloat("##fps", &f, 0.1f, 1.f, 240.f, "%.0f fps")) (void)s.tryEdit(setProperty(timeline.with("fps"), std::clamp(std::round(f), 1.f, 240.f), "Frame rate"), true);
    if (ImGui::IsItemDeactivatedAfterEdit()) s.document().seal();
}

// [SECTION] Spread
void TimelinePanel::spreadBar() {
    Session& s = mUi.s;
    const int ti = curveTrackIndex();
    if (ti < 0) return;
    const Timeline& tl = s.scene().timeline;
    const Track& tr = tl.tracks[size_t(ti)];
    Result<Address> a = parseAddress(tr.target);
    if (!a || a->kind != ObjectKind::Layer || a->block != Block::Deposit || a->property == "preset") return;
    ImGui::AlignTextToFramePadding();
    ImGui::TextDisabled("Spread of %s:", trackLabel(s.scene(), tr).c_str());
    ImGui::SameLine();
    Spread sp = tr.spread;
    bool changed = false;
    ImGui::SetNextItemWidth(100 * mUi.scale);
    const char* fields[] = {"none", "random", "altitude", "direction", "point", "image"};
    int fi = int(sp.field);
    if (ImGui::Combo("##field", &fi, fields, 6)) sp.field = SpreadField(fi), changed = true;
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("What orders the rocks: altitude puts the peaks first");
    ImGui::SameLine();
    ImGui::SetNextItemWidth(80 * mUi.scale);
    if (ImGui::DragFloat("##spdur", &sp.duration, 0.05f, 0.f, 600.f, "%.2f s")) changed = true;
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Seconds between the first rock and the last");
    ImGui::SameLine();
    if (ImGui::Checkbox("Reverse", &sp.reverse)) changed = true;
    if (sp.field == SpreadField::Direction || sp.field == SpreadField::Point) {
        ImGui::SameLine();
        ImGui::SetNextItemWidth(120 * mUi.scale);
        float xz[2] = {sp.vector.x, sp.vector.z};
        if (ImGui::DragFloat2("##vec", xz, 0.05f, -1e5f, 1e5f, "%.2f")) sp.vector = glm::vec3(xz[0], 0.f, xz[1]), changed = true;
        if (ImGui::IsItemHovered()) ImGui::SetTooltip(sp.field == SpreadField::Direction ? "Direction (x, z): that side first" : "Point (x, z): the nearest first");
    }
    if (sp.field == SpreadField::Image) {
        ImGui::SameLine();
        ImGui::SetNextItemWidth(150 * mUi.scale);
        std::string img = sp.image;
        if (ImGui::InputText("##img", &img, ImGuiInputTextFlags_EnterReturnsTrue)) sp.image = img, changed = true;
    }
    ImGui::SameLine();
    bool ov = s.view.overlay == Overlay::Spread;
    if (ImGui::Checkbox("Show in viewport", &ov)) mUi.run("view.overlay_spread", {ov ? "on" : "off"});
    if (changed) {
        if (sp.field == SpreadField::Direction && glm::length(glm::vec2(sp.vector.x, sp.vector.z)) < 1e-6f) sp.vector = glm::vec3(1, 0, 0);
        (void)s.tryEdit(Edit{SetSpread{tr.target, sp}, "Spread"}, ImGui::IsItemActive());
    }
    if (ImGui::IsItemDeactivatedAfterEdit()) s.document().seal();
}

// [SECTION] Ruler
void TimelinePanel::ruler(const Geometry& g, ImDrawList* dl) {
    const Timeline& tl = mUi.s.scene().timeline;
    if (mUi.probe) {
        // Where a time is on screen: x = x0 + (t - v0) / (v1 - v0) * (x1 - x0), on the ruler's row.
        mUi.probe->widget("timeline.ruler", ImVec2(g.x0, g.y0), ImVec2(g.x1, g.y0 + g.rulerH));
        mUi.probe->set("timeline.view", {double(g.v0), double(g.v0 + g.vspan)});
    }
    const float fps = std::max(tl.fps, 1.f), sc = mUi.scale;
    dl->AddRectFilled(ImVec2(g.x0, g.y0), ImVec2(g.x1, g.y1), IM_COL32(24, 24, 27, 255));
    // The ruler: a tick per frame when they are far enough apart, labelled seconds.
    dl->AddRectFilled(ImVec2(g.x0, g.y0), ImVec2(g.x1, g.y0 + g.rulerH), IM_COL32(40, 40, 44, 255));
    if (g.x1 - g.x0 >= 1.f) {
        if (g.pxPerSec / fps >= 5.f * sc)  // at most a tick every 5 px
            for (int f = int(std::ceil(g.v0 * fps - 1e-3f)); float(f) / fps <= g.v1 + 1e-4f; ++f)
                dl->AddLine(ImVec2(g.X(float(f) / fps), g.y0 + g.rulerH * 0.7f), ImVec2(g.X(float(f) / fps), g.y0 + g.rulerH), IM_COL32(110, 110, 115, 255));
        // Labelled ticks 1, 2 or 5 times a power of ten seconds apart, at least 60 px: counted
        // by an integer (a float time stepping by a small step stalls far along a long timeline).
        const double want = 60.0 * double(sc) / double(g.pxPerSec);
        const double p10 = std::pow(10.0, std::floor(std::log10(want)));
        const double major = std::max(0.01, want <= p10 ? p10 : want <= 2 * p10 ? 2 * p10 : want <= 5 * p10 ? 5 * p10 : 10 * p10);
        const int decimals = major >= 1.0 ? 0 : int(std::ceil(-std::log10(major) - 1e-9));
        const long first = long(std::ceil(double(g.v0) / major - 1e-6)), last = long(std::floor(double(g.v1) / major + 1e-6));
        for (long i = first; i <= last && i - first < 256; ++i) {
            const float t = float(double(i) * major);
            dl->AddLine(ImVec2(g.X(t), g.y0 + g.rulerH * 0.35f), ImVec2(g.X(t), g.y1), IM_COL32(70, 70, 76, 255));
            char lab[32];
            int n = std::snprintf(lab, sizeof lab, "%.*f", decimals, double(i) * major + 0.0);  // + 0.0: never "-0"
            if (decimals > 0)
                while (n > 0 && (lab[n - 1] == '0' || lab[n - 1] == '.')) {  // "1.50" -> "1.5", "2.00" -> "2"
                    const bool dot = lab[n - 1] == '.';
                    lab[--n] = 0;
                    if (dot) break;
                }
            std::snprintf(lab + n, sizeof lab - size_t(n), "s");
            dl->AddText(ImVec2(g.X(t) + 3, g.y0 + 1), IM_COL32(190, 190, 195, 255), lab);
        }
    }
    if (tl.loop.y > tl.loop.x) dl->AddRectFilled(ImVec2(g.Xc(tl.loop.x), g.y0 + g.rulerH - 4), ImVec2(g.Xc(tl.loop.y), g.y0 + g.rulerH), IM_COL32(80, 160, 255, 160));
    if (g.zoomed) {
        // The shown range, and where it sits in the whole duration (a bar), in the ruler's row
        // of the label column.
        char lab[48];
        std::snprintf(lab, sizeof lab, "%.2f-%.2f s", double(g.v0), double(g.v1));
        dl->AddText(ImVec2(g.origin.x + 6.f, g.y0 + 1.f), IM_COL32(170, 170, 175, 255), lab);
        const float d = std::max(tl.duration, 0.1f), bx0 = g.origin.x + 14.f * sc + ImGui::CalcTextSize(lab).x, bx1 = g.x0 - 10.f;
        const float by = g.y0 + g.rulerH * 0.5f - 2.f * sc;
        if (bx1 > bx0 + 20.f) {
            dl->AddRectFilled(ImVec2(bx0, by), ImVec2(bx1, by + 4.f * sc), IM_COL32(60, 60, 66, 255), 2.f);
            dl->AddRectFilled(ImVec2(bx0 + (bx1 - bx0) * g.v0 / d, by), ImVec2(std::max(bx0 + (bx1 - bx0) * g.v1 / d, bx0 + (bx1 - bx0) * g.v0 / d + 3.f), by + 4.f * sc),
                              IM_COL32(160, 160, 168, 255), 2.f);
        }
    }
    const ImGuiIO& io = ImGui::GetIO();
    if (ImGui::IsWindowHovered() && io.MousePos.x >= g.origin.x && io.MousePos.x < g.x0 && io.MousePos.y >= g.y0 && io.MousePos.y < g.y0 + g.rulerH)
        ImGui::SetTooltip("The part of the timeline shown. Ctrl+wheel zooms about the cursor, Shift+wheel or the middle button pans, %s shows it all.",
                          bindingOf(mUi.s, "timeline.view_all").c_str());
}

// [SECTION] Rows
void TimelinePanel::wheel(const Geometry& g, const std::vector<size_t>& shown) {
    // The wheel zooms (Ctrl, or alone in the curve view), pans (Shift) or scrolls the rows; not
    // while dragging, when the keys under the cursor would jump.
    Session& s = mUi.s;
    const Timeline& tl = s.scene().timeline;
    const ImGuiIO& io = ImGui::GetIO();
    const TimeView view{g.v0, g.v1};
    const int fit = std::max(1, int((g.y1 - g.rowsTop) / g.rowH));
    const bool wheelNow = g.hovered && mDrag == Drag::None && io.MouseWheel != 0.f;
    if (wheelNow && g.mouse.x >= g.x0 - 4.f && (io.KeyCtrl || (s.timeline.curves && !io.KeyShift)))
        s.timeline.ruler = zoomedView(view, tl, g.T(g.mouse.x), std::pow(0.8f, io.MouseWheel));
    else if (wheelNow && io.KeyShift)
        s.timeline.ruler = pannedView(view, tl, -io.MouseWheel * 0.1f * g.vspan);
    else if (wheelNow && !s.timeline.curves)
        mScroll -= int(io.MouseWheel);
    if (g.hovered && mDrag == Drag::None && io.MouseWheelH != 0.f) s.timeline.ruler = pannedView(view, tl, -io.MouseWheelH * 0.1f * g.vspan);
    if (g.hovered && ImGui::IsMouseDragging(ImGuiMouseButton_Middle, 0.f) && io.MouseDelta.x != 0.f)
        s.timeline.ruler = pannedView(view, tl, -io.MouseDelta.x / std::max(g.pxPerSec, 1e-3f));
    mScroll = std::clamp(mScroll, 0, std::max(0, int(shown.size()) - fit));
}

void TimelinePanel::rows(const Geometry& g, ImDrawList* dl, const std::vector<size_t>& shown) {
    Session& s = mUi.s;
    const Scene& scene = s.scene();
    const Timeline& tl = scene.timeline;
    const int fit = std::max(1, int((g.y1 - g.rowsTop) / g.rowH));
    if (int(shown.size()) > fit) {
        const float h = (g.y1 - g.rowsTop) * float(fit) / float(shown.size());
        const float top = g.rowsTop + (g.y1 - g.rowsTop - h) * float(mScroll) / float(std::max(1, int(shown.size()) - fit));
        dl->AddRectFilled(ImVec2(g.x1 + 2, top), ImVec2(g.x1 + 6, top + h), IM_COL32(120, 120, 128, 255), 2.f);
    }
    const int current = curveTrackIndex();
    for (size_t r = size_t(mScroll); r < shown.size(); ++r) {
        const size_t ti = shown[r];
        const Track& tr = tl.tracks[ti];
        const float ry = g.rowsTop + float(r - size_t(mScroll)) * g.rowH;
        if (ry + g.rowH > g.y1 + 1) break;
        if (r % 2) dl->AddRectFilled(ImVec2(g.x0, ry), ImVec2(g.x1, ry + g.rowH), IM_COL32(30, 30, 34, 255));
        dl->AddRectFilled(ImVec2(g.origin.x, ry), ImVec2(g.x0 - 4, ry + g.rowH), int(ti) == current ? IM_COL32(70, 52, 28, 255) : IM_COL32(34, 34, 38, 255));
        dl->PushClipRect(ImVec2(g.origin.x, ry), ImVec2(g.x0 - 6, ry + g.rowH), true);
        dl->AddText(ImVec2(g.origin.x + 6, ry + (g.rowH - ImGui::GetTextLineHeight()) * 0.5f), IM_COL32(220, 220, 225, 255), trackLabel(scene, tr).c_str());
        dl->PopClipRect();
        if (g.hovered && g.mouse.y >= ry && g.mouse.y < ry + g.rowH && g.mouse.x < g.x0 && ImGui::IsMouseClicked(0)) s.timeline.curveTrack = tr.target;
        for (size_t k = 0; k + 1 < tr.keys.size(); ++k)
            if (tr.keys[k].interp != KeyInterp::Constant)
                dl->AddLine(ImVec2(g.Xc(tr.keys[k].time), ry + g.rowH * 0.5f), ImVec2(g.Xc(tr.keys[k + 1].time), ry + g.rowH * 0.5f), IM_COL32(120, 100, 70, 200), 2.f);
        for (size_t k = 0; k < tr.keys.size(); ++k) {
            if (!g.inView(tr.keys[k].time)) continue;
            const ImVec2 c(g.X(tr.keys[k].time), ry + g.rowH * 0.5f);
            const bool sel = s.timeline.keys.count({tr.target, tr.keys[k].id}) > 0;
            const KeyInterp in = tr.keys[k].interp;
            const ImU32 fill = sel ? kAccent : in == KeyInterp::Constant ? IM_COL32(150, 150, 155, 255) : in == KeyInterp::Linear ? IM_COL32(120, 190, 255, 255) : IM_COL32(235, 235, 235, 255);
            diamond(dl, c, g.keyR, fill, IM_COL32(10, 10, 10, 255));
            mHits.push_back({{ti, k}, c});
        }
    }
    if (shown.empty()) {
        const char* hint = tl.tracks.empty() ? "No tracks yet: click the diamond beside a property in the inspector to key it at the playhead (K keys the selection)."
                                             : "The selection has no tracks (show All, or key one of its properties).";
        dl->AddText(ImVec2(g.x0 + 8, g.rowsTop + 6), IM_COL32(150, 150, 155, 255), hint);
    }
}

void TimelinePanel::draw() {
    Session& s = mUi.s;
    const Timeline& tl = s.scene().timeline;
    s.timeline.hovered = ImGui::IsWindowHovered(ImGuiHoveredFlags_ChildWindows);
    transport();
    const std::vector<size_t> shown = tracksOf(tl, s.selection.items(), s.timeline.allTracks);
    // The curve view's track: the track of the first selected key, else the first shown.
    if (!s.timeline.keys.empty()) s.timeline.curveTrack = s.timeline.keys.begin()->track;
    const int ct = curveTrackIndex();
    if (ct < 0 || std::find(shown.begin(), shown.end(), size_t(ct)) == shown.end()) s.timeline.curveTrack = shown.empty() ? std::string() : tl.tracks[shown.front()].target;
    spreadBar();

    // The labels on the left, the keys or the curve on the right.
    Geometry g;
    g.origin = ImGui::GetCursorScreenPos();
    g.avail = ImGui::GetContentRegionAvail();
    const float labelW = 210.f * mUi.scale;
    g.rulerH = 20.f * mUi.scale, g.rowH = ImGui::GetFrameHeight();
    g.x0 = g.origin.x + labelW, g.x1 = g.origin.x + g.avail.x - 8.f * mUi.scale;
    g.y0 = g.origin.y, g.y1 = g.origin.y + std::max(g.avail.y, g.rulerH + g.rowH);
    // The visible range: kept between frames, clamped to the duration.
    const TimeView view = resolvedView(s.timeline.ruler, tl);
    g.v0 = view.t0, g.v1 = view.t1, g.vspan = view.t1 - view.t0;
    g.zoomed = g.vspan < std::max(tl.duration, 0.1f) - 1e-4f;
    g.pxPerSec = (g.x1 - g.x0) / g.vspan;
    g.mouse = ImGui::GetIO().MousePos;
    g.hovered = ImGui::IsWindowHovered() && g.mouse.x >= g.origin.x && g.mouse.y >= g.y0 && g.mouse.y < g.y1 && g.mouse.x < g.x1 + 8;
    g.rowsTop = g.y0 + g.rulerH;
    g.keyR = 5.5f * mUi.scale;
    mKeyArea = ImVec4(g.x0, g.rowsTop, g.x1 - g.x0, 0.f);
    ImDrawList* dl = ImGui::GetWindowDrawList();
    mHits.clear();
    ruler(g, dl);
    wheel(g, shown);
    if (!s.timeline.curves) rows(g, dl, shown);
    else if (curveTrackIndex() >= 0) curves(g, dl);
    // The playhead.
    const float now = s.world().time();
    if (g.inView(now)) {
        dl->AddLine(ImVec2(g.X(now), g.y0), ImVec2(g.X(now), g.y1), kAccent, 2.f);
        dl->AddTriangleFilled(ImVec2(g.X(now) - 6, g.y0), ImVec2(g.X(now) + 6, g.y0), ImVec2(g.X(now), g.y0 + 8), kAccent);
    }
    interaction(g, dl, shown);
    keyMenu();
    s.pruneKeys();
}

// [SECTION] Interaction
void TimelinePanel::interaction(const Geometry& g, ImDrawList* dl, const std::vector<size_t>& shown) {
    Session& s = mUi.s;
    const Scene& scene = s.scene();
    const Timeline& tl = scene.timeline;
    const ImGuiIO& io = ImGui::GetIO();
    const ImVec2 mouse = g.mouse;
    ImGui::SetCursorScreenPos(g.origin);
    ImGui::InvisibleButton("##timeline", ImVec2(std::max(g.avail.x, 10.f), std::max(g.y1 - g.y0, 10.f)), ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight);
    const bool area = ImGui::IsItemHovered();
    auto keyAt = [&](ImVec2 m) -> int {
        int best = -1;
        float bd = g.keyR + 3.f;
        for (size_t i = 0; i < mHits.size(); ++i) {
            const float d = std::max(std::fabs(mHits[i].at.x - m.x), std::fabs(mHits[i].at.y - m.y));
            if (d < bd) bd = d, best = int(i);
        }
        return best;
    };
    std::set<KeyId>& sel = s.timeline.keys;
    if (area && ImGui::IsMouseClicked(0) && mDrag == Drag::None) {
        mPress = mouse;
        if (mouse.y < g.rowsTop && mouse.x >= g.x0) {
            mDrag = Drag::Scrub;
            s.timeline.play.playing = false;
        } else if (int h = keyAt(mouse); h >= 0) {
            const KeyRef r = mHits[size_t(h)].ref;
            const KeyId id = idOf(r);
            if (io.KeyCtrl) {
                if (!sel.erase(id)) sel.insert(id);
            } else if (io.KeyShift) {
                sel.insert(id);
            } else if (!sel.count(id)) {
                sel = {id};
            }
            s.timeline.curveTrack = id.track;
            mStart = tl;
            mDragKeys = s.selectedKeyRefs();
            mCurveKey = r;
            mDrag = s.timeline.curves ? Drag::KeyValue : Drag::Keys;
        } else if (mouse.x >= g.x0) {
            mDrag = Drag::Box;
            if (!io.KeyShift && !io.KeyCtrl) sel.clear();
        }
    }
    if (mDrag == Drag::Scrub) s.setPlayhead(io.KeyShift ? g.T(mouse.x) : snapToFrame(tl, g.T(mouse.x)));
    if (mDrag == Drag::Keys && io.MouseDown[0] && std::fabs(mouse.x - mPress.x) > 2.f) {
        // From where the drag began: the keys keep their ids, so the selection follows them.
        const float dt = (mouse.x - mPress.x) / std::max(g.pxPerSec, 1e-3f);
        const Timeline n = movedKeys(mStart, mDragKeys, dt, !io.KeyShift, nullptr);
        (void)s.applyTimeline(n, "Move keys", true);
    }
    if (mDrag == Drag::Box) {
        const ImVec2 a(std::min(mPress.x, mouse.x), std::min(mPress.y, mouse.y)), b(std::max(mPress.x, mouse.x), std::max(mPress.y, mouse.y));
        dl->AddRectFilled(a, b, IM_COL32(255, 160, 40, 40));
        dl->AddRect(a, b, kAccent);
        if (!io.MouseDown[0]) {
            for (const KeyHit& k : mHits)
                if (k.at.x >= a.x && k.at.x <= b.x && k.at.y >= a.y - g.keyR && k.at.y <= b.y + g.keyR) sel.insert(idOf(k.ref));
            // A click on empty ground (no drag) moves the playhead there.
            if (std::fabs(mouse.x - mPress.x) < 3.f && std::fabs(mouse.y - mPress.y) < 3.f && mouse.x >= g.x0) s.setPlayhead(snapToFrame(tl, g.T(mouse.x)));
        }
    }
    if (mDrag != Drag::None && !io.MouseDown[0]) {
        if (mDrag == Drag::Keys || mDrag == Drag::KeyValue || mDrag == Drag::TangentIn || mDrag == Drag::TangentOut) s.document().seal();
        mDrag = Drag::None;
    }
    // Double click on a row: a key there with the value at that time.
    if (area && ImGui::IsMouseDoubleClicked(0) && !s.timeline.curves && mouse.y >= g.rowsTop && mouse.x >= g.x0) {
        const size_t r = size_t(mScroll) + size_t((mouse.y - g.rowsTop) / g.rowH);
        if (r < shown.size()) {
            const Track& tr = tl.tracks[shown[r]];
            const float t = snapToFrame(tl, g.T(mouse.x));
            if (Result<TrackTarget> target = trackTarget(tr.target, scene)) {
                PropValue v;
                if (target->property) {
                    if (Result<Curve> c = Curve::compile(tr.keys, *target->property)) v = c->sample(t);
                } else if (Result<Curve> c = Curve::compileStepped(tr.keys)) {
                    v = c->sample(t);
                }
                if (!std::holds_alternative<std::monostate>(v)) (void)s.applyTimeline(withKey(tl, scene, tr.target, t, v), "Add key");
            }
        }
    }
    // Right click: the keys' interpolation, tangents, delete.
    if (area && ImGui::IsMouseClicked(1)) {
        if (int h = keyAt(mouse); h >= 0 && !sel.count(idOf(mHits[size_t(h)].ref))) sel = {idOf(mHits[size_t(h)].ref)};
        if (!sel.empty()) ImGui::OpenPopup("##keymenu");
    }
}

void TimelinePanel::keyMenu() {
    if (!ImGui::BeginPopup("##keymenu")) return;
    const size_t n = mUi.s.timeline.keys.size();
    ImGui::TextDisabled("%zu key%s", n, n == 1 ? "" : "s");
    for (const std::string& id : keyMenuCommands()) {
        if (id.empty()) ImGui::Separator();
        else mUi.menuItem(id);
    }
    ImGui::EndPopup();
}

}  // namespace scree::editor
