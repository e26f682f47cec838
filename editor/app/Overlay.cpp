// Colours over the rocks in the viewport: the spread of a layer's track (which rocks start first)
// or the repetition view (how much each rock looks like its nearest neighbours). Each rock that
// shows (an id pass says which) is filled with its colour inside its silhouette's hull; a legend
// says what the colours mean. And the layer inspector's repetition figure and decorrelate.
#include <algorithm>
#include <cmath>
#include <imgui.h>

#include "App.h"
#include "Theme.h"

namespace scree::editor {

namespace {
ImU32 ramp(float u, int alpha) {
    u = std::clamp(u, 0.f, 1.f);
    const glm::vec3 a(1.f, 0.86f, 0.2f), b(0.86f, 0.2f, 0.55f), c(0.15f, 0.3f, 0.95f);
    const glm::vec3 v = u < 0.5f ? glm::mix(a, b, u * 2.f) : glm::mix(b, c, (u - 0.5f) * 2.f);
    return IM_COL32(int(v.x * 255), int(v.y * 255), int(v.z * 255), alpha);
}
ImU32 heat(float u, int alpha) {  // repetition: green (unique) to red (copies)
    u = std::clamp(u, 0.f, 1.f);
    const glm::vec3 a(0.2f, 0.8f, 0.35f), b(1.f, 0.85f, 0.2f), c(0.95f, 0.2f, 0.15f);
    const glm::vec3 v = u < 0.5f ? glm::mix(a, b, u * 2.f) : glm::mix(b, c, (u - 0.5f) * 2.f);
    return IM_COL32(int(v.x * 255), int(v.y * 255), int(v.z * 255), alpha);
}
}  // namespace

void App::refreshRepetition() {
    const uint32_t layer = currentLayer();
    if (layer == mRepetitionLayer && mRepetitionRevision == mDoc->world().revision()) return;
    // While playing every frame is a new revision: keep the figure (it is of the design, not a frame).
    if (layer == mRepetitionLayer && mPlay.playing && mRepetitionRevision != 0) return;
    mRepetitionLayer = layer;
    mRepetitionRevision = mDoc->world().revision();
    mRepetition = measureRepetition(mDoc->world(), layer);
}

void App::repetitionSection(uint32_t layer) {
    if (!ImGui::CollapsingHeader("Repetition", ImGuiTreeNodeFlags_DefaultOpen)) return;
    if (mRepetitionLayer != layer) mRepetitionRevision = 0;
    refreshRepetition();
    const RepetitionReport& r = mRepetition;
    ImGui::Text("Looks repeated: %.3f", double(r.figure));
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("The mean, over the layer's %zu rocks, of each rock's likeness to the nearest of its %d neighbours that looks most like it:\n"
                          "orientation, scale, deposit coverage, direction, colour, preset and texture offset. 0: none alike, 1: copies side by side.",
                          r.rocks, kRepetitionNeighbours);
    ImGui::SameLine();
    ImGui::TextDisabled("(%.0f%% of rocks over 0.5)", double(r.worstShare * 100.f));
    ImGui::ProgressBar(r.figure, ImVec2(-1, 6 * mScale), "");
    bool view = mOverlay == 2;
    if (ImGui::Checkbox("Repetition view", &view)) mOverlay = view ? 2 : 0, mDirtyView = true;
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Colour the layer's rocks: green unlike their neighbours, red copies");
    ImGui::SameLine();
    if (ImGui::Button("Decorrelate")) {
        size_t n = 0;
        const float before = r.figure;
        Edit e = decorrelate(mDoc->world(), layer, 0.25f, 0.5f, &n);
        if (n == 0) message("Decorrelate: no rock needed a change");
        else if (applyEdit(e)) {
            mRepetitionRevision = 0;
            refreshRepetition();
            char line[160];
            std::snprintf(line, sizeof line, "Decorrelated %zu rocks: repetition %.3f -> %.3f", n, double(before), double(mRepetition.figure));
            message(line);
        }
    }
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Turn the worst quarter (and any over 0.5) about their up axis and shift their deposit texture, one undo step");
}

void App::drawRockOverlay(ImDrawList* dl) {
    if (mOverlay == 0) return;
    const World& w = mDoc->world();
    uint32_t layer = currentLayer();
    std::string prop;
    // The spread shown is the curve view's track's, when it is a layer's.
    if (mOverlay == 1 && mCurveTrack >= 0 && size_t(mCurveTrack) < w.scene().timeline.tracks.size()) {
        Result<Address> a = parseAddress(w.scene().timeline.tracks[size_t(mCurveTrack)].target);
        if (a && a->kind == ObjectKind::Layer && w.scene().layerIndex(a->id) >= 0) layer = a->id, prop = a->property;
    }
    const int li = w.scene().layerIndex(layer);
    if (li < 0) return;
    std::vector<float> value;  // per rock of the layer, 0..1
    std::string legendA, legendB;
    if (mOverlay == 1) {
        std::vector<float> off = w.spreadOffsets(layer, prop);
        if (off.empty()) {
            legendA = "this layer has no spread track";
        } else {
            const float hi = std::max(*std::max_element(off.begin(), off.end()), 1e-6f);
            value.resize(off.size());
            for (size_t i = 0; i < off.size(); ++i) value[i] = off[i] / hi;
            char a[64], b[64];
            std::snprintf(a, sizeof a, "first (+0 s)");
            std::snprintf(b, sizeof b, "last (+%.2f s)", double(hi));
            legendA = a, legendB = b;
        }
    } else {
        if (mRepetitionLayer != layer || mRepetitionRevision != w.revision()) refreshRepetition();
        value = mRepetition.score;
        legendA = "unlike";
        legendB = "a copy";
    }
    const ImVec2 o(mViewPos.x, mViewPos.y);
    if (!value.empty()) {
        const std::vector<Address>& vis = visibleRocks();
        const InstanceTable& t = w.table();
        const size_t rb = t.layerBegin[size_t(li)];
        int drawn = 0;
        for (const Address& a : vis) {
            if (a.kind != ObjectKind::LayerInstance || a.id != layer) continue;
            const long r = w.rowOf(a);
            if (r < 0 || size_t(r) < rb || size_t(r) - rb >= value.size() || ++drawn > 20000) continue;
            const std::vector<ImVec2> poly = rockOutline(t.model[size_t(r)]);
            if (poly.empty()) continue;
            const float v = value[size_t(r) - rb];
            const ImU32 c = mOverlay == 1 ? ramp(v, 150) : heat(v, 150);
            dl->AddConvexPolyFilled(poly.data(), int(poly.size()), c);
            dl->AddPolyline(poly.data(), int(poly.size()), (c & 0x00FFFFFF) | 0xFF000000, ImDrawFlags_Closed, 1.f);
        }
    }
    // The legend, top-right.
    const float W = 210 * mScale, H = ImGui::GetTextLineHeight() * 2.f + 18 * mScale;
    const ImVec2 a(o.x + mViewSize.x - W - 10 * mScale, o.y + 40 * mScale);
    dl->AddRectFilled(a, ImVec2(a.x + W, a.y + H), IM_COL32(15, 15, 18, 200), 4.f);
    const std::string title = (mOverlay == 1 ? "Spread of " : "Repetition of ") + w.scene().layers[size_t(li)].name;
    dl->AddText(ImVec2(a.x + 6, a.y + 3), IM_COL32(235, 235, 235, 255), title.c_str());
    if (!legendB.empty()) {
        const float y = a.y + ImGui::GetTextLineHeight() + 6;
        const float step = (W - 12) / 32.f;
        for (int i = 0; i < 32; ++i) {
            const float u = (float(i) + 0.5f) / 32.f;
            const float x = a.x + 6 + float(i) * step;
            dl->AddRectFilled(ImVec2(x, y), ImVec2(x + step + 0.5f, y + 6), mOverlay == 1 ? ramp(u, 255) : heat(u, 255));
        }
        dl->AddText(ImVec2(a.x + 6, y + 7), IM_COL32(200, 200, 205, 255), legendA.c_str());
        const ImVec2 ts = ImGui::CalcTextSize(legendB.c_str());
        dl->AddText(ImVec2(a.x + W - ts.x - 6, y + 7), IM_COL32(200, 200, 205, 255), legendB.c_str());
    } else {
        dl->AddText(ImVec2(a.x + 6, a.y + ImGui::GetTextLineHeight() + 6), IM_COL32(200, 200, 205, 255), legendA.c_str());
    }
}

}  // namespace scree::editor
