// The scene document: plain data that can be loaded, edited and saved without a GL context.
// JSON on disk ({"format": "scree-scene", "version": 6, ...}); relative paths are resolved against
// the scene file's folder; unknown fields, wrong types and out-of-range values are refused with
// a JSON path; a newer version is refused. Everything editable has a stable address
// (scene/Address.h): instances by id, layers by id, scattered instances by candidate id, cameras
// and presets by name. Each struct's fields are listed once, in a property table
// (core/Property.h), and the reader and the writer go through the tables.
//
//   Result<Scene> s = loadScene("content/scenes/default.json");
//   s->instances[0].deposit.set("coverage", 0.9f);
//   Status ok = saveScene(*s, "my.json");
#pragma once
#include <cstdint>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <initializer_list>
#include <string>
#include <vector>

#include "anim/Timeline.h"
#include "core/Property.h"
#include "core/Result.h"
#include "deposit/DepositParams.h"
#include "deposit/Preset.h"
#include "scatter/Scatter.h"
#include "terrain/Heightfield.h"
#include "terrain/HeightmapIO.h"

namespace scree {

constexpr const char* kSceneFormat = "scree-scene";
// 7: several assets ("assets": [...], a placed instance's "asset"; a version 1-6 "asset" block is read as the only one);
// 6: painted rocks (a layer override's "painted" and "ignore_rules"); 5: the timeline; 4: layer ids and the Poisson generator per layer; 3: deposit presets and variation;
// 2: scatter layers, erosion, heightmaps. 1 to 5 are still read; 1 to 3 (their layers get ids 1, 2, ...
// in order and keep the sweep generator they were laid out with).
constexpr int kSceneVersion = 7;
constexpr size_t kMaxSceneAssets = 64;
constexpr const char* kDefaultPreset = "snow";  // when the scene names none
constexpr const char* kScenePreset = "scene";   // the preset a legacy "deposit_textures" block defines
constexpr size_t kMaxSceneFileBytes = 32u << 20;
constexpr size_t kMaxSceneInstances = 100000;  // explicit instances; scatter layers will generate more
constexpr int kMaxRenderDimension = 8192;

// The base surface maps of an asset (docs/ARCHITECTURE.md, "Conventions"). Paths as written in the file; resolve with
// Scene::resolve().
struct SurfaceTextures {
    std::string diffuse, specular, normal, cavity, detailDiffuse, detailNormal;
    // Optional merged maps (scree-content writes them): packed on load when absent.
    std::string diffuseSpecular, normalCavity, detailPacked;
    bool operator==(const SurfaceTextures&) const = default;
};
// The deposit's own maps (legacy, versions 1-2: presets carry them now; a scene that still has
// them gets a preset named "scene" made of them, with the default parameters).
struct DepositTextures {
    std::string diffuse, normal, specular;
    bool operator==(const DepositTextures&) const = default;
};

struct AssetDesc {
    std::string name = "rock";  // unique; what layers and placed instances name in "asset"
    std::string mesh;     // the cage: OBJ, glTF or GLB (asset/MeshImport.h)
    std::string object;   // one object/group (OBJ) or mesh/node (glTF) by name; empty: all, merged
    int subdivision = 2;  // Catmull-Clark level
    SurfaceTextures textures;
    bool operator==(const AssetDesc&) const = default;
};

enum class Anchor : int { World, Terrain };  // Terrain: position.y is an offset above the ground

struct Instance {
    uint32_t id = 0;
    glm::vec3 position{0.f};
    glm::vec3 rotation{0.f};  // degrees; applied about X, then Y, then Z (matrix Rz*Ry*Rx)
    glm::vec3 scale{1.f};
    Anchor anchor = Anchor::World;
    std::string asset;        // the asset drawn; empty: the scene's first
    DepositOverride deposit;  // only the parameters this instance changes
    bool operator==(const Instance&) const = default;
};

struct Sun {
    glm::vec3 direction{0.4f, 0.8f, 0.3f};  // towards the sun; normalised on use
    glm::vec3 color{1.f, 0.96f, 0.9f};
    float intensity = 3.f;
    bool operator==(const Sun&) const = default;
};

struct Sky {
    glm::vec3 color{0.55f, 0.65f, 0.85f};     // light from above
    glm::vec3 groundColor{0.25f, 0.22f, 0.2f};// light bounced from below
    float intensity = 0.6f;
    glm::vec3 background{0.62f, 0.72f, 0.86f};
    bool operator==(const Sky&) const = default;
};

struct Camera {
    std::string name = "main";
    glm::vec3 position{0.f, 5.f, 12.f};
    glm::vec3 target{0.f};
    float fov = 45.f;  // vertical, degrees
    float nearPlane = 0.1f, farPlane = 500.f;
    bool operator==(const Camera&) const = default;
};

enum class Tonemap : int { None, Aces };

struct RenderSettings {
    int width = 1280, height = 720;
    int samples = 4;       // MSAA
    float exposure = 1.f;  // multiplies linear radiance before output
    Tonemap tonemap = Tonemap::Aces;  // applied to PNG output only (EXR stays linear)
    bool operator==(const RenderSettings&) const = default;
};

struct ResolvedDeposit {
    DepositParams params;
    int preset = -1;  // index in the PresetLibrary; -1: unknown (the built-in defaults)
    glm::vec3 shelterDirection{0.f, 1.f, 0.f};  // the direction before the variation, normalised (picks a shelter map)
};

struct Scene {
    int version = kSceneVersion;
    TerrainDesc terrain;
    bool hasTerrain = true;
    std::string terrainHeightmap;     // "terrain.heightmap.path": imported instead of generated
    HeightmapImport heightmapImport;  // its metres per pixel and height range
    SurfaceTextures terrainTextures;  // "terrain.textures"; empty: the asset's maps
    DepositOverride terrainDeposit;  // what "terrain.deposit" changes from the scene defaults
    std::vector<AssetDesc> assets{AssetDesc{}};  // at least one; names unique; [0] is what an instance without "asset" draws
    DepositTextures depositTextures;  // legacy: the "scene" preset
    DepositOverride deposit;          // scene-wide: the default preset, and parameters that change it for everything
    std::vector<Instance> instances;  // placed by hand
    std::vector<ScatterLayer> layers; // placed by rules (engine/scatter)
    Sun sun;
    Sky sky;
    std::vector<Camera> cameras;
    RenderSettings render;
    Timeline timeline;  // tracks keyed on addresses (anim/Timeline.h); the world evaluates them

