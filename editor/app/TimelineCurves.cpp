// The timeline's curve view: one track's components over time with its keys; a scalar key drags
// up and down (its value), a Bezier key's tangent handles drag its slope (both sides together;
// Alt breaks them).
#include <algorithm>
#include <cmath>

#include "Theme.h"
#include "TimelinePanel.h"
#include "anim/Curve.h"

namespace scree::editor {

void TimelinePanel::curves(const Geometry& g, ImDrawList* dl) {
    Session& s = mUi.s;
    const Scene& scene = s.scene();
    const Timeline& tl = scene.timeline;
    const ImGuiIO& io = ImGui::GetIO();
    const int ti = curveTrackIndex();
    const Track& tr = tl.tracks[size_t(ti)];
    Result<TrackTarget> target = trackTarget(tr.target, scene);
    dl->AddText(ImVec2(g.origin.x + 6, g.rowsTop + 4), IM_COL32(220, 220, 225, 255), trackLabel(scene, tr).c_str());
    if (!target || !target->property) {
        dl->AddText(ImVec2(g.x0 + 8, g.rowsTop + 24), IM_COL32(150, 150, 155, 255), "A stepped track (a preset's name): its keys hold until the next.");
        return;
    }
    Result<Curve> curve = Curve::compile(tr.keys, *target->property);
    if (!curve) return;
    const PropType type = target->property->type;
    const int comps = type == PropType::Float || type == PropType::Int ? 1 : type == PropType::Vec2 || type == PropType::Range ? 2 : 3;
    const int N = std::max(32, int((g.x1 - g.x0) / 3.f));
    std::vector<glm::vec3> samples(size_t(N) + 1);
    float lo = 1e30f, hi = -1e30f;
    for (int i = 0; i <= N; ++i) {
        samples[size_t(i)] = curve->sampleVec(g.v0 + g.vspan * float(i) / float(N));
        for (int c = 0; c < comps; ++c) lo = std::min(lo, samples[size_t(i)][c]), hi = std::max(hi, samples[size_t(i)][c]);
    }
    if (hi - lo < 1e-4f) lo -= 0.5f, hi += 0.5f;
    const float pad = (hi - lo) * 0.12f;
    lo -= pad, hi += pad;
    const float cy0 = g.rowsTop + 6, cy1 = g.y1 - 6;
    auto Y = [&](float v) { return cy1 - (v - lo) / (hi - lo) * (cy1 - cy0); };
    auto V = [&](float y) { return lo + (cy1 - y) / (cy1 - cy0) * (hi - lo); };
    for (float gv : {lo + pad, hi - pad}) {
        dl->AddLine(ImVec2(g.x0, Y(gv)), ImVec2(g.x1, Y(gv)), IM_COL32(60, 60, 66, 255));
        char lab[24];
        std::snprintf(lab, sizeof lab, "%.3g", double(gv));
        dl->AddText(ImVec2(g.x0 - ImGui::CalcTextSize(lab).x - 6, Y(gv) - 7), IM_COL32(160, 160, 165, 255), lab);
    }
    const ImU32 cols[3] = {comps == 1 ? IM_COL32(240, 240, 240, 255) : kAxisX, kAxisY, kAxisZ};
    for (int c = 0; c < comps; ++c) {
        std::vector<ImVec2> pts(size_t(N) + 1);
        for (int i = 0; i <= N; ++i) pts[size_t(i)] = ImVec2(g.X(g.v0 + g.vspan * float(i) / float(N)), Y(samples[size_t(i)][c]));
        dl->AddPolyline(pts.data(), int(pts.size()), cols[c], 0, 2.f);
    }
    const bool scalar = comps == 1 && type == PropType::Float;
    const float sc = mUi.scale;
    dl->PushClipRect(ImVec2(g.x0, g.rowsTop), ImVec2(g.x1, g.y1), true);  // handles may reach out of view
    for (size_t k = 0; k < tr.keys.size(); ++k) {
        const Key& key = tr.keys[k];
        if (!g.inView(key.time)) continue;
        const glm::vec3 v = curve->sampleVec(key.time);
        const bool sel = s.timeline.keys.count({tr.target, key.id}) > 0;
        // Tangent handles: a third of the way to the neighbouring key, along the slope.
        if (scalar && key.interp == KeyInterp::Bezier && (sel || tr.keys.size() <= 12)) {
            const float hin = k > 0 ? (key.time - tr.keys[k - 1].time) / 3.f : 0.f;
            const float hout = k + 1 < tr.keys.size() ? (tr.keys[k + 1].time - key.time) / 3.f : 0.f;
            const ImVec2 c(g.X(key.time), Y(v.x));
            auto handle = [&](float h, float slope, bool given, Drag kind) {
                const ImVec2 hp(g.X(key.time + h), Y(v.x + slope * h));
                dl->AddLine(c, hp, IM_COL32(200, 170, 90, 200), 1.2f);
                dl->AddCircleFilled(hp, 3.5f * sc, given ? kAccent : IM_COL32(200, 170, 90, 255));
                if (g.hovered && ImGui::IsMouseClicked(0) && hp.x >= g.x0 && hp.x <= g.x1 && std::hypot(g.mouse.x - hp.x, g.mouse.y - hp.y) < 6 * sc &&
                    mDrag == Drag::None)
                    mDrag = kind, mCurveKey = {size_t(ti), k}, mStart = tl;
            };
            if (hin > 0) handle(-hin, curve->inSlope(k).x, key.inSlope.has_value(), Drag::TangentIn);
            if (hout > 0) handle(hout, curve->outSlope(k).x, key.outSlope.has_value(), Drag::TangentOut);
        }
        for (int c = 0; c < comps; ++c) {
            const ImVec2 at(g.X(key.time), Y(v[c]));
            const float h = 4.f * sc;
            dl->AddRectFilled(ImVec2(at.x - h, at.y - h), ImVec2(at.x + h, at.y + h), sel ? kAccent : IM_COL32(235, 235, 235, 255));
            dl->AddRect(ImVec2(at.x - h, at.y - h), ImVec2(at.x + h, at.y + h), IM_COL32(10, 10, 10, 255));
            if (c == 0) mHits.push_back({{size_t(ti), k}, at});
        }
        const char* in = key.interp == KeyInterp::Constant ? "C" : key.interp == KeyInterp::Linear ? "L" : "B";
        dl->AddText(ImVec2(g.X(key.time) + 5, cy1 - 14), IM_COL32(150, 150, 155, 255), in);
    }
    dl->PopClipRect();
    // Dragging a scalar key vertically changes its value; a handle, its slope.
    if (mDrag == Drag::KeyValue && scalar && io.MouseDown[0]) {
        const float nv = std::clamp(V(g.mouse.y), target->property->lo, target->property->hi);
        (void)s.applyTimeline(withKeyValue(mStart, mCurveKey, nv), "Key value", true);
    }
    if ((mDrag == Drag::TangentIn || mDrag == Drag::TangentOut) && io.MouseDown[0] && mCurveKey.track < mStart.tracks.size() &&
        mCurveKey.key < mStart.tracks[mCurveKey.track].keys.size()) {
        const Key& key = mStart.tracks[mCurveKey.track].keys[mCurveKey.key];
        const float dt = std::max(std::fabs(g.T(g.mouse.x) - key.time), 1e-3f);
        const float dv = V(g.mouse.y) - curve->sampleVec(key.time).x;
        const bool inSide = mDrag == Drag::TangentIn;
        const float slope = (inSide ? -dv : dv) / dt * (inSide ? -1.f : 1.f);
        std::optional<float> in = key.inSlope ? std::optional<float>(key.inSlope->x) : std::nullopt;
        std::optional<float> out = key.outSlope ? std::optional<float>(key.outSlope->x) : std::nullopt;
        // Alt breaks the tangent; otherwise both sides turn together (a smooth key).
        if (inSide) in = slope, out = io.KeyAlt ? out : std::optional<float>(slope);
        else out = slope, in = io.KeyAlt ? in : std::optional<float>(slope);
        (void)s.applyTimeline(withSlopes(mStart, mCurveKey, in, out), "Tangent", true);
    }
}

}  // namespace scree::editor
