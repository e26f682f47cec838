// [SECTION] index: Tables · Queries · Deposit resolution · Reading · Writing
#include "scene/Scene.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <set>

#include "core/FileIO.h"
#include "core/PropertyJson.h"
#include "deposit/DepositJson.h"
#include "scene/DepositResolution.h"
#include "scene/TimelineJson.h"

namespace scree {

// [SECTION] Tables
namespace {
constexpr float kBig = 1e6f;
#define F(T, key, type, member, lo, hi, unit, interp, flags, help) \
    Property { key, PropType::type, SCREE_FIELD(T, member), lo, hi, unit, Interp::interp, {}, flags, help }

const Property kSun[] = {
    F(Sun, "direction", Direction, direction, -1.f, 1.f, "", Slerp, 0, "Towards the sun"),
    F(Sun, "color", Color, color, 0.f, 1000.f, "", Color, 0, "The sun's colour (linear)"),
    F(Sun, "intensity", Float, intensity, 0.f, 1e5f, "", Linear, 0, "Multiplies the colour"),
};
const Property kSky[] = {
    F(Sky, "color", Color, color, 0.f, 1000.f, "", Color, 0, "Light from above (linear)"),
    F(Sky, "ground_color", Color, groundColor, 0.f, 1000.f, "", Color, 0, "Light bounced from below (linear)"),
    F(Sky, "intensity", Float, intensity, 0.f, 1e5f, "", Linear, 0, "Multiplies both"),
    F(Sky, "background", Color, background, 0.f, 1000.f, "", Color, 0, "What the camera sees where nothing is (linear)"),
};
const Property kCamera[] = {
    F(Camera, "name", String, name, 0.f, 0.f, "", None, prop::kRequired, "Unique in the scene"),
    F(Camera, "position", Vec3, position, -kBig, kBig, "m", Linear, prop::kRequired, "Where the camera is"),
    F(Camera, "target", Vec3, target, -kBig, kBig, "m", Linear, prop::kRequired, "What it looks at"),
    F(Camera, "fov", Float, fov, 1.f, 170.f, "deg", Linear, 0, "Vertical field of view"),
    F(Camera, "near", Float, nearPlane, 1e-4f, 1e5f, "m", None, 0, "Near clipping plane"),
    F(Camera, "far", Float, farPlane, 1e-3f, 1e7f, "m", None, 0, "Far clipping plane"),
};
const EnumName kTonemaps[] = {{"aces", int(Tonemap::Aces)}, {"none", int(Tonemap::None)}};
const EnumName kAnchors[] = {{"world", int(Anchor::World)}, {"terrain", int(Anchor::Terrain)}};
static_assert(sizeof(Tonemap) == sizeof(int) && sizeof(Anchor) == sizeof(int));  // Enum properties store the int
const Property kRender[] = {
    F(RenderSettings, "width", Int, width, 1.f, float(kMaxRenderDimension), "px", None, 0, "Image width"),
    F(RenderSettings, "height", Int, height, 1.f, float(kMaxRenderDimension), "px", None, 0, "Image height"),
    F(RenderSettings, "samples", Int, samples, 1.f, 16.f, "", None, 0, "MSAA samples per pixel"),
    F(RenderSettings, "exposure", Float, exposure, 0.f, 1e4f, "", Linear, 0, "Multiplies the linear radiance"),
    Property{"tonemap", PropType::Enum, SCREE_FIELD(RenderSettings, tonemap), 0.f, 0.f, "", Interp::Step, kTonemaps, 0,
             "The PNG's tone curve (EXR stays linear)"},
};
const Property kInstance[] = {
    F(Instance, "id", UInt, id, 0.f, 0.f, "", None, prop::kRequired, "Unique, stable"),
    F(Instance, "position", Vec3, position, -kBig, kBig, "m", Linear, prop::kRequired, "World position (y above the ground when anchored)"),
    F(Instance, "rotation", Vec3, rotation, -36000.f, 36000.f, "deg", Linear, 0, "Degrees about X, then Y, then Z"),
    F(Instance, "scale", ScalarOrVec3, scale, 1e-4f, 1e4f, "", Linear, 0, "A number or per axis"),
    Property{"anchor", PropType::Enum, SCREE_FIELD(Instance, anchor), 0.f, 0.f, "", Interp::None, kAnchors, prop::kSkipIfDefault,
             "world, or terrain: the position's y is above the ground"},
    F(Instance, "asset", String, asset, 0.f, 0.f, "", None, prop::kSkipIfEmpty, "The asset drawn (empty: the scene's first)"),
};
const Property kAsset[] = {
    F(AssetDesc, "name", String, name, 0.f, 0.f, "", None, 0, "Unique; what layers and instances name in \"asset\""),
    F(AssetDesc, "mesh", Path, mesh, 0.f, 0.f, "", None, prop::kRequired, "The cage (OBJ, glTF or GLB)"),
    F(AssetDesc, "object", String, object, 0.f, 0.f, "", None, prop::kSkipIfEmpty, "One object, group or glTF mesh by name (empty: all)"),
    F(AssetDesc, "subdivision", Int, subdivision, 0.f, 6.f, "", None, 0, "Catmull-Clark level (LODs: this, one below, 0)"),
};
#define TX(key, member, flags, help) F(SurfaceTextures, key, Path, member, 0.f, 0.f, "", None, flags, help)
const Property kTextures[] = {
    TX("diffuse", diffuse, prop::kRequired, "DiffuseMap (sRGB)"),
    TX("specular", specular, prop::kRequired, "SpecularMap"),
    TX("normal", normal, prop::kRequired, "NormalMap"),
    TX("cavity", cavity, prop::kRequired, "CavityMap"),
    TX("detail_diffuse", detailDiffuse, prop::kRequired, "DiffuseDetail"),
    TX("detail_normal", detailNormal, prop::kRequired, "NormalDetail"),
    TX("diffuse_specular", diffuseSpecular, prop::kSkipIfEmpty, "Merged: DiffuseMap.rgb + SpecularMap in alpha"),
    TX("normal_cavity", normalCavity, prop::kSkipIfEmpty, "Merged: NormalMap.rgb + CavityMap in alpha"),
    TX("detail_packed", detailPacked, prop::kSkipIfEmpty, "Merged: NormalDetail.rgb + DiffuseDetail in alpha"),
};
#undef TX
const Property kLegacyTextures[] = {
    F(DepositTextures, "diffuse", Path, diffuse, 0.f, 0.f, "", None, prop::kRequired, ""),
    F(DepositTextures, "normal", Path, normal, 0.f, 0.f, "", None, prop::kRequired, ""),
    F(DepositTextures, "specular", Path, specular, 0.f, 0.f, "", None, prop::kRequired, ""),
};
const Property kHeightmap[] = {
    F(Scene, "path", Path, terrainHeightmap, 0.f, 0.f, "", None, prop::kRequired, "16-bit grey PNG/TIFF or float EXR, square"),
    F(Scene, "metres_per_pixel", Float, heightmapImport.metresPerPixel, 1e-4f, 1e5f, "m", None, prop::kRequired, "Post spacing"),
    F(Scene, "min_height", Float, heightmapImport.minHeight, -1e5f, 1e5f, "m", None, prop::kRequired, "Height of grey 0"),
    F(Scene, "max_height", Float, heightmapImport.maxHeight, -1e5f, 1e5f, "m", None, prop::kRequired, "Height of full scale"),
};
#undef F
const Sun kSunDefaults{};
const Sky kSkyDefaults{};
const Camera kCameraDefaults{};
const RenderSettings kRenderDefaults{};
const Instance kInstanceDefaults{};
const AssetDesc kAssetDefaults{};
const SurfaceTextures kTextureDefaults{};
const DepositTextures kLegacyDefaults{};
const Scene kSceneDefaults{};
const PropertyTable kSunTable{"sun", kSun, &kSunDefaults};
const PropertyTable kSkyTable{"sky", kSky, &kSkyDefaults};
const PropertyTable kCameraTable{"camera", kCamera, &kCameraDefaults};
const PropertyTable kRenderTable{"render", kRender, &kRenderDefaults};
const PropertyTable kInstanceTable{"instance", kInstance, &kInstanceDefaults};
const PropertyTable kAssetTable{"asset", kAsset, &kAssetDefaults};
const PropertyTable kTextureTable{"textures", kTextures, &kTextureDefaults};
const PropertyTable kLegacyTable{"deposit textures", kLegacyTextures, &kLegacyDefaults};
const PropertyTable kHeightmapTable{"heightmap", kHeightmap, &kSceneDefaults};
}  // namespace

const PropertyTable& sunProperties() { return kSunTable; }
const PropertyTable& skyProperties() { return kSkyTable; }
const PropertyTable& cameraProperties() { return kCameraTable; }
const PropertyTable& renderProperties() { return kRenderTable; }
const PropertyTable& instanceProperties() { return kInstanceTable; }
const PropertyTable& assetProperties() { return kAssetTable; }
const PropertyTable& surfaceTextureProperties() { return kTextureTable; }
const PropertyTable& heightmapProperties() { return kHeightmapTable; }

// [SECTION] Queries
std::string Scene::resolve(const std::string& relative) const {
    if (relative.empty()) return relative;
    return resolveRelativeTo(path.empty() ? std::string("./scene.json") : path, relative);
}

int Scene::assetIndex(const std::string& name) const {
    if (name.empty()) return assets.empty() ? -1 : 0;
    for (size_t i = 0; i < assets.size(); ++i)
        if (assets[i].name == name) return int(i);
    return -1;
}
const AssetDesc* Scene::findAsset(const std::string& name) const {
    const int i = assetIndex(name);
    return i < 0 ? nullptr : &assets[size_t(i)];
}
AssetDesc* Scene::findAssetMutable(const std::string& name) {
    const int i = assetIndex(name);
    return i < 0 ? nullptr : &assets[size_t(i)];
}
std::vector<std::string> Scene::assetUsers(const std::string& name) const {
    std::vector<std::string> users;
    const bool first = !assets.empty() && assets.front().name == name;
    for (const ScatterLayer& L : layers)
        if (L.asset == name) users.push_back("layer " + L.name);
    for (const Instance& i : instances)
        if (i.asset == name || (i.asset.empty() && first)) users.push_back("rock " + std::to_string(i.id));
    return users;
}

const Camera* Scene::findCamera(const std::string& name) const {
    if (cameras.empty()) return nullptr;
    if (name.empty()) return &cameras.front();
    for (const Camera& c : cameras)
        if (c.name == name) return &c;
    return nullptr;
}

Camera* Scene::findCameraMutable(const std::string& name) { return const_cast<Camera*>(findCamera(name)); }

const ScatterLayer* Scene::findLayer(const std::string& name) const {
    for (const ScatterLayer& l : layers)
        if (l.name == name) return &l;
    return nullptr;
}
ScatterLayer* Scene::findLayer(const std::string& name) { return const_cast<ScatterLayer*>(std::as_const(*this).findLayer(name)); }

int Scene::layerIndex(uint32_t id) const {
    for (size_t i = 0; i < layers.size(); ++i)
        if (layers[i].id == id) return int(i);
    return -1;
}

int Scene::instanceIndex(uint32_t id) const {
    for (size_t i = 0; i < instances.size(); ++i)
        if (instances[i].id == id) return int(i);
    return -1;
}

uint32_t Scene::nextLayerId() const {
    uint32_t m = 0;
    for (const ScatterLayer& L : layers) m = std::max(m, L.id);
    return m + 1;
}

uint32_t Scene::nextInstanceId() const {
    uint32_t m = 0;
    for (const Instance& i : instances) m = std::max(m, i.id);
    return m + 1;
}

std::string Scene::defaultPreset() const {
    return depositTextures.diffuse.empty() ? std::string(kDefaultPreset) : std::string(kScenePreset);
}

// [SECTION] Deposit resolution: the one composition (scene/DepositResolution.h)
std::string presetFor(const Scene& scene, const DepositOverride* block, const DepositOverride* own) {
    std::string name = scene.deposit.preset.empty() ? scene.defaultPreset() : scene.deposit.preset;
    if (block && !block->preset.empty()) name = block->preset;
    if (own && !own->preset.empty()) name = own->preset;
    return name;
}

ResolvedDeposit resolveDeposit(const Scene& scene, const PresetLibrary& lib, const DepositChain& c) {
    ResolvedDeposit r;
    if (c.base && (!c.own || c.own->preset.empty())) {
        r = *c.base;
    } else {
        r.preset = lib.indexOf(presetFor(scene, c.block, c.own));
        if (r.preset >= 0) {
            r.params = lib.presets()[size_t(r.preset)].params;
            if (c.terrain) lib.presets()[size_t(r.preset)].terrain.applyTo(r.params);
        }
        scene.deposit.applyTo(r.params);
        if (c.block) c.block->applyTo(r.params);
    }
    if (c.layerLevel) c.layerLevel(c.context, r.params);
    // The shelter map follows the direction the chain names without the layer's jitter (and
    // without the instance's own keys): the one before the variation.
    glm::vec3 unvaried = r.params.direction;
    if (c.own && c.own->isSet(size_t(depositProperties().indexOf("direction")))) unvaried = c.own->values.direction;
    r.shelterDirection = glm::length(unvaried) > 1e-6f ? glm::normalize(unvaried) : glm::vec3(0, 1, 0);
    // The layer's variation, then the instance's own override: an explicit per-instance value
    // wins over the jitter.
    if (c.draw) applyVariation(r.params, *c.draw);
    if (c.own) c.own->applyTo(r.params);
    if (c.ownLevel) c.ownLevel(c.context, r.params);
    return r;
}

ResolvedDeposit Scene::resolveDeposit(const PresetLibrary& lib, std::initializer_list<const DepositOverride*> chain,
                                      const ScatterLayer* varied, uint32_t id, bool terrain) const {
    const VariationDraw draw = varied ? drawVariation(varied->variation, varied->seed, id) : VariationDraw{};
    return scree::resolveDeposit(*this, lib, {.block = chain.size() > 0 ? *chain.begin() : nullptr, .terrain = terrain,
                                              .draw = varied ? &draw : nullptr, .own = chain.size() > 1 ? *(chain.begin() + 1) : nullptr});
}

ResolvedDeposit Scene::instanceDeposit(const Instance& inst, const PresetLibrary& lib) const {
    return scree::resolveDeposit(*this, lib, {.own = &inst.deposit});
}

ResolvedDeposit Scene::scatteredDeposit(const ScatterInstance& inst, const PresetLibrary& lib) const {
    const ScatterLayer& L = layers[inst.layer];
    const DepositOverride* own = inst.overrideIndex >= 0 ? &L.overrides[size_t(inst.overrideIndex)].deposit : nullptr;
    return resolveDeposit(lib, {&L.deposit, own}, &L, inst.id);
}

ResolvedDeposit Scene::terrainDepositParams(const PresetLibrary& lib) const {
    return scree::resolveDeposit(*this, lib, {.block = &terrainDeposit, .terrain = true});
}

Status Scene::checkPresets(const PresetLibrary& lib) const {
    auto check = [&](const std::string& name, const std::string& where) -> Status {
        if (name.empty() || lib.find(name)) return okStatus();
        return makeError(path + ": " + where + ": unknown preset \"" + name + "\" (known: " + lib.names() + ")");
    };
    if (Status s = check(deposit.preset.empty() ? defaultPreset() : deposit.preset, "$.deposit.preset"); !s) return s;
    if (Status s = check(terrainDeposit.preset, "$.terrain.deposit.preset"); !s) return s;
    for (size_t i = 0; i < instances.size(); ++i)
        if (Status s = check(instances[i].deposit.preset, "$.instances[" + std::to_string(i) + "].deposit.preset"); !s) return s;
    for (size_t l = 0; l < layers.size(); ++l) {
        const std::string lp = "$.layers[" + std::to_string(l) + "]";
        if (Status s = check(layers[l].deposit.preset, lp + ".deposit.preset"); !s) return s;
        for (size_t o = 0; o < layers[l].overrides.size(); ++o)
            if (Status s = check(layers[l].overrides[o].deposit.preset, lp + ".overrides[" + std::to_string(o) + "].deposit.preset"); !s) return s;
    }
    for (size_t t = 0; t < timeline.tracks.size(); ++t)
        for (size_t k = 0; k < timeline.tracks[t].keys.size(); ++k)
            if (const std::string* name = std::get_if<std::string>(&timeline.tracks[t].keys[k].value))
                if (Status s = check(*name, "$.timeline.tracks[" + std::to_string(t) + "].keys[" + std::to_string(k) + "].value"); !s) return s;
    return okStatus();
}

glm::mat4 instanceMatrix(const Instance& inst, const Heightfield* terrain) {
    glm::vec3 p = inst.position;
    if (inst.anchor == Anchor::Terrain && terrain) p.y += terrain->height(p.x, p.z);
    glm::mat4 m = glm::translate(glm::mat4(1.f), p);
    m = glm::rotate(m, glm::radians(inst.rotation.z), glm::vec3(0, 0, 1));
    m = glm::rotate(m, glm::radians(inst.rotation.y), glm::vec3(0, 1, 0));
    m = glm::rotate(m, glm::radians(inst.rotation.x), glm::vec3(1, 0, 0));
    return glm::scale(m, inst.scale);
}

// [SECTION] Reading
namespace {

void readDepositBlock(JsonObject& parent, const char* key, DepositOverride& out, JsonErrors& errs) {
    if (auto o = parent.object(key)) readDepositOverride(*o, out, errs);
}

void readTextures(JsonObject& o, SurfaceTextures& t) {
    readProperties(o, kTextureTable, &t);
    o.finish();
}

void readLayer(JsonObject& o, ScatterLayer& L, JsonErrors& errs) {
    if (o.has("density") && o.has("count")) errs.fail(o.pathOf("count"), "give either \"count\" or \"density\", not both");
    readProperties(o, layerProperties(), &L);
    readDepositBlock(o, "deposit", L.deposit, errs);
    if (auto v = o.object("variation")) readDepositVariation(*v, L.variation);
    if (const Json* arr = o.array("overrides")) {
        if (arr->size() > kMaxLayerOverrides)
            errs.fail(o.pathOf("overrides"), std::to_string(arr->size()) + " overrides, over the limit of " + std::to_string(kMaxLayerOverrides));
        std::set<uint32_t> ids;
        for (size_t i = 0; i < arr->size() && !errs.failed(); ++i) {
            std::string op = o.pathOf("overrides") + "[" + std::to_string(i) + "]";
            JsonObject v((*arr)[i], op, errs);
            if (!v.valid()) break;
            InstanceOverride ov;
            readProperties(v, overrideProperties(), &ov);
            if (!errs.failed() && !ids.insert(ov.id).second) errs.fail(op + ".id", "duplicate id " + std::to_string(ov.id));
            readDepositBlock(v, "deposit", ov.deposit, errs);
            v.finish();
            L.overrides.push_back(ov);
        }
    }
    o.finish();
}

}  // namespace

Result<Scene> parseScene(const std::string& text, const std::string& path) {
    Result<Json> parsed = parseJsonStrict(text, path);
    if (!parsed) return parsed.takeError();
    const Json& doc = *parsed;
    JsonErrors errs{path, {}};
    JsonObject root(doc, "$", errs);
    if (!root.valid()) return makeError(errs.message());

    Result<int> version = readDocumentHeader(root, errs, kSceneFormat, kSceneVersion, "scene");
    if (!version) return version.takeError();
    Scene s;
    s.path = path;
    s.version = *version;

    readDepositBlock(root, "deposit", s.deposit, errs);

    if (root.has("terrain")) {
        if (auto t = root.object("terrain")) {
            readProperties(*t, terrainProperties(), &s.terrain);
            if (auto e = t->object("erosion")) {
                readProperties(*e, erosionProperties(), &s.terrain.erosion);
                e->finish();
            }
            if (auto hm = t->object("heightmap")) {
                readProperties(*hm, kHeightmapTable, &s);
                hm->finish();
                if (!errs.failed() && s.heightmapImport.maxHeight <= s.heightmapImport.minHeight)
                    errs.fail(hm->pathOf("max_height"), "must be above min_height");
                for (const char* k : {"size", "resolution"})
                    if (!errs.failed() && t->has(k)) errs.fail(t->pathOf(k), "comes from the heightmap; remove it or the heightmap");
            }
            if (auto tx = t->object("textures")) readTextures(*tx, s.terrainTextures);
            readDepositBlock(*t, "deposit", s.terrainDeposit, errs);
            t->finish();
        }
    } else {
        s.hasTerrain = false;
    }

    // Version 7 lists its assets; earlier versions have one "asset" block (still read, any version).
    s.assets.clear();
    auto readAsset = [&](JsonObject& a) {
        AssetDesc d;
        readProperties(a, kAssetTable, &d);
        if (auto t = a.object("textures", true)) readTextures(*t, d.textures);
        a.finish();
        if (errs.failed()) return;
        if (d.name.empty() || d.name.find('/') != std::string::npos) errs.fail(a.pathOf("name"), "an asset's name must be non-empty, without '/'");
        else if (s.findAsset(d.name)) errs.fail(a.pathOf("name"), "duplicate asset name \"" + d.name + "\"");
        s.assets.push_back(std::move(d));
    };
    if (root.has("assets") && root.has("asset")) errs.fail("$.asset", "both \"asset\" and \"assets\": keep one (\"assets\" since version 7)");
    if (root.has("assets")) {
        if (const Json* arr = root.array("assets")) {
            if (arr->empty()) errs.fail("$.assets", "needs at least one asset");
            if (arr->size() > kMaxSceneAssets)
                errs.fail("$.assets", std::to_string(arr->size()) + " assets, over the limit of " + std::to_string(kMaxSceneAssets));
            for (size_t i = 0; i < arr->size() && !errs.failed(); ++i) {
                JsonObject o((*arr)[i], "$.assets[" + std::to_string(i) + "]", errs);
                if (!o.valid()) break;
                readAsset(o);
            }
        }
    } else if (auto a = root.object("asset", true)) {
        readAsset(*a);
    }
    // Required up to version 2; since version 3 an optional legacy block (the "scene" preset).
    if (auto t = root.object("deposit_textures", s.version < 3)) {
        readProperties(*t, kLegacyTable, &s.depositTextures);
        t->finish();
    }

    if (const Json* arr = root.array("instances")) {
        if (arr->size() > kMaxSceneInstances)
            errs.fail("$.instances", std::to_string(arr->size()) + " instances, over the limit of " + std::to_string(kMaxSceneInstances));
        std::set<uint32_t> ids;
        for (size_t i = 0; i < arr->size() && !errs.failed(); ++i) {
            std::string ip = "$.instances[" + std::to_string(i) + "]";
            JsonObject o((*arr)[i], ip, errs);
            if (!o.valid()) break;
            Instance inst;
            readProperties(o, kInstanceTable, &inst);
            if (!errs.failed() && !ids.insert(inst.id).second) errs.fail(ip + ".id", "duplicate id " + std::to_string(inst.id));
            readDepositBlock(o, "deposit", inst.deposit, errs);
            o.finish();
            if (!errs.failed() && !inst.asset.empty() && !s.findAsset(inst.asset))
                errs.fail(ip + ".asset", "no asset named \"" + inst.asset + "\"");
            s.instances.push_back(inst);
        }
    }

    if (const Json* arr = root.array("layers")) {
        if (arr->size() > kMaxScatterLayers)
            errs.fail("$.layers", std::to_string(arr->size()) + " layers, over the limit of " + std::to_string(kMaxScatterLayers));
        std::set<std::string> names;
        std::set<uint32_t> ids;
        for (size_t i = 0; i < arr->size() && !errs.failed(); ++i) {
            std::string lp = "$.layers[" + std::to_string(i) + "]";
            JsonObject o((*arr)[i], lp, errs);
            if (!o.valid()) break;
            ScatterLayer L;
            // Scenes up to version 3 were laid out by the sweep generator (their overrides name its
            // candidates); a version 4 layer that does not say uses the parallel tiles.
            L.poisson = s.version < 4 ? PoissonMode::Sweep : PoissonMode::Tiles;
            L.id = 0;
            readLayer(o, L, errs);
            if (!errs.failed() && L.name.empty()) errs.fail(lp + ".name", "must not be empty");
            if (!errs.failed() && !names.insert(L.name).second) errs.fail(lp + ".name", "duplicate layer name \"" + L.name + "\"");
            if (!errs.failed() && L.id != 0 && !ids.insert(L.id).second) errs.fail(lp + ".id", "duplicate id " + std::to_string(L.id));
            if (!errs.failed() && !s.findAsset(L.asset)) errs.fail(lp + ".asset", "no asset named \"" + L.asset + "\"");
            s.layers.push_back(std::move(L));
        }
        if (!errs.failed() && !s.layers.empty() && !s.hasTerrain) errs.fail("$.layers", "scatter layers need a terrain");
        // Layers without an id (older files, or written by hand) get the next free ones, in order.
        uint32_t next = 1;
        for (const ScatterLayer& L : s.layers) next = std::max(next, L.id + 1);
        for (ScatterLayer& L : s.layers)
            if (L.id == 0) L.id = next++;
    }

    if (auto o = root.object("sun")) {
        readProperties(*o, kSunTable, &s.sun);
        o->finish();
    }
    if (auto o = root.object("sky")) {
        readProperties(*o, kSkyTable, &s.sky);
        o->finish();
    }
    if (const Json* arr = root.array("cameras")) {
        std::set<std::string> names;
        for (size_t i = 0; i < arr->size() && !errs.failed(); ++i) {
            std::string cp = "$.cameras[" + std::to_string(i) + "]";
            JsonObject o((*arr)[i], cp, errs);
            if (!o.valid()) break;
            Camera c;
            readProperties(o, kCameraTable, &c);
            o.finish();
            if (errs.failed()) break;
            if (!names.insert(c.name).second) errs.fail(cp + ".name", "duplicate camera name \"" + c.name + "\"");
            else if (c.farPlane <= c.nearPlane) errs.fail(cp + ".far", "far must be greater than near");
            else if (glm::length(c.target - c.position) < 1e-6f) errs.fail(cp + ".target", "target equals position");
            s.cameras.push_back(c);
        }
    }
    if (auto o = root.object("render")) {
        readProperties(*o, kRenderTable, &s.render);
        o->finish();
    }
    if (s.cameras.empty() && !errs.failed()) s.cameras.push_back(Camera{});
    if (!errs.failed()) readTimeline(root, s, errs);  // its targets name the layers, instances and cameras above
    root.consume("format");
    root.finish();
    if (errs.failed()) return makeError(errs.message());
    return s;
}

Result<Scene> loadScene(const std::string& path) {
    Result<std::string> text = readTextFile(path, kMaxSceneFileBytes);
    if (!text) return text.takeError();
    return parseScene(*text, path);
}

// [SECTION] Writing
namespace {
OrderedJson tableJson(const PropertyTable& t, const void* object, uint64_t mask = ~0ull) {
    OrderedJson j = OrderedJson::object();
    writeProperties(j, t, object, mask);
    return j;
}
uint64_t without(const PropertyTable& t, std::initializer_list<const char*> names) {
    uint64_t m = ~0ull;
    for (const char* n : names) m &= ~(1ull << t.indexOf(n));
    return m;
}
}  // namespace

std::string serializeScene(const Scene& s) {
    OrderedJson j;
    j["format"] = kSceneFormat;
    j["version"] = kSceneVersion;
    if (s.hasTerrain) {
        const bool imported = !s.terrainHeightmap.empty();
        OrderedJson tj = tableJson(terrainProperties(), &s.terrain,
                                   imported ? without(terrainProperties(), {"size", "resolution"}) : ~0ull);
        if (imported) tj["heightmap"] = tableJson(kHeightmapTable, &s);
        // Written when set, even switched off: its settings are kept.
        if (!(s.terrain.erosion == ErosionDesc{})) tj["erosion"] = tableJson(erosionProperties(), &s.terrain.erosion);
        if (!s.terrainTextures.diffuse.empty()) tj["textures"] = tableJson(kTextureTable, &s.terrainTextures);
        if (!s.terrainDeposit.empty()) tj["deposit"] = writeDepositOverride(s.terrainDeposit);
        j["terrain"] = tj;
    }
    OrderedJson assets = OrderedJson::array();
    for (const AssetDesc& a : s.assets) {
        OrderedJson aj = tableJson(kAssetTable, &a);
        aj["textures"] = tableJson(kTextureTable, &a.textures);
        assets.push_back(aj);
    }
    j["assets"] = assets;
    if (!s.depositTextures.diffuse.empty()) j["deposit_textures"] = tableJson(kLegacyTable, &s.depositTextures);
    j["deposit"] = writeDepositOverride(s.deposit);
    OrderedJson insts = OrderedJson::array();
    for (const Instance& i : s.instances) {
        OrderedJson ij = tableJson(kInstanceTable, &i);
        if (!i.deposit.empty()) ij["deposit"] = writeDepositOverride(i.deposit);
        insts.push_back(ij);
    }
    j["instances"] = insts;
    if (!s.layers.empty()) {
        OrderedJson layers = OrderedJson::array();
        const PropertyTable& lt = layerProperties();
        for (const ScatterLayer& L : s.layers) {
            OrderedJson lj = tableJson(lt, &L, L.count >= 0 ? without(lt, {"density"}) : without(lt, {"count"}));
            if (!L.deposit.empty()) lj["deposit"] = writeDepositOverride(L.deposit);
            if (L.variation.any()) lj["variation"] = writeDepositVariation(L.variation);
            if (!L.overrides.empty()) {
                OrderedJson ovs = OrderedJson::array();
                for (const InstanceOverride& o : L.overrides) {
                    OrderedJson oj = tableJson(overrideProperties(), &o);
                    if (!o.deposit.empty()) oj["deposit"] = writeDepositOverride(o.deposit);
                    ovs.push_back(oj);
                }
                lj["overrides"] = ovs;
            }
            layers.push_back(lj);
        }
        j["layers"] = layers;
    }
    j["sun"] = tableJson(kSunTable, &s.sun);
    j["sky"] = tableJson(kSkyTable, &s.sky);
    OrderedJson cams = OrderedJson::array();
    for (const Camera& c : s.cameras) cams.push_back(tableJson(kCameraTable, &c));
    j["cameras"] = cams;
    j["render"] = tableJson(kRenderTable, &s.render);
    if (!(s.timeline == Timeline{})) j["timeline"] = writeTimeline(s.timeline, s);
    return j.dump(2) + "\n";
}

Status saveScene(const Scene& scene, const std::string& path) {
    // "Save as" into another folder: rebase every relative path so it still names the same file.
    namespace fs = std::filesystem;
    fs::path from = fs::absolute(fs::path(scene.path.empty() ? "./scene.json" : scene.path)).parent_path();
    fs::path to = fs::absolute(fs::path(path)).parent_path();
    if (from.lexically_normal() == to.lexically_normal()) return writeFileAtomic(path, serializeScene(scene));
    Scene copy = scene;
    auto rebase = [&](std::string& p) {
        if (p.empty() || fs::path(p).is_absolute()) return;
        p = (from / p).lexically_normal().lexically_proximate(to).string();
    };
    // Every Path property of the tables that hold files.
    auto rebaseAll = [&](const PropertyTable& t, void* object) {
        for (const Property& p : t.properties)
            if (p.type == PropType::Path) rebase(*static_cast<std::string*>(p.field(object)));
    };
    for (AssetDesc& a : copy.assets) {
        rebaseAll(kTextureTable, &a.textures);
        rebaseAll(kAssetTable, &a);
    }
    rebaseAll(kTextureTable, &copy.terrainTextures);
    rebaseAll(kLegacyTable, &copy.depositTextures);
    rebaseAll(kHeightmapTable, &copy);
    for (ScatterLayer& L : copy.layers) rebaseAll(layerProperties(), &L);
    for (Track& t : copy.timeline.tracks) rebaseAll(spreadProperties(), &t.spread);
    return writeFileAtomic(path, serializeScene(copy));
}

}  // namespace scree
