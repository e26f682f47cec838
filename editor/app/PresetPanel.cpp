// The preset library panel: every preset (built-in and the user's) as a thumbnail the engine
// renders — the scene's rock on a patch of ground, with that preset — cached by the preset's
// content, so a thumbnail is rendered again only when its preset changes. Selecting one puts its
// parameters in the inspector, over a large live preview that turns with the mouse and has a
// coverage slider (and a sweep) over the whole range. Duplicate, rename, delete and give a preset
// to the selection or to a layer are edits (undoable); Save writes it atomically into the scene's
// "presets" folder (saving the scene saves every changed preset too).
//
// The preview is a second, tiny world (its own renderer) that takes the document's presets,
// edits included, whenever they change.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <imgui.h>
#include <imgui_stdlib.h>

#include "App.h"
#include "Keys.h"
#include "Theme.h"

namespace scree::editor {

namespace fs = std::filesystem;

namespace {
Scene previewScene(const Scene& main) {
    Scene s;
    s.path = main.path.empty() ? (fs::current_path() / "untitled.json").string() : main.path;  // the asset's paths resolve as the scene's
    s.asset = main.asset;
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

Status App::ensurePreview() {
    if (mPreviewWorld) {
        // Follow the document's presets (edits included).
        if (!(mPreviewWorld->presets().presets() == mDoc->world().presets().presets()))
            if (Status s = mPreviewWorld->replacePresets(mDoc->world().presets()); !s) return s;
        return okStatus();
    }
    if (mPreviewFailed) return makeError("the preset preview could not be created");
    Result<std::unique_ptr<World>> w = World::create(previewScene(mDoc->scene()));
    if (!w) {
        mPreviewFailed = true;
        return w.takeError();
    }
    mPreviewWorld = std::move(*w);
    (void)mPreviewWorld->apply(snapToGround(*mPreviewWorld, {Address::instance(1)}));
    if (Status s = mPreviewWorld->replacePresets(mDoc->world().presets()); !s) return s;
    Result<std::unique_ptr<Renderer>> r = Renderer::create();
    if (!r) {
        mPreviewFailed = true;
        return r.takeError();
    }
    mPreviewRenderer = std::move(*r);
    return okStatus();
}

Status App::renderPresetInto(const std::string& preset, float coverage, float yaw, float pitch, RenderTarget& target) {
    if (Status s = ensurePreview(); !s) return s;
    World& pw = *mPreviewWorld;
    std::vector<Edit> edits;
    const Address dep = Address::of(ObjectKind::SceneDeposit);
    edits.push_back(setProperty(dep.with("preset"), preset));
    edits.push_back(setProperty(dep.with("coverage"), coverage >= 0.f ? PropValue(coverage) : PropValue(std::monostate{})));
    if (Result<Edit> r = pw.apply(batch(std::move(edits), "preview")); !r) return r.takeError();
    Bounds b = boundsOf(pw, {Address::instance(1)});
    if (!b.valid) b.radius = 1.f;
    Camera cam;
    cam.fov = 30.f;
    const float dist = b.radius / std::sin(glm::radians(cam.fov * 0.5f)) * 1.08f;
    cam.target = b.center - glm::vec3(0.f, b.radius * 0.12f, 0.f);
    cam.position = cam.target + dist * glm::vec3(std::cos(pitch) * std::sin(yaw), std::sin(pitch), std::cos(pitch) * std::cos(yaw));
    cam.nearPlane = 0.05f;
    cam.farPlane = 100.f;
    RenderOptions o;
    o.shadowMapSize = 1024;
    o.shelterMapSize = 512;
    if (Status s = mPreviewRenderer->render(pw, cam, o, target); !s) return s;
    const RenderSettings& rs = pw.scene().render;
    return mPreviewRenderer->present(target, rs.exposure, rs.tonemap);
}

void App::refreshThumbnails() {
    const PresetLibrary& lib = mDoc->world().presets();
    const int size = int(96 * mScale);
    int budget = mScript ? 64 : 2;  // a couple a frame keeps the interface moving
    for (const DepositPreset& p : lib.presets()) {
        Thumb& t = mThumbs[p.name];
        const std::string key = presetKey(p);
        if (t.target && t.key == key) continue;
        if (budget-- <= 0) break;
        if (!t.target) {
            Result<std::unique_ptr<RenderTarget>> rt = RenderTarget::create(size, size, viewportSamples());
            if (!rt) {
                message(rt.error(), true);
                return;
            }
            t.target = std::move(*rt);
        }
        if (Status s = renderPresetInto(p.name, -1.f, 0.7f, 0.32f, *t.target); !s) {
            message("preset thumbnails: " + s.error(), true);
            t.key = key;  // do not retry every frame
            return;
        }
        t.key = key;
    }
    for (auto it = mThumbs.begin(); it != mThumbs.end();)
        if (!lib.find(it->first)) it = mThumbs.erase(it);
        else ++it;
}

bool App::presetUnsaved(const std::string& name) {
    const uint64_t rev = mDoc->world().revision();
    auto it = mUnsaved.find(name);
    if (it != mUnsaved.end() && it->second.first == rev) return it->second.second;
    const bool u = mDoc->presetUnsaved(name);
    mUnsaved[name] = {rev, u};
    return u;
}

void App::applyPresetOp(Result<Edit> e) {
    if (!e) {
        message(e.error(), true);
        return;
    }
    if (applyEdit(*e)) message(e->label);
}

void App::presetPanel() {
    const PresetLibrary& lib = mDoc->world().presets();
    refreshThumbnails();
    std::string selected;
    if (mSel.size() == 1 && mSel.items().front().kind == ObjectKind::Preset) selected = mSel.items().front().name;
    // The operations on the selected preset.
    const DepositPreset* sp = selected.empty() ? nullptr : lib.find(selected);
    ImGui::BeginDisabled(!sp);
    if (ImGui::Button("Duplicate")) mPresetRenaming = 2, mPresetNameEdit = freePresetName(lib, selected), mPresetNameFocus = true;
    ImGui::SameLine();
    ImGui::BeginDisabled(sp && sp->origin == PresetOrigin::Builtin);
    if (ImGui::Button("Rename")) mPresetRenaming = 1, mPresetNameEdit = selected, mPresetNameFocus = true;
    ImGui::SameLine();
    if (ImGui::Button("Delete")) {
        applyPresetOp(deletePresetEdit(mDoc->world(), selected));
        if (!lib.find(selected)) mSel.clear();
    }
    ImGui::EndDisabled();
    ImGui::SameLine();
    if (ImGui::Button("Save")) {
        if (Status s = mDoc->savePreset(selected); !s) message(s.error(), true);
        else message("Saved preset " + selected + " in " + userPresetDirectory(mDoc->path()));
        mUnsaved.clear();
    }
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Write it into the scene's \"presets\" folder (atomically)");
    if (mPresetRenaming) {
        ImGui::SetNextItemWidth(-70 * mScale);
        if (mPresetNameFocus) ImGui::SetKeyboardFocusHere(), mPresetNameFocus = false;  // type the name at once
        const bool enter = ImGui::InputText("##presetname", &mPresetNameEdit, ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_AutoSelectAll);
        ImGui::SameLine();
        if (enter || ImGui::Button("OK")) {
            if (mPresetRenaming == 2) {
                Result<Edit> e = duplicatePresetEdit(mDoc->world(), selected, mPresetNameEdit);
                const std::string made = mPresetNameEdit;
                applyPresetOp(std::move(e));
                if (lib.find(made)) {
                    Address a = Address::of(ObjectKind::Preset);
                    a.name = made;
                    mSel.set({a});
                }
            } else {
                const std::string to = mPresetNameEdit;
                applyPresetOp(renamePresetEdit(mDoc->world(), selected, to));
                if (lib.find(to)) {
                    Address a = Address::of(ObjectKind::Preset);
                    a.name = to;
                    mSel.set({a});
                }
            }
            mPresetRenaming = 0;
        }
        if (ImGui::IsKeyPressed(key::Escape)) mPresetRenaming = 0;
    }
    // Give it to the rocks or layer selected before, or to the brush's layer.
    const uint32_t layer = currentLayer();
    const int li = mDoc->scene().layerIndex(layer);
    std::string ln = li >= 0 ? mDoc->scene().layers[size_t(li)].name : "";
    char lbl[96];
    std::snprintf(lbl, sizeof lbl, "Give to layer %s", ln.c_str());
    ImGui::BeginDisabled(li < 0);
    if (ImGui::Button(lbl)) applyEdit(assignPresetEdit({Address::layer(layer)}, selected));
    ImGui::EndDisabled();
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("The current layer (the selection's, or the one the brush options name)");
    ImGui::SameLine();
    ImGui::BeginDisabled(mPresetTargets.empty());
    std::snprintf(lbl, sizeof lbl, "Give to %zu selected", mPresetTargets.size());
    if (ImGui::Button(lbl)) applyEdit(assignPresetEdit(mPresetTargets, selected));
    ImGui::EndDisabled();
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("The rocks, layers or terrain selected before you picked the preset");
    ImGui::EndDisabled();
    ImGui::Separator();

    // The grid of thumbnails.
    const float cell = 96 * mScale + 8 * mScale;
    const int cols = std::max(1, int(ImGui::GetContentRegionAvail().x / cell));
    ImGui::BeginChild("##grid");
    int i = 0;
    for (const DepositPreset& p : lib.presets()) {
        ImGui::PushID(p.name.c_str());
        if (i % cols) ImGui::SameLine();
        ImGui::BeginGroup();
        const ImVec2 at = ImGui::GetCursorScreenPos();
        const bool isSel = p.name == selected;
        auto it = mThumbs.find(p.name);
        const ImVec2 sz(96 * mScale, 96 * mScale);
        if (it != mThumbs.end() && it->second.target)
            ImGui::Image((ImTextureID)(intptr_t)it->second.target->uiTexture(), sz, ImVec2(0, 1), ImVec2(1, 0));
        else
            ImGui::Dummy(sz);
        if (ImGui::IsItemClicked()) {
            // Remember what was selected (rocks, layers, the terrain): "Give to selected".
            if (!(mSel.size() == 1 && mSel.items().front().kind == ObjectKind::Preset)) {
                mPresetTargets.clear();
                for (const Address& a : mSel.items())
                    if (a.kind != ObjectKind::Preset && a.kind != ObjectKind::Camera) mPresetTargets.push_back(a);
            }
            Address a = Address::of(ObjectKind::Preset);
            a.name = p.name;
            mSel.set({a});
            mPresetRenaming = 0;
        }
        ImDrawList* dl = ImGui::GetWindowDrawList();
        if (isSel) dl->AddRect(at, ImVec2(at.x + sz.x, at.y + sz.y), kAccent, 0.f, 0, 3.f);
        const bool unsaved = p.origin != PresetOrigin::Builtin && presetUnsaved(p.name);
        const char* origin = p.origin == PresetOrigin::Builtin ? "built-in" : unsaved ? "unsaved" : "user";
        dl->AddRectFilled(ImVec2(at.x + 2, at.y + 2), ImVec2(at.x + ImGui::CalcTextSize(origin).x + 8, at.y + ImGui::GetTextLineHeight() + 4), IM_COL32(15, 15, 18, 170), 3.f);
        dl->AddText(ImVec2(at.x + 5, at.y + 3), unsaved ? kAccent : IM_COL32(200, 200, 205, 230), origin);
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

void App::presetPreview(const std::string& name) {
    const int w = std::max(64, int(ImGui::GetContentRegionAvail().x)), h = int(float(w) * 0.72f);
    if (mSweep) {
        const double t = (mTime - mSweepStart) / 2.5;
        mPreviewCoverage = float(std::min(t, 1.0));
        if (t >= 1.0) mSweep = false;
    }
    const DepositPreset* p = mDoc->world().presets().find(name);
    if (!p) return;
    char key[96];
    std::snprintf(key, sizeof key, "|%d|%d|%.4f|%.4f|%.4f", w, h, double(mPreviewCoverage), double(mPreviewYaw), double(mPreviewPitch));
    const std::string k = presetKey(*p) + key;
    if (!mPreviewTarget || mPreviewTarget->width() != w || mPreviewTarget->height() != h) {
        Result<std::unique_ptr<RenderTarget>> rt = RenderTarget::create(w, h, viewportSamples());
        if (!rt) {
            message(rt.error(), true);
            return;
        }
        mPreviewTarget = std::move(*rt);
        mPreviewKey.clear();
    }
    if (k != mPreviewKey) {
        if (Status s = renderPresetInto(name, mPreviewCoverage, mPreviewYaw, mPreviewPitch, *mPreviewTarget); !s) {
            ImGui::TextColored(ImVec4(1.f, 0.45f, 0.4f, 1.f), "%s", s.error().c_str());
            return;
        }
        mPreviewKey = k;
    }
    const ImVec2 at = ImGui::GetCursorScreenPos();
    ImGui::Image((ImTextureID)(intptr_t)mPreviewTarget->uiTexture(), ImVec2(float(w), float(h)), ImVec2(0, 1), ImVec2(1, 0));
    ImGui::SetCursorScreenPos(at);
    ImGui::InvisibleButton("##turn", ImVec2(float(w), float(h)));
    if (ImGui::IsItemActive()) {
        const ImVec2 d = ImGui::GetIO().MouseDelta;
        mPreviewYaw -= d.x * 0.01f;
        mPreviewPitch = std::clamp(mPreviewPitch + d.y * 0.01f, -0.1f, 1.4f);
    }
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Drag to turn the rock");
    float c = mPreviewCoverage < 0.f ? p->params.coverage : mPreviewCoverage;
    ImGui::SetNextItemWidth(-ImGui::CalcTextSize("Sweep").x * 2.f - 40 * mScale);
    if (ImGui::SliderFloat("##cov", &c, 0.f, 1.f, "preview coverage %.2f")) mPreviewCoverage = c, mSweep = false;
    ImGui::SameLine();
    if (ImGui::Button("Sweep")) mSweep = true, mSweepStart = mTime;
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Coverage from 0 to 1 over 2.5 s");
    ImGui::SameLine();
    if (ImGui::Button("Own")) mPreviewCoverage = -1.f, mSweep = false;
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("The preset's own coverage");
}

void App::textureThumbnail(const std::string& path) {
    if (path.empty()) return;
    auto it = mTexThumbs.find(path);
    if (it == mTexThumbs.end()) {
        std::unique_ptr<UiImage> img;
        if (Result<Image> im = loadImage(path)) {
            if (Result<std::unique_ptr<UiImage>> u = UiImage::create(resizeImage(*im, 48, 48))) img = std::move(*u);
        }
        it = mTexThumbs.emplace(path, std::move(img)).first;
    }
    const float s = ImGui::GetFrameHeight() * 1.6f;
    if (it->second) ImGui::Image((ImTextureID)(intptr_t)it->second->texture(), ImVec2(s, s));
    else ImGui::TextDisabled("(cannot read)");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", path.c_str());
}

}  // namespace scree::editor
