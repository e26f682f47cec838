// [SECTION] index: Keys and tracks · The document's objects · The timeline · Presets · One edit, a batch
#include "scene/Edit.h"

#include <algorithm>
#include <optional>

#include "core/Json.h"
#include "scene/TimelineJson.h"

namespace scree {

namespace {

std::string where(const Address& a) { return a.str() + ": "; }

Status checkPresetName(const Address& a, const std::string& name, const PresetLibrary* presets) {
    if (name.empty()) return okStatus();  // inherit
    if (!validPresetName(name)) return makeError(where(a) + "\"" + name.substr(0, 64) + "\" is not a preset name (1-64 of a-z, 0-9, _ and -)");
    if (presets && !presets->find(name)) return makeError(where(a) + "unknown preset \"" + name + "\" (known: " + presets->names() + ")");
    return okStatus();
}

// [SECTION] Keys and tracks
Track* trackOf(Scene& scene, const std::string& target) {
    for (Track& t : scene.timeline.tracks)
        if (t.target == target) return &t;
    return nullptr;
}
std::vector<Key>::iterator keyIt(Track& t, uint32_t id) {
    return std::find_if(t.keys.begin(), t.keys.end(), [&](const Key& k) { return k.id == id; });
}
// Keys stay in time order; a batch checks the order is strict once it is applied.
void sortKeys(Track& t) {
    std::stable_sort(t.keys.begin(), t.keys.end(), [](const Key& a, const Key& b) { return a.time < b.time; });
}
Result<Edit> applyInsertKey(Scene& scene, const InsertKey& ins, const std::string& label) {
    Track* tr = trackOf(scene, ins.track);
    if (!tr) {
        if (scene.timeline.tracks.size() >= kMaxTracks) return makeError(ins.track + ": the timeline has " + std::to_string(kMaxTracks) + " tracks, the limit");
        Track made;
        made.target = ins.track;
        scene.timeline.tracks.push_back(std::move(made));
        tr = &scene.timeline.tracks.back();
    }
    Key key = ins.key;
    if (key.id == 0) key.id = nextKeyId(*tr);
    if (keyIt(*tr, key.id) != tr->keys.end()) return makeError(ins.track + ": a key with id " + std::to_string(key.id) + " exists already");
    if (tr->keys.size() >= kMaxKeysPerTrack) return makeError(ins.track + ": " + std::to_string(kMaxKeysPerTrack) + " keys, the limit");
    const uint32_t id = key.id;
    tr->keys.insert(std::upper_bound(tr->keys.begin(), tr->keys.end(), key.time, [](float t, const Key& k) { return t < k.time; }), std::move(key));
    return Edit{EraseKey{ins.track, id}, label};
}

Result<Edit> applySet(Scene& scene, PresetLibrary* presets, const SetProperty& set, const std::string& label) {
    const Address& a = set.address;
    Result<PropertyRef> ref = findProperty(a, scene, presets);
    if (!ref) return ref.takeError();
    const KindDesc& kind = a.desc();

    // An object whose record does not exist yet (a scattered instance without an override
    // record): the record is made, and the inverse erases it.
    if (ref->missing) {
        if (std::holds_alternative<std::monostate>(set.value)) return Edit{SetProperty{a, std::monostate{}}, label};  // nothing to unset
        if (!kind.makeRecord) return makeError(where(a) + "the object has no storage for it");
        if (!kind.makeRecord(a, scene)) {
            const ScatterLayer& L = scene.layers[size_t(scene.layerIndex(a.id))];
            return makeError(where(a) + "the layer has " + std::to_string(L.overrides.size()) + " overrides, the limit");
        }
        Result<Edit> inner = applySet(scene, presets, set, label);
        if (!inner) {
            scene.layers[size_t(scene.layerIndex(a.id))].overrides.pop_back();
            return inner.takeError();
        }
        return Edit{EraseOverride{a.id, a.candidate}, label};
    }

    if (ref->presetName) {
        const std::string* name = std::get_if<std::string>(&set.value);
        if (!name) return makeError(where(a) + "expected a preset name, got " + formatValue(set.value));
        if (Status s = checkPresetName(a, *name, presets); !s) return s.takeError();
        if (a.kind == ObjectKind::Preset) return makeError(where(a) + "a preset's terrain block cannot name another preset");
        std::string old = ref->override->preset;
        ref->override->preset = *name;
        return Edit{SetProperty{a, old}, label};
    }
    const Property& p = *ref->property;
    if (ref->override) {
        PropValue old = ref->override->value(ref->index);
        if (Status s = ref->override->setValue(ref->index, set.value); !s) return makeError(where(a) + s.error());
        return Edit{SetProperty{a, old}, label};
    }
    // Plain properties: the table row's checks, then the kind's own rules.
    PropValue value = set.value;
    const PropValue old = getValue(p, ref->object);
    Address inverseAddress = a;
    bool accepted = false;
    if (kind.checkSet)
        if (Status s = kind.checkSet(a, p, value, inverseAddress, accepted, scene); !s) return s.takeError();
    if (std::holds_alternative<std::monostate>(value) && p.type != PropType::OptVec3)
        return makeError(where(a) + "this property cannot be unset");
    if (!accepted)
        if (Status s = checkValue(p, value); !s) return makeError(where(a) + s.error());
    visitField(p, ref->object, [&](auto& f) {
        using T = std::remove_cvref_t<decltype(f)>;
        if constexpr (std::is_same_v<T, std::optional<glm::vec3>>) {
            if (std::holds_alternative<std::monostate>(value)) f.reset();
            else f = std::get<glm::vec3>(value);
        } else {
            f = std::get<T>(value);
        }
    });
    return Edit{SetProperty{inverseAddress, old}, label};
}

// [SECTION] The document's objects: instances, layers, override records, cameras
std::optional<Result<Edit>> applyObject(Scene& scene, PresetLibrary* presets, const Edit& e) {
    const std::string& label = e.label;
    if (const auto* ins = std::get_if<InsertInstance>(&e.op)) {
        const Address a = Address::instance(ins->instance.id);
        if (scene.instanceIndex(ins->instance.id) >= 0) return makeError(where(a) + "an instance with this id exists already");
        if (ins->index > scene.instances.size()) return makeError(where(a) + "index past the end of the instances");
        if (scene.instances.size() >= kMaxSceneInstances) return makeError(where(a) + "the scene has the most instances it can");
        if (!ins->instance.deposit.preset.empty())
            if (Status s = checkPresetName(a, ins->instance.deposit.preset, presets); !s) return s.takeError();
        scene.instances.insert(scene.instances.begin() + std::ptrdiff_t(ins->index), ins->instance);
        return Edit{EraseInstance{ins->instance.id}, label};
    }
    if (const auto* er = std::get_if<EraseInstance>(&e.op)) {
        const int i = scene.instanceIndex(er->id);
        if (i < 0) return makeError("instances/" + std::to_string(er->id) + ": no instance with id " + std::to_string(er->id));
        InsertInstance back{scene.instances[size_t(i)], size_t(i)};
        scene.instances.erase(scene.instances.begin() + i);
        return Edit{back, label};
    }
    if (const auto* ins = std::get_if<InsertLayer>(&e.op)) {
        const ScatterLayer& L = ins->layer;
        const Address a = Address::layer(L.id);
        if (L.id == 0) return makeError(where(a) + "a layer needs an id");
        if (scene.layerIndex(L.id) >= 0) return makeError(where(a) + "a layer with this id exists already");
        if (L.name.empty() || scene.findLayer(L.name)) return makeError(where(a) + "a layer needs a unique, non-empty name");
        if (!scene.findAsset(L.asset)) return makeError(where(a) + "no asset named \"" + L.asset + "\"");
        if (!scene.hasTerrain) return makeError(where(a) + "scatter layers need a terrain");
        if (ins->index > scene.layers.size()) return makeError(where(a) + "index past the end of the layers");
        if (scene.layers.size() >= kMaxScatterLayers) return makeError(where(a) + "the scene has the most layers it can");
        scene.layers.insert(scene.layers.begin() + std::ptrdiff_t(ins->index), L);
        return Edit{EraseLayer{L.id}, label};
    }
    if (const auto* er = std::get_if<EraseLayer>(&e.op)) {
        const int i = scene.layerIndex(er->id);
        if (i < 0) return makeError("layers/" + std::to_string(er->id) + ": no layer with id " + std::to_string(er->id));
        InsertLayer back{scene.layers[size_t(i)], size_t(i)};
        scene.layers.erase(scene.layers.begin() + i);
        return Edit{back, label};
    }
    if (const auto* mv = std::get_if<MoveLayer>(&e.op)) {
        const int i = scene.layerIndex(mv->id);
        if (i < 0) return makeError("layers/" + std::to_string(mv->id) + ": no layer with id " + std::to_string(mv->id));
        if (mv->index >= scene.layers.size()) return makeError("layers/" + std::to_string(mv->id) + ": index past the end of the layers");
        ScatterLayer L = std::move(scene.layers[size_t(i)]);
        scene.layers.erase(scene.layers.begin() + i);
        scene.layers.insert(scene.layers.begin() + std::ptrdiff_t(mv->index), std::move(L));
        return Edit{MoveLayer{mv->id, size_t(i)}, label};
    }
    if (const auto* ins = std::get_if<InsertOverride>(&e.op)) {
        const Address a = Address::scattered(ins->layer, ins->record.id);
        const int li = scene.layerIndex(ins->layer);
        if (li < 0) return makeError(where(a) + "no layer with id " + std::to_string(ins->layer));
        ScatterLayer& L = scene.layers[size_t(li)];
        if (L.findOverride(ins->record.id)) return makeError(where(a) + "the instance has an override record already");
        if (ins->index > L.overrides.size()) return makeError(where(a) + "index past the end of the overrides");
        if (!ins->record.deposit.preset.empty())
            if (Status s = checkPresetName(a, ins->record.deposit.preset, presets); !s) return s.takeError();
        L.overrides.insert(L.overrides.begin() + std::ptrdiff_t(ins->index), ins->record);
        return Edit{EraseOverride{ins->layer, ins->record.id}, label};
    }
    if (const auto* er = std::get_if<EraseOverride>(&e.op)) {
        const Address a = Address::scattered(er->layer, er->candidate);
        const int li = scene.layerIndex(er->layer);
        if (li < 0) return makeError(where(a) + "no layer with id " + std::to_string(er->layer));
        ScatterLayer& L = scene.layers[size_t(li)];
        for (size_t k = 0; k < L.overrides.size(); ++k)
            if (L.overrides[k].id == er->candidate) {
                InsertOverride back{er->layer, L.overrides[k], k};
                L.overrides.erase(L.overrides.begin() + std::ptrdiff_t(k));
                return Edit{back, label};
            }
        return makeError(where(a) + "the instance has no override record");
    }
    if (const auto* ins = std::get_if<InsertCamera>(&e.op)) {
        const std::string& n = ins->camera.name;
        if (n.empty() || n.find('/') != std::string::npos) return makeError("cameras/" + n + ": a camera's name must be non-empty, without '/'");
        if (scene.findCamera(n) && scene.findCamera(n)->name == n) return makeError("cameras/" + n + ": a camera named \"" + n + "\" exists already");
        if (ins->index > scene.cameras.size()) return makeError("cameras/" + n + ": index past the end of the cameras");
        if (!(ins->camera.farPlane > ins->camera.nearPlane)) return makeError("cameras/" + n + ": far must be greater than near");
        scene.cameras.insert(scene.cameras.begin() + std::ptrdiff_t(ins->index), ins->camera);
        return Edit{EraseCamera{n}, label};
    }
    if (const auto* er = std::get_if<EraseCamera>(&e.op)) {
        for (size_t k = 0; k < scene.cameras.size(); ++k)
            if (scene.cameras[k].name == er->name) {
                InsertCamera back{scene.cameras[k], k};
                scene.cameras.erase(scene.cameras.begin() + std::ptrdiff_t(k));
                return Edit{back, label};
            }
        return makeError("cameras/" + er->name + ": no camera named \"" + er->name + "\"");
    }
    if (const auto* ins = std::get_if<InsertAsset>(&e.op)) {
        const AssetDesc& d = ins->asset;
        const std::string w = "assets/" + d.name + ": ";
        if (d.name.empty() || d.name.find('/') != std::string::npos) return makeError(w + "an asset's name must be non-empty, without '/'");
        if (scene.findAsset(d.name)) return makeError(w + "an asset named \"" + d.name + "\" exists already");
        if (d.mesh.empty()) return makeError(w + "an asset needs a mesh");
        if (d.subdivision < 0 || d.subdivision > 6) return makeError(w + "subdivision must be 0 to 6");
        if (ins->index > scene.assets.size()) return makeError(w + "index past the end of the assets");
        if (scene.assets.size() >= kMaxSceneAssets) return makeError(w + "the scene has the most assets it can");
        scene.assets.insert(scene.assets.begin() + std::ptrdiff_t(ins->index), d);
        return Edit{EraseAsset{d.name}, label};
    }
    if (const auto* er = std::get_if<EraseAsset>(&e.op)) {
        const int i = scene.assetIndex(er->name);
        const std::string w = "assets/" + er->name + ": ";
        if (er->name.empty() || i < 0) return makeError(w + "no asset named \"" + er->name + "\"");
        if (scene.assets.size() == 1) return makeError(w + "the scene's only asset cannot be removed");
        if (std::vector<std::string> users = scene.assetUsers(er->name); !users.empty())
            return makeError(w + users.front() + (users.size() > 1 ? " and " + std::to_string(users.size() - 1) + " more use it" : " uses it") +
                             "; assign another asset to them first");
        InsertAsset back{scene.assets[size_t(i)], size_t(i)};
        scene.assets.erase(scene.assets.begin() + i);
        return Edit{back, label};
    }
    return std::nullopt;
}

// [SECTION] The timeline: the whole of it, keys, spreads, tracks
std::optional<Result<Edit>> applyTimeline(Scene& scene, const Edit& e) {
    const std::string& label = e.label;
    if (const auto* st = std::get_if<SetTimeline>(&e.op)) {
        // The reader's checks, all of them: the timeline written out and read back.
        Scene check;
        check.layers = scene.layers;  // what the targets may name
        check.instances = scene.instances;
        check.cameras = scene.cameras;
        check.hasTerrain = scene.hasTerrain;
        check.path = scene.path;
        OrderedJson root = OrderedJson::object();
        root["timeline"] = writeTimeline(st->timeline, scene);
        Result<Json> parsed = parseJsonStrict(root.dump(), "timeline");
        if (!parsed) return parsed.takeError();
        JsonErrors errs{"timeline", {}};
        JsonObject o(*parsed, "$", errs);
        readTimeline(o, check, errs);
        if (errs.failed()) return makeError(errs.message());
        Timeline old = std::move(scene.timeline);
        scene.timeline = st->timeline;
        assignKeyIds(scene.timeline);
        return Edit{SetTimeline{std::move(old)}, label};
    }
    if (const auto* ins = std::get_if<InsertKey>(&e.op)) return applyInsertKey(scene, *ins, label);
    if (const auto* er = std::get_if<EraseKey>(&e.op)) {
        Track* tr = trackOf(scene, er->track);
        if (!tr) return makeError(er->track + ": no track");
        const auto k = keyIt(*tr, er->key);
        if (k == tr->keys.end()) return makeError(er->track + ": no key " + std::to_string(er->key));
        if (tr->keys.size() == 1) {
            // The last key: the track goes, and comes back whole (its spread too).
            const size_t index = size_t(tr - scene.timeline.tracks.data());
            InsertTrack back{*tr, index};
            scene.timeline.tracks.erase(scene.timeline.tracks.begin() + std::ptrdiff_t(index));
            return Edit{std::move(back), label};
        }
        InsertKey back{er->track, *k};
        tr->keys.erase(k);
        return Edit{std::move(back), label};
    }
    if (const auto* set = std::get_if<SetKey>(&e.op)) {
        Track* tr = trackOf(scene, set->track);
        if (!tr) return makeError(set->track + ": no track");
        const auto k = keyIt(*tr, set->key);
        if (k == tr->keys.end()) return makeError(set->track + ": no key " + std::to_string(set->key));
        SetKey back{set->track, set->key, *k};
        *k = set->value;
        k->id = set->key;
        sortKeys(*tr);
        return Edit{std::move(back), label};
    }
    if (const auto* sp = std::get_if<SetSpread>(&e.op)) {
        Track* tr = trackOf(scene, sp->track);
        if (!tr) return makeError(sp->track + ": no track");
        SetSpread back{sp->track, tr->spread};
        tr->spread = sp->spread;
        return Edit{std::move(back), label};
    }
    if (const auto* ins = std::get_if<InsertTrack>(&e.op)) {
        const std::string& t = ins->track.target;
        if (trackOf(scene, t)) return makeError(t + ": a second track for it");
        if (ins->index > scene.timeline.tracks.size()) return makeError(t + ": index past the end of the tracks");
        if (scene.timeline.tracks.size() >= kMaxTracks) return makeError(t + ": the timeline has " + std::to_string(kMaxTracks) + " tracks, the limit");
        Track tr = ins->track;
        assignKeyIds(tr);
        scene.timeline.tracks.insert(scene.timeline.tracks.begin() + std::ptrdiff_t(ins->index), std::move(tr));
        return Edit{EraseTrack{t}, label};
    }
    if (const auto* er = std::get_if<EraseTrack>(&e.op)) {
        Track* tr = trackOf(scene, er->track);
        if (!tr) return makeError(er->track + ": no track");
        const size_t index = size_t(tr - scene.timeline.tracks.data());
        InsertTrack back{*tr, index};
        scene.timeline.tracks.erase(scene.timeline.tracks.begin() + std::ptrdiff_t(index));
        return Edit{std::move(back), label};
    }
    return std::nullopt;
}

// [SECTION] Presets
std::optional<Result<Edit>> applyPreset(const Scene& scene, PresetLibrary* presets, const Edit& e) {
    const std::string& label = e.label;
    if (const auto* ins = std::get_if<InsertPreset>(&e.op)) {
        const std::string& n = ins->preset.name;
        if (!presets) return makeError("presets/" + n + ": no preset library");
        if (!validPresetName(n)) return makeError("presets/" + n.substr(0, 64) + ": not a preset name (1-64 of a-z, 0-9, _ and -)");
        if (presets->find(n)) return makeError("presets/" + n + ": a preset named \"" + n + "\" exists already");
        if (presets->size() >= kMaxPresets) return makeError("presets/" + n + ": more than " + std::to_string(kMaxPresets) + " presets");
        presets->insert(ins->preset, ins->index);
        return Edit{ErasePreset{n}, label};
    }
    if (const auto* er = std::get_if<ErasePreset>(&e.op)) {
        if (!presets) return makeError("presets/" + er->name + ": no preset library");
        const int i = presets->indexOf(er->name);
        if (i < 0) return makeError("presets/" + er->name + ": no preset named \"" + er->name + "\"");
        if (presets->presets()[size_t(i)].origin == PresetOrigin::Builtin) return makeError("presets/" + er->name + ": a built-in preset cannot be deleted");
        if (std::string user = presetUser(scene, er->name); !user.empty())
            return makeError("presets/" + er->name + ": " + user + " uses it (give it another preset first)");
        InsertPreset back{presets->presets()[size_t(i)], size_t(i)};
        presets->remove(er->name);
        return Edit{std::move(back), label};
    }
    return std::nullopt;
}

// [SECTION] One edit, a batch
Result<Edit> applyOne(Scene& scene, PresetLibrary* presets, const Edit& e) {
    const std::string& label = e.label;
    if (const auto* set = std::get_if<SetProperty>(&e.op)) return applySet(scene, presets, *set, label);
    if (std::optional<Result<Edit>> r = applyObject(scene, presets, e)) return std::move(*r);
    if (std::optional<Result<Edit>> r = applyTimeline(scene, e)) return std::move(*r);
    if (std::optional<Result<Edit>> r = applyPreset(scene, presets, e)) return std::move(*r);
    const EditBatch& b = std::get<EditBatch>(e.op);
    EditBatch inverse;
    for (const Edit& x : b.edits) {
        Result<Edit> inv = applyOne(scene, presets, x);
        if (!inv) {
            // Roll back what was applied: the document is as it was before the batch.
            for (auto it = inverse.edits.rbegin(); it != inverse.edits.rend(); ++it) (void)applyOne(scene, presets, *it);
            return inv.takeError();
        }
        inverse.edits.push_back(std::move(*inv));
    }
    std::reverse(inverse.edits.begin(), inverse.edits.end());
    return Edit{std::move(inverse), label};
}

}  // namespace

Result<Edit> applyEdit(Scene& scene, PresetLibrary* presets, const Edit& e) {
    Result<Edit> inverse = applyOne(scene, presets, e);
    if (!inverse) return inverse;
    // The tracks the edit touched, checked once it is all applied (a batch may move keys past
    // each other): a broken one undoes the whole edit.
    std::vector<std::string> tracks;
    editTracks(e, tracks);
    std::sort(tracks.begin(), tracks.end());
    tracks.erase(std::unique(tracks.begin(), tracks.end()), tracks.end());
    for (const std::string& t : tracks)
        if (const Track* tr = findTrack(scene.timeline, t))
            if (Status ok = checkTrack(*tr, scene); !ok) {
                (void)applyOne(scene, presets, *inverse);
                return ok.takeError();
            }
    return inverse;
}

void editTracks(const Edit& e, std::vector<std::string>& tracks, bool* trackSetChanged) {
    std::visit(
        [&](const auto& op) {
            using T = std::decay_t<decltype(op)>;
            if constexpr (std::is_same_v<T, InsertKey> || std::is_same_v<T, EraseKey> || std::is_same_v<T, SetKey> || std::is_same_v<T, SetSpread> ||
                          std::is_same_v<T, EraseTrack>) {
                tracks.push_back(op.track);
                // A first key makes its track, a last key's erasure removes it.
                if constexpr (std::is_same_v<T, InsertKey> || std::is_same_v<T, EraseKey> || std::is_same_v<T, EraseTrack>)
                    if (trackSetChanged) *trackSetChanged = true;
            } else if constexpr (std::is_same_v<T, InsertTrack>) {
                tracks.push_back(op.track.target);
                if (trackSetChanged) *trackSetChanged = true;
            } else if constexpr (std::is_same_v<T, EditBatch>) {
                for (const Edit& x : op.edits) editTracks(x, tracks, trackSetChanged);
            }
        },
        e.op);
}

uint32_t nextKeyId(const Track& t) {
    uint32_t m = 0;
    for (const Key& k : t.keys) m = std::max(m, k.id);
    return m + 1;
}

void assignKeyIds(Track& tr) {
    uint32_t next = nextKeyId(tr);
    for (Key& k : tr.keys)
        if (k.id == 0) k.id = next++;
}

void assignKeyIds(Timeline& t) {
    for (Track& tr : t.tracks) assignKeyIds(tr);
}

const Track* findTrack(const Timeline& t, const std::string& target) {
    for (const Track& tr : t.tracks)
        if (tr.target == target) return &tr;
    return nullptr;
}

const Key* findKey(const Timeline& t, const std::string& track, uint32_t key) {
    const Track* tr = findTrack(t, track);
    if (!tr) return nullptr;
    for (const Key& k : tr->keys)
        if (k.id == key) return &k;
    return nullptr;
}

Edit setProperty(const Address& a, PropValue v, std::string label) {
    if (label.empty()) label = a.property;
    return Edit{SetProperty{a, std::move(v)}, std::move(label)};
}

Edit addInstance(const Scene& scene, Instance inst) {
    if (inst.id == 0) inst.id = scene.nextInstanceId();
    return Edit{InsertInstance{inst, scene.instances.size()}, "Add instance"};
}

Edit duplicateInstance(const Scene& scene, uint32_t id) {
    const int i = scene.instanceIndex(id);
    if (i < 0) return Edit{EditBatch{}, "Duplicate"};
    Instance copy = scene.instances[size_t(i)];
    copy.id = scene.nextInstanceId();
    return Edit{InsertInstance{copy, size_t(i) + 1}, "Duplicate instance"};
}

Edit addLayer(const Scene& scene, ScatterLayer layer) {
    if (layer.id == 0) layer.id = scene.nextLayerId();
    if (layer.name.empty() || scene.findLayer(layer.name)) {
        const std::string base = layer.name.empty() ? "layer" : layer.name;
        for (int k = 1;; ++k) {
            std::string n = base + " " + std::to_string(k);
            if (!scene.findLayer(n)) {
                layer.name = n;
                break;
            }
        }
    }
    if (layer.asset.empty() || !scene.findAsset(layer.asset)) layer.asset = scene.assets.empty() ? "rock" : scene.assets.front().name;
    return Edit{InsertLayer{layer, scene.layers.size()}, "Add layer"};
}

Edit batch(std::vector<Edit> edits, std::string label) { return Edit{EditBatch{std::move(edits)}, std::move(label)}; }

Edit addAsset(const Scene& scene, AssetDesc asset) {
    if (asset.name.empty() || scene.findAsset(asset.name)) {
        const std::string base = asset.name.empty() ? "asset" : asset.name;
        for (int k = 2;; ++k)
            if (!scene.findAsset(base + " " + std::to_string(k))) {
                asset.name = base + " " + std::to_string(k);
                break;
            }
    }
    std::string label = "Import " + asset.name;
    return Edit{InsertAsset{std::move(asset), scene.assets.size()}, std::move(label)};
}

Edit addCamera(const Scene& scene, Camera camera) {
    auto taken = [&](const std::string& n) {
        for (const Camera& c : scene.cameras)
            if (c.name == n) return true;
        return false;
    };
    if (camera.name.empty() || taken(camera.name))
        for (int k = 1;; ++k)
            if (!taken("view " + std::to_string(k))) {
                camera.name = "view " + std::to_string(k);
                break;
            }
    std::string label = "Bookmark " + camera.name;
    return Edit{InsertCamera{std::move(camera), scene.cameras.size()}, std::move(label)};
}

bool touchesTimeline(const Edit& e) {
    if (std::holds_alternative<SetTimeline>(e.op)) return true;
    if (const auto* b = std::get_if<EditBatch>(&e.op))
        for (const Edit& x : b->edits)
            if (touchesTimeline(x)) return true;
    return false;
}

std::string presetUser(const Scene& s, const std::string& name) {
    if (s.deposit.preset == name) return "deposit/preset";
    if (s.terrainDeposit.preset == name) return "terrain/deposit/preset";
    for (const ScatterLayer& L : s.layers) {
        if (L.deposit.preset == name) return "layers/" + std::to_string(L.id) + "/deposit/preset";
        for (const InstanceOverride& o : L.overrides)
            if (o.deposit.preset == name) return "layers/" + std::to_string(L.id) + "/instances/" + std::to_string(o.id) + "/deposit/preset";
    }
    for (const Instance& i : s.instances)
        if (i.deposit.preset == name) return "instances/" + std::to_string(i.id) + "/deposit/preset";
    for (const Track& t : s.timeline.tracks)
        for (const Key& k : t.keys)
            if (const std::string* v = std::get_if<std::string>(&k.value); v && *v == name) return "a key of the track " + t.target;
    return "";
}

bool sameTargets(const Edit& a, const Edit& b) {
    if (std::holds_alternative<SetTimeline>(a.op)) return std::holds_alternative<SetTimeline>(b.op);
    // A key set or a spread set is absolute: a drag's frames merge.
    if (const auto* x = std::get_if<SetKey>(&a.op)) {
        const auto* y = std::get_if<SetKey>(&b.op);
        return y && x->track == y->track && x->key == y->key;
    }
    if (const auto* x = std::get_if<SetSpread>(&a.op)) {
        const auto* y = std::get_if<SetSpread>(&b.op);
        return y && x->track == y->track;
    }
    if (const auto* x = std::get_if<SetProperty>(&a.op)) {
        const auto* y = std::get_if<SetProperty>(&b.op);
        return y && x->address == y->address;
    }
    const auto* x = std::get_if<EditBatch>(&a.op);
    const auto* y = std::get_if<EditBatch>(&b.op);
    if (!x || !y || x->edits.size() != y->edits.size() || x->edits.empty()) return false;
    for (size_t i = 0; i < x->edits.size(); ++i)
        if (!sameTargets(x->edits[i], y->edits[i])) return false;
    return true;
}

void editTargets(const Edit& e, std::vector<Address>& out) {
    std::visit(
        [&](const auto& op) {
            using T = std::decay_t<decltype(op)>;
            if constexpr (std::is_same_v<T, SetProperty>) out.push_back(op.address);
            else if constexpr (std::is_same_v<T, InsertInstance>) out.push_back(Address::instance(op.instance.id));
            else if constexpr (std::is_same_v<T, EraseInstance>) out.push_back(Address::instance(op.id));
            else if constexpr (std::is_same_v<T, InsertLayer>) out.push_back(Address::layer(op.layer.id));
            else if constexpr (std::is_same_v<T, EraseLayer> || std::is_same_v<T, MoveLayer>) out.push_back(Address::layer(op.id));
            else if constexpr (std::is_same_v<T, InsertOverride>) out.push_back(Address::scattered(op.layer, op.record.id));
            else if constexpr (std::is_same_v<T, EraseOverride>) out.push_back(Address::scattered(op.layer, op.candidate));
            else if constexpr (std::is_same_v<T, InsertCamera> || std::is_same_v<T, EraseCamera>) {
                Address c = Address::of(ObjectKind::Camera);
                if constexpr (std::is_same_v<T, InsertCamera>) c.name = op.camera.name;
                else c.name = op.name;
                out.push_back(c);
            } else if constexpr (std::is_same_v<T, InsertAsset> || std::is_same_v<T, EraseAsset>) {
                Address p = Address::of(ObjectKind::Asset);
                if constexpr (std::is_same_v<T, InsertAsset>) p.name = op.asset.name;
                else p.name = op.name;
                out.push_back(p);
            } else if constexpr (std::is_same_v<T, InsertPreset> || std::is_same_v<T, ErasePreset>) {
                Address p = Address::of(ObjectKind::Preset);
                if constexpr (std::is_same_v<T, InsertPreset>) p.name = op.preset.name;
                else p.name = op.name;
                out.push_back(p);
            } else if constexpr (std::is_same_v<T, EditBatch>) {
                for (const Edit& x : op.edits) editTargets(x, out);
            } else {
                // The timeline's: no object (the world sees touchesTimeline() and editTracks()).
            }
        },
        e.op);
}

}  // namespace scree
