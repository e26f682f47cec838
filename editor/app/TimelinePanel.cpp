// The timeline panel: a transport bar (play, pause, loop, step, speed, the playhead), the tracks
// of the selection (or of the whole scene) with their keys over a ruler of the scene's duration,
// and a curve view of one track with its tangents. Keys are dragged (snapped to frames; Shift:
// free), box-selected, deleted (Delete), given an interpolation (right click); every change is
// one SetTimeline edit (a drag merges into one undo step). A layer track's spread is edited
// under the transport, and the viewport can colour the layer's rocks by when they start.
//
// Playback follows the wall clock at the chosen speed and shows whole frames of the scene's
// frame rate: a slow frame drops frames instead of slowing time, and the interface never waits.
#include <algorithm>
#include <cmath>
#include <imgui.h>
#include <imgui_stdlib.h>

#include "../core/Inspect.h"
#include "App.h"
#include "Keys.h"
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

Status App::tryTimeline(Timeline t, const std::string& label, bool merge) {
    Edit e{SetTimeline{std::move(t)}, label};
    return tryEdit(e, merge);
}

void App::setPlayhead(float t) {
    const Timeline& tl = mDoc->scene().timeline;
    t = std::clamp(t, 0.f, std::max(tl.duration, 0.f));
    if (t != mDoc->world().time()) mDoc->world().evaluate(t);
    mPlayExact = t;
}

void App::togglePlay() {
    mPlay.playing = !mPlay.playing;
    if (mPlay.playing) {
        const Timeline& tl = mDoc->scene().timeline;
        const float hi = tl.loop.y > tl.loop.x ? tl.loop.y : tl.duration;
        if (mDoc->world().time() >= hi - 1e-4f && mPlay.speed > 0.f) setPlayhead(tl.loop.y > tl.loop.x ? tl.loop.x : 0.f);
        mPlayExact = mDoc->world().time();
        mPlayFrames = 0;
        mPlayClock = 0.0;
    }
}

void App::stepFrames(int frames) {
    mPlay.playing = false;
    const Timeline& tl = mDoc->scene().timeline;
    setPlayhead(snapToFrame(tl, mDoc->world().time()) + float(frames) / std::max(tl.fps, 1.f));
}

void App::playbackTick() {
    if (!mPlay.playing) return;
    const Timeline& tl = mDoc->scene().timeline;
    double exact = mPlayExact;
    const float t = advancePlayhead(mPlay, tl, mPlayExact, mDt, &exact);
    mPlayExact = exact;
    if (t != mDoc->world().time()) {
        mDoc->world().evaluate(t);
        ++mPlayFrames;
    }
    mPlayClock += mDt;
}

void App::keySelection() {
    if (mSel.empty()) return;
    const Timeline& tl = mDoc->scene().timeline;
    const float t = snapToFrame(tl, mDoc->world().time());
    Timeline out = tl;
    int keyed = 0;
    for (size_t i : tracksOf(tl, mSel.items(), false)) {
        Result<Address> a = parseAddress(tl.tracks[i].target);
        if (!a) continue;
        Result<PropValue> v = readAddress(*a, mDoc->world().evaluated(), &mDoc->world().presets());
        if (!v || std::holds_alternative<std::monostate>(*v)) continue;
        out = withKey(out, mDoc->scene(), tl.tracks[i].target, t, *v);
        ++keyed;
    }
    if (!keyed) {
        // Nothing animated yet: the deposit coverage of what is selected.
        for (const Address& obj : mSel.items()) {
            if (obj.kind != ObjectKind::Layer && obj.kind != ObjectKind::LayerInstance && obj.kind != ObjectKind::Instance && obj.kind != ObjectKind::Terrain) continue;
            const Address a = obj.with(Block::Deposit, "coverage");
            const long row = mDoc->world().rowOf(obj.kind == ObjectKind::Layer ? Address() : obj);
            float value = 0.5f;
            if (Result<PropValue> v = readAddress(a, mDoc->world().evaluated(), &mDoc->world().presets()); v && std::holds_alternative<float>(*v)) value = std::get<float>(*v);
            else if (obj.kind != ObjectKind::Layer && row >= 0) value = mDoc->world().table().deposit[size_t(row)].coverage;
            else if (obj.kind == ObjectKind::Layer) {
                const int li = mDoc->scene().layerIndex(obj.id);
                const InstanceTable& tab = mDoc->world().table();
                if (li >= 0 && tab.layerBegin[size_t(li)] < tab.layerBegin[size_t(li) + 1]) value = tab.deposit[tab.layerBegin[size_t(li)]].coverage;
            }
            out = withKey(out, mDoc->scene(), a.str(), t, value);
            ++keyed;
        }
    }
    if (keyed && applyTimeline(out, "Key " + std::to_string(keyed) + (keyed == 1 ? " property" : " properties"))) message("Keyed " + std::to_string(keyed) + " at " + std::to_string(t).substr(0, 5) + " s");
}

