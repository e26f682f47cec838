// Importing a mesh as an asset of the level (the Assets tab, the `asset.import` command): on a
// worker thread the file is read and checked (its counts and problems, asset/MeshInfo.h), and its
// normal and cavity maps are baked from its geometry (bake/BakeJob.h: OpenVDB; cached by the
// inputs' contents, so importing the same file again bakes nothing), with progress and Cancel.
// When it is done the application adds the asset with one edit (addAsset: undoable): the baked
// normal and cavity, a generic stone diffuse and gloss (a mesh brings no maps Scree reads), and
// the bundled detail maps. Maps go to "<scene folder>/baked/" (an untitled level: beside the mesh).
//
//   std::unique_ptr<AssetImport> job = AssetImport::start(scene, "/models/my_rock.glb", {});
//   ui: job->progress(), job->stage(); job->cancel();
//   if (job->done()) { Result<ImportedAsset> a = job->take(); world.apply(addAsset(scene, a->asset)); }
#pragma once
#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "asset/MeshInfo.h"
#include "core/Progress.h"
#include "core/Result.h"
#include "scene/Scene.h"

namespace scree::editor {

struct AssetImportSettings {
    std::string name;     // the asset's name (empty: the file's stem); made unique when added
    std::string object;   // one object or glTF mesh (empty: all)
    int subdivision = -1; // the level it renders at (and the bake's low mesh); -1: the highest up to 3 that keeps
                          // its finest LOD under 32768 quads (a dense mesh needs less smoothing than a cage)
    int mapSize = 512;    // the baked maps' size
};

struct ImportedAsset {
    AssetDesc asset;
    MeshStats info;                  // of the file as read (before repairs)
    std::vector<std::string> notes;  // what the import changed or ignored
    bool bakedNow = false;           // false: the maps came from the cache
};

// The folder the bakes of the level's imports go to.
std::string bakeFolderFor(const std::string& scenePath, const std::string& meshPath);
// The bundled maps an imported asset uses (content/textures).
std::string builtinTextureDirectory();

class AssetImport {
public:
    static std::unique_ptr<AssetImport> start(const Scene& scene, const std::string& meshPath, const AssetImportSettings& settings);
    ~AssetImport();  // cancels and waits
    AssetImport(const AssetImport&) = delete;
    AssetImport& operator=(const AssetImport&) = delete;

    const std::string& mesh() const { return mMesh; }
    bool done() const { return mDone.load(); }
    float progress() const { return mProgress.fraction.load(); }
    std::string stage() const;
    void cancel() { mProgress.cancel = true; }
    bool cancelled() const { return mProgress.cancel.load(); }
    void wait();
    // The result once done (an error when it failed or was cancelled); once.
    Result<ImportedAsset> take();

private:
    AssetImport() = default;
    void run(Scene scene, AssetImportSettings settings);
    std::string mMesh;
    Progress mProgress;
    std::atomic<bool> mDone{false};
    mutable std::mutex mMutex;
    std::string mStage;
    Result<ImportedAsset> mResult = makeError("not done");
    std::thread mThread;
};

}  // namespace scree::editor
