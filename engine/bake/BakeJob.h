// A whole bake for one asset, as scree-bake and the editor's Assets tab run it: import the cage,
// make the low mesh (the asset's render level) and the high surface (the limit surface at a high
// level, or a user's own high-poly mesh), its level set (reused from `<stem>_high.vdb` when made
// from the same inputs), the maps, and write them with OpenImageIO, atomically.
//
// Cached by content: `<stem>.bake.json` records the hash of every input (the mesh files' bytes and
// every setting) and of every file written. A second run with the same inputs checks the hashes
// of the files on disk and does nothing; a changed input or a corrupt or missing file makes it
// bake again. Runs on the calling thread; reports stages and progress (core/Progress.h) and stops
// when cancelled, writing nothing.
//
//   AssetBakeRequest req{.mesh = "boulder.obj", .outDir = "textures", .stem = "boulder"};
//   Result<AssetBakeResult> r = runAssetBake(req);
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "asset/ImportOptions.h"
#include "bake/Bake.h"
#include "core/Result.h"

namespace scree {

constexpr int kBakeFormatVersion = 1;  // part of every cache key: a change to the bake's maths bumps it

struct AssetBakeRequest {
    std::string mesh;              // the asset's cage (.obj, .gltf, .glb)
    MeshImportOptions import;
    int level = 3;                 // the low mesh: the level the asset renders at
    int highLevel = 5;             // the high surface: OpenSubdiv level of the limit surface
    std::string highMesh;          // or a user's own high-poly mesh, used as it is
    LevelSetDesc levelSet;
    BakeDesc bake;
    std::string outDir, stem;      // writes <outDir>/<stem>_{cavity,ao,curvature,normal}.png
    bool keepLevelSet = true;      // <stem>_high.vdb, for the next bake of the same surface
    bool force = false;            // bake even when the cache says the files are up to date
};

struct AssetBakeResult {
    std::vector<std::string> written;  // paths, or the up-to-date ones when nothing was baked
    bool upToDate = false;             // the cache held every file
    bool levelSetReused = false;
    size_t highTriangles = 0, lowTriangles = 0, activeVoxels = 0;
    BakedMaps maps;                    // images left empty when up to date
    double levelSetSeconds = 0.0;
    std::vector<std::string> notes;    // from the import
};

// The cache key of a request (hex), from its inputs' contents.
Result<std::string> bakeKey(const AssetBakeRequest& req);

Result<AssetBakeResult> runAssetBake(const AssetBakeRequest& req, const std::function<void(const std::string& stage)>& onStage = {});

}  // namespace scree
