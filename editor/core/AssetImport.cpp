#include "AssetImport.h"

#include <algorithm>
#include <filesystem>

#include "asset/MeshImport.h"
#include "bake/BakeJob.h"
#include "deposit/Preset.h"

namespace scree::editor {

namespace fs = std::filesystem;

std::string builtinTextureDirectory() { return (fs::path(builtinPresetDirectory()).parent_path() / "textures").lexically_normal().string(); }

std::string bakeFolderFor(const std::string& scenePath, const std::string& meshPath) {
    const fs::path base = scenePath.empty() ? fs::absolute(meshPath).parent_path() : fs::absolute(scenePath).parent_path();
    return (base / "baked").lexically_normal().string();
}

std::unique_ptr<AssetImport> AssetImport::start(const Scene& scene, const std::string& meshPath, const AssetImportSettings& settings) {
    std::unique_ptr<AssetImport> job(new AssetImport());
    job->mMesh = meshPath;
    job->mStage = "Reading " + fs::path(meshPath).filename().string();
    AssetImport* j = job.get();
    Scene copy;
    copy.path = scene.path;
    for (const AssetDesc& a : scene.assets) copy.assets.push_back(a);
    job->mThread = std::thread([j, copy = std::move(copy), settings]() mutable { j->run(std::move(copy), std::move(settings)); });
    return job;
}

AssetImport::~AssetImport() {
    cancel();
    wait();
}

void AssetImport::wait() {
    if (mThread.joinable()) mThread.join();
}

std::string AssetImport::stage() const {
    std::lock_guard<std::mutex> lock(mMutex);
    return mStage;
}

Result<ImportedAsset> AssetImport::take() {
    wait();
    Result<ImportedAsset> r = std::move(mResult);
    mResult = makeError("taken");
    return r;
}

void AssetImport::run(Scene scene, AssetImportSettings settings) {
    ProgressScope scope(&mProgress);
    auto setStage = [&](const std::string& s) {
        std::lock_guard<std::mutex> lock(mMutex);
        mStage = s;
    };
    auto finish = [&](Result<ImportedAsset> r) {
        mResult = std::move(r);
        mDone = true;
    };
    ImportedAsset out;
    const std::string path = fs::absolute(mMesh).lexically_normal().string();
    // The file as it is (its problems), then as Scree takes it (triangulated, UVs made).
    Result<PolyMesh> raw = readMesh(path, {.object = settings.object});
    if (!raw) return finish(raw.takeError());
    out.info = analyzeMesh(*raw);
    if (mProgress.cancel) return finish(makeError(path + ": import cancelled"));
    const std::string stem = settings.name.empty() ? fs::path(path).stem().string() : settings.name;
    if (settings.subdivision < 0) {
        // Level 1 makes a quad per face corner; each further level four of each.
        int level = 0;
        for (size_t q = out.info.corners; level < 3 && q <= 32768; q *= 4) ++level;
        settings.subdivision = level;
    }
    AssetBakeRequest req;
    req.mesh = path;
    req.import.object = settings.object;
    req.level = settings.subdivision;
    // The high surface: the limit surface at level 5, or lower for a dense mesh (about 2 million
    // quads at most; a dense mesh carries its detail itself).
    req.highLevel = 1;
    for (size_t q = out.info.corners * 4; req.highLevel < 5 && q <= (size_t(1) << 21); q *= 4) ++req.highLevel;
    req.highLevel = std::max(req.highLevel, req.level);
    req.bake.width = req.bake.height = settings.mapSize;
    req.bake.ao = req.bake.curvature = false;
    req.outDir = bakeFolderFor(scene.path, path);
    req.stem = stem;
    for (char& c : req.stem)
        if (c == '/' || c == '\\' || c == ' ') c = '_';
    setStage("Baking " + fs::path(path).filename().string());
    Result<AssetBakeResult> baked = runAssetBake(req, [&](const std::string& s) { setStage(s); });
    if (!baked) return finish(baked.takeError());
    if (mProgress.cancel) return finish(makeError(path + ": import cancelled"));
    out.notes = baked->notes;
    out.bakedNow = !baked->upToDate;
    // Paths relative to the scene's folder when it has one (as a saved scene writes them).
    auto rel = [&](const std::string& p) {
        if (scene.path.empty()) return p;
        const fs::path r = fs::path(p).lexically_relative(fs::absolute(scene.path).parent_path());
        return r.empty() ? p : r.string();
    };
    const fs::path outDir(req.outDir), tex(builtinTextureDirectory());
    AssetDesc& a = out.asset;
    a.name = stem;
    a.mesh = rel(path);
    a.object = settings.object;
    a.subdivision = settings.subdivision;
    // The bundled maps by their absolute path: they belong to the installation, not the project.
    a.textures.diffuse = (tex / "stone_diffuse.png").string();
    a.textures.specular = (tex / "stone_specular.png").string();
    a.textures.normal = rel((outDir / (req.stem + "_normal.png")).string());
    a.textures.cavity = rel((outDir / (req.stem + "_cavity.png")).string());
    a.textures.detailDiffuse = (tex / "detail_diffuse.png").string();
    a.textures.detailNormal = (tex / "detail_normal.png").string();
    setStage("Done");
    mProgress.fraction = 1.f;
    finish(out);
}

}  // namespace scree::editor
