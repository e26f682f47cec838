#include "AssetPanel.h"

#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "Probe.h"
#include "Theme.h"
#include "asset/MeshImport.h"

namespace scree::editor {

namespace fs = std::filesystem;
namespace {
// The asset alone on a small patch of ground, in the level's light, with its default preset.
Scene thumbScene(const Scene& main, const AssetDesc& asset) {
    Scene s;
    s.path = main.path.empty() ? (fs::current_path() / "untitled.json").string() : main.path;  // the asset's paths resolve as the scene's
    s.assets = {asset};
    s.terrainTextures = main.terrainTextures.diffuse.empty() ? main.assets.front().textures : main.terrainTextures;
    s.terrain.size = 10.f;
    s.terrain.resolution = 33;
    s.terrain.height = 0.2f;
    s.terrain.octaves = 2;
    s.terrain.textureTiling = main.terrain.textureTiling;
    Instance rock;
    rock.id = 1;
    rock.rotation = glm::vec3(0.f, 35.f, 0.f);
    s.instances.push_back(rock);
    s.sun = main.sun;
    s.sky = main.sky;
    s.cameras.push_back(Camera{});
    s.render.exposure = main.render.exposure;
    s.render.tonemap = main.render.tonemap;
    s.deposit.preset = main.defaultPreset();
    s.deposit.set("coverage", 0.35f);
    return s;
}
// On the same line as the last item when a small button with this label still fits there.
void sameLineIfFits(const char* label) {
    const ImGuiStyle& st = ImGui::GetStyle();
    const float w = ImGui::CalcTextSize(label).x + 2.f * st.FramePadding.x;
    ImGui::SameLine();
    if (ImGui::GetContentRegionAvail().x < w) ImGui::NewLine();
}
std::string thumbKey(const Scene& s, const AssetDesc& a) {
    std::string k = s.resolve(a.mesh) + "|" + a.object + "|" + std::to_string(a.subdivision);
    for (const std::string* p : {&a.textures.diffuse, &a.textures.specular, &a.textures.normal, &a.textures.cavity}) k += "|" + s.resolve(*p);
    return k;
}
}  // namespace

void AssetPanel::reset() {
    mThumbs.clear();
    mInfo.clear();
}

Status AssetPanel::renderThumb(const AssetDesc& asset, RenderTarget& target) {
    if (!mRenderer) {
        if (mFailed) return makeError("the asset thumbnails could not be drawn");
        Result<std::unique_ptr<Renderer>> r = Renderer::create();
        if (!r) {
            mFailed = true;
            return r.takeError();
        }
        mRenderer = std::move(*r);
    }
    Result<std::unique_ptr<World>> w = World::create(thumbScene(mUi.s.scene(), asset));
    if (!w) return w.takeError();
    World& pw = **w;
    (void)pw.apply(snapToGround(pw, {Address::instance(1)}));
    const Camera cam = framingCamera(boundsOf(pw, {Address::instance(1)}), 0.7f, 0.35f, 1.1f);
    RenderOptions o;
    o.shadowMapSize = 1024;
    o.shelterMapSize = 512;
    if (Status s = mRenderer->render(pw, cam, o, target); !s) return s;
    return mRenderer->present(target, pw.scene().render.exposure, pw.scene().render.tonemap);
}

const MeshStats* AssetPanel::infoOf(const std::string& key) {
    auto it = mInfo.find(key);
    if (it == mInfo.end()) {
        const size_t bar = key.find('|');
        Info info;
        Result<PolyMesh> raw = readMesh(key.substr(0, bar), {.object = key.substr(bar + 1)});
        if (raw) info.ok = true, info.stats = analyzeMesh(*raw);
        else info.error = raw.error();
        it = mInfo.emplace(key, std::move(info)).first;
    }
    return it->second.ok ? &it->second.stats : nullptr;
}

void AssetPanel::draw() {
    Session& s = mUi.s;
    const Scene& scene = s.scene();
    // Import: the file browser, then the bake on a worker.
    mUi.button("asset.import", {}, "Import mesh...");
    if (const AssetImport* job = s.importJob()) {
        ImGui::TextUnformatted(job->stage().c_str());
        char pct[32];
        std::snprintf(pct, sizeof pct, "%.0f %%", job->progress() * 100.f);
        ImGui::ProgressBar(job->progress(), ImVec2(-80 * mUi.scale, 0), pct);
        if (mUi.probe) mUi.probe->item("asset.progress", pct);
        ImGui::SameLine();
        mUi.button("asset.cancel_import", {}, "Cancel");
    }
    ImGui::Separator();
    std::string selected;
    if (s.selection.size() == 1 && s.selection.items().front().kind == ObjectKind::Asset) selected = s.selection.items().front().name;
    const uint32_t layer = s.currentLayer();
    const int li = scene.layerIndex(layer);
    const float size = 64 * mUi.scale;
    int budget = s.scripted ? 16 : 1;  // thumbnails: one a frame keeps the interface moving
    ImGui::BeginChild("##assets");
    for (const AssetDesc& a : scene.assets) {
        ImGui::PushID(a.name.c_str());
        Thumb& t = mThumbs[a.name];
        const std::string key = thumbKey(scene, a);
        if ((!t.target || t.key != key) && budget-- > 0) {
            if (!t.target) {
                Result<std::unique_ptr<RenderTarget>> rt = RenderTarget::create(int(size), int(size), s.view.samples);
                if (rt) t.target = std::move(*rt);
            }
            if (t.target)
                if (Status st = renderThumb(a, *t.target); !st) s.message("asset thumbnail: " + st.error(), true);
            t.key = key;
        }
        const ImVec2 at = ImGui::GetCursorScreenPos();
        if (t.target && t.key == key) ImGui::Image((ImTextureID)(intptr_t)t.target->uiTexture(), ImVec2(size, size), ImVec2(0, 1), ImVec2(1, 0));
        else ImGui::Dummy(ImVec2(size, size));
        if (mUi.probe) mUi.probe->item("asset.thumb." + a.name, a.name);
        if (ImGui::IsItemClicked()) {
            Address ad = Address::of(ObjectKind::Asset);
            ad.name = a.name;
            s.selection.set({ad});
        }
        if (a.name == selected) ImGui::GetWindowDrawList()->AddRect(at, ImVec2(at.x + size, at.y + size), kAccent, 0.f, 0, 3.f);
        ImGui::SameLine();
        ImGui::BeginGroup();
        ImGui::TextUnformatted(a.name.c_str());
        ImGui::TextDisabled("%s%s%s, level %d", fs::path(a.mesh).filename().string().c_str(), a.object.empty() ? "" : " : ", a.object.c_str(), a.subdivision);
        const std::string infoKey = scene.resolve(a.mesh) + "|" + a.object;
        if (const MeshStats* st = infoOf(infoKey)) {
            ImGui::TextDisabled("%zu faces, %zu vertices%s", st->faces, st->vertices, st->facesWithUvs < st->faces ? ", UVs made" : "");
            ImGui::PushTextWrapPos(0.f);
            for (size_t k = 0; k < st->problems.size() && k < 3; ++k) ImGui::TextColored(ImVec4(0.95f, 0.7f, 0.3f, 1.f), "%s", st->problems[k].c_str());
            ImGui::PopTextWrapPos();
        } else {
            ImGui::PushTextWrapPos(0.f);
            ImGui::TextColored(ImVec4(0.95f, 0.4f, 0.35f, 1.f), "%s", mInfo[infoKey].error.c_str());
            ImGui::PopTextWrapPos();
        }
        const std::vector<std::string> users = scene.assetUsers(a.name);
        ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
        ImGui::PushTextWrapPos(0.f);
        if (users.empty()) ImGui::TextUnformatted("nothing draws it");
        else ImGui::Text("drawn by %s%s", users.front().c_str(), users.size() > 1 ? (" and " + std::to_string(users.size() - 1) + " more").c_str() : "");
        ImGui::PopTextWrapPos();
        ImGui::PopStyleColor();
        ImGui::EndGroup();
        // The operations on their own row: the panel is narrow.
        if (li >= 0) {
            char lbl[96];
            std::snprintf(lbl, sizeof lbl, "To layer %s", scene.layers[size_t(li)].name.c_str());
            mUi.button("asset.assign", {a.name, std::to_string(layer)}, lbl, true);
            if (mUi.probe) mUi.probe->item("asset.to_layer." + a.name, lbl);
            sameLineIfFits("To selection");
        }
        mUi.button("asset.assign", {a.name}, "To selection", true);
        if (mUi.probe) mUi.probe->item("asset.to_selection." + a.name, "To selection");
        sameLineIfFits("Remove");
        mUi.button("asset.remove", {a.name}, "Remove", true);
        ImGui::Separator();
        ImGui::PopID();
    }
    ImGui::EndChild();
    for (auto it = mThumbs.begin(); it != mThumbs.end();)
        if (!scene.findAsset(it->first)) it = mThumbs.erase(it);
        else ++it;
}

}  // namespace scree::editor
