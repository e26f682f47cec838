#include "Inspect.h"

#include <cstring>

#include "Selection.h"
#include "Tools.h"

namespace scree::editor {

namespace {
Section section(std::string title, const PropertyTable& t, std::string block, const std::vector<Address>& objs, bool deposit = false,
                bool background = false) {
    return Section{std::move(title), &t, std::move(block), objs, deposit, background};
}

// The deposit parameters an object has when it sets nothing itself.
DepositParams effectiveDeposit(const World& w, const Address& a) {
    const Scene& s = w.scene();
    const PresetLibrary& lib = w.presets();
    switch (a.kind) {
        case ObjectKind::Instance: {
            const int i = s.instanceIndex(a.id);
            if (i >= 0) return s.instanceDeposit(s.instances[size_t(i)], lib).params;
            break;
        }
        case ObjectKind::LayerInstance: {
            const long r = w.rowOf(a);
            if (r >= 0) return w.table().deposit[size_t(r)];
            break;
        }
        case ObjectKind::Layer: {
            const int li = s.layerIndex(a.id);
            if (li >= 0) return s.resolveDeposit(lib, {&s.layers[size_t(li)].deposit}).params;
            break;
        }
        case ObjectKind::Terrain: return s.terrainDepositParams(lib).params;
        case ObjectKind::Preset:
            if (const DepositPreset* p = lib.find(a.name)) return p->params;
            break;
        default: break;
    }
    return s.resolveDeposit(lib, {&s.deposit}).params;
}
}  // namespace

std::vector<Section> sectionsFor(const World& w, const std::vector<Address>& sel) {
    std::vector<Section> out;
    if (sel.empty()) return out;
    const ObjectKind k = sel.front().kind;
    bool same = true, rocks = true;
    for (const Address& a : sel) {
        same = same && a.kind == k;
        rocks = rocks && isRock(a);
    }
    if (!same) {
        if (rocks) out.push_back(section("Deposit", depositProperties(), "deposit", sel, true));
        return out;
    }
    (void)w;
    switch (k) {
        case ObjectKind::Instance:
            out.push_back(section("Transform", instanceProperties(), "", sel));
            out.push_back(section("Deposit", depositProperties(), "deposit", sel, true));
            break;
        case ObjectKind::LayerInstance:
            out.push_back(section("Scattered rock", overrideProperties(), "", sel));
            out.push_back(section("Deposit", depositProperties(), "deposit", sel, true));
            break;
        case ObjectKind::Layer:
            out.push_back(section("Layer rules", layerProperties(), "", sel));
            out.push_back(section("Deposit", depositProperties(), "deposit", sel, true));
            out.push_back(section("Variation", variationProperties(), "variation", sel));
            break;
        case ObjectKind::Terrain:
            out.push_back(section("Terrain", terrainProperties(), "", sel, false, true));
            out.push_back(section("Erosion", erosionProperties(), "erosion", sel, false, true));
            out.push_back(section("Terrain deposit", depositProperties(), "deposit", sel, true));
            break;
        case ObjectKind::SceneDeposit: out.push_back(section("Scene deposit", depositProperties(), "", sel, true)); break;
        case ObjectKind::Sun: out.push_back(section("Sun", sunProperties(), "", sel)); break;
        case ObjectKind::Sky: out.push_back(section("Sky", skyProperties(), "", sel)); break;
        case ObjectKind::Render: out.push_back(section("Render", renderProperties(), "", sel)); break;
        case ObjectKind::Camera: out.push_back(section("Camera", cameraProperties(), "", sel)); break;
        case ObjectKind::Preset:
            out.push_back(section("Preset", presetProperties(), "", sel));
            out.push_back(section("Parameters", depositProperties(), "", sel));
            out.push_back(section("Textures", presetTextureProperties(), "textures", sel));
            out.push_back(section("On the terrain", depositProperties(), "terrain", sel, true));
            break;
        default: break;
    }
    return out;
}

Address fieldAddress(const Address& object, const Section& s, const char* property) { return object.object().with(s.block, property); }

bool shownInInspector(const Section&, const Property& p) {
    return std::strcmp(p.name, "id") != 0 && std::strcmp(p.name, "asset") != 0;
}

FieldState readField(const World& w, const Section& s, const Property& p) {
    FieldState f;
    bool first = true;
    f.anySet = false;
    f.allSet = true;
    for (const Address& o : s.objects) {
        Result<PropValue> v = readAddress(fieldAddress(o, s, p.name), w.scene(), &w.presets());
        PropValue value = v ? *v : PropValue{};
        const bool set = !std::holds_alternative<std::monostate>(value);
        if (s.deposit && !set) {
            const DepositParams eff = effectiveDeposit(w, o);
            value = getValue(p, &eff);
        } else if (!set && p.type != PropType::OptVec3) {
            value = getValue(p, s.table->defaults);  // a scattered rock without an override record
        } else if (!set && p.type == PropType::OptVec3 && isRock(o)) {
            // An override's position, rotation or scale that is not set: the rock's own.
            if (Result<Pose> pose = poseOf(w, o)) {
                if (std::strcmp(p.name, "position") == 0) value = pose->position;
                if (std::strcmp(p.name, "rotation") == 0) value = eulerDegrees(pose->rotation);
                if (std::strcmp(p.name, "scale") == 0) value = pose->scale;
            }
        }
        f.anySet = f.anySet || set;
        f.allSet = f.allSet && set;
        if (first) f.value = value;
        else if (!sameValue(f.value, value)) f.mixed = true;
        first = false;
    }
    if (!s.deposit && p.type != PropType::OptVec3) f.anySet = f.allSet = true;
    return f;
}

FieldState readPreset(const World& w, const Section& s) {
    FieldState f;
    bool first = true;
    for (const Address& o : s.objects) {
        Result<PropValue> v = readAddress(fieldAddress(o, s, "preset"), w.scene(), &w.presets());
        PropValue value = v && std::holds_alternative<std::string>(*v) ? *v : PropValue(std::string());
        if (first) f.value = value;
        else if (!sameValue(f.value, value)) f.mixed = true;
        first = false;
    }
    return f;
}

Edit setField(const Section& s, const Property& p, const PropValue& v) {
    std::vector<Edit> edits;
    const std::string label = "Set " + s.title + " " + p.name + (s.objects.size() > 1 ? " of " + std::to_string(s.objects.size()) : std::string());
    for (const Address& o : s.objects) edits.push_back(setProperty(fieldAddress(o, s, p.name), v, label));
    if (edits.size() == 1) return edits.front();
    return batch(std::move(edits), label);
}

Edit setPresetField(const Section& s, const std::string& preset) {
    std::vector<Edit> edits;
    const std::string label = "Set preset " + (preset.empty() ? std::string("(inherited)") : preset) +
                              (s.objects.size() > 1 ? " on " + std::to_string(s.objects.size()) : std::string());
    for (const Address& o : s.objects) edits.push_back(setProperty(fieldAddress(o, s, "preset"), preset, label));
    if (edits.size() == 1) return edits.front();
    return batch(std::move(edits), label);
}

Edit resetField(const Section& s, const Property& p) {
    std::vector<Edit> edits;
    for (const Address& o : s.objects) edits.push_back(setProperty(fieldAddress(o, s, p.name), std::monostate{}, std::string("reset ") + p.name));
    return batch(std::move(edits), "Reset " + s.title + " " + p.name);
}

}  // namespace scree::editor