void App::keyButton(const Address& a, const PropValue& value) {
    const Timeline& tl = mDoc->scene().timeline;
    const std::string target = a.str();
    const int ti = trackIndex(tl, target);
    const float t = snapToFrame(tl, mDoc->world().time());
    const bool onKey = ti >= 0 && keyNear(tl, size_t(ti), t) >= 0;
    const float h = ImGui::GetFrameHeight();
    ImGui::PushID(target.c_str());
    const ImVec2 p = ImGui::GetCursorScreenPos();
    const bool clicked = ImGui::InvisibleButton("##key", ImVec2(h * 0.8f, h));
    const bool hov = ImGui::IsItemHovered();
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const ImVec2 c(p.x + h * 0.4f, p.y + h * 0.5f);
    const ImU32 edge = ti >= 0 ? kAccent : hov ? IM_COL32(230, 230, 230, 255) : IM_COL32(130, 130, 135, 255);
    diamond(dl, c, h * 0.26f, onKey ? kAccent : 0, edge);
    if (hov)
        ImGui::SetTooltip("%s", onKey ? "Keyed here: click to update the key (right click: delete it)"
                                : ti >= 0 ? "Animated: click to add a key at the playhead"
                                          : "Key this property at the playhead (it becomes animated)");
    if (clicked && !std::holds_alternative<std::monostate>(value)) {
        if (applyTimeline(withKey(tl, mDoc->scene(), target, t, value), "Key " + a.property)) message("Keyed " + target + " at " + std::to_string(t).substr(0, 5) + " s");
    }
    if (onKey && ImGui::IsItemClicked(1)) applyTimeline(withoutKeys(tl, {{size_t(ti), size_t(keyNear(tl, size_t(ti), t))}}), "Delete key");
    ImGui::PopID();
    ImGui::SameLine(0, 2);
}

