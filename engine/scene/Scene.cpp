#include "scene/Scene.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <glm/geometric.hpp>
#include <set>

#include "core/FileIO.h"

namespace scree {

std::string Scene::resolve(const std::string& relative) const {
    if (relative.empty()) return relative;
    return resolveRelativeTo(path.empty() ? std::string("./scene.json") : path, relative);
}

const Camera* Scene::findCamera(const std::string& name) const {
    if (cameras.empty()) return nullptr;
    if (name.empty()) return &cameras.front();
    for (const Camera& c : cameras)
        if (c.name == name) return &c;
    return nullptr;
}

std::string Scene::defaultPreset() const {
    return depositTextures.diffuse.empty() ? std::string(kDefaultPreset) : std::string(kScenePreset);
}

ResolvedDeposit Scene::resolveDeposit(const PresetLibrary& lib, std::initializer_list<const DepositOverride*> chain,
                                      const ScatterLayer* varied, uint32_t id, bool terrain) const {
    std::string name = deposit.preset.empty() ? defaultPreset() : deposit.preset;
    for (const DepositOverride* o : chain)
        if (o && !o->preset.empty()) name = o->preset;
    ResolvedDeposit r;
    r.preset = lib.indexOf(name);
    if (r.preset >= 0) {
        r.params = lib.presets()[size_t(r.preset)].params;
        if (terrain) lib.presets()[size_t(r.preset)].terrain.applyTo(r.params);
    }
    deposit.applyTo(r.params);
    // The layer's override, then its variation, then the instance's own override: an explicit
    // per-instance value wins over the jitter.
    size_t k = 0;
    for (const DepositOverride* o : chain) {
        if (o) o->applyTo(r.params);
        if (++k == 1 && varied) varied->variation.apply(r.params, varied->seed, id);
    }
    return r;
}

ResolvedDeposit Scene::instanceDeposit(const Instance& inst, const PresetLibrary& lib) const {
    return resolveDeposit(lib, {&inst.deposit});
}

ResolvedDeposit Scene::scatteredDeposit(const ScatterInstance& inst, const PresetLibrary& lib) const {
    const ScatterLayer& L = layers[inst.layer];
    const DepositOverride* own = inst.overrideIndex >= 0 ? &L.overrides[size_t(inst.overrideIndex)].deposit : nullptr;
    return resolveDeposit(lib, {&L.deposit, own}, &L, inst.id);
}

ResolvedDeposit Scene::terrainDepositParams(const PresetLibrary& lib) const {
    return resolveDeposit(lib, {&terrainDeposit}, nullptr, 0, true);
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
    return okStatus();
}

ScatterLayer* Scene::findLayer(const std::string& name) {
    for (ScatterLayer& l : layers)
        if (l.name == name) return &l;
    return nullptr;
}

namespace {

constexpr float kBig = 1e6f;

void readDepositOverride(JsonObject& parent, const char* key, DepositOverride& out, JsonErrors& errs) {
    if (auto o = parent.object(key)) readDepositOverride(*o, out, errs);
}

bool checkDirection(JsonErrors& errs, const std::string& path, const glm::vec3& d) {
    if (glm::length(d) < 1e-6f) {
        errs.fail(path, "direction must not be the zero vector");
        return false;
    }
    return true;
}

// A required path: present, a string, not empty.
void readPath(JsonObject& o, const char* key, std::string& out, JsonErrors& errs) {
    if (o.string(key, out, true) && out.empty()) errs.fail(o.pathOf(key), "path must not be empty");
}

void readTextures(JsonObject& o, SurfaceTextures& t, JsonErrors& errs) {
    readPath(o, "diffuse", t.diffuse, errs);
    readPath(o, "specular", t.specular, errs);
    readPath(o, "normal", t.normal, errs);
    readPath(o, "cavity", t.cavity, errs);
    readPath(o, "detail_diffuse", t.detailDiffuse, errs);
    readPath(o, "detail_normal", t.detailNormal, errs);
    if (o.has("diffuse_specular")) readPath(o, "diffuse_specular", t.diffuseSpecular, errs);
    if (o.has("normal_cavity")) readPath(o, "normal_cavity", t.normalCavity, errs);
    if (o.has("detail_packed")) readPath(o, "detail_packed", t.detailPacked, errs);
    o.finish();
}

void readRange(JsonObject& o, const char* key, glm::vec2& out, float lo, float hi, JsonErrors& errs) {
    if (o.vec2(key, out, lo, hi) && out.x > out.y) errs.fail(o.pathOf(key), "minimum is above maximum");
}

void readLayer(JsonObject& o, ScatterLayer& L, JsonErrors& errs) {
    o.string("name", L.name, true);
    o.string("asset", L.asset);
    o.uinteger("seed", L.seed);
    if (o.has("density") && o.has("count")) errs.fail(o.pathOf("count"), "give either \"count\" or \"density\", not both");
    o.number("density", L.density, 0.f, 1e6f);
    o.integer("count", L.count, 0, int(kMaxScatterInstances));
    if (o.has("density_mask")) readPath(o, "density_mask", L.densityMask, errs);
    o.number("spacing", L.spacing, 1e-3f, 1e4f);
    readRange(o, "slope", L.slope, 0.f, 90.f, errs);
    readRange(o, "altitude", L.altitude, -1e6f, 1e6f, errs);
    readRange(o, "scale", L.scale, 1e-3f, 1e3f, errs);
    o.scalarOrVec3("scale_jitter", L.scaleJitter, 0.f, 0.95f);
    o.number("align", L.align, 0.f, 1.f);
    std::string rot = "yaw";
    if (o.string("rotation", rot)) {
        if (rot == "yaw") L.rotation = RotationMode::Yaw;
        else if (rot == "random") L.rotation = RotationMode::Random;
        else errs.fail(o.pathOf("rotation"), "expected \"yaw\" or \"random\", got \"" + rot.substr(0, 64) + "\"");
    }
    o.number("sink", L.sink, 0.f, 1.f);
    o.boolean("avoid_overlap", L.avoidOverlap);
    readDepositOverride(o, "deposit", L.deposit, errs);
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
            v.uinteger("id", ov.id, true);
            if (!errs.failed() && !ids.insert(ov.id).second) errs.fail(op + ".id", "duplicate id " + std::to_string(ov.id));
            v.boolean("deleted", ov.deleted);
            glm::vec3 t;
            if (v.vec3("position", t, -kBig, kBig)) ov.position = t;
            if (v.vec3("rotation", t, -36000.f, 36000.f)) ov.rotation = t;
            if (v.scalarOrVec3("scale", t, 1e-4f, 1e4f)) ov.scale = t;
            readDepositOverride(v, "deposit", ov.deposit, errs);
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

    readDepositOverride(root, "deposit", s.deposit, errs);

    if (root.has("terrain")) {
        if (auto t = root.object("terrain")) {
            TerrainDesc& td = s.terrain;
            t->number("size", td.size, 1.f, 100000.f);
            t->integer("resolution", td.resolution, 2, kMaxTerrainResolution);
            t->number("height", td.height, 0.f, 10000.f);
            t->uinteger("seed", td.seed);
            t->integer("octaves", td.octaves, 1, 16);
            t->number("frequency", td.frequency, 1e-6f, 100.f);
            t->number("ridged", td.ridged, 0.f, 1.f);
            t->number("warp", td.warp, 0.f, 10000.f);
            t->number("texture_tiling", td.textureTiling, 1e-4f, 1000.f);
            if (auto e = t->object("erosion")) {
                ErosionDesc& ed = td.erosion;
                e->integer("droplets", ed.droplets, 0, 20000000);
                e->integer("max_steps", ed.maxSteps, 1, 4096);
                e->number("inertia", ed.inertia, 0.f, 1.f);
                e->number("capacity", ed.capacity, 0.f, 1000.f);
                e->number("min_slope", ed.minSlope, 0.f, 10.f);
                e->number("erode_rate", ed.erodeRate, 0.f, 1.f);
                e->number("deposit_rate", ed.depositRate, 0.f, 1.f);
                e->number("evaporation", ed.evaporation, 0.f, 1.f);
                e->number("gravity", ed.gravity, 0.f, 1000.f);
                e->integer("radius", ed.radius, 1, 16);
                e->integer("thermal_iterations", ed.thermalIterations, 0, 10000);
                e->number("talus", ed.talusDegrees, 0.f, 89.f);
                e->number("thermal_rate", ed.thermalRate, 0.f, 1.f);
                e->uinteger("seed", ed.seed);
                e->finish();
            }
            if (auto hm = t->object("heightmap")) {
                readPath(*hm, "path", s.terrainHeightmap, errs);
                HeightmapImport& hi = s.heightmapImport;
                hm->number("metres_per_pixel", hi.metresPerPixel, 1e-4f, 1e5f, true);
                hm->number("min_height", hi.minHeight, -1e5f, 1e5f, true);
                hm->number("max_height", hi.maxHeight, -1e5f, 1e5f, true);
                hm->finish();
                if (!errs.failed() && hi.maxHeight <= hi.minHeight) errs.fail(hm->pathOf("max_height"), "must be above min_height");
                for (const char* k : {"size", "resolution"})
                    if (!errs.failed() && t->has(k))
                        errs.fail(t->pathOf(k), "comes from the heightmap; remove it or the heightmap");
            }
            if (auto tx = t->object("textures")) readTextures(*tx, s.terrainTextures, errs);
            readDepositOverride(*t, "deposit", s.terrainDeposit, errs);
            t->finish();
        }
    } else {
        s.hasTerrain = false;
    }

    if (auto a = root.object("asset", true)) {
        a->string("name", s.asset.name);
        readPath(*a, "mesh", s.asset.mesh, errs);
        a->integer("subdivision", s.asset.subdivision, 0, 6);
        if (auto t = a->object("textures", true)) readTextures(*t, s.asset.textures, errs);
        a->finish();
    }
    // Required up to version 2; since version 3 an optional legacy block (the "scene" preset).
    if (auto t = root.object("deposit_textures", s.version < 3)) {
        readPath(*t, "diffuse", s.depositTextures.diffuse, errs);
        readPath(*t, "normal", s.depositTextures.normal, errs);
        readPath(*t, "specular", s.depositTextures.specular, errs);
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
            o.uinteger("id", inst.id, true);
            if (!errs.failed() && !ids.insert(inst.id).second) errs.fail(ip + ".id", "duplicate id " + std::to_string(inst.id));
            o.vec3("position", inst.position, -kBig, kBig, true);
            o.vec3("rotation", inst.rotation, -36000.f, 36000.f);
            o.scalarOrVec3("scale", inst.scale, 1e-4f, 1e4f);
            std::string anchor = "world";
            if (o.string("anchor", anchor)) {
                if (anchor == "terrain") inst.anchor = Anchor::Terrain;
                else if (anchor != "world") errs.fail(ip + ".anchor", "expected \"world\" or \"terrain\", got \"" + anchor + "\"");
            }
            readDepositOverride(o, "deposit", inst.deposit, errs);
            o.finish();
            s.instances.push_back(inst);
        }
    }

