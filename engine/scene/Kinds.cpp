// The object kinds, one descriptor each (scene/Kinds.h). Everything a kind needs that is not a
// property table row lives here: where its blocks' values are in the document, whether it exists,
// its own rules for values, its scopes and its names.
#include "scene/Kinds.h"

#include <array>

#include "scene/Address.h"
#include "scene/Scene.h"

namespace scree {

namespace {
constexpr std::array<const char*, 7> kBlockNames = {"", "deposit", "variation", "erosion", "heightmap", "textures", "terrain"};

std::string clipName(const std::string& s) {
    std::string t = s.substr(0, 120);
    for (char& c : t)
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
    return t;
}

// [SECTION] Existence
Status always(const Address&, const Scene&, const PresetLibrary*) { return okStatus(); }
Status terrainExists(const Address& a, const Scene& s, const PresetLibrary*) {
    return s.hasTerrain ? okStatus() : makeError(a.str() + ": the scene has no terrain");
}
Status layerExists(const Address& a, const Scene& s, const PresetLibrary*) {
    return s.layerIndex(a.id) >= 0 ? okStatus() : makeError(a.str() + ": no layer with id " + std::to_string(a.id));
}
Status instanceExists(const Address& a, const Scene& s, const PresetLibrary*) {
    return s.instanceIndex(a.id) >= 0 ? okStatus() : makeError(a.str() + ": no instance with id " + std::to_string(a.id));
}
Status cameraExists(const Address& a, const Scene& s, const PresetLibrary*) {
    if (a.name.empty() || !s.findCamera(a.name)) return makeError(a.str() + ": no camera named \"" + clipName(a.name) + "\"");
    return okStatus();
}
Status assetExists(const Address& a, const Scene& s, const PresetLibrary*) {
    if (!s.findAsset(a.name)) return makeError(a.str() + ": no asset named \"" + clipName(a.name) + "\"");  // "": the first
    return okStatus();
}
Status presetExists(const Address& a, const Scene&, const PresetLibrary* lib) {
    if (!lib || !lib->find(a.name)) return makeError(a.str() + ": no preset named \"" + clipName(a.name) + "\"");
    return okStatus();
}

// [SECTION] Storage: the struct a block's table reads and writes
ScatterLayer& layerOf(const Address& a, Scene& s) { return s.layers[size_t(s.layerIndex(a.id))]; }
InstanceOverride* recordOf(const Address& a, Scene& s) {
    for (InstanceOverride& o : layerOf(a, s).overrides)
        if (o.id == a.candidate) return &o;
    return nullptr;
}
Instance& instanceOf(const Address& a, Scene& s) { return s.instances[size_t(s.instanceIndex(a.id))]; }
DepositPreset* presetOf(const Address& a, PresetLibrary* lib) { return lib ? lib->findMutable(a.name) : nullptr; }

template <class T>
void* ptr(T& x) { return static_cast<void*>(&x); }

// [SECTION] The kinds' own rules
// Each reads the value only when it has the row's type (the row's check, after, says what is
// wrong with any other).
Status checkLayer(const Address& a, const Property& p, PropValue& value, Address&, bool& accepted, const Scene& s) {
    const std::string_view name = p.name;
    if (name == "count" && std::holds_alternative<std::monostate>(value)) value = int(-1);  // back to the density
    if (name == "count" && value == PropValue(int(-1))) accepted = true;
    const std::string* n = std::get_if<std::string>(&value);
    if (name == "name" && n) {
        if (n->empty()) return makeError(a.str() + ": a layer's name must not be empty");
        const ScatterLayer* other = s.findLayer(*n);
        if (other && other->id != a.id) return makeError(a.str() + ": a layer named \"" + *n + "\" exists already");
    }
    if (name == "asset" && n && (n->empty() || !s.findAsset(*n))) return makeError(a.str() + ": no asset named \"" + clipName(*n) + "\"");
    return okStatus();
}
Status checkInstance(const Address& a, const Property& p, PropValue& value, Address&, bool&, const Scene& s) {
    const std::string* n = std::get_if<std::string>(&value);
    if (std::string_view(p.name) == "asset" && n && !n->empty() && !s.findAsset(*n))
        return makeError(a.str() + ": no asset named \"" + clipName(*n) + "\"");
    return okStatus();
}
// An asset's name is what layers and instances refer to it by: renamed only while nothing uses it.
Status checkAsset(const Address& a, const Property& p, PropValue& value, Address& inverse, bool&, const Scene& s) {
    const std::string* n = std::get_if<std::string>(&value);
    if (std::string_view(p.name) != "name" || !n || a.block != Block::None) return okStatus();
    if (n->empty() || n->find('/') != std::string::npos) return makeError(a.str() + ": an asset's name must be non-empty, without '/'");
    const AssetDesc* current = s.findAsset(a.name);  // "": the first
    const std::string name = current ? current->name : a.name;
    if (*n == name) return okStatus();
    if (s.findAsset(*n)) return makeError(a.str() + ": an asset named \"" + clipName(*n) + "\" exists already");
    if (std::vector<std::string> users = s.assetUsers(name); !users.empty())
        return makeError(a.str() + ": " + users.front() + (users.size() > 1 ? " and " + std::to_string(users.size() - 1) + " more use it" : " uses it") +
                         "; assign another asset to them first");
    inverse.name = *n;
    return okStatus();
}
Status checkCamera(const Address& a, const Property& p, PropValue& value, Address& inverse, bool&, const Scene& s) {
    const std::string_view name = p.name;
    if (const std::string* n = std::get_if<std::string>(&value); name == "name" && n) {
        if (n->empty() || n->find('/') != std::string::npos) return makeError(a.str() + ": a camera's name must be non-empty, without '/'");
        if (*n != a.name && s.findCamera(*n)) return makeError(a.str() + ": a camera named \"" + *n + "\" exists already");
        inverse.name = *n;  // the camera is found by its new name from now on
    }
    if (const float* f = std::get_if<float>(&value); (name == "near" || name == "far") && f) {
        Camera c = *s.findCamera(a.name);
        (name == "near" ? c.nearPlane : c.farPlane) = *f;
        if (c.farPlane <= c.nearPlane) return makeError(a.str() + ": far must be greater than near");
    }
    return okStatus();
}
Status checkTerrain(const Address& a, const Property& p, PropValue& value, Address&, bool&, const Scene& s) {
    const float* f = std::get_if<float>(&value);
    if (a.block != Block::Heightmap || !f) return okStatus();
    const std::string_view name = p.name;
    HeightmapImport h = s.heightmapImport;
    if (name == "min_height") h.minHeight = *f;
    if (name == "max_height") h.maxHeight = *f;
    if (h.maxHeight <= h.minHeight) return makeError(a.str() + ": max_height must be above min_height");
    return okStatus();
}
Status checkTimeline(const Address& a, const Property& p, PropValue& value, Address&, bool&, const Scene& s) {
    const std::string_view name = p.name;
    Timeline t = s.timeline;
    if (const float* f = std::get_if<float>(&value); name == "duration" && f) t.duration = *f;
    if (const glm::vec2* l = std::get_if<glm::vec2>(&value); name == "loop" && l) t.loop = *l;
    if (t.loop != glm::vec2(0.f) && t.loop.y > t.duration + 1e-6f) return makeError(a.str() + ": the loop ends after the duration");
    return okStatus();
}

bool makeOverrideRecord(const Address& a, Scene& s) {
    ScatterLayer& L = layerOf(a, s);
    if (L.overrides.size() >= kMaxLayerOverrides) return false;
    InstanceOverride rec;
    rec.id = a.candidate;
    L.overrides.push_back(rec);
    return true;
}

// [SECTION] Names
std::string layerName(const Scene& s, uint32_t id) {
    const int li = s.layerIndex(id);
    return li >= 0 ? s.layers[size_t(li)].name : "layer " + std::to_string(id);
}
std::string fixed(const char* n) { return n; }

const PropertyTable& noTable() {
    static const PropertyTable t{"none", {}, nullptr};
    return t;
}

std::vector<KindDesc> makeKinds() {
    using B = BlockDesc;
    std::vector<KindDesc> k(kObjectKindCount);
    auto at = [&](ObjectKind kind) -> KindDesc& { return k[size_t(kind)]; };

    at(ObjectKind::SceneDeposit) = {
        .kind = ObjectKind::SceneDeposit, .head = "deposit", .ident = Ident::Single, .noun = "the scene's deposit",
        .blocks = {B{.block = Block::None, .deposit = true, .scope = Scope::AllRows, .section = "Scene deposit",
                     .storage = [](const Address&, Scene& s, PresetLibrary*) { return ptr(s.deposit); }}},
        .ownDeposit = Block::None, .sceneLabel = "Scene deposit", .propertyOnly = true, .exists = always,
        .name = [](const Address&, const Scene&) { return fixed("scene"); },
        .title = [](const Address&, const Scene&) { return fixed("Scene deposit"); }};

    const char* terrainShape = "the terrain's shape is not animated";
    at(ObjectKind::Terrain) = {
        .kind = ObjectKind::Terrain, .head = "terrain", .ident = Ident::Single, .noun = "the terrain",
        .blocks = {B{.block = Block::None, .table = terrainProperties, .scope = Scope::Assets, .section = "Terrain", .background = true,
                     .notAnimated = terrainShape, .storage = [](const Address&, Scene& s, PresetLibrary*) { return ptr(s.terrain); }},
                   B{.block = Block::Erosion, .table = erosionProperties, .scope = Scope::Assets, .section = "Erosion", .background = true,
                     .notAnimated = terrainShape, .storage = [](const Address&, Scene& s, PresetLibrary*) { return ptr(s.terrain.erosion); }},
                   B{.block = Block::Heightmap, .table = heightmapProperties, .scope = Scope::Assets, .background = true,
                     .notAnimated = terrainShape, .storage = [](const Address&, Scene& s, PresetLibrary*) { return ptr(s); }},
                   B{.block = Block::Textures, .table = surfaceTextureProperties, .scope = Scope::Assets, .notAnimated = terrainShape,
                     .storage = [](const Address&, Scene& s, PresetLibrary*) { return ptr(s.terrainTextures); }},
                   B{.block = Block::Deposit, .deposit = true, .scope = Scope::TerrainRow, .section = "Terrain deposit",
                     .storage = [](const Address&, Scene& s, PresetLibrary*) { return ptr(s.terrainDeposit); }}},
        .drawn = Drawn::Terrain, .ownDeposit = Block::Deposit, .sceneLabel = "Terrain", .exists = terrainExists, .checkSet = checkTerrain,
        .name = [](const Address&, const Scene&) { return fixed("terrain"); },
        .title = [](const Address&, const Scene&) { return fixed("Terrain"); }};

    at(ObjectKind::Asset) = {
        .kind = ObjectKind::Asset, .head = "assets", .ident = Ident::Name, .noun = "an asset",
        .blocks = {B{.block = Block::None, .table = assetProperties, .scope = Scope::Assets, .section = "Asset", .notAnimated = "assets are not animated",
                     .storage = [](const Address& a, Scene& s, PresetLibrary*) -> void* { return s.findAssetMutable(a.name); }},
                   B{.block = Block::Textures, .table = surfaceTextureProperties, .scope = Scope::Assets, .section = "Textures",
                     .notAnimated = "assets are not animated",
                     .storage = [](const Address& a, Scene& s, PresetLibrary*) -> void* {
                         AssetDesc* d = s.findAssetMutable(a.name);
                         return d ? ptr(d->textures) : nullptr;
                     }}},
        .objectScope = Scope::Assets, .exists = assetExists, .checkSet = checkAsset,
        .name = [](const Address& a, const Scene&) { return "asset " + a.name; },
        .title = [](const Address& a, const Scene&) { return "Asset " + a.name; }};

    at(ObjectKind::Layer) = {
        .kind = ObjectKind::Layer, .head = "layers", .ident = Ident::Id, .noun = "a layer",
        .blocks = {B{.block = Block::None, .table = layerProperties, .scope = Scope::LayerPlacement, .section = "Layer rules",
                     .storage = [](const Address& a, Scene& s, PresetLibrary*) { return ptr(layerOf(a, s)); }},
                   B{.block = Block::Deposit, .deposit = true, .scope = Scope::LayerDeposit, .section = "Deposit",
                     .storage = [](const Address& a, Scene& s, PresetLibrary*) { return ptr(layerOf(a, s).deposit); }},
                   B{.block = Block::Variation, .table = variationProperties, .scope = Scope::LayerVariation, .section = "Variation",
                     .storage = [](const Address& a, Scene& s, PresetLibrary*) { return ptr(layerOf(a, s).variation); }}},
        .objectScope = Scope::LayerList, .ownDeposit = Block::Deposit, .exists = layerExists, .checkSet = checkLayer,
        .name = [](const Address& a, const Scene& s) { return layerName(s, a.id); },
        .title = [](const Address& a, const Scene& s) { return "Layer " + layerName(s, a.id); }};

    at(ObjectKind::LayerInstance) = {
        .kind = ObjectKind::LayerInstance, .head = "layers", .ident = Ident::Candidate, .noun = "a scattered instance",
        .blocks = {B{.block = Block::None, .table = overrideProperties, .scope = Scope::ScatteredPlacement, .section = "Scattered rock",
                     .notAnimated = "a scattered instance's transform is not animated (key a hand-placed instance instead)",
                     .storage = [](const Address& a, Scene& s, PresetLibrary*) -> void* { return recordOf(a, s); }},
                   B{.block = Block::Deposit, .deposit = true, .scope = Scope::ScatteredDeposit, .section = "Deposit", .presetKeyable = false,
                     .storage = [](const Address& a, Scene& s, PresetLibrary*) -> void* {
                         InstanceOverride* o = recordOf(a, s);
                         return o ? ptr(o->deposit) : nullptr;
                     }}},
        .objectScope = Scope::ScatteredPlacement, .drawn = Drawn::Scattered, .ownDeposit = Block::Deposit, .exists = layerExists,
        .makeRecord = makeOverrideRecord,
        .name = [](const Address& a, const Scene& s) { return layerName(s, a.id) + " #" + std::to_string(a.candidate); },
        .title = [](const Address& a, const Scene& s) {
            const int li = s.layerIndex(a.id);
            return (li >= 0 ? s.layers[size_t(li)].name : std::string("?")) + " #" + std::to_string(a.candidate) + " (scattered)";
        }};

    at(ObjectKind::Instance) = {
        .kind = ObjectKind::Instance, .head = "instances", .ident = Ident::Id, .noun = "an instance",
        .blocks = {B{.block = Block::None, .table = instanceProperties, .scope = Scope::PlacedTransform, .section = "Transform",
                     .storage = [](const Address& a, Scene& s, PresetLibrary*) { return ptr(instanceOf(a, s)); }},
                   B{.block = Block::Deposit, .deposit = true, .scope = Scope::PlacedDeposit, .section = "Deposit",
                     .storage = [](const Address& a, Scene& s, PresetLibrary*) { return ptr(instanceOf(a, s).deposit); }}},
        .objectScope = Scope::PlacedList, .drawn = Drawn::Placed, .ownDeposit = Block::Deposit, .exists = instanceExists, .checkSet = checkInstance,
        .name = [](const Address& a, const Scene&) { return "rock " + std::to_string(a.id); },
        .title = [](const Address& a, const Scene&) { return "Rock " + std::to_string(a.id) + " (hand-placed)"; }};

    auto single = [&](ObjectKind kind, const char* head, const char* noun, const PropertyTable& (*table)(), Scope scope, void* (*storage)(const Address&, Scene&, PresetLibrary*),
                      const char* label, const char* section) {
        at(kind) = {.kind = kind, .head = head, .ident = Ident::Single, .noun = noun,
                    .blocks = {B{.block = Block::None, .table = table, .scope = scope, .section = section, .storage = storage}},
                    .sceneLabel = label, .exists = always};
    };
    single(ObjectKind::Sun, "sun", "the sun", sunProperties, Scope::Sun, [](const Address&, Scene& s, PresetLibrary*) { return ptr(s.sun); }, "Sun", "Sun");
    single(ObjectKind::Sky, "sky", "the sky", skyProperties, Scope::Sky, [](const Address&, Scene& s, PresetLibrary*) { return ptr(s.sky); }, "Sky", "Sky");
    single(ObjectKind::Render, "render", "the render settings", renderProperties, Scope::Render,
           [](const Address&, Scene& s, PresetLibrary*) { return ptr(s.render); }, "Render settings", "Render");
    at(ObjectKind::Sun).name = [](const Address&, const Scene&) { return fixed("sun"); };
    at(ObjectKind::Sun).title = [](const Address&, const Scene&) { return fixed("Sun"); };
    at(ObjectKind::Sky).name = [](const Address&, const Scene&) { return fixed("sky"); };
    at(ObjectKind::Sky).title = [](const Address&, const Scene&) { return fixed("Sky"); };
    at(ObjectKind::Render).name = [](const Address&, const Scene&) { return fixed("render"); };
    at(ObjectKind::Render).title = [](const Address&, const Scene&) { return fixed("Render settings"); };

    at(ObjectKind::Camera) = {
        .kind = ObjectKind::Camera, .head = "cameras", .ident = Ident::Name, .noun = "a camera",
        .blocks = {B{.block = Block::None, .table = cameraProperties, .scope = Scope::Cameras, .section = "Camera",
                     .storage = [](const Address& a, Scene& s, PresetLibrary*) -> void* { return s.findCameraMutable(a.name); }}},
        .objectScope = Scope::Cameras, .exists = cameraExists, .checkSet = checkCamera,
        .name = [](const Address& a, const Scene&) { return "camera " + a.name; },
        .title = [](const Address& a, const Scene&) { return "Camera " + a.name; }};

    at(ObjectKind::Preset) = {
        .kind = ObjectKind::Preset, .head = "presets", .ident = Ident::Name, .noun = "a preset",
        .blocks = {B{.block = Block::None, .table = presetProperties, .scope = Scope::PresetRows, .section = "Preset",
                     .storage = [](const Address& a, Scene&, PresetLibrary* lib) -> void* { return presetOf(a, lib); }},
                   B{.block = Block::None, .table = depositProperties, .scope = Scope::PresetRows, .section = "Parameters",
                     .storage = [](const Address& a, Scene&, PresetLibrary* lib) -> void* {
                         DepositPreset* p = presetOf(a, lib);
                         return p ? ptr(p->params) : nullptr;
                     }},
                   B{.block = Block::Textures, .table = presetTextureProperties, .scope = Scope::Assets, .section = "Textures",
                     .storage = [](const Address& a, Scene&, PresetLibrary* lib) -> void* {
                         DepositPreset* p = presetOf(a, lib);
                         return p ? ptr(p->textures) : nullptr;
                     }},
                   B{.block = Block::Terrain, .deposit = true, .scope = Scope::PresetRows, .section = "On the terrain",
                     .storage = [](const Address& a, Scene&, PresetLibrary* lib) -> void* {
                         DepositPreset* p = presetOf(a, lib);
                         return p ? ptr(p->terrain) : nullptr;
                     }}},
        .objectScope = Scope::PresetList,
        .notAnimated = "presets are not animated; key the deposit of the layers, instances or terrain that use them",
        .exists = presetExists,
        .name = [](const Address& a, const Scene&) { return "preset " + a.name; },
        .title = [](const Address& a, const Scene&) { return "Preset " + a.name; }};

    at(ObjectKind::Timeline) = {
        .kind = ObjectKind::Timeline, .head = "timeline", .ident = Ident::Single, .noun = "the timeline",
        .blocks = {B{.block = Block::None, .table = timelineProperties, .scope = Scope::None, .notAnimated = "the timeline's settings are not animated",
                     .storage = [](const Address&, Scene& s, PresetLibrary*) { return ptr(s.timeline); }}},
        .exists = always, .checkSet = checkTimeline,
        .name = [](const Address&, const Scene&) { return fixed("timeline"); },
        .title = [](const Address&, const Scene&) { return fixed("Timeline"); }};
    return k;
}
}  // namespace

const char* blockName(Block b) { return kBlockNames[size_t(b)]; }

std::optional<Block> blockNamed(std::string_view name) {
    for (size_t i = 1; i < kBlockNames.size(); ++i)
        if (name == kBlockNames[i]) return Block(i);
    return std::nullopt;
}

const PropertyTable& BlockDesc::properties() const { return table ? table() : deposit ? depositProperties() : noTable(); }

const BlockDesc* KindDesc::block(Block b, std::string_view property) const {
    for (const BlockDesc& d : blocks) {
        if (d.block != b) continue;
        if (property.empty() || (d.deposit && property == "preset") || d.properties().find(property)) return &d;
    }
    return nullptr;
}

std::span<const KindDesc> objectKinds() {
    static const std::vector<KindDesc> kinds = makeKinds();
    return kinds;
}

const KindDesc& describe(ObjectKind k) { return objectKinds()[size_t(k)]; }

}  // namespace scree
