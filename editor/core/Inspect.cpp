#include "Inspect.h"

#include <cstring>

#include "Selection.h"
#include "Tools.h"

namespace scree::editor {

std::vector<Section> sectionsFor(const World& w, const std::vector<Address>& sel) {
    (void)w;
    std::vector<Section> out;
    if (sel.empty()) return out;
    const ObjectKind k = sel.front().kind;
    bool same = true, rocks = true;
    for (const Address& a : sel) {
        same = same && a.kind == k;
        rocks = rocks && isRock(a);
    }
    if (!same) {
        // Rocks of both kinds share their deposit.
        if (rocks) out.push_back(Section{"Deposit", &depositProperties(), Block::Deposit, sel, true, false});
        return out;
    }
    // The kind's blocks that the inspector shows, in the descriptor's order (scene/Kinds.h).
    for (const BlockDesc& b : describe(k).blocks)
        if (b.section) out.push_back(Section{b.section, &b.properties(), b.block, sel, b.deposit, b.background});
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
            // Inherited: what the object is drawn with at the playhead.
            Result<DepositParams> eff = w.depositOf(o);
            value = eff ? getValue(p, &*eff) : getValue(p, s.table->defaults);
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