    if (const Json* arr = root.array("layers")) {
        if (arr->size() > kMaxScatterLayers)
            errs.fail("$.layers", std::to_string(arr->size()) + " layers, over the limit of " + std::to_string(kMaxScatterLayers));
        std::set<std::string> names;
        for (size_t i = 0; i < arr->size() && !errs.failed(); ++i) {
            std::string lp = "$.layers[" + std::to_string(i) + "]";
            JsonObject o((*arr)[i], lp, errs);
            if (!o.valid()) break;
            ScatterLayer L;
            readLayer(o, L, errs);
            if (!errs.failed() && L.name.empty()) errs.fail(lp + ".name", "must not be empty");
            if (!errs.failed() && !names.insert(L.name).second) errs.fail(lp + ".name", "duplicate layer name \"" + L.name + "\"");
            if (!errs.failed() && L.asset != s.asset.name)
                errs.fail(lp + ".asset", "no asset named \"" + L.asset + "\" (this scene has \"" + s.asset.name + "\")");
            s.layers.push_back(std::move(L));
        }
        if (!errs.failed() && !s.layers.empty() && !s.hasTerrain) errs.fail("$.layers", "scatter layers need a terrain");
    }

    if (auto o = root.object("sun")) {
        o->vec3("direction", s.sun.direction, -1.f, 1.f);
        o->vec3("color", s.sun.color, 0.f, 1000.f);
        o->number("intensity", s.sun.intensity, 0.f, 1e5f);
        o->finish();
        if (!errs.failed()) checkDirection(errs, "$.sun.direction", s.sun.direction);
    }
    if (auto o = root.object("sky")) {
        o->vec3("color", s.sky.color, 0.f, 1000.f);
        o->vec3("ground_color", s.sky.groundColor, 0.f, 1000.f);
        o->number("intensity", s.sky.intensity, 0.f, 1e5f);
        o->vec3("background", s.sky.background, 0.f, 1000.f);
        o->finish();
    }
    if (const Json* arr = root.array("cameras")) {
        std::set<std::string> names;
        for (size_t i = 0; i < arr->size() && !errs.failed(); ++i) {
            std::string cp = "$.cameras[" + std::to_string(i) + "]";
            JsonObject o((*arr)[i], cp, errs);
            if (!o.valid()) break;
            Camera c;
            o.string("name", c.name, true);
            o.vec3("position", c.position, -kBig, kBig, true);
            o.vec3("target", c.target, -kBig, kBig, true);
            o.number("fov", c.fov, 1.f, 170.f);
            o.number("near", c.nearPlane, 1e-4f, 1e5f);
            o.number("far", c.farPlane, 1e-3f, 1e7f);
            o.finish();
            if (errs.failed()) break;
            if (!names.insert(c.name).second) errs.fail(cp + ".name", "duplicate camera name \"" + c.name + "\"");
            else if (c.farPlane <= c.nearPlane) errs.fail(cp + ".far", "far must be greater than near");
            else if (glm::length(c.target - c.position) < 1e-6f) errs.fail(cp + ".target", "target equals position");
            s.cameras.push_back(c);
        }
    }
    if (auto o = root.object("render")) {
        o->integer("width", s.render.width, 1, kMaxRenderDimension);
        o->integer("height", s.render.height, 1, kMaxRenderDimension);
        o->integer("samples", s.render.samples, 1, 16);
        o->number("exposure", s.render.exposure, 0.f, 1e4f);
        std::string tm = "aces";
        if (o->string("tonemap", tm)) {
            if (tm == "aces") s.render.tonemap = Tonemap::Aces;
            else if (tm == "none") s.render.tonemap = Tonemap::None;
            else errs.fail("$.render.tonemap", "expected \"aces\" or \"none\", got \"" + tm + "\"");
        }
        o->finish();
    }
    root.consume("format");
    root.finish();
    if (errs.failed()) return makeError(errs.message());
    if (s.cameras.empty()) s.cameras.push_back(Camera{});
    return s;
}

Result<Scene> loadScene(const std::string& path) {
    Result<std::string> text = readTextFile(path, kMaxSceneFileBytes);
    if (!text) return text.takeError();
    return parseScene(*text, path);
}

namespace {
OrderedJson vec(const glm::vec3& v) { return OrderedJson::array({v.x, v.y, v.z}); }
OrderedJson texturesJson(const SurfaceTextures& x) {
    OrderedJson j = {{"diffuse", x.diffuse}, {"specular", x.specular}, {"normal", x.normal},
                     {"cavity", x.cavity}, {"detail_diffuse", x.detailDiffuse}, {"detail_normal", x.detailNormal}};
    if (!x.diffuseSpecular.empty()) j["diffuse_specular"] = x.diffuseSpecular;
    if (!x.normalCavity.empty()) j["normal_cavity"] = x.normalCavity;
    if (!x.detailPacked.empty()) j["detail_packed"] = x.detailPacked;
    return j;
}
}  // namespace

std::string serializeScene(const Scene& s) {
    OrderedJson j;
    j["format"] = kSceneFormat;
    j["version"] = kSceneVersion;
    if (s.hasTerrain) {
        const TerrainDesc& t = s.terrain;
        OrderedJson tj = {{"size", t.size}, {"resolution", t.resolution}, {"height", t.height},
                          {"seed", t.seed}, {"octaves", t.octaves}, {"frequency", t.frequency},
                          {"ridged", t.ridged}, {"warp", t.warp}, {"texture_tiling", t.textureTiling}};
        if (!s.terrainHeightmap.empty()) {
            tj.erase("size");
            tj.erase("resolution");
            tj["heightmap"] = {{"path", s.terrainHeightmap}, {"metres_per_pixel", s.heightmapImport.metresPerPixel},
                               {"min_height", s.heightmapImport.minHeight}, {"max_height", s.heightmapImport.maxHeight}};
        }
        const ErosionDesc& e = t.erosion;
        if (!(e == ErosionDesc{}))  // written when set, even switched off: its settings are kept
            tj["erosion"] = {{"droplets", e.droplets}, {"max_steps", e.maxSteps}, {"inertia", e.inertia},
                             {"capacity", e.capacity}, {"min_slope", e.minSlope}, {"erode_rate", e.erodeRate},
                             {"deposit_rate", e.depositRate}, {"evaporation", e.evaporation}, {"gravity", e.gravity},
                             {"radius", e.radius}, {"thermal_iterations", e.thermalIterations},
                             {"talus", e.talusDegrees}, {"thermal_rate", e.thermalRate}, {"seed", e.seed}};
        if (!s.terrainTextures.diffuse.empty()) tj["textures"] = texturesJson(s.terrainTextures);
        if (!s.terrainDeposit.empty()) tj["deposit"] = writeDepositOverride(s.terrainDeposit);
        j["terrain"] = tj;
    }
    j["asset"] = {{"name", s.asset.name}, {"mesh", s.asset.mesh}, {"subdivision", s.asset.subdivision},
                  {"textures", texturesJson(s.asset.textures)}};
    if (!s.depositTextures.diffuse.empty())
        j["deposit_textures"] = {{"diffuse", s.depositTextures.diffuse}, {"normal", s.depositTextures.normal},
                                 {"specular", s.depositTextures.specular}};
    j["deposit"] = writeDepositOverride(s.deposit);
    OrderedJson insts = OrderedJson::array();
    for (const Instance& i : s.instances) {
        OrderedJson ij = {{"id", i.id}, {"position", vec(i.position)}, {"rotation", vec(i.rotation)}};
        if (i.scale.x == i.scale.y && i.scale.y == i.scale.z) ij["scale"] = i.scale.x;
        else ij["scale"] = vec(i.scale);
        if (i.anchor == Anchor::Terrain) ij["anchor"] = "terrain";
        if (!i.deposit.empty()) ij["deposit"] = writeDepositOverride(i.deposit);
        insts.push_back(ij);
    }
    j["instances"] = insts;
    if (!s.layers.empty()) {
        OrderedJson layers = OrderedJson::array();
        for (const ScatterLayer& L : s.layers) {
            OrderedJson lj = {{"name", L.name}, {"asset", L.asset}, {"seed", L.seed}};
            if (L.count >= 0) lj["count"] = L.count;
            else lj["density"] = L.density;
            if (!L.densityMask.empty()) lj["density_mask"] = L.densityMask;
            lj["spacing"] = L.spacing;
            lj["slope"] = {L.slope.x, L.slope.y};
            lj["altitude"] = {L.altitude.x, L.altitude.y};
            lj["scale"] = {L.scale.x, L.scale.y};
            lj["scale_jitter"] = vec(L.scaleJitter);
            lj["align"] = L.align;
            lj["rotation"] = L.rotation == RotationMode::Random ? "random" : "yaw";
            lj["sink"] = L.sink;
            lj["avoid_overlap"] = L.avoidOverlap;
            if (!L.deposit.empty()) lj["deposit"] = writeDepositOverride(L.deposit);
            if (L.variation.any()) lj["variation"] = writeDepositVariation(L.variation);
            if (!L.overrides.empty()) {
                OrderedJson ovs = OrderedJson::array();
                for (const InstanceOverride& o : L.overrides) {
                    OrderedJson oj = {{"id", o.id}};
                    if (o.deleted) oj["deleted"] = true;
                    if (o.position) oj["position"] = vec(*o.position);
                    if (o.rotation) oj["rotation"] = vec(*o.rotation);
                    if (o.scale) oj["scale"] = vec(*o.scale);
                    if (!o.deposit.empty()) oj["deposit"] = writeDepositOverride(o.deposit);
                    ovs.push_back(oj);
                }
                lj["overrides"] = ovs;
            }
            layers.push_back(lj);
        }
        j["layers"] = layers;
    }
    j["sun"] = {{"direction", vec(s.sun.direction)}, {"color", vec(s.sun.color)}, {"intensity", s.sun.intensity}};
    j["sky"] = {{"color", vec(s.sky.color)}, {"ground_color", vec(s.sky.groundColor)}, {"intensity", s.sky.intensity},
                {"background", vec(s.sky.background)}};
    OrderedJson cams = OrderedJson::array();
    for (const Camera& c : s.cameras)
        cams.push_back({{"name", c.name}, {"position", vec(c.position)}, {"target", vec(c.target)}, {"fov", c.fov},
                        {"near", c.nearPlane}, {"far", c.farPlane}});
    j["cameras"] = cams;
    j["render"] = {{"width", s.render.width}, {"height", s.render.height}, {"samples", s.render.samples},
                   {"exposure", s.render.exposure},
                   {"tonemap", s.render.tonemap == Tonemap::Aces ? "aces" : "none"}};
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
    SurfaceTextures& t = copy.asset.textures;
    SurfaceTextures& g = copy.terrainTextures;
    for (SurfaceTextures* x : {&t, &g})
        for (std::string* p : {&x->diffuse, &x->specular, &x->normal, &x->cavity, &x->detailDiffuse, &x->detailNormal,
                               &x->diffuseSpecular, &x->normalCavity, &x->detailPacked})
            rebase(*p);
    for (std::string* p : {&copy.asset.mesh, &copy.depositTextures.diffuse, &copy.depositTextures.normal, &copy.depositTextures.specular})
        rebase(*p);
    for (ScatterLayer& L : copy.layers) rebase(L.densityMask);
    rebase(copy.terrainHeightmap);
    return writeFileAtomic(path, serializeScene(copy));
}

}  // namespace scree
