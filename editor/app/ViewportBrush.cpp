// The brushes in the viewport: paint rocks of the current layer, erase them, paint a deposit
// (editor/core/Brush.h does the choosing). A stroke dabs every quarter radius along the cursor's
// path on the ground and is one undo step. While it paints, the viewport renders the quick
// picture and keeps the shadow and shelter maps (RenderOptions::keepDepthMaps); they are redrawn
// once when the stroke ends.
#include <algorithm>
#include <cmath>

#include "Theme.h"
#include "ViewportPanel.h"

namespace scree::editor {

bool ViewportPanel::groundUnder(glm::vec2 mouse, glm::vec3& at) const {
    const Heightfield* T = mUi.s.world().terrain();
    if (!T) return false;
    glm::vec3 o, d;
    gizmoView().ray(mouse, o, d);
    std::optional<glm::vec3> hit = raycastTerrain(*T, o, d);
    if (!hit) return false;
    at = *hit;
    return true;
}

void ViewportPanel::endStroke() {
    if (!mStroke) return;
    Session& s = mUi.s;
    s.document().seal();
    const double secs = std::max(s.clock - mStrokeStats.start, 1e-6);
    mStrokeStats.seconds = secs;
    const size_t now = layerRockCount(s.world(), mStroke->layer());
    char line[200];
    if (mStroke->tool() == BrushTool::Deposit)
        std::snprintf(line, sizeof line, "Deposit stroke: %d dabs, %d frames in %.2f s (%.1f frames/s, slowest %.0f ms)", mStrokeStats.dabs, mStrokeStats.frames, secs,
                      mStrokeStats.frames / secs, mStrokeStats.worstMs);
    else
        std::snprintf(line, sizeof line, "%s: %+ld rocks (layer now %zu), %d dabs, %d frames in %.2f s (%.1f frames/s, slowest %.0f ms)",
                      mStroke->tool() == BrushTool::Paint ? "Paint" : "Erase", long(now) - long(mStrokeStats.added), now, mStrokeStats.dabs, mStrokeStats.frames, secs,
                      mStrokeStats.frames / secs, mStrokeStats.worstMs);
    s.message(line);
    mStroke.reset();
    s.view.dirty = true;  // the full picture, with the depth maps brought up to date
}

void ViewportPanel::brushInput(glm::vec2 mouse) {
    Session& s = mUi.s;
    ImGuiIO& io = ImGui::GetIO();
    mBrushOnGround = groundUnder(mouse, mBrushAt);
    if (!mStroke && mHovered && ImGui::IsMouseClicked(0) && !io.KeyAlt) {
        const uint32_t layer = s.currentLayer();
        const Tool tool = s.view.tool;
        BrushTool t = tool == Tool::Paint ? BrushTool::Paint : tool == Tool::Erase ? BrushTool::Erase : BrushTool::Deposit;
        BrushSettings b = s.brush.settings;
        // Ctrl inverts: painting erases, erasing paints, the deposit's offset changes sign.
        if (io.KeyCtrl && t == BrushTool::Paint) t = BrushTool::Erase;
        else if (io.KeyCtrl && t == BrushTool::Erase) t = BrushTool::Paint;
        else if (io.KeyCtrl && t == BrushTool::Deposit) b.coverage = -b.coverage;
        if (layer == 0 && t != BrushTool::Deposit) return s.message("The brush paints a layer's rocks: add a layer first", true);
        if (s.view.lockedLayers.count(layer)) return s.message("The layer is locked", true);
        mStroke = std::make_unique<BrushStroke>(t, layer, b);
        mStrokeStats = {};
        mStrokeStats.start = s.clock;
        mStrokeStats.added = layerRockCount(s.world(), layer);
        mLastDab = glm::vec2(1e30f);
    }
    if (!mStroke) return;
    if (!io.MouseDown[0]) return endStroke();
    mStrokeStats.frames++;
    mStrokeStats.worstMs = std::max(mStrokeStats.worstMs, double(io.DeltaTime) * 1000.0);
    if (!mBrushOnGround) return;
    const glm::vec2 at(mBrushAt.x, mBrushAt.z);
    const float stepLen = std::max(mStroke->settings().radius * 0.25f, 0.05f);
    // Dabs along the path from the last dab, a quarter radius apart (a fast drag leaves no gaps).
    const glm::vec2 from = mLastDab.x > 1e29f ? at : mLastDab;
    const float len = glm::length(at - from);
    if (mLastDab.x < 1e29f && len < stepLen) return;
    const int n = mLastDab.x > 1e29f ? 1 : std::min(64, int(len / stepLen));
    // This frame's dabs as one edit: the world re-thins the layer once a frame, not once a dab.
    std::vector<glm::vec2> centres;
    for (int i = 1; i <= n; ++i) {
        const glm::vec2 p = mLastDab.x > 1e29f ? at : from + (at - from) * (float(i) * stepLen / len);
        centres.push_back(p);
        mStrokeStats.dabs++;
    }
    mLastDab = centres.back();
    Edit e = mStroke->dabs(s.world(), centres);
    if (std::get<EditBatch>(e.op).edits.empty()) return;
    mDabApplied = true;
    const std::string label = e.label;
    if (Status st = s.document().applyGrouped(e, label); !st) {
        s.message(st.error(), true);
        return endStroke();
    }
}

void ViewportPanel::drawBrushCursor(ImDrawList* dl) {
    const Session& s = mUi.s;
    if (s.view.tool == Tool::Select || !mBrushOnGround) return;
    const Heightfield* T = s.world().terrain();
    if (!T) return;
    const BrushSettings& b = mStroke ? mStroke->settings() : s.brush.settings;
    const ImU32 col = s.view.tool == Tool::Erase || (mStroke && mStroke->tool() == BrushTool::Erase) ? IM_COL32(240, 90, 80, 235)
                      : s.view.tool == Tool::Deposit                                                   ? IM_COL32(120, 200, 255, 235)
                                                                                                       : kAccent;
    auto ring = [&](float r, ImU32 c, float thick) {
        ImVec2 pts[64];
        for (int k = 0; k < 64; ++k) {
            const float t = float(k) / 64.f * 6.2831853f;
            const float x = mBrushAt.x + r * std::cos(t), z = mBrushAt.z + r * std::sin(t);
            bool front = true;
            const glm::vec2 p = project(glm::vec3(x, T->height(x, z) + 0.05f, z), &front);
            if (!front) return;
            pts[k] = ImVec2(mPos.x + p.x, mPos.y + p.y);
        }
        dl->AddPolyline(pts, 64, IM_COL32(0, 0, 0, 150), ImDrawFlags_Closed, thick + 2.f * mUi.scale);
        dl->AddPolyline(pts, 64, c, ImDrawFlags_Closed, thick);
    };
    ring(b.radius, col, 2.f * mUi.scale);
    if (b.falloff > 0.02f && b.falloff < 0.98f) ring(b.radius * (1.f - b.falloff), (col & 0x00FFFFFF) | 0x90000000, 1.f * mUi.scale);
    const glm::vec2 c = project(mBrushAt);
    dl->AddCircleFilled(ImVec2(mPos.x + c.x, mPos.y + c.y), 2.5f * mUi.scale, col);
}

void ViewportPanel::brushOptions() {
    Session& s = mUi.s;
    const Scene& scene = s.scene();
    BrushSettings& b = s.brush.settings;
    ImGui::TextColored(ImVec4(1.f, 0.66f, 0.25f, 1.f), "%s", toolName(s.view.tool));
    ImGui::SameLine();
    ImGui::TextDisabled("(Esc: back to select)");
    const uint32_t layer = s.currentLayer();
    const int li = scene.layerIndex(layer);
    const std::string current = li >= 0 ? scene.layers[size_t(li)].name : std::string("(no layer)");
    if (ImGui::BeginCombo("Layer", current.c_str())) {
        for (const ScatterLayer& L : scene.layers)
            if (ImGui::Selectable(L.name.c_str(), L.id == layer)) {
                s.brush.layerChoice = L.id;
                s.selection.clear();
            }
        ImGui::EndCombo();
    }
    ImGui::SliderFloat("Radius", &b.radius, 0.25f, 50.f, "%.2f m", ImGuiSliderFlags_Logarithmic);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s and %s: smaller and larger", bindingOf(s, "brush.smaller").c_str(), bindingOf(s, "brush.larger").c_str());
    if (s.view.tool == Tool::Paint) {
        ImGui::SliderFloat("Strength", &b.strength, 0.1f, 100.f, "%.1f rocks/100 m2", ImGuiSliderFlags_Logarithmic);
        if (ImGui::IsItemHovered())
            ImGui::SetTooltip("The density the stroke paints to, where the layer's candidates allow (%s: spacing %.2f m)", current.c_str(),
                              li >= 0 ? double(scene.layers[size_t(li)].spacing) : 0.0);
    } else if (s.view.tool == Tool::Erase) {
        float share = std::clamp(b.eraseShare, 0.f, 1.f) * 100.f;
        if (ImGui::SliderFloat("Strength", &share, 1.f, 100.f, "%.0f%% removed")) b.eraseShare = share / 100.f;
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("The share of the rocks under the brush that a stroke removes (evenly spread)");
    }
    ImGui::SliderFloat("Falloff", &b.falloff, 0.f, 1.f, "%.2f");
    if (s.view.tool == Tool::Paint) {
        ImGui::Checkbox("Ignore rules", &b.ignoreRules);
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("Paint on any slope and altitude, over other rocks (the spacing still holds)");
        ImGui::TextDisabled("Ctrl: erase while held");
    }
    if (s.view.tool == Tool::Deposit) {
        int mode = int(b.depositMode);
        ImGui::RadioButton("Coverage", &mode, 0);
        ImGui::SameLine();
        ImGui::RadioButton("Preset", &mode, 1);
        b.depositMode = DepositBrushMode(mode);
        if (b.depositMode == DepositBrushMode::Coverage) {
            ImGui::SliderFloat("Offset", &b.coverage, -1.f, 1.f, "%+.2f");
            ImGui::TextDisabled("Ctrl: the opposite offset");
        } else {
            const PresetLibrary& lib = s.world().presets();
            if (b.preset.empty() && lib.size()) b.preset = lib.presets().front().name;
            if (ImGui::BeginCombo("Preset", b.preset.c_str())) {
                for (const DepositPreset& p : lib.presets())
                    if (ImGui::Selectable(p.name.c_str(), p.name == b.preset)) b.preset = p.name;
                ImGui::EndCombo();
            }
        }
    }
    if (li >= 0) {
        const ScatterLayerStats& st = s.world().scatter().stats[size_t(li)];
        ImGui::TextDisabled("%s: %zu rocks (%zu painted, %zu erased)", current.c_str(), st.placed, st.painted, st.deleted);
    }
    if (mStrokeStats.frames > 0 && !mStroke)
        ImGui::TextDisabled("Last stroke: %d dabs, %.1f frames/s", mStrokeStats.dabs, mStrokeStats.frames / std::max(mStrokeStats.seconds, 1e-6));
    ImGui::Separator();
}

}  // namespace scree::editor
