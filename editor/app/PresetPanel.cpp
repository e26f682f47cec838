// The preset library panel (PresetPanel.h).
#include "PresetPanel.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <imgui.h>
#include <imgui_stdlib.h>

#include "../core/PresetOps.h"
#include "Theme.h"
#include "asset/Image.h"

namespace scree::editor {

namespace fs = std::filesystem;
namespace {
Scene previewScene(const Scene& main) {
    Scene s;
    s.path = main.path.empty() ? (fs::current_path() / "untitled.json").string() : main.path;  // the asset's paths resolve as the scene's
    s.assets = {main.assets.front()};
    s.terrainTextures = main.terrainTextures;
    s.terrain.size = 10.f;
    s.terrain.resolution = 65;
    s.terrain.height = 0.5f;
    s.terrain.seed = 11;
    s.terrain.octaves = 3;
    s.terrain.frequency = 0.18f;
    s.terrain.ridged = 0.f;
    s.terrain.warp = 0.5f;
    s.terrain.textureTiling = main.terrain.textureTiling;
    s.hasTerrain = true;
    Instance rock;
    rock.id = 1;
    rock.rotation = glm::vec3(0.f, 35.f, 0.f);
    s.instances.push_back(rock);
    s.sun = main.sun;
    s.sky = main.sky;
    Camera c;
    c.name = "preview";
    s.cameras.push_back(c);
    s.render.exposure = main.render.exposure;
    s.render.tonemap = main.render.tonemap;
    s.deposit.preset = main.defaultPreset();
    return s;
}
std::string presetKey(const DepositPreset& p) { return serializePreset(p) + "|" + p.path; }
}  // namespace


void PresetPanel::reset() {
    mWorld.reset();
    mFailed = false;
    mThumbs.clear();
    mPreviewKey.clear();
    mTexThumbs.clear();
    mUnsaved.clear();
    mNaming = Naming::None;
}

Status PresetPanel::ensurePreview() {
    const World& doc = mUi.s.world();
    if (mWorld) {
        // Follow the document's presets (edits included).
        if (!(mWorld->presets().presets() == doc.presets().presets()))
            if (Status s = mWorld->replacePresets(doc.presets()); !s) return s;
        return okStatus();
    }
    if (mFailed) return makeError("the preset preview could not be created");
    Result<std::unique_ptr<World>> w = World::create(previewScene(doc.scene()));
    if (!w) {
        mFailed = true;
        return w.takeError();
    }
    mWorld = std::move(*w);
    (void)mWorld->apply(snapToGround(*mWorld, {Address::instance(1)}));
    if (Status s = mWorld->replacePresets(doc.presets()); !s) return s;
    Result<std::unique_ptr<Renderer>> r = Renderer::create();
    if (!r) {
        mFailed = true;
        return r.takeError();
    }
    mRenderer = std::move(*r);
    return okStatus();
}

Status PresetPanel::renderInto(const std::string& preset, float coverage, float yaw, float pitch, RenderTarget& target) {
    if (Status s = ensurePreview(); !s) return s;
    World& pw = *mWorld;
    std::vector<Edit> edits;
    const Address dep = Address::of(ObjectKind::SceneDeposit);
    edits.push_back(setProperty(dep.with("preset"), preset));
    edits.push_back(setProperty(dep.with("coverage"), coverage >= 0.f ? PropValue(coverage) : PropValue(std::monostate{})));
    if (Result<Edit> r = pw.apply(batch(std::move(edits), "preview")); !r) return r.takeError();
    const Camera cam = framingCamera(boundsOf(pw, {Address::instance(1)}), yaw, pitch);
    RenderOptions o;
    o.shadowMapSize = 1024;
    o.shelterMapSize = 512;
    if (Status s = mRenderer->render(pw, cam, o, target); !s) return s;
    const RenderSettings& rs = pw.scene().render;
    return mRenderer->present(target, rs.exposure, rs.tonemap);
}

void PresetPanel::refreshThumbnails() {
    const PresetLibrary& lib = mUi.s.world().presets();
    const int size = int(96 * mUi.scale);
    int budget = mUi.s.scripted ? 64 : 2;  // a couple a frame keeps the interface moving
    for (const DepositPreset& p : lib.presets()) {
        Thumb& t = mThumbs[p.name];
        const std::string key = presetKey(p);
        if (t.target && t.key == key) continue;
        if (budget-- <= 0) break;
        if (!t.target) {
            Result<std::unique_ptr<RenderTarget>> rt = RenderTarget::create(size, size, mUi.s.view.samples);
            if (!rt) return mUi.s.message(rt.error(), true);
            t.target = std::move(*rt);
        }
        if (Status s = renderInto(p.name, -1.f, 0.7f, 0.32f, *t.target); !s) {
            mUi.s.message("preset thumbnails: " + s.error(), true);
            t.key = key;  // do not retry every frame
            return;
        }
        t.key = key;
    }
    for (auto it = mThumbs.begin(); it != mThumbs.end();)
        if (!lib.find(it->first)) it = mThumbs.erase(it);
        else ++it;
}

bool PresetPanel::unsaved(const std::string& name) {
    const uint64_t rev = mUi.s.world().revision(), saves = mUi.s.saves();
    Unsaved& u = mUnsaved[name];
    if (u.revision != rev || u.saves != saves) u = {rev, saves, mUi.s.document().presetUnsaved(name)};
    return u.unsaved;
}

void PresetPanel::operations(const std::string& selected) {
    Session& s = mUi.s;
    const PresetLibrary& lib = s.world().presets();
    const CommandArgs sel = selected.empty() ? CommandArgs{} : CommandArgs{selected};
    // Duplicate and rename open a name field first; the field's OK runs the command.
    ImGui::BeginDisabled(selected.empty());
    if (ImGui::Button("Duplicate")) mNaming = Naming::Duplicate, mName = freePresetName(lib, selected), mNameFocus = true;
    ImGui::SameLine();
    const DepositPreset* sp = selected.empty() ? nullptr : lib.find(selected);
    ImGui::BeginDisabled(sp && sp->origin == PresetOrigin::Builtin);
    if (ImGui::Button("Rename")) mNaming = Naming::Rename, mName = selected, mNameFocus = true;
    ImGui::EndDisabled();
    ImGui::EndDisabled();
    ImGui::SameLine();
    mUi.button("preset.delete", sel, "Delete");
    ImGui::SameLine();
    if (mUi.button("preset.save", sel, "Save")) mUnsaved.clear();
    if (mNaming != Naming::None) {
        ImGui::SetNextItemWidth(-70 * mUi.scale);
        if (mNameFocus) ImGui::SetKeyboardFocusHere(), mNameFocus = false;  // type the name at once
        const bool enter = ImGui::InputText("##presetname", &mName, ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_AutoSelectAll);
        ImGui::SameLine();
        if (enter || ImGui::Button("OK")) {
            mUi.run(mNaming == Naming::Duplicate ? "preset.duplicate" : "preset.rename", {selected, mName});
            mNaming = Naming::None;
        }
        if (ImGui::IsKeyPressed(key::Escape)) mNaming = Naming::None;
    }
    // Give it to the rocks or layer selected before, or to the brush's layer.
    const uint32_t layer = s.currentLayer();
    const int li = s.scene().layerIndex(layer);
    char lbl[96];
    std::snprintf(lbl, sizeof lbl, "Give to layer %s", li >= 0 ? s.scene().layers[size_t(li)].name.c_str() : "");
    mUi.button("preset.give_layer", li >= 0 ? CommandArgs{selected, std::to_string(layer)} : CommandArgs{selected}, lbl);
    ImGui::SameLine();
    std::snprintf(lbl, sizeof lbl, "Give to %zu selected", s.ui.presetTargets.size());
    mUi.button("preset.give_selection", sel, lbl);
    ImGui::Separator();
}

void PresetPanel::draw() {
    Session& s = mUi.s;
    const PresetLibrary& lib = s.world().presets();
    refreshThumbnails();
    std::string selected;
    if (s.selection.size() == 1 && s.selection.items().front().kind == ObjectKind::Preset) selected = s.selection.items().front().name;
    operations(selected);
    // The grid of thumbnails.
    const float cell = 96 * mUi.scale + 8 * mUi.scale;
    const int cols = std::max(1, int(ImGui::GetContentRegionAvail().x / cell));
    ImGui::BeginChild("##grid");
    int i = 0;
    for (const DepositPreset& p : lib.presets()) {
        ImGui::PushID(p.name.c_str());
        if (i % cols) ImGui::SameLine();
        ImGui::BeginGroup();
        const ImVec2 at = ImGui::GetCursorScreenPos();
        const ImVec2 sz(96 * mUi.scale, 96 * mUi.scale);
        auto it = mThumbs.find(p.name);
        if (it != mThumbs.end() && it->second.target) ImGui::Image((ImTextureID)(intptr_t)it->second.target->uiTexture(), sz, ImVec2(0, 1), ImVec2(1, 0));
        else ImGui::Dummy(sz);
        if (mUi.probe) mUi.probe->item("preset.thumb." + p.name, p.name);
        if (ImGui::IsItemClicked()) {
            mUi.run("select.preset", {p.name});
            mNaming = Naming::None;
        }
        ImDrawList* dl = ImGui::GetWindowDrawList();
        if (p.name == selected) dl->AddRect(at, ImVec2(at.x + sz.x, at.y + sz.y), kAccent, 0.f, 0, 3.f);
        const bool isUnsaved = p.origin != PresetOrigin::Builtin && unsaved(p.name);
        const char* origin = p.origin == PresetOrigin::Builtin ? "built-in" : isUnsaved ? "unsaved" : "user";
        dl->AddRectFilled(ImVec2(at.x + 2, at.y + 2), ImVec2(at.x + ImGui::CalcTextSize(origin).x + 8, at.y + ImGui::GetTextLineHeight() + 4), IM_COL32(15, 15, 18, 170), 3.f);
        dl->AddText(ImVec2(at.x + 5, at.y + 3), isUnsaved ? kAccent : IM_COL32(200, 200, 205, 230), origin);
        ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + sz.x);
        ImGui::TextUnformatted(p.name.c_str());
        ImGui::PopTextWrapPos();
        if (ImGui::IsItemHovered() && !p.description.empty()) ImGui::SetTooltip("%s", p.description.c_str());
        ImGui::EndGroup();
        ImGui::PopID();
        ++i;
    }
    ImGui::EndChild();
}

