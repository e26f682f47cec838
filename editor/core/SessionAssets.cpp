// The session's assets (Session.h, "[SECTION] Assets"): the import on its worker, and giving an
// asset to layers and rocks.
#include <filesystem>
#include <set>

#include "Session.h"
#include "asset/MeshImport.h"
#include "core/FileIO.h"
#include "export/LevelExport.h"

namespace scree::editor {

// [SECTION] Assets
Status Session::startImport(const std::string& mesh, const AssetImportSettings& settings) {
    if (mImport) return makeError("an import is running (" + mImport->mesh() + "): wait for it or cancel it");
    if (!isMeshPath(mesh)) return makeError(mesh + ": not a mesh Scree reads (" + std::string(kMeshExtensions) + ")");
    std::error_code ec;
    if (!std::filesystem::is_regular_file(mesh, ec)) return makeError(mesh + ": file not found");
    mImport = AssetImport::start(scene(), mesh, settings);
    status("Importing " + mesh);
    if (scripted) waitImport();
    return okStatus();
}

void Session::cancelImport() {
    if (!mImport) return;
    message("Import of " + mImport->mesh() + " cancelled");
    mImport.reset();  // cancels and waits: the bake writes nothing
}

void Session::waitImport() {
    if (!mImport) return;
    mImport->wait();
    pollImport();
}

void Session::pollImport() {
    if (!mImport || !mImport->done()) return;
    std::unique_ptr<AssetImport> job = std::move(mImport);
    Result<ImportedAsset> r = job->take();
    if (!r) return message(r.error(), true);
    const Edit e = addAsset(scene(), r->asset);
    if (Status s = tryEdit(e); !s) return;
    const std::string name = scene().assets.back().name;
    std::string text = "Imported " + name + " (" + std::to_string(r->info.faces) + " faces" + (r->bakedNow ? ", maps baked" : ", maps from the cache") + ")";
    if (!r->info.problems.empty()) text += "; " + r->info.problems.front();
    message(text);
    for (const std::string& n : r->notes) message(name + ": " + n);
    selection.set({[&] {
        Address a = Address::of(ObjectKind::Asset);
        a.name = name;
        return a;
    }()});
}

Status Session::assignAsset(const std::string& asset, const std::vector<Address>& targets) {
    if (!scene().findAsset(asset)) return makeError("no asset named \"" + asset + "\"");
    std::vector<Edit> edits;
    std::set<uint32_t> layers;
    size_t scattered = 0;
    for (const Address& t : targets) {
        const Address a = t.object();
        if (a.kind == ObjectKind::Layer) layers.insert(a.id);
        else if (a.kind == ObjectKind::Instance) edits.push_back(setProperty(a.with("asset"), asset));
        else if (a.kind == ObjectKind::LayerInstance) ++scattered;
    }
    for (uint32_t id : layers) edits.push_back(setProperty(Address::layer(id).with("asset"), asset));
    if (edits.empty())
        return makeError(scattered ? "a scattered rock takes its layer's asset: select the layer (or hand-placed rocks)"
                                   : "select layers or hand-placed rocks to give the asset to");
    const size_t n = edits.size();
    return tryEdit(batch(std::move(edits), "Assign " + asset + (n == 1 ? "" : " to " + std::to_string(n))));
}

}  // namespace scree::editor

namespace scree::editor {

Result<std::string> Session::exportLevel(const std::string& path) {
    const std::string ext = lowerExtension(path);
    const World& w = world();
    std::string bytes, what;
    if (ext == ".glb" || ext == ".gltf") {
        LevelExportOptions o;
        o.binary = ext == ".glb";
        o.generator = "Scree editor";
        LevelExportStats st;
        Result<std::string> r = scree::exportLevel(w, o, &st);
        if (!r) return makeError(path + ": " + r.error());
        bytes = std::move(*r);
        char buf[160];
        std::snprintf(buf, sizeof buf, "%zu rocks in %zu nodes, %.1f MB", st.instances, st.instancedNodes, double(st.bytes) * 1e-6);
        what = buf;
    } else if (ext == ".csv" || ext == ".json") {
        Result<std::string> r = instanceTable(w, ext.substr(1));
        if (!r) return makeError(path + ": " + r.error());
        bytes = std::move(*r);
        what = "the instance table";
    } else {
        return makeError(path + ": export to .glb, .gltf, .csv or .json");
    }
    if (Status s = writeFileAtomic(path, bytes); !s) return s.takeError();
    char t[32];
    std::snprintf(t, sizeof t, "%.2f", double(w.time()));
    return "Exported " + std::filesystem::path(path).filename().string() + " at " + t + " s: " + what;
}

}  // namespace scree::editor
