#include "scene/Address.h"

#include <charconv>
#include <vector>

namespace scree {

namespace {
std::vector<std::string_view> split(std::string_view s) {
    std::vector<std::string_view> out;
    size_t start = 0;
    while (true) {
        size_t slash = s.find('/', start);
        out.push_back(s.substr(start, slash == std::string_view::npos ? std::string_view::npos : slash - start));
        if (slash == std::string_view::npos) break;
        start = slash + 1;
    }
    return out;
}

bool parseId(std::string_view s, uint32_t& out) {
    if (s.empty() || s.size() > 10) return false;
    uint64_t v = 0;
    auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || p != s.data() + s.size() || v > 0xFFFFFFFFull) return false;
    out = uint32_t(v);
    return true;
}

std::string clip(std::string_view s) {
    std::string t(s.substr(0, 120));
    for (char& c : t)
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
    return t;
}

const char* kindName(ObjectKind k) {
    switch (k) {
        case ObjectKind::SceneDeposit: return "the scene's deposit";
        case ObjectKind::Terrain: return "the terrain";
        case ObjectKind::Asset: return "the asset";
        case ObjectKind::Layer: return "a layer";
        case ObjectKind::LayerInstance: return "a scattered instance";
        case ObjectKind::Instance: return "an instance";
        case ObjectKind::Sun: return "the sun";
        case ObjectKind::Sky: return "the sky";
        case ObjectKind::Camera: return "a camera";
        case ObjectKind::Render: return "the render settings";
        case ObjectKind::Preset: return "a preset";
    }
    return "it";
}

// The table of an address's object or block (nullptr: a deposit block, whose table is the
// deposit's, with "preset" besides).
struct TableOf {
    const PropertyTable* table = nullptr;
    bool deposit = false;   // a deposit block (depositProperties() + "preset")
    bool presetRoot = false;  // presets/<name>/<p>: presetProperties() then depositProperties()
};
Result<TableOf> tableOf(const Address& a) {
    const std::string& b = a.block;
    auto bad = [&]() -> Result<TableOf> { return makeError(a.str() + ": " + kindName(a.kind) + " has no block \"" + b + "\""); };
    switch (a.kind) {
        case ObjectKind::SceneDeposit: return TableOf{nullptr, true};
        case ObjectKind::Terrain:
            if (b.empty()) return TableOf{&terrainProperties()};
            if (b == "erosion") return TableOf{&erosionProperties()};
            if (b == "heightmap") return TableOf{&heightmapProperties()};
            if (b == "textures") return TableOf{&surfaceTextureProperties()};
            if (b == "deposit") return TableOf{nullptr, true};
            return bad();
        case ObjectKind::Asset:
            if (b.empty()) return TableOf{&assetProperties()};
            if (b == "textures") return TableOf{&surfaceTextureProperties()};
            return bad();
        case ObjectKind::Layer:
            if (b.empty()) return TableOf{&layerProperties()};
            if (b == "deposit") return TableOf{nullptr, true};
            if (b == "variation") return TableOf{&variationProperties()};
            return bad();
        case ObjectKind::LayerInstance:
            if (b.empty()) return TableOf{&overrideProperties()};
            if (b == "deposit") return TableOf{nullptr, true};
            return bad();
        case ObjectKind::Instance:
            if (b.empty()) return TableOf{&instanceProperties()};
            if (b == "deposit") return TableOf{nullptr, true};
            return bad();
        case ObjectKind::Sun: return b.empty() ? Result<TableOf>(TableOf{&sunProperties()}) : bad();
        case ObjectKind::Sky: return b.empty() ? Result<TableOf>(TableOf{&skyProperties()}) : bad();
        case ObjectKind::Render: return b.empty() ? Result<TableOf>(TableOf{&renderProperties()}) : bad();
        case ObjectKind::Camera: return b.empty() ? Result<TableOf>(TableOf{&cameraProperties()}) : bad();
        case ObjectKind::Preset:
            if (b.empty()) return TableOf{&presetProperties(), false, true};
            if (b == "terrain") return TableOf{nullptr, true};
            if (b == "textures") return TableOf{&presetTextureProperties()};
            return bad();
    }
    return bad();
}
}  // namespace

std::string Address::str() const {
    std::string s;
    switch (kind) {
        case ObjectKind::SceneDeposit: s = "deposit"; break;
        case ObjectKind::Terrain: s = "terrain"; break;
        case ObjectKind::Asset: s = "asset"; break;
        case ObjectKind::Layer: s = "layers/" + std::to_string(id); break;
        case ObjectKind::LayerInstance: s = "layers/" + std::to_string(id) + "/instances/" + std::to_string(candidate); break;
        case ObjectKind::Instance: s = "instances/" + std::to_string(id); break;
        case ObjectKind::Sun: s = "sun"; break;
        case ObjectKind::Sky: s = "sky"; break;
        case ObjectKind::Render: s = "render"; break;
        case ObjectKind::Camera: s = "cameras/" + name; break;
        case ObjectKind::Preset: s = "presets/" + name; break;
    }
    if (!block.empty()) s += "/" + block;
    if (!property.empty()) s += "/" + property;
    return s;
}