void PresetPanel::preview(const std::string& name) {
    // At most a third of the panel's height: it stays in view over the parameters below it.
    int w = std::max(64, int(ImGui::GetContentRegionAvail().x)), h = int(float(w) * 0.72f);
    if (const int most = std::max(48, int(ImGui::GetWindowHeight() * 0.34f)); h > most) h = most, w = std::max(64, int(float(h) / 0.72f));
    if (mSweep) {
        const double t = (mUi.s.clock - mSweepStart) / 2.5;
        mCoverage = float(std::min(t, 1.0));
        if (t >= 1.0) mSweep = false;
    }
    const DepositPreset* p = mUi.s.world().presets().find(name);
    if (!p) return;
    char key[96];
    std::snprintf(key, sizeof key, "|%d|%d|%.4f|%.4f|%.4f", w, h, double(mCoverage), double(mYaw), double(mPitch));
    const std::string k = presetKey(*p) + key;
    if (!mPreviewTarget || mPreviewTarget->width() != w || mPreviewTarget->height() != h) {
        Result<std::unique_ptr<RenderTarget>> rt = RenderTarget::create(w, h, mUi.s.view.samples);
        if (!rt) return mUi.s.message(rt.error(), true);
        mPreviewTarget = std::move(*rt);
        mPreviewKey.clear();
    }
    if (k != mPreviewKey) {
        if (Status s = renderInto(name, mCoverage, mYaw, mPitch, *mPreviewTarget); !s) {
            ImGui::TextColored(ImVec4(1.f, 0.45f, 0.4f, 1.f), "%s", s.error().c_str());
            return;
        }
        mPreviewKey = k;
    }
    const ImVec2 at = ImGui::GetCursorScreenPos();
    ImGui::Image((ImTextureID)(intptr_t)mPreviewTarget->uiTexture(), ImVec2(float(w), float(h)), ImVec2(0, 1), ImVec2(1, 0));
    ImGui::SetCursorScreenPos(at);
    ImGui::InvisibleButton("##turn", ImVec2(float(w), float(h)));
    if (mUi.probe) mUi.probe->item("preset.preview", name);
    if (ImGui::IsItemActive()) {
        const ImVec2 d = ImGui::GetIO().MouseDelta;
        mYaw -= d.x * 0.01f;
        mPitch = std::clamp(mPitch + d.y * 0.01f, -0.1f, 1.4f);
    }
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Drag to turn the rock");
    float c = mCoverage < 0.f ? p->params.coverage : mCoverage;
    ImGui::SetNextItemWidth(-ImGui::CalcTextSize("Sweep").x * 2.f - 40 * mUi.scale);
    if (ImGui::SliderFloat("##cov", &c, 0.f, 1.f, "preview coverage %.2f")) mCoverage = c, mSweep = false;
    ImGui::SameLine();
    if (ImGui::Button("Sweep")) mSweep = true, mSweepStart = mUi.s.clock;
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Coverage from 0 to 1 over 2.5 s");
    ImGui::SameLine();
    if (ImGui::Button("Own")) mCoverage = -1.f, mSweep = false;
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("The preset's own coverage");
}

void PresetPanel::textureThumbnail(const std::string& path) {
    if (path.empty()) return;
    auto it = mTexThumbs.find(path);
    if (it == mTexThumbs.end()) {
        std::unique_ptr<UiImage> img;
        if (Result<Image> im = loadImage(path))
            if (Result<std::unique_ptr<UiImage>> u = UiImage::create(resizeImage(*im, 48, 48))) img = std::move(*u);
        it = mTexThumbs.emplace(path, std::move(img)).first;
    }
    const float sz = ImGui::GetFrameHeight() * 1.6f;
    if (it->second) ImGui::Image((ImTextureID)(intptr_t)it->second->texture(), ImVec2(sz, sz));
    else ImGui::TextDisabled("(cannot read)");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", path.c_str());
}

}  // namespace scree::editor
