// The brushes in the viewport: paint rocks of the current layer, erase them, paint a deposit
// (editor/core/Brush.h does the choosing). A stroke dabs every quarter radius along the cursor's
// path on the ground and is one undo step. While it paints, the viewport renders the quick
// picture and keeps the shadow and shelter maps (RenderOptions::keepDepthMaps); they are redrawn
// once when the stroke ends.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <imgui.h>

#include "App.h"
#include "Theme.h"

namespace scree::editor {

uint32_t App::currentLayer() const {
    const Scene& s = mDoc->scene();
    for (const Address& a : mSel.items())
        if ((a.kind == ObjectKind::Layer || a.kind == ObjectKind::LayerInstance) && s.layerIndex(a.id) >= 0) return a.id;
    if (s.layerIndex(mLayerChoice) >= 0) return mLayerChoice;
    return s.layers.empty() ? 0 : s.layers.front().id;
}

void App::setTool(Tool t) {
    if (mStroke) endStroke();
    mTool = t;
    mDirtyView = true;
}

bool App::groundUnder(glm::vec2 mouse, glm::vec3& at) const {
    const Heightfield* T = mDoc->world().terrain();
    if (!T) return false;
    glm::vec3 o, d;
    ray(mouse, o, d);
    std::optional<glm::vec3> hit = raycastTerrain(*T, o, d);
    if (!hit) return false;
    at = *hit;
    return true;
}

void App::endStroke() {
    if (!mStroke) return;
    mDoc->seal();
    const double secs = std::max(mTime - mStrokeStats.start, 1e-6);
    mStrokeStats.seconds = secs;
    const size_t now = layerRockCount(mDoc->world(), mStroke->layer());
    char line[200];
    if (mStroke->tool() == BrushTool::Deposit)
        std::snprintf(line, sizeof line, "Deposit stroke: %d dabs, %d frames in %.2f s (%.1f frames/s, slowest %.0f ms)", mStrokeStats.dabs, mStrokeStats.frames, secs,
                      mStrokeStats.frames / secs, mStrokeStats.worstMs);
    else
        std::snprintf(line, sizeof line, "%s: %+ld rocks (layer now %zu), %d dabs, %d frames in %.2f s (%.1f frames/s, slowest %.0f ms)",
                      mStroke->tool() == BrushTool::Paint ? "Paint" : "Erase", long(now) - long(mStrokeStats.added), now, mStrokeStats.dabs, mStrokeStats.frames, secs,
                      mStrokeStats.frames / secs, mStrokeStats.worstMs);
    message(line);
    mStroke.reset();
    mDirtyView = true;  // the full picture, with the depth maps brought up to date
}

void App::brushInput(glm::vec2 mouse) {
    ImGuiIO& io = ImGui::GetIO();
    mBrushOnGround = groundUnder(mouse, mBrushAt);
    if (!mStroke && mViewHovered && ImGui::IsMouseClicked(0) && !io.KeyAlt) {
        const uint32_t layer = currentLayer();
        BrushTool t = mTool == Tool::Paint ? BrushTool::Paint : mTool == Tool::Erase ? BrushTool::Erase : BrushTool::Deposit;
        BrushSettings s = mBrush;
        // Ctrl inverts: painting erases, erasing paints, the deposit's offset changes sign.
        if (io.KeyCtrl && t == BrushTool::Paint) t = BrushTool::Erase;
        else if (io.KeyCtrl && t == BrushTool::Erase) t = BrushTool::Paint;
        else if (io.KeyCtrl && t == BrushTool::Deposit) s.coverage = -s.coverage;
        if (layer == 0 && t != BrushTool::Deposit) {
            message("The brush paints a layer's rocks: add a layer first", true);
            return;
        }
        if (mLockedLayers.count(layer)) {
            message("The layer is locked", true);
            return;
        }
        mStroke = std::make_unique<BrushStroke>(t, layer, s);
        mStrokeStats = {};
        mStrokeStats.start = mTime;
        mStrokeStats.added = layerRockCount(mDoc->world(), layer);
        mLastDab = glm::vec2(1e30f);
    }
    if (!mStroke) return;
    if (!io.MouseDown[0]) {
        endStroke();
        return;
    }
    mStrokeStats.frames++;
    mStrokeStats.worstMs = std::max(mStrokeStats.worstMs, mDt * 1000.0);
    if (!mBrushOnGround) return;
    const glm::vec2 at(mBrushAt.x, mBrushAt.z);
    const float stepLen = std::max(mStroke->settings().radius * 0.25f, 0.05f);
    // Dabs along the path from the last dab, a quarter radius apart (a fast drag leaves no gaps).
    glm::vec2 from = mLastDab.x > 1e29f ? at : mLastDab;
    const float len = glm::length(at - from);
    if (mLastDab.x < 1e29f && len < stepLen) return;
    const int n = mLastDab.x > 1e29f ? 1 : std::min(64, int(len / stepLen));
    std::vector<Edit> edits;
    for (int i = 1; i <= n; ++i) {
        const glm::vec2 p = mLastDab.x > 1e29f ? at : from + (at - from) * (float(i) * stepLen / len);
        Edit e = mStroke->dab(mDoc->world(), p);
        mStrokeStats.dabs++;
        mLastDab = p;
        if (!std::get<EditBatch>(e.op).edits.empty()) {
            const std::string label = e.label;
            mDabApplied = true;
            if (Status s = mDoc->applyGrouped(e, label); !s) {
                message(s.error(), true);
                endStroke();
                return;
            }
        }
    }
}

void App::drawBrushCursor(ImDrawList* dl) {
    if (mTool == Tool::Select || !mBrushOnGround) return;
    const Heightfield* T = mDoc->world().terrain();
    if (!T) return;
    const ImVec2 o(mViewPos.x, mViewPos.y);
    const BrushSettings& s = mStroke ? mStroke->settings() : mBrush;
    const ImU32 col = mTool == Tool::Erase || (mStroke && mStroke->tool() == BrushTool::Erase) ? IM_COL32(240, 90, 80, 235)
                      : mTool == Tool::Deposit                                                 ? IM_COL32(120, 200, 255, 235)
                                                                                               : kAccent;
    auto ring = [&](float r, ImU32 c, float thick) {
        ImVec2 pts[64];
        int n = 0;
        for (int k = 0; k < 64; ++k) {
            const float t = float(k) / 64.f * 6.2831853f;
            const float x = mBrushAt.x + r * std::cos(t), z = mBrushAt.z + r * std::sin(t);
            bool front = true;
            const glm::vec2 p = project(glm::vec3(x, T->height(x, z) + 0.05f, z), &front);
            if (!front) return;
            pts[n++] = ImVec2(o.x + p.x, o.y + p.y);
        }
        dl->AddPolyline(pts, n, IM_COL32(0, 0, 0, 150), ImDrawFlags_Closed, thick + 2.f * mScale);
        dl->AddPolyline(pts, n, c, ImDrawFlags_Closed, thick);
    };
    ring(s.radius, col, 2.f * mScale);
    if (s.falloff > 0.02f && s.falloff < 0.98f) ring(s.radius * (1.f - s.falloff), (col & 0x00FFFFFF) | 0x90000000, 1.f * mScale);
    const glm::vec2 c = project(mBrushAt);
    dl->AddCircleFilled(ImVec2(o.x + c.x, o.y + c.y), 2.5f * mScale, col);
}

void App::brushOptions() {
    const Scene& scene = mDoc->scene();
    const char* names[] = {"Select", "Paint rocks", "Erase rocks", "Paint deposit"};
    ImGui::TextColored(ImVec4(1.f, 0.66f, 0.25f, 1.f), "%s", names[int(mTool)]);
    ImGui::SameLine();
    ImGui::TextDisabled("(Esc: back to select)");
    const uint32_t layer = currentLayer();
    const int li = scene.layerIndex(layer);
    std::string current = li >= 0 ? scene.layers[size_t(li)].name : std::string("(no layer)");
    if (ImGui::BeginCombo("Layer", current.c_str())) {
        for (const ScatterLayer& L : scene.layers)
            if (ImGui::Selectable(L.name.c_str(), L.id == layer)) {
                mLayerChoice = L.id;
                mSel.clear();
            }
        ImGui::EndCombo();
    }
    ImGui::SliderFloat("Radius", &mBrush.radius, 0.25f, 50.f, "%.2f m", ImGuiSliderFlags_Logarithmic);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("[ and ]: smaller and larger");
    if (mTool == Tool::Paint) {
        ImGui::SliderFloat("Strength", &mBrush.strength, 0.1f, 100.f, "%.1f rocks/100 m2", ImGuiSliderFlags_Logarithmic);
        if (ImGui::IsItemHovered())
            ImGui::SetTooltip("The density the stroke paints to, where the layer's candidates allow (%s: spacing %.2f m)", current.c_str(),
                              li >= 0 ? double(scene.layers[size_t(li)].spacing) : 0.0);
    } else if (mTool == Tool::Erase) {
        float share = std::clamp(mBrush.eraseShare, 0.f, 1.f) * 100.f;
        if (ImGui::SliderFloat("Strength", &share, 1.f, 100.f, "%.0f%% removed")) mBrush.eraseShare = share / 100.f;
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("The share of the rocks under the brush that a stroke removes (evenly spread)");
    }
    ImGui::SliderFloat("Falloff", &mBrush.falloff, 0.f, 1.f, "%.2f");
    if (mTool == Tool::Paint) {
        ImGui::Checkbox("Ignore rules", &mBrush.ignoreRules);
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("Paint on any slope and altitude, over other rocks (the spacing still holds)");
        ImGui::TextDisabled("Ctrl: erase while held");
    }
    if (mTool == Tool::Deposit) {
        int mode = int(mBrush.depositMode);
        ImGui::RadioButton("Coverage", &mode, 0);
        ImGui::SameLine();
        ImGui::RadioButton("Preset", &mode, 1);
        mBrush.depositMode = DepositBrushMode(mode);
        if (mBrush.depositMode == DepositBrushMode::Coverage) {
            ImGui::SliderFloat("Offset", &mBrush.coverage, -1.f, 1.f, "%+.2f");
            ImGui::TextDisabled("Ctrl: the opposite offset");
        } else {
            const PresetLibrary& lib = mDoc->world().presets();
            if (mBrush.preset.empty() && lib.size()) mBrush.preset = lib.presets().front().name;
            if (ImGui::BeginCombo("Preset", mBrush.preset.c_str())) {
                for (const DepositPreset& p : lib.presets())
                    if (ImGui::Selectable(p.name.c_str(), p.name == mBrush.preset)) mBrush.preset = p.name;
                ImGui::EndCombo();
            }
        }
    }
    if (li >= 0) {
        const ScatterLayerStats& st = mDoc->world().scatter().stats[size_t(li)];
        ImGui::TextDisabled("%s: %zu rocks (%zu painted, %zu erased)", current.c_str(), st.placed, st.painted, st.deleted);
    }
    if (mStrokeStats.frames > 0 && !mStroke)
        ImGui::TextDisabled("Last stroke: %d dabs, %.1f frames/s", mStrokeStats.dabs, mStrokeStats.frames / std::max(mStrokeStats.seconds, 1e-6));
    ImGui::Separator();
}

}  // namespace scree::editor