    std::string path;  // the file it was loaded from (for resolving and messages)

    std::string resolve(const std::string& relative) const;
    const Camera* findCamera(const std::string& name) const;  // empty name: the first camera
    Camera* findCameraMutable(const std::string& name);
    const ScatterLayer* findLayer(const std::string& name) const;
    ScatterLayer* findLayer(const std::string& name);
    // An asset by name; the empty name is the first asset. -1 / null when there is none.
    int assetIndex(const std::string& name) const;
    const AssetDesc* findAsset(const std::string& name) const;
    AssetDesc* findAssetMutable(const std::string& name);
    // What uses an asset ("layer stones", "rock 3"), for refusing to remove or rename it.
    std::vector<std::string> assetUsers(const std::string& name) const;
    int layerIndex(uint32_t id) const;     // -1 when no layer has this id
    int instanceIndex(uint32_t id) const;  // -1 when no hand-placed instance has this id
    uint32_t nextLayerId() const;          // one past the largest layer id
    uint32_t nextInstanceId() const;       // one past the largest hand-placed instance id

    // The deposit resolution chain for the document's own objects (without animation): shorthands
    // for scene/DepositResolution.h's resolveDeposit(), the one composition the world's
    // instance table uses too (with its cached layer bases, variation draws and tracks).
    std::string defaultPreset() const;
    ResolvedDeposit resolveDeposit(const PresetLibrary& lib, std::initializer_list<const DepositOverride*> chain,
                                   const ScatterLayer* varied = nullptr, uint32_t id = 0, bool terrain = false) const;
    ResolvedDeposit instanceDeposit(const Instance& inst, const PresetLibrary& lib) const;
    ResolvedDeposit terrainDepositParams(const PresetLibrary& lib) const;
    ResolvedDeposit scatteredDeposit(const ScatterInstance& inst, const PresetLibrary& lib) const;
    // Every preset the scene names exists in `lib`; the error names the JSON path.
    Status checkPresets(const PresetLibrary& lib) const;
    bool operator==(const Scene&) const = default;
};

// The tables of the scene's own structs (the layer's, terrain's and deposit's are in their modules).
const PropertyTable& sunProperties();
const PropertyTable& skyProperties();
const PropertyTable& cameraProperties();
const PropertyTable& renderProperties();
const PropertyTable& instanceProperties();      // an Instance (its deposit block: depositProperties())
const PropertyTable& assetProperties();         // AssetDesc (its textures: surfaceTextureProperties())
const PropertyTable& surfaceTextureProperties();
const PropertyTable& heightmapProperties();     // on the Scene: terrain.heightmap's path, scale and range

Result<Scene> parseScene(const std::string& text, const std::string& path);
Result<Scene> loadScene(const std::string& path);
std::string serializeScene(const Scene& scene);
Status saveScene(const Scene& scene, const std::string& path);

// The world matrix of an instance: translate * Rz * Ry * Rx * scale; with Anchor::Terrain the
// position's y is taken above the terrain height at (x, z).
glm::mat4 instanceMatrix(const Instance& inst, const Heightfield* terrain);

}  // namespace scree
