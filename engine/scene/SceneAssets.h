// Everything a scene needs on the CPU before it can be drawn: the smoothed rock, the terrain and
// its mesh, the images, and each instance's world matrix. No GL here; render/ uploads it.
//
//   Result<SceneAssets> a = loadSceneAssets(scene);
//   glm::mat4 m = a->instanceMatrices[0];
#pragma once
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <memory>
#include <optional>
#include <vector>

#include "asset/Image.h"
#include "asset/Mesh.h"
#include "deposit/Preset.h"
#include "scene/Scene.h"
#include "terrain/Heightfield.h"

namespace scree {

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

constexpr int kRockLodCount = 3;  // subdivision levels L, L-1 and 0 (the cage's limit surface)

struct SceneAssets {
    TriMesh rock;                 // LOD 0: the asset's subdivision level
    std::vector<TriMesh> rockLods;// LOD 0 (== rock): level L; LOD 1: L-1; LOD 2: level 0
    float rockRadius = 1.f;       // bounding sphere about the mesh origin
    std::optional<Heightfield> terrain;
    MaterialImages rockMaps, terrainMaps;
    PresetLibrary presets;               // built-in, the user's (next to the scene), the legacy "scene" one
    std::vector<PresetImages> presetMaps;// parallel to presets.presets()
    std::vector<glm::mat4> instanceMatrices;  // parallel to scene.instances
    std::vector<Image> layerMasks;            // parallel to scene.layers (empty image: no mask)
    ScatterResult scatter;                    // what the layers placed
    std::shared_ptr<ScatterCache> scatterCache = std::make_shared<ScatterCache>();  // for rescatter()
};

// Every instance the renderer draws: the hand-placed ones, then the scattered ones.
struct RenderInstance {
    glm::mat4 model;
    DepositParams deposit;
    int preset = 0;                   // index into assets.presets
    glm::vec3 shelterDirection{0.f, 1.f, 0.f};  // the direction before variation (selects a shelter map)
};
// The terrain's, resolved like an instance's.
RenderInstance terrainRenderInstance(const Scene& scene, const SceneAssets& assets);
void collectRenderInstances(const Scene& scene, const SceneAssets& assets, std::vector<RenderInstance>& out);

// Re-runs the scatter layers (after an edit) with the assets already loaded.
Status rescatter(const Scene& scene, SceneAssets& assets);

Result<SceneAssets> loadSceneAssets(const Scene& scene);

// The scene's terrain: generated from noise, or imported from its heightmap; then eroded.
Result<Heightfield> buildTerrain(const Scene& scene);

// The world matrix of an instance: translate * Rz * Ry * Rx * scale; with Anchor::Terrain the
// position's y is taken above the terrain height at (x, z).
glm::mat4 instanceMatrix(const Instance& inst, const Heightfield* terrain);

}  // namespace scree