Address Address::object() const {
    Address o = *this;
    o.block.clear();
    o.property.clear();
    return o;
}

Result<Address> parseAddress(std::string_view text) {
    auto bad = [&](const std::string& why) -> Result<Address> { return makeError(clip(text) + ": " + why); };
    if (text.empty()) return makeError("(empty address): not an address");
    std::vector<std::string_view> seg = split(text);
    for (std::string_view s : seg)
        if (s.empty()) return bad("empty part in the address");
    Address a;
    size_t i = 1;
    const std::string_view head = seg[0];
    auto rest = [&](std::initializer_list<const char*> blocks) -> Result<Address> {
        // [block] property, or nothing (the object itself)
        if (i >= seg.size()) return a;
        for (const char* b : blocks)
            if (seg[i] == b && i + 1 < seg.size()) {
                a.block = b;
                ++i;
                break;
            }
        if (i + 1 != seg.size()) return bad("too many parts");
        a.property = std::string(seg[i]);
        return a;
    };
    if (head == "deposit") {
        a.kind = ObjectKind::SceneDeposit;
        if (seg.size() != 2) return bad("expected deposit/<parameter>");
        a.property = std::string(seg[1]);
        return a;
    }
    if (head == "terrain") {
        a.kind = ObjectKind::Terrain;
        return rest({"erosion", "heightmap", "textures", "deposit"});
    }
    if (head == "asset") {
        a.kind = ObjectKind::Asset;
        return rest({"textures"});
    }
    if (head == "sun" || head == "sky" || head == "render") {
        a.kind = head == "sun" ? ObjectKind::Sun : head == "sky" ? ObjectKind::Sky : ObjectKind::Render;
        return rest({});
    }
    if (head == "layers") {
        if (seg.size() < 2 || !parseId(seg[1], a.id)) return bad("expected layers/<id>");
        a.kind = ObjectKind::Layer;
        i = 2;
        if (i < seg.size() && seg[i] == "instances") {
            if (i + 1 >= seg.size() || !parseId(seg[i + 1], a.candidate)) return bad("expected layers/<id>/instances/<candidate>");
            a.kind = ObjectKind::LayerInstance;
            i += 2;
            return rest({"deposit"});
        }
        return rest({"deposit", "variation"});
    }
    if (head == "instances") {
        if (seg.size() < 2 || !parseId(seg[1], a.id)) return bad("expected instances/<id>");
        a.kind = ObjectKind::Instance;
        i = 2;
        return rest({"deposit"});
    }
    if (head == "cameras" || head == "presets") {
        if (seg.size() < 2) return bad(std::string("expected ") + std::string(head) + "/<name>");
        a.kind = head == "cameras" ? ObjectKind::Camera : ObjectKind::Preset;
        a.name = std::string(seg[1]);
        i = 2;
        return head == "cameras" ? rest({}) : rest({"terrain", "textures"});
    }
    return bad("no such object (terrain, deposit, asset, layers, instances, sun, sky, render, cameras, presets)");
}

Result<const Property*> propertyOf(const Address& a) {
    if (a.property.empty()) return makeError(a.str() + ": names an object, not a property");
    Result<TableOf> t = tableOf(a);
    if (!t) return t.takeError();
    if (t->deposit) {
        if (a.property == "preset") return static_cast<const Property*>(nullptr);
        if (const Property* p = depositProperties().find(a.property)) return p;
    } else if (t->presetRoot) {
        if (const Property* p = presetProperties().find(a.property)) return p;
        if (const Property* p = depositProperties().find(a.property)) return p;
    } else if (const Property* p = t->table->find(a.property)) {
        if (std::string_view(p->name) == "id") return makeError(a.str() + ": ids are fixed (they are what addresses name)");
        return p;
    }
    return makeError(a.str() + ": " + kindName(a.kind) + (a.block.empty() ? "" : "'s " + a.block) + " has no property \"" + clip(a.property) + "\"");
}

