// Addresses, read and written through the kinds' descriptors (scene/Kinds.h): the syntax is
// head/ident[/block]/property, where the ident is the kind's (an id, a candidate, a name).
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

std::string heads() {
    std::string h;
    for (const KindDesc& k : objectKinds()) {
        if (k.ident == Ident::Candidate) continue;  // shares "layers"
        h += (h.empty() ? "" : ", ") + std::string(k.head);
    }
    return h;
}

// The block of an address, checked against its kind (any block of that name when the property
// is empty).
Result<const BlockDesc*> blockOf(const Address& a) {
    const KindDesc& k = a.desc();
    if (const BlockDesc* b = k.block(a.block)) return b;
    return makeError(a.str() + ": " + k.noun + " has no block \"" + blockName(a.block) + "\"");
}
}  // namespace

std::string Address::str() const {
    const KindDesc& k = desc();
    std::string s = k.head;
    if (kind == ObjectKind::Asset && name.empty()) s = "asset";  // the first asset, as scenes before version 7 named it
    switch (k.ident) {
        case Ident::Single: break;
        case Ident::Id: s += "/" + std::to_string(id); break;
        case Ident::Candidate: s += "/" + std::to_string(id) + "/instances/" + std::to_string(candidate); break;
        case Ident::Name:
            if (!name.empty() || kind != ObjectKind::Asset) s += "/" + name;
            break;
    }
    if (block != Block::None) s += "/" + std::string(blockName(block));
    if (!property.empty()) s += "/" + property;
    return s;
}

Address Address::object() const {
    Address o = *this;
    o.block = Block::None;
    o.property.clear();
    return o;
}

Result<Address> parseAddress(std::string_view text) {
    auto bad = [&](const std::string& why) -> Result<Address> { return makeError(clip(text) + ": " + why); };
    if (text.empty()) return makeError("(empty address): not an address");
    std::vector<std::string_view> seg = split(text);
    for (std::string_view s : seg)
        if (s.empty()) return bad("empty part in the address");
    // "asset/..." (scenes and scripts before several assets): the scene's first asset, its name
    // filled in by resolveAddress().
    std::vector<std::string_view> legacy;
    if (seg[0] == "asset") {
        legacy = {"assets", ""};
        legacy.insert(legacy.end(), seg.begin() + 1, seg.end());
        seg = legacy;
    }
    // The kind: by its head, the candidate form before the id form ("layers/1/instances/4").
    const KindDesc* kind = nullptr;
    for (const KindDesc& k : objectKinds()) {
        if (seg[0] != k.head) continue;
        if (k.ident == Ident::Candidate && !(seg.size() >= 3 && seg[2] == "instances")) continue;
        if (!kind || k.ident == Ident::Candidate) kind = &k;
    }
    if (!kind) return bad("no such object (" + heads() + ")");
    Address a;
    a.kind = kind->kind;
    size_t i = 1;
    switch (kind->ident) {
        case Ident::Single: break;
        case Ident::Id:
            if (seg.size() < 2 || !parseId(seg[1], a.id)) return bad(std::string("expected ") + kind->head + "/<id>");
            i = 2;
            break;
        case Ident::Candidate:
            if (!parseId(seg[1], a.id)) return bad("expected layers/<id>");
            if (seg.size() < 4 || !parseId(seg[3], a.candidate)) return bad("expected layers/<id>/instances/<candidate>");
            i = 4;
            break;
        case Ident::Name:
            if (seg.size() < 2) return bad(std::string("expected ") + kind->head + "/<name>");
            a.name = std::string(seg[1]);
            i = 2;
            break;
    }
    if (i >= seg.size()) {
        // A single object with nothing after its head names one of its properties: "deposit"
        // alone is not an address (the scene's deposit has no object of its own to select).
        if (kind->propertyOnly) return bad(std::string("expected ") + kind->head + "/<parameter>");
        return a;
    }
    // [block] property: a block only when a property follows it.
    if (i + 1 < seg.size()) {
        std::optional<Block> b = blockNamed(seg[i]);
        if (b && kind->block(*b)) {
            a.block = *b;
            ++i;
        }
    }
    if (i + 1 != seg.size()) {
        if (kind->propertyOnly) return bad(std::string("expected ") + kind->head + "/<parameter>");
        return bad("too many parts");
    }
    a.property = std::string(seg[i]);
    return a;
}

Result<const Property*> propertyOf(const Address& a) {
    if (a.property.empty()) return makeError(a.str() + ": names an object, not a property");
    Result<const BlockDesc*> b = blockOf(a);
    if (!b) return b.takeError();
    const KindDesc& k = a.desc();
    const BlockDesc* d = k.block(a.block, a.property);
    if (d && d->deposit && a.property == "preset") return static_cast<const Property*>(nullptr);
    if (d) {
        const Property* p = d->properties().find(a.property);
        if (std::string_view(p->name) == "id") return makeError(a.str() + ": ids are fixed (they are what addresses name)");
        return p;
    }
    const std::string blockPart = a.block == Block::None ? "" : std::string("'s ") + blockName(a.block);
    return makeError(a.str() + ": " + k.noun + blockPart + " has no property \"" + clip(a.property) + "\"");
}

Status checkAddress(const Address& a, const Scene& scene, const PresetLibrary* presets) {
    const KindDesc& k = a.desc();
    if (Status s = k.exists(a, scene, presets); !s) return s;
    if (a.property.empty()) return a.block == Block::None ? okStatus() : makeError(a.str() + ": names a block, not a property");
    Result<const Property*> p = propertyOf(a);
    if (!p) return p.takeError();
    return okStatus();
}

Result<Address> resolveAddress(std::string_view text, const Scene& scene, const PresetLibrary* presets) {
    Result<Address> a = parseAddress(text);
    if (!a) return a;
    if (a->kind == ObjectKind::Asset && a->name.empty() && !scene.assets.empty()) a->name = scene.assets.front().name;
    if (Status s = checkAddress(*a, scene, presets); !s) return s.takeError();
    return a;
}

Result<PropertyRef> findProperty(const Address& a, Scene& scene, PresetLibrary* presets) {
    if (Status s = checkAddress(a, scene, presets); !s) return s.takeError();
    if (a.property.empty()) return makeError(a.str() + ": names an object, not a property");
    Result<const Property*> prop = propertyOf(a);
    if (!prop) return prop.takeError();
    const BlockDesc* b = a.desc().block(a.block, a.property);
    PropertyRef r;
    r.property = *prop;
    r.block = b;
    void* storage = b->storage(a, scene, presets);
    r.missing = storage == nullptr;
    if (b->deposit) {
        r.presetName = *prop == nullptr;
        if (*prop) r.index = size_t(depositProperties().indexOf(a.property));
        if (storage) {
            r.override = static_cast<DepositOverride*>(storage);
            r.object = &r.override->values;
        }
    } else {
        r.object = storage;
        if (*prop) r.index = size_t(b->properties().indexOf(a.property));
    }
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
