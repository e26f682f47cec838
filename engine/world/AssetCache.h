// The world's assets, each cached by the inputs that make it: an edit that does not change an
// input never reloads or recomputes it. Entries: the rock (cage import + OpenSubdiv LODs, by mesh
// path and level), images (by resolved path and channel count), material sets (by their texture
// paths), the terrain (by every terrain and erosion setting and the heightmap import), the preset
// library (by its folders) and each preset's maps (by its texture paths).
//
//   AssetCache cache;
//   Result<std::shared_ptr<const RockAsset>> rock = cache.rock("/abs/rock.obj", 3);
//   cache.stats().rockBuilds;   // 1; asking again with the same inputs returns the same entry
#pragma once
#include <cstddef>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "asset/Image.h"
#include "asset/Mesh.h"
#include "core/Result.h"
#include "deposit/Preset.h"
#include "scene/Scene.h"
#include "terrain/Heightfield.h"

namespace scree {

// A rock's LODs: subdivision levels L, L-1 and 0 (the cage's limit surface), then up to five
// meshoptimizer simplifications of level L, each about half the triangles of the one before.
constexpr int kMaxRockLods = 8;
// The renderer's default pick (RenderOptions::rockErrorPixels): the coarsest LOD whose error,
// projected, is within this many pixels; the export writes it for the web page.
constexpr float kRockErrorPixels = 1.f;

struct RockAsset {
    std::vector<TriMesh> lods;           // LOD 0: level L; LOD 1: L-1; LOD 2: level 0; 3+: simplified
    std::vector<float> lodErrors;        // per LOD: its geometric error against LOD 0 (mesh units)
    int subdivisionLods = 1;             // how many of `lods` are subdivision levels
    float radius = 1.f;                  // bounding sphere about the mesh origin
    std::vector<glm::vec3> supportPoints;// extreme points, for resting instances on the ground
};

struct MaterialImages {
    Image diffuse, specular, normal, cavity, detailDiffuse, detailNormal;  // the article's 8-texture set
    // The article's merged set: DiffuseMap.a = SpecularMap, NormalMap.a = CavityMap,
    // NormalDetail.a = DiffuseDetail (from the scene's packed files, else packed on load).
    Image diffuseSpecular, normalCavity, detailPacked;
};

// A preset's deposit maps; every preset's are resampled to one size (texture array layers).
struct PresetImages {
    Image diffuseSpecular;  // RGBA: DiffuseDeposit (sRGB) + SpecularDeposit in alpha
    Image normal;           // NormalDeposit
    Image packed;           // the merged form: NormalDeposit.rgb + grey DiffuseDeposit in alpha
    glm::vec3 packedColor{1.f};  // linear colour that the grey is multiplied by (the colouriser)
};

// The merged deposit texture: normal.rgb, and in alpha the diffuse's linear luminance divided by
// twice its mean (so the grey uses the 8 bits well); packedDepositColor() gives the colour that
// brings it back (twice the mean linear colour).
Result<Image> packDepositTexture(const Image& diffuseSrgb, const Image& normal);
glm::vec3 packedDepositColor(const Image& diffuseSrgb);
// The merged surface maps from the unmerged ones.
Status packSurfaceMaps(MaterialImages& m);

// The scene's terrain: generated from noise, or imported from its heightmap; then eroded. On a
// worker thread with a core/Progress.h installed it reports progress and stops early when
// cancelled (the result is then incomplete).
Result<Heightfield> buildTerrain(const Scene& scene);

class AssetCache {
public:
    struct Stats {
        size_t rockBuilds = 0, imageLoads = 0, materialBuilds = 0, terrainBuilds = 0, presetLoads = 0, presetMapBuilds = 0;
    };
    // `scenePath` and `where` name the file and field in messages ("<scene>: assets[1].mesh: ...");
    // `object` picks one object or glTF mesh (empty: all).
    Result<std::shared_ptr<const RockAsset>> rock(const std::string& scenePath, const std::string& meshPath, int level,
                                                  const std::string& object = {}, const std::string& where = "asset.mesh");
    Result<std::shared_ptr<const Image>> image(const std::string& scenePath, const std::string& path, int channels);
    Result<std::shared_ptr<const MaterialImages>> material(const Scene& scene, const SurfaceTextures& t);
    Result<std::shared_ptr<const Heightfield>> terrain(const Scene& scene);
    // A terrain built elsewhere (the editor's background rebuild: buildTerrain on a copy of the
    // scene) becomes the entry for that scene's terrain inputs.
    void adoptTerrain(const Scene& scene, std::shared_ptr<const Heightfield> terrain);
    static std::string terrainKey(const Scene& scene);
    // The built-in presets, the user's next to the scene, and a legacy scene's own "scene" preset.
    Result<PresetLibrary> presets(const Scene& scene);
    // Every preset's maps at one common size (the largest), parallel to lib.presets().
    Result<std::shared_ptr<const std::vector<PresetImages>>> presetMaps(const PresetLibrary& lib);
    const Stats& stats() const { return mStats; }
    // Drops what the current scene no longer uses (entries not asked for since the last call).
    void trim();

private:
    template <class T>
    struct Entry {
        std::shared_ptr<const T> value;
        bool used = true;
    };
    std::map<std::tuple<std::string, int, std::string>, Entry<RockAsset>> mRocks;
    std::map<std::tuple<std::string, int>, Entry<Image>> mImages;
    std::map<std::string, Entry<MaterialImages>> mMaterials;
    std::map<std::string, Entry<Heightfield>> mTerrains;
    std::map<std::string, Entry<std::vector<PresetImages>>> mPresetMaps;
    std::map<std::string, std::pair<PresetLibrary, bool>> mLibraries;
    Stats mStats;
};

}  // namespace scree