Status checkAddress(const Address& a, const Scene& scene, const PresetLibrary* presets) {
    const std::string s = a.str();
    switch (a.kind) {
        case ObjectKind::Terrain:
            if (!scene.hasTerrain) return makeError(s + ": the scene has no terrain");
            break;
        case ObjectKind::Layer:
        case ObjectKind::LayerInstance:
            if (scene.layerIndex(a.id) < 0) return makeError(s + ": no layer with id " + std::to_string(a.id));
            break;
        case ObjectKind::Instance:
            if (scene.instanceIndex(a.id) < 0) return makeError(s + ": no instance with id " + std::to_string(a.id));
            break;
        case ObjectKind::Camera:
            if (!scene.findCamera(a.name) || a.name.empty()) return makeError(s + ": no camera named \"" + clip(a.name) + "\"");
            break;
        case ObjectKind::Preset:
            if (!presets || !presets->find(a.name)) return makeError(s + ": no preset named \"" + clip(a.name) + "\"");
            break;
        default: break;
    }
    if (a.property.empty()) return a.block.empty() ? okStatus() : makeError(s + ": names a block, not a property");
    Result<const Property*> p = propertyOf(a);
    if (!p) return p.takeError();
    return okStatus();
}

Result<Address> resolveAddress(std::string_view text, const Scene& scene, const PresetLibrary* presets) {
    Result<Address> a = parseAddress(text);
    if (!a) return a;
    if (Status s = checkAddress(*a, scene, presets); !s) return s.takeError();
    return a;
}

Result<PropertyRef> findProperty(const Address& a, Scene& scene, PresetLibrary* presets) {
    if (Status s = checkAddress(a, scene, presets); !s) return s.takeError();
    if (a.property.empty()) return makeError(a.str() + ": names an object, not a property");
    Result<const Property*> prop = propertyOf(a);
    if (!prop) return prop.takeError();
    PropertyRef r;
    r.property = *prop;
    Result<TableOf> t = tableOf(a);
    auto depositBlock = [&](DepositOverride& o) {
        r.override = &o;
        r.object = &o.values;
        r.presetName = *prop == nullptr;
        if (*prop) r.index = size_t(depositProperties().indexOf(a.property));
    };
    switch (a.kind) {
        case ObjectKind::SceneDeposit: depositBlock(scene.deposit); break;
        case ObjectKind::Terrain:
            if (a.block.empty()) r.object = &scene.terrain;
            else if (a.block == "erosion") r.object = &scene.terrain.erosion;
            else if (a.block == "heightmap") r.object = &scene;
            else if (a.block == "textures") r.object = &scene.terrainTextures;
            else depositBlock(scene.terrainDeposit);
            break;
        case ObjectKind::Asset: r.object = a.block.empty() ? static_cast<void*>(&scene.asset) : &scene.asset.textures; break;
        case ObjectKind::Layer: {
            ScatterLayer& L = scene.layers[size_t(scene.layerIndex(a.id))];
            if (a.block.empty()) r.object = &L;
            else if (a.block == "variation") r.object = &L.variation;
            else depositBlock(L.deposit);
            break;
        }
        case ObjectKind::LayerInstance: {
            ScatterLayer& L = scene.layers[size_t(scene.layerIndex(a.id))];
            InstanceOverride* o = nullptr;
            for (InstanceOverride& x : L.overrides)
                if (x.id == a.candidate) o = &x;
            r.instanceOverride = o;
            if (a.block.empty()) r.object = o;
            else if (o) depositBlock(o->deposit);
            else r.presetName = *prop == nullptr, r.index = *prop ? size_t(depositProperties().indexOf(a.property)) : 0;
            break;
        }
        case ObjectKind::Instance: {
            Instance& inst = scene.instances[size_t(scene.instanceIndex(a.id))];
            if (a.block.empty()) r.object = &inst;
            else depositBlock(inst.deposit);
            break;
        }
        case ObjectKind::Sun: r.object = &scene.sun; break;
        case ObjectKind::Sky: r.object = &scene.sky; break;
        case ObjectKind::Render: r.object = &scene.render; break;
        case ObjectKind::Camera: r.object = scene.findCameraMutable(a.name); break;
        case ObjectKind::Preset: {
            DepositPreset* p = presets->findMutable(a.name);
            if (a.block == "terrain") depositBlock(p->terrain);
            else if (a.block == "textures") r.object = &p->textures;
            else if (presetProperties().find(a.property)) r.object = p;
            else r.object = &p->params;
            break;
        }
    }
    (void)t;
    return r;
}

Result<PropValue> readAddress(const Address& a, const Scene& scene, const PresetLibrary* presets) {
    Result<PropertyRef> r = findProperty(a, const_cast<Scene&>(scene), const_cast<PresetLibrary*>(presets));
    if (!r) return r.takeError();
    if (r->presetName) {
        if (!r->override) return PropValue(std::string());
        return PropValue(r->override->preset);
    }
    if (r->override) return r->override->value(r->index);
    if (!r->object) return PropValue(std::monostate{});
    return getValue(*r->property, r->object);
}

}  // namespace scree