void App::timelinePanel() {
    World& w = mDoc->world();
    const Scene& scene = mDoc->scene();
    const Timeline& tl = scene.timeline;
    const float fps = std::max(tl.fps, 1.f);
    const float now = w.time();
    ImGuiIO& io = ImGui::GetIO();
    mTimelineHovered = ImGui::IsWindowHovered(ImGuiHoveredFlags_ChildWindows);

    // [Transport]
    auto button = [&](const char* label, const char* tip) {
        const bool c = ImGui::Button(label);
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", tip);
        ImGui::SameLine(0, 3);
        return c;
    };
    if (button("|<", "To the start")) mPlay.playing = false, setPlayhead(tl.loop.y > tl.loop.x ? tl.loop.x : 0.f);
    if (button("<", "A frame back (Left; Shift: ten)")) stepFrames(-1);
    ImGui::PushStyleColor(ImGuiCol_Button, mPlay.playing ? ImVec4(0.78f, 0.47f, 0.12f, 0.95f) : ImGui::GetStyleColorVec4(ImGuiCol_Button));
    if (button(mPlay.playing ? " Pause " : " Play  ", "Space: play or pause at the scene's frame rate")) togglePlay();
    ImGui::PopStyleColor();
    if (button(">", "A frame on (Right; Shift: ten)")) stepFrames(1);
    if (button(">|", "To the end")) mPlay.playing = false, setPlayhead(tl.loop.y > tl.loop.x ? tl.loop.y : tl.duration);
    ImGui::Checkbox("Loop", &mPlay.loop);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(70 * mScale);
    const float speeds[] = {0.25f, 0.5f, 1.f, 2.f, 4.f};
    char sp[16];
    std::snprintf(sp, sizeof sp, "%gx", double(mPlay.speed));
    if (ImGui::BeginCombo("##speed", sp)) {
        for (float s : speeds) {
            std::snprintf(sp, sizeof sp, "%gx", double(s));
            if (ImGui::Selectable(sp, s == mPlay.speed)) mPlay.speed = s;
        }
        ImGui::EndCombo();
    }
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Playback speed");
    ImGui::SameLine();
    ImGui::SetNextItemWidth(90 * mScale);
    float tnow = now;
    if (ImGui::DragFloat("##time", &tnow, 0.01f, 0.f, tl.duration, "%.2f s")) mPlay.playing = false, setPlayhead(tnow);
    ImGui::SameLine();
    ImGui::TextDisabled("frame %d / %d", int(std::lround(now * fps)), int(std::lround(tl.duration * fps)));
    if (mPlay.playing && mPlayClock > 0.5) {
        ImGui::SameLine();
        ImGui::TextDisabled("  %.0f fps shown", mPlayFrames / mPlayClock);
    }
    ImGui::SameLine(0, 14);
    if (ImGui::RadioButton("Selection", !mTracksAll)) mTracksAll = false;
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("The tracks of what is selected (every track when nothing is)");
    ImGui::SameLine();
    if (ImGui::RadioButton("All", mTracksAll)) mTracksAll = true;
    ImGui::SameLine(0, 14);
    if (ImGui::RadioButton("Keys", !mCurveView)) mCurveView = false;
    ImGui::SameLine();
    if (ImGui::RadioButton("Curves", mCurveView)) mCurveView = true;
    ImGui::SameLine(0, 14);
    {
        float d = tl.duration, f = tl.fps;
        ImGui::SetNextItemWidth(70 * mScale);
        if (ImGui::DragFloat("##dur", &d, 0.1f, 0.1f, 3600.f, "%.1f s") ) {
            Timeline n = tl;
            n.duration = std::max(d, 0.1f);
            applyTimeline(n, "Duration", true);
        }
        if (ImGui::IsItemDeactivatedAfterEdit()) mDoc->seal();
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("The scene's duration");
        ImGui::SameLine();
        ImGui::SetNextItemWidth(60 * mScale);
        if (ImGui::DragFloat("##fps", &f, 0.1f, 1.f, 240.f, "%.0f fps")) {
            Timeline n = tl;
            n.fps = std::clamp(std::round(f), 1.f, 240.f);
            applyTimeline(n, "Frame rate", true);
        }
        if (ImGui::IsItemDeactivatedAfterEdit()) mDoc->seal();
    }

    std::vector<size_t> shown = tracksOf(tl, mSel.items(), mTracksAll);
    // The curve view's track: the track of the first selected key, else the first shown.
    if (!mKeySel.empty()) mCurveTrack = int(mKeySel.begin()->track);
    if (mCurveTrack >= int(tl.tracks.size()) || (mCurveTrack >= 0 && std::find(shown.begin(), shown.end(), size_t(mCurveTrack)) == shown.end()))
        mCurveTrack = shown.empty() ? -1 : int(shown.front());
    if (mCurveTrack < 0 && !shown.empty()) mCurveTrack = int(shown.front());

    // [Spread] of the curve's track, when it is a layer's deposit track.
    if (mCurveTrack >= 0) {
        const Track& tr = tl.tracks[size_t(mCurveTrack)];
        Result<Address> a = parseAddress(tr.target);
        if (a && a->kind == ObjectKind::Layer && a->block == Block::Deposit && a->property != "preset") {
            ImGui::AlignTextToFramePadding();
            ImGui::TextDisabled("Spread of %s:", trackLabel(scene, tr).c_str());
            ImGui::SameLine();
            Spread sp = tr.spread;
            bool changed = false;
            ImGui::SetNextItemWidth(100 * mScale);
            const char* fields[] = {"none", "random", "altitude", "direction", "point", "image"};
            int fi = int(sp.field);
            if (ImGui::Combo("##field", &fi, fields, 6)) sp.field = SpreadField(fi), changed = true;
            if (ImGui::IsItemHovered()) ImGui::SetTooltip("What orders the rocks: altitude puts the peaks first");
            ImGui::SameLine();
            ImGui::SetNextItemWidth(80 * mScale);
            if (ImGui::DragFloat("##spdur", &sp.duration, 0.05f, 0.f, 600.f, "%.2f s")) changed = true;
            if (ImGui::IsItemHovered()) ImGui::SetTooltip("Seconds between the first rock and the last");
            ImGui::SameLine();
            if (ImGui::Checkbox("Reverse", &sp.reverse)) changed = true;
            if (sp.field == SpreadField::Direction || sp.field == SpreadField::Point) {
                ImGui::SameLine();
                ImGui::SetNextItemWidth(120 * mScale);
                float xz[2] = {sp.vector.x, sp.vector.z};
                if (ImGui::DragFloat2("##vec", xz, 0.05f, -1e5f, 1e5f, "%.2f")) sp.vector = glm::vec3(xz[0], 0.f, xz[1]), changed = true;
                if (ImGui::IsItemHovered()) ImGui::SetTooltip(sp.field == SpreadField::Direction ? "Direction (x, z): that side first" : "Point (x, z): the nearest first");
            }
            if (sp.field == SpreadField::Image) {
                ImGui::SameLine();
                ImGui::SetNextItemWidth(150 * mScale);
                std::string img = sp.image;
                if (ImGui::InputText("##img", &img, ImGuiInputTextFlags_EnterReturnsTrue)) sp.image = img, changed = true;
            }
            ImGui::SameLine();
            bool ov = mOverlay == 1;
            if (ImGui::Checkbox("Show in viewport", &ov)) mOverlay = ov ? 1 : 0, mDirtyView = true;
            if (changed) {
                if (sp.field == SpreadField::Direction && glm::length(glm::vec2(sp.vector.x, sp.vector.z)) < 1e-6f) sp.vector = glm::vec3(1, 0, 0);
                Timeline n = tl;
                n.tracks[size_t(mCurveTrack)].spread = sp;
                applyTimeline(n, "Spread", ImGui::IsItemActive());
            }
            if (ImGui::IsItemDeactivatedAfterEdit()) mDoc->seal();
        }
    }

    // [Tracks] the labels on the left, the keys or the curve on the right.
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    const float labelW = 210.f * mScale, rulerH = 20.f * mScale, rowH = ImGui::GetFrameHeight();
    const float x0 = origin.x + labelW, x1 = origin.x + avail.x - 8.f * mScale;
    const float y0 = origin.y, y1 = origin.y + std::max(avail.y, rulerH + rowH);
    // The visible range: Ctrl+wheel zooms about the cursor, Shift+wheel or a middle drag pans,
    // Home over the timeline frames the whole duration (App.cpp's shortcuts). The view is kept
    // between frames, clamped to the duration.
    const TimeView view = resolvedView(mTlView, tl);
    const float v0 = view.t0, v1 = view.t1, vspan = v1 - v0;
    const bool zoomed = vspan < std::max(tl.duration, 0.1f) - 1e-4f;
    auto X = [&](float t) { return x0 + ((t - v0) / vspan) * (x1 - x0); };
    auto Xc = [&](float t) { return std::clamp(X(t), x0, x1); };  // for spans that run out of view
    auto inView = [&](float t) { const float x = X(t); return x >= x0 - 1.f && x <= x1 + 1.f; };
    auto T = [&](float x) { return v0 + (x - x0) / std::max(x1 - x0, 1.f) * vspan; };
    ImDrawList* dl = ImGui::GetWindowDrawList();
    dl->AddRectFilled(ImVec2(x0, y0), ImVec2(x1, y1), IM_COL32(24, 24, 27, 255));
    // The ruler: a tick per frame when they are far enough apart, labelled seconds.
    dl->AddRectFilled(ImVec2(x0, y0), ImVec2(x1, y0 + rulerH), IM_COL32(40, 40, 44, 255));
    const float pxPerSec = (x1 - x0) / vspan;
    if (x1 - x0 >= 1.f) {
        if (pxPerSec / fps >= 5.f * mScale)  // at most a tick every 5 px
            for (int f = int(std::ceil(v0 * fps - 1e-3f)); float(f) / fps <= v1 + 1e-4f; ++f)
                dl->AddLine(ImVec2(X(float(f) / fps), y0 + rulerH * 0.7f), ImVec2(X(float(f) / fps), y0 + rulerH), IM_COL32(110, 110, 115, 255));
        // Labelled ticks 1, 2 or 5 times a power of ten seconds apart, at least 60 px: counted
        // by an integer (a float time stepping by a small step stalls far along a long timeline).
        const double want = 60.0 * double(mScale) / double(pxPerSec);
        const double p10 = std::pow(10.0, std::floor(std::log10(want)));
        const double major = std::max(0.01, want <= p10 ? p10 : want <= 2 * p10 ? 2 * p10 : want <= 5 * p10 ? 5 * p10 : 10 * p10);
        const int decimals = major >= 1.0 ? 0 : int(std::ceil(-std::log10(major) - 1e-9));
        const long first = long(std::ceil(double(v0) / major - 1e-6)), last = long(std::floor(double(v1) / major + 1e-6));
        for (long i = first; i <= last && i - first < 256; ++i) {
            const float t = float(double(i) * major);
            dl->AddLine(ImVec2(X(t), y0 + rulerH * 0.35f), ImVec2(X(t), y1), IM_COL32(70, 70, 76, 255));
            char lab[32];
            int n = std::snprintf(lab, sizeof lab, "%.*f", decimals, double(i) * major + 0.0);  // + 0.0: never "-0"
            if (decimals > 0)
                while (n > 0 && (lab[n - 1] == '0' || lab[n - 1] == '.')) {  // "1.50" -> "1.5", "2.00" -> "2"
                    const bool dot = lab[n - 1] == '.';
                    lab[--n] = 0;
                    if (dot) break;
                }
            std::snprintf(lab + n, sizeof lab - size_t(n), "s");
            dl->AddText(ImVec2(X(t) + 3, y0 + 1), IM_COL32(190, 190, 195, 255), lab);
        }
    }
    if (tl.loop.y > tl.loop.x) {
        dl->AddRectFilled(ImVec2(Xc(tl.loop.x), y0 + rulerH - 4), ImVec2(Xc(tl.loop.y), y0 + rulerH), IM_COL32(80, 160, 255, 160));
    }
    if (zoomed) {
        // The shown range, and where it sits in the whole duration (a bar), in the ruler's row
        // of the label column.
        char lab[48];
        std::snprintf(lab, sizeof lab, "%.2f-%.2f s", double(v0), double(v1));
        dl->AddText(ImVec2(origin.x + 6.f, y0 + 1.f), IM_COL32(170, 170, 175, 255), lab);
        const float d = std::max(tl.duration, 0.1f), bx0 = origin.x + 14.f * mScale + ImGui::CalcTextSize(lab).x, bx1 = x0 - 10.f;
        const float by = y0 + rulerH * 0.5f - 2.f * mScale;
        if (bx1 > bx0 + 20.f) {
            dl->AddRectFilled(ImVec2(bx0, by), ImVec2(bx1, by + 4.f * mScale), IM_COL32(60, 60, 66, 255), 2.f);
            dl->AddRectFilled(ImVec2(bx0 + (bx1 - bx0) * v0 / d, by), ImVec2(std::max(bx0 + (bx1 - bx0) * v1 / d, bx0 + (bx1 - bx0) * v0 / d + 3.f), by + 4.f * mScale),
                              IM_COL32(160, 160, 168, 255), 2.f);
        }
    }
    if (ImGui::IsWindowHovered() && io.MousePos.x >= origin.x && io.MousePos.x < x0 && io.MousePos.y >= y0 && io.MousePos.y < y0 + rulerH)
        ImGui::SetTooltip("The part of the timeline shown. Ctrl+wheel zooms about the cursor, Shift+wheel or the middle button pans, Home shows it all.");
    // Rows.
    const ImVec2 mouse = io.MousePos;
    const bool hovered = ImGui::IsWindowHovered() && mouse.x >= origin.x && mouse.y >= y0 && mouse.y < y1 && mouse.x < x1 + 8;
    struct KeyHit {
        KeyRef ref;
        ImVec2 at;
    };
    std::vector<KeyHit> keyHits;
    const float rowsTop = y0 + rulerH;
    mTimelineKeyArea = ImVec4(x0, rowsTop, x1 - x0, 0.f);
    const float keyR = 5.5f * mScale;
    // Rows scroll with the wheel when there are more than fit.
    const int fit = std::max(1, int((y1 - rowsTop) / rowH));
    // The wheel zooms (Ctrl, or alone in the curve view), pans (Shift) or scrolls the rows; not
    // while dragging, when the keys under the cursor would jump.
    const bool wheel = hovered && mTlDrag == 0 && io.MouseWheel != 0.f;
    if (wheel && mouse.x >= x0 - 4.f && (io.KeyCtrl || (mCurveView && !io.KeyShift)))
        mTlView = zoomedView(view, tl, T(mouse.x), std::pow(0.8f, io.MouseWheel));
    else if (wheel && io.KeyShift)
        mTlView = pannedView(view, tl, -io.MouseWheel * 0.1f * vspan);
    else if (wheel && !mCurveView)
        mTlScroll -= int(io.MouseWheel);
    if (hovered && mTlDrag == 0 && io.MouseWheelH != 0.f) mTlView = pannedView(view, tl, -io.MouseWheelH * 0.1f * vspan);
    if (hovered && ImGui::IsMouseDragging(ImGuiMouseButton_Middle, 0.f) && io.MouseDelta.x != 0.f)
        mTlView = pannedView(view, tl, -io.MouseDelta.x / std::max(pxPerSec, 1e-3f));
    mTlScroll = std::clamp(mTlScroll, 0, std::max(0, int(shown.size()) - fit));
    if (!mCurveView) {
        if (int(shown.size()) > fit) {
            const float h = (y1 - rowsTop) * float(fit) / float(shown.size());
            const float top = rowsTop + (y1 - rowsTop - h) * float(mTlScroll) / float(std::max(1, int(shown.size()) - fit));
            dl->AddRectFilled(ImVec2(x1 + 2, top), ImVec2(x1 + 6, top + h), IM_COL32(120, 120, 128, 255), 2.f);
        }
        for (size_t r = size_t(mTlScroll); r < shown.size(); ++r) {
            const size_t ti = shown[r];
            const Track& tr = tl.tracks[ti];
            const float ry = rowsTop + float(r - size_t(mTlScroll)) * rowH;
            if (ry + rowH > y1 + 1) break;
            const bool current = int(ti) == mCurveTrack;
            if (r % 2) dl->AddRectFilled(ImVec2(x0, ry), ImVec2(x1, ry + rowH), IM_COL32(30, 30, 34, 255));
            dl->AddRectFilled(ImVec2(origin.x, ry), ImVec2(x0 - 4, ry + rowH), current ? IM_COL32(70, 52, 28, 255) : IM_COL32(34, 34, 38, 255));
            dl->PushClipRect(ImVec2(origin.x, ry), ImVec2(x0 - 6, ry + rowH), true);
            dl->AddText(ImVec2(origin.x + 6, ry + (rowH - ImGui::GetTextLineHeight()) * 0.5f), IM_COL32(220, 220, 225, 255), trackLabel(scene, tr).c_str());
            dl->PopClipRect();
            if (hovered && mouse.y >= ry && mouse.y < ry + rowH && mouse.x < x0 && ImGui::IsMouseClicked(0)) mCurveTrack = int(ti);
            for (size_t k = 0; k + 1 < tr.keys.size(); ++k)
                if (tr.keys[k].interp != KeyInterp::Constant)
                    dl->AddLine(ImVec2(Xc(tr.keys[k].time), ry + rowH * 0.5f), ImVec2(Xc(tr.keys[k + 1].time), ry + rowH * 0.5f), IM_COL32(120, 100, 70, 200), 2.f);
            for (size_t k = 0; k < tr.keys.size(); ++k) {
                if (!inView(tr.keys[k].time)) continue;
                const ImVec2 c(X(tr.keys[k].time), ry + rowH * 0.5f);
                const bool sel = mKeySel.count({ti, k}) > 0;
                const KeyInterp in = tr.keys[k].interp;
                const ImU32 fill = sel ? kAccent : in == KeyInterp::Constant ? IM_COL32(150, 150, 155, 255) : in == KeyInterp::Linear ? IM_COL32(120, 190, 255, 255) : IM_COL32(235, 235, 235, 255);
                diamond(dl, c, keyR, fill, IM_COL32(10, 10, 10, 255));
                keyHits.push_back({{ti, k}, c});
            }
        }
        if (shown.empty()) {
            const char* hint = tl.tracks.empty() ? "No tracks yet: click the diamond beside a property in the inspector to key it at the playhead (K keys the selection)."
                                                 : "The selection has no tracks (show All, or key one of its properties).";
            dl->AddText(ImVec2(x0 + 8, rowsTop + 6), IM_COL32(150, 150, 155, 255), hint);
        }
    } else if (mCurveTrack >= 0) {
        // [Curve view] one track: its components, keys, and Bezier tangent handles.
        const Track& tr = tl.tracks[size_t(mCurveTrack)];
        Result<TrackTarget> target = trackTarget(tr.target, scene);
        dl->AddText(ImVec2(origin.x + 6, rowsTop + 4), IM_COL32(220, 220, 225, 255), trackLabel(scene, tr).c_str());
        if (target && target->property) {
            Result<Curve> curve = Curve::compile(tr.keys, *target->property);
            if (curve) {
                const int comps = target->property->type == PropType::Float || target->property->type == PropType::Int ? 1
                                  : target->property->type == PropType::Vec2 || target->property->type == PropType::Range ? 2 : 3;
                const int N = std::max(32, int((x1 - x0) / 3.f));
                std::vector<glm::vec3> samples(size_t(N) + 1);
                float lo = 1e30f, hi = -1e30f;
                for (int i = 0; i <= N; ++i) {
                    samples[size_t(i)] = curve->sampleVec(v0 + vspan * float(i) / float(N));
                    for (int c = 0; c < comps; ++c) lo = std::min(lo, samples[size_t(i)][c]), hi = std::max(hi, samples[size_t(i)][c]);
                }
                if (hi - lo < 1e-4f) lo -= 0.5f, hi += 0.5f;
                const float pad = (hi - lo) * 0.12f;
                lo -= pad, hi += pad;
                const float cy0 = rowsTop + 6, cy1 = y1 - 6;
                auto Y = [&](float v) { return cy1 - (v - lo) / (hi - lo) * (cy1 - cy0); };
                auto V = [&](float y) { return lo + (cy1 - y) / (cy1 - cy0) * (hi - lo); };
                for (float gv : {lo + pad, hi - pad}) {
                    dl->AddLine(ImVec2(x0, Y(gv)), ImVec2(x1, Y(gv)), IM_COL32(60, 60, 66, 255));
                    char lab[24];
                    std::snprintf(lab, sizeof lab, "%.3g", double(gv));
                    dl->AddText(ImVec2(x0 - ImGui::CalcTextSize(lab).x - 6, Y(gv) - 7), IM_COL32(160, 160, 165, 255), lab);
                }
                const ImU32 cols[3] = {comps == 1 ? IM_COL32(240, 240, 240, 255) : kAxisX, kAxisY, kAxisZ};
                for (int c = 0; c < comps; ++c) {
                    std::vector<ImVec2> pts(size_t(N) + 1);
                    for (int i = 0; i <= N; ++i) pts[size_t(i)] = ImVec2(X(v0 + vspan * float(i) / float(N)), Y(samples[size_t(i)][c]));
                    dl->AddPolyline(pts.data(), int(pts.size()), cols[c], 0, 2.f);
                }
                const bool scalar = comps == 1 && target->property->type == PropType::Float;
                dl->PushClipRect(ImVec2(x0, rowsTop), ImVec2(x1, y1), true);  // handles may reach out of view
                for (size_t k = 0; k < tr.keys.size(); ++k) {
                    const Key& key = tr.keys[k];
                    if (!inView(key.time)) continue;
                    const glm::vec3 v = curve->sampleVec(key.time);
                    const bool sel = mKeySel.count({size_t(mCurveTrack), k}) > 0;
                    // Tangent handles: a third of the way to the neighbouring key, along the slope.
                    if (scalar && key.interp == KeyInterp::Bezier && (sel || tr.keys.size() <= 12)) {
                        const float hin = k > 0 ? (key.time - tr.keys[k - 1].time) / 3.f : 0.f;
                        const float hout = k + 1 < tr.keys.size() ? (tr.keys[k + 1].time - key.time) / 3.f : 0.f;
                        const ImVec2 c(X(key.time), Y(v.x));
                        if (hin > 0) {
                            const ImVec2 hp(X(key.time - hin), Y(v.x - curve->inSlope(k).x * hin));
                            dl->AddLine(c, hp, IM_COL32(200, 170, 90, 200), 1.2f);
                            dl->AddCircleFilled(hp, 3.5f * mScale, key.inSlope ? kAccent : IM_COL32(200, 170, 90, 255));
                            if (hovered && ImGui::IsMouseClicked(0) && hp.x >= x0 && hp.x <= x1 && std::hypot(mouse.x - hp.x, mouse.y - hp.y) < 6 * mScale && !mTlDrag)
                                mTlDrag = 5, mTlCurveKey = {size_t(mCurveTrack), k}, mTlStart = tl;
                        }
                        if (hout > 0) {
                            const ImVec2 hp(X(key.time + hout), Y(v.x + curve->outSlope(k).x * hout));
                            dl->AddLine(c, hp, IM_COL32(200, 170, 90, 200), 1.2f);
                            dl->AddCircleFilled(hp, 3.5f * mScale, key.outSlope ? kAccent : IM_COL32(200, 170, 90, 255));
                            if (hovered && ImGui::IsMouseClicked(0) && hp.x >= x0 && hp.x <= x1 && std::hypot(mouse.x - hp.x, mouse.y - hp.y) < 6 * mScale && !mTlDrag)
                                mTlDrag = 6, mTlCurveKey = {size_t(mCurveTrack), k}, mTlStart = tl;
                        }
                    }
                    for (int c = 0; c < comps; ++c) {
                        const ImVec2 at(X(key.time), Y(v[c]));
                        const float s = 4.f * mScale;
                        dl->AddRectFilled(ImVec2(at.x - s, at.y - s), ImVec2(at.x + s, at.y + s), sel ? kAccent : IM_COL32(235, 235, 235, 255));
                        dl->AddRect(ImVec2(at.x - s, at.y - s), ImVec2(at.x + s, at.y + s), IM_COL32(10, 10, 10, 255));
                        if (c == 0) keyHits.push_back({{size_t(mCurveTrack), k}, at});
                    }
                    const char* in = key.interp == KeyInterp::Constant ? "C" : key.interp == KeyInterp::Linear ? "L" : "B";
                    dl->AddText(ImVec2(X(key.time) + 5, cy1 - 14), IM_COL32(150, 150, 155, 255), in);
                }
                dl->PopClipRect();
                // Dragging a scalar key vertically changes its value; a handle, its slope.
                if (mTlDrag == 4 && scalar && io.MouseDown[0]) {
                    const float nv = std::clamp(V(mouse.y), target->property->lo, target->property->hi);
                    applyTimeline(withKeyValue(mTlStart, mTlCurveKey, nv), "Key value", true);
                }
                if ((mTlDrag == 5 || mTlDrag == 6) && io.MouseDown[0]) {
                    const Key& key = mTlStart.tracks[mTlCurveKey.track].keys[mTlCurveKey.key];
                    const float dt = std::max(std::fabs(T(mouse.x) - key.time), 1e-3f);
                    const float dv = V(mouse.y) - curve->sampleVec(key.time).x;
                    const float slope = (mTlDrag == 5 ? -dv : dv) / dt * (mTlDrag == 5 ? -1.f : 1.f);
                    std::optional<float> in = key.inSlope ? std::optional<float>(key.inSlope->x) : std::nullopt;
                    std::optional<float> out = key.outSlope ? std::optional<float>(key.outSlope->x) : std::nullopt;
                    // Alt breaks the tangent; otherwise both sides turn together (a smooth key).
                    if (mTlDrag == 5) in = slope, out = io.KeyAlt ? out : std::optional<float>(slope);
                    else out = slope, in = io.KeyAlt ? in : std::optional<float>(slope);
                    applyTimeline(withSlopes(mTlStart, mTlCurveKey, in, out), "Tangent", true);
                }
            }
        } else {
            dl->AddText(ImVec2(x0 + 8, rowsTop + 24), IM_COL32(150, 150, 155, 255), "A stepped track (a preset's name): its keys hold until the next.");
        }
    }
    // The playhead.
    if (inView(now)) {
        dl->AddLine(ImVec2(X(now), y0), ImVec2(X(now), y1), kAccent, 2.f);
        dl->AddTriangleFilled(ImVec2(X(now) - 6, y0), ImVec2(X(now) + 6, y0), ImVec2(X(now), y0 + 8), kAccent);
    }

    // [Interaction]
    ImGui::SetCursorScreenPos(origin);
    ImGui::InvisibleButton("##timeline", ImVec2(std::max(avail.x, 10.f), std::max(y1 - y0, 10.f)), ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight);
    const bool area = ImGui::IsItemHovered();
    auto keyAt = [&](ImVec2 m) -> int {
        int best = -1;
        float bd = keyR + 3.f;
        for (size_t i = 0; i < keyHits.size(); ++i) {
            const float d = std::max(std::fabs(keyHits[i].at.x - m.x), std::fabs(keyHits[i].at.y - m.y));
            if (d < bd) bd = d, best = int(i);
        }
        return best;
    };
    if (area && ImGui::IsMouseClicked(0) && mTlDrag == 0) {
        mTlPress = mouse;
        if (mouse.y < rowsTop && mouse.x >= x0) {
            mTlDrag = 3;  // scrub
            mPlay.playing = false;
        } else if (int h = keyAt(mouse); h >= 0) {
            const KeyRef r = keyHits[size_t(h)].ref;
            if (io.KeyCtrl) {
                if (!mKeySel.erase(r)) mKeySel.insert(r);
            } else if (io.KeyShift) {
                mKeySel.insert(r);
            } else if (!mKeySel.count(r)) {
                mKeySel = {r};
            }
            mCurveTrack = int(r.track);
            mTlStart = tl;
            mTlDragKeys.assign(mKeySel.begin(), mKeySel.end());
            mTlCurveKey = r;
            mTlDrag = mCurveView ? 4 : 1;
        } else if (mouse.x >= x0) {
            mTlDrag = 2;  // box
            if (!io.KeyShift && !io.KeyCtrl) mKeySel.clear();
        }
    }
    if (mTlDrag == 3) {
        setPlayhead(io.KeyShift ? T(mouse.x) : snapToFrame(tl, T(mouse.x)));
    }
    if (mTlDrag == 1 && io.MouseDown[0] && std::fabs(mouse.x - mTlPress.x) > 2.f) {
        std::vector<KeyRef> moved;
        const float dt = (mouse.x - mTlPress.x) / std::max(pxPerSec, 1e-3f);
        Timeline n = movedKeys(mTlStart, mTlDragKeys, dt, !io.KeyShift, &moved);
        if (!(n == tl)) applyTimeline(n, "Move keys", true);
        mKeySel = std::set<KeyRef>(moved.begin(), moved.end());
    }
    if (mTlDrag == 2) {
        const ImVec2 a(std::min(mTlPress.x, mouse.x), std::min(mTlPress.y, mouse.y)), b(std::max(mTlPress.x, mouse.x), std::max(mTlPress.y, mouse.y));
        dl->AddRectFilled(a, b, IM_COL32(255, 160, 40, 40));
        dl->AddRect(a, b, kAccent);
        if (!io.MouseDown[0]) {
            for (const KeyHit& k : keyHits)
                if (k.at.x >= a.x && k.at.x <= b.x && k.at.y >= a.y - keyR && k.at.y <= b.y + keyR) mKeySel.insert(k.ref);
            // A click on empty ground (no drag) moves the playhead there.
            if (std::fabs(mouse.x - mTlPress.x) < 3.f && std::fabs(mouse.y - mTlPress.y) < 3.f && mouse.x >= x0) setPlayhead(snapToFrame(tl, T(mouse.x)));
        }
    }
    if (mTlDrag && !io.MouseDown[0]) {
        if (mTlDrag == 1 || mTlDrag >= 4) mDoc->seal();
        mTlDrag = 0;
    }
    // Double click on a row: a key there with the value at that time.
    if (area && ImGui::IsMouseDoubleClicked(0) && !mCurveView && mouse.y >= rowsTop && mouse.x >= x0) {
        const size_t r = size_t(mTlScroll) + size_t((mouse.y - rowsTop) / rowH);
        if (r < shown.size()) {
            const Track& tr = tl.tracks[shown[r]];
            Result<Address> a = parseAddress(tr.target);
            const float t = snapToFrame(tl, T(mouse.x));
            Result<TrackTarget> target = trackTarget(tr.target, scene);
            if (a && target) {
                PropValue v;
                if (target->property) {
                    if (Result<Curve> c = Curve::compile(tr.keys, *target->property)) v = c->sample(t);
                } else if (Result<Curve> c = Curve::compileStepped(tr.keys)) {
                    v = c->sample(t);
                }
                if (!std::holds_alternative<std::monostate>(v)) applyTimeline(withKey(tl, scene, tr.target, t, v), "Add key");
            }
        }
    }
    // Right click: the keys' interpolation, tangents, delete.
    if (area && ImGui::IsMouseClicked(1)) {
        if (int h = keyAt(mouse); h >= 0 && !mKeySel.count(keyHits[size_t(h)].ref)) mKeySel = {keyHits[size_t(h)].ref};
        if (!mKeySel.empty()) ImGui::OpenPopup("##keymenu");
    }
    if (ImGui::BeginPopup("##keymenu")) {
        std::vector<KeyRef> keys(mKeySel.begin(), mKeySel.end());
        ImGui::TextDisabled("%zu key%s", keys.size(), keys.size() == 1 ? "" : "s");
        if (ImGui::MenuItem("Constant")) applyTimeline(withInterp(tl, keys, KeyInterp::Constant, scene), "Interpolation");
        if (ImGui::MenuItem("Linear")) applyTimeline(withInterp(tl, keys, KeyInterp::Linear, scene), "Interpolation");
        if (ImGui::MenuItem("Bezier")) applyTimeline(withInterp(tl, keys, KeyInterp::Bezier, scene), "Interpolation");
        if (ImGui::MenuItem("Automatic tangents")) {
            Timeline n = tl;
            for (const KeyRef& k : keys) n = withSlopes(n, k, std::nullopt, std::nullopt);
            applyTimeline(n, "Automatic tangents");
        }
        ImGui::Separator();
        if (ImGui::MenuItem("Delete", "Delete")) {
            applyTimeline(withoutKeys(tl, keys), "Delete keys");
            mKeySel.clear();
        }
        ImGui::EndPopup();
    }
    // Keys that no longer exist (undo) leave the selection.
    for (auto it = mKeySel.begin(); it != mKeySel.end();)
        if (it->track >= tl.tracks.size() || it->key >= tl.tracks[it->track].keys.size()) it = mKeySel.erase(it);
        else ++it;
}

const std::vector<Address>& App::visibleRocks() {
    const World& w = mDoc->world();
    // Playing changes the revision every frame but not which rocks show (an id pass a frame
    // would halve the frame rate): the set is kept while the view stays.
    const bool stale = !(mVisibleCam == mCam) || (mVisibleRevision != w.revision() && !mPlay.playing);
    if (stale) {
        mVisibleRevision = w.revision();
        mVisibleCam = mCam;
        const int W = int(mViewSize.x), H = int(mViewSize.y);
        // A quarter-size id pass is plenty to know which rocks show.
        const Camera cam = mCam.toCamera();
        Result<std::vector<Address>> hits = mRenderer->pickRect(w, cam, std::max(W / 2, 16), std::max(H / 2, 16), 0, 0, std::max(W / 2, 16), std::max(H / 2, 16));
        mVisible = hits ? *hits : std::vector<Address>{};
        mDirtyView = true;  // the id pass used the renderer's frame state
    }
    return mVisible;
}

}  // namespace scree::editor
