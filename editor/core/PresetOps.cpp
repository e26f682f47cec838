#include "PresetOps.h"

namespace scree::editor {

std::string freePresetName(const PresetLibrary& lib, const std::string& base) {
    std::string stem = base.substr(0, 50);
    if (!validPresetName(stem)) stem = "preset";
    for (int i = 1;; ++i) {
        const std::string n = stem + (i == 1 ? "_copy" : "_copy" + std::to_string(i));
        if (!lib.find(n)) return n;
    }
}

std::vector<Address> presetUsers(const Scene& s, const std::string& name) {
    std::vector<Address> out;
    if (s.deposit.preset == name) out.push_back(Address::of(ObjectKind::SceneDeposit).with("preset"));
    if (s.terrainDeposit.preset == name) out.push_back(Address::of(ObjectKind::Terrain).with(Block::Deposit, "preset"));
    for (const ScatterLayer& L : s.layers) {
        if (L.deposit.preset == name) out.push_back(Address::layer(L.id).with(Block::Deposit, "preset"));
        for (const InstanceOverride& o : L.overrides)
            if (o.deposit.preset == name) out.push_back(Address::scattered(L.id, o.id).with(Block::Deposit, "preset"));
    }
    for (const Instance& i : s.instances)
        if (i.deposit.preset == name) out.push_back(Address::instance(i.id).with(Block::Deposit, "preset"));
    return out;
}

Result<Edit> duplicatePresetEdit(const World& w, const std::string& from, const std::string& to) {
    const DepositPreset* src = w.presets().find(from);
    if (!src) return makeError("presets/" + from + ": no preset named \"" + from + "\"");
    DepositPreset copy = *src;
    copy.name = to;
    copy.origin = PresetOrigin::User;  // its textures stay relative to the source file until it is saved
    return Edit{InsertPreset{copy, w.presets().size()}, "Duplicate preset " + from + " as " + to};
}

Result<Edit> renamePresetEdit(const World& w, const std::string& from, const std::string& to) {
    const int i = w.presets().indexOf(from);
    if (i < 0) return makeError("presets/" + from + ": no preset named \"" + from + "\"");
    if (from == to) return makeError("presets/" + from + ": the same name");
    if (!validPresetName(to)) return makeError("\"" + to.substr(0, 64) + "\" is not a preset name (1-64 of a-z, 0-9, _ and -)");
    if (w.presets().find(to)) return makeError("a preset named \"" + to + "\" exists already");
    const DepositPreset& p = w.presets().presets()[size_t(i)];
    if (p.origin == PresetOrigin::Builtin) return makeError("presets/" + from + ": a built-in preset keeps its name (duplicate it, then rename the copy)");
    DepositPreset copy = p;
    copy.name = to;
    std::vector<Edit> edits;
    edits.push_back(Edit{InsertPreset{copy, size_t(i)}, "insert"});
    for (const Address& a : presetUsers(w.scene(), from)) edits.push_back(setProperty(a, to));
    Timeline t = w.scene().timeline;
    bool keyed = false;
    for (Track& tr : t.tracks)
        for (Key& k : tr.keys)
            if (std::string* v = std::get_if<std::string>(&k.value); v && *v == from) *v = to, keyed = true;
    if (keyed) edits.push_back(Edit{SetTimeline{t}, "keys"});
    edits.push_back(Edit{ErasePreset{from}, "erase"});
    return batch(std::move(edits), "Rename preset " + from + " to " + to);
}

Result<Edit> deletePresetEdit(const World& w, const std::string& name) {
    const DepositPreset* p = w.presets().find(name);
    if (!p) return makeError("presets/" + name + ": no preset named \"" + name + "\"");
    if (p->origin == PresetOrigin::Builtin) return makeError("presets/" + name + ": a built-in preset cannot be deleted");
    if (std::string user = presetUser(w.scene(), name); !user.empty()) return makeError("presets/" + name + ": " + user + " uses it (give it another preset first)");
    return Edit{ErasePreset{name}, "Delete preset " + name};
}

Edit assignPresetEdit(const std::vector<Address>& objects, const std::string& name) {
    std::vector<Edit> edits;
    for (const Address& o : objects) {
        if (const std::optional<Block> b = o.desc().ownDeposit) edits.push_back(setProperty(o.object().with(*b, "preset"), name));
    }
    const size_t n = edits.size();
    return batch(std::move(edits), "Give " + name + " to " + std::to_string(n) + (n == 1 ? " object" : " objects"));
}

}  // namespace scree::editor
