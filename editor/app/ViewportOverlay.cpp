// Colours over the rocks in the viewport: the spread of a layer's track (which rocks start first)
// or the repetition view (how much each rock looks like its nearest neighbours). Each rock that
// shows (an id pass says which) is filled with its colour inside its silhouette's hull; a legend
// says what the colours mean.
#include <algorithm>
#include <cmath>

#include "Theme.h"
#include "ViewportPanel.h"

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

const RepetitionReport& RepetitionCache::get(const Session& s, uint32_t layer) {
    const uint64_t rev = s.world().revision();
    // While playing every frame is a new revision: keep the figure (it is of the design, not a frame).
    const bool keep = layer == mLayer && mRevision != 0 && (mRevision == rev || s.timeline.play.playing);
    if (!keep) {
        mLayer = layer;
        mRevision = rev;
        mReport = measureRepetition(s.world(), layer);
    }
    return mReport;
}

const std::vector<Address>& ViewportPanel::visibleRocks() {
    const Session& s = mUi.s;
    const World& w = s.world();
    // Playing changes the revision every frame but not which rocks show (an id pass a frame
    // would halve the frame rate): the set is kept while the view stays.
    const bool stale = !(mVisibleCamera == s.camera) || (mVisibleRevision != w.revision() && !s.timeline.play.playing);
    if (stale) {
        mVisibleRevision = w.revision();
        mVisibleCamera = s.camera;
        const int W = std::max(int(mSize.x) / 2, 16), H = std::max(int(mSize.y) / 2, 16);  // a quarter-size id pass is plenty
        Result<std::vector<Address>> hits = mUi.renderer.pickRect(w, s.camera.toCamera(), W, H, 0, 0, W, H);
        mVisible = hits ? *hits : std::vector<Address>{};
        mUi.s.view.dirty = true;  // the id pass used the renderer's frame state
    }
    return mVisible;
}

void ViewportPanel::drawRockOverlay(ImDrawList* dl) {
    const Session& s = mUi.s;
    if (s.view.overlay == Overlay::None) return;
    const bool spread = s.view.overlay == Overlay::Spread;
    const World& w = s.world();
    uint32_t layer = s.currentLayer();
    std::string prop;
    // The spread shown is the curve view's track's, when it is a layer's.
    if (spread && !s.timeline.curveTrack.empty()) {
        Result<Address> a = parseAddress(s.timeline.curveTrack);
        if (a && a->kind == ObjectKind::Layer && w.scene().layerIndex(a->id) >= 0) layer = a->id, prop = a->property;
    }
    const int li = w.scene().layerIndex(layer);
    if (li < 0) return;
    std::vector<float> value;  // per rock of the layer, 0..1
    std::string legendA, legendB;
    if (spread) {
        std::vector<float> off = w.spreadOffsets(layer, prop);
        if (off.empty()) {
            legendA = "this layer has no spread track";
        } else {
            const float hi = std::max(*std::max_element(off.begin(), off.end()), 1e-6f);
            value.resize(off.size());
            for (size_t i = 0; i < off.size(); ++i) value[i] = off[i] / hi;
            char b[64];
            std::snprintf(b, sizeof b, "last (+%.2f s)", double(hi));
            legendA = "first (+0 s)", legendB = b;
        }
    } else {
        value = mRepetition.get(s, layer).score;
        legendA = "unlike";
        legendB = "a copy";
    }
    if (!value.empty()) {
        const std::vector<Address>& vis = visibleRocks();
        const InstanceTable& t = w.table();
        const size_t rb = t.layerBegin[size_t(li)];
        int drawn = 0;
        for (const Address& a : vis) {
            if (a.kind != ObjectKind::LayerInstance || a.id != layer) continue;
            const long r = w.rowOf(a);
            if (r < 0 || size_t(r) < rb || size_t(r) - rb >= value.size() || ++drawn > 20000) continue;
            const std::vector<ImVec2> poly = rockOutline(t.model[size_t(r)], size_t(r));
            if (poly.empty()) continue;
            const float v = value[size_t(r) - rb];
            const ImU32 c = spread ? ramp(v, 150) : heat(v, 150);
            dl->AddConvexPolyFilled(poly.data(), int(poly.size()), c);
            dl->AddPolyline(poly.data(), int(poly.size()), (c & 0x00FFFFFF) | 0xFF000000, ImDrawFlags_Closed, 1.f);
        }
    }
    // The legend, top-right.
    const float W = 210 * mUi.scale, H = ImGui::GetTextLineHeight() * 2.f + 18 * mUi.scale;
    const ImVec2 a(mPos.x + mSize.x - W - 10 * mUi.scale, mPos.y + 40 * mUi.scale);
    dl->AddRectFilled(a, ImVec2(a.x + W, a.y + H), IM_COL32(15, 15, 18, 200), 4.f);
    const std::string title = (spread ? "Spread of " : "Repetition of ") + w.scene().layers[size_t(li)].name;
    dl->AddText(ImVec2(a.x + 6, a.y + 3), IM_COL32(235, 235, 235, 255), title.c_str());
    if (!legendB.empty()) {
        const float y = a.y + ImGui::GetTextLineHeight() + 6;
        const float step = (W - 12) / 32.f;
        for (int i = 0; i < 32; ++i) {
            const float u = (float(i) + 0.5f) / 32.f;
            const float x = a.x + 6 + float(i) * step;
            dl->AddRectFilled(ImVec2(x, y), ImVec2(x + step + 0.5f, y + 6), spread ? ramp(u, 255) : heat(u, 255));
        }
        dl->AddText(ImVec2(a.x + 6, y + 7), IM_COL32(200, 200, 205, 255), legendA.c_str());
        const ImVec2 ts = ImGui::CalcTextSize(legendB.c_str());
        dl->AddText(ImVec2(a.x + W - ts.x - 6, y + 7), IM_COL32(200, 200, 205, 255), legendB.c_str());
    } else {
        dl->AddText(ImVec2(a.x + 6, a.y + ImGui::GetTextLineHeight() + 6), IM_COL32(200, 200, 205, 255), legendA.c_str());
    }
}

}  // namespace scree::editor
