// Addresses: the stable names of everything editable (docs/ARCHITECTURE.md, "Addresses"). Edits, undo records,
// timeline tracks, picking results and the inspector all speak in addresses; they survive
// renames, reordering and regeneration because they name ids, not positions:
//
//   terrain, terrain/height, terrain/erosion/droplets, terrain/heightmap/min_height,
//   terrain/textures/diffuse, terrain/deposit/coverage
//   deposit/coverage, deposit/preset                    the scene-wide deposit block
//   assets/<name>, assets/<name>/subdivision, assets/<name>/textures/diffuse  (asset/... : the first asset)
//   layers/<id>, layers/<id>/spacing, layers/<id>/deposit/coverage, layers/<id>/variation/hue
//   layers/<id>/instances/<k>, .../position, .../deleted, .../deposit/coverage   (candidate k)
//   instances/<id>, instances/<id>/position, instances/<id>/deposit/preset
//   sun/intensity, sky/color, render/exposure, cameras/<name>/fov
//   presets/<name>, presets/<name>/coverage, presets/<name>/terrain/coverage,
//   presets/<name>/mapping, presets/<name>/textures/diffuse
//
//   Result<Address> a = resolveAddress("layers/3/deposit/coverage", scene, &presets);
//   Result<PropValue> v = readAddress(*a, scene, &presets);
#pragma once
#include <compare>
#include <cstdint>
#include <string>
#include <string_view>

#include "core/Property.h"
#include "core/Result.h"
#include "scene/Kinds.h"
#include "scene/Scene.h"

namespace scree {

struct Address {
    ObjectKind kind = ObjectKind::Sun;
    uint32_t id = 0;         // Layer, LayerInstance: the layer's id; Instance: the instance's id
    uint32_t candidate = 0;  // LayerInstance: the scattered instance's candidate id
    std::string name;        // Camera, Preset: its name
    Block block = Block::None;  // a sub-block: deposit, variation, erosion, heightmap, textures, terrain (scene/Kinds.h)
    std::string property;    // "" for the object (or block) itself

    static Address instance(uint32_t id) { return make(ObjectKind::Instance, id, 0); }
    static Address layer(uint32_t id) { return make(ObjectKind::Layer, id, 0); }
    static Address scattered(uint32_t layer, uint32_t candidate) { return make(ObjectKind::LayerInstance, layer, candidate); }
    static Address of(ObjectKind k) { return make(k, 0, 0); }
    // The same object's property: Address::layer(3).with(Block::Deposit, "coverage").
    Address with(Block b, std::string propertyName) const {
        Address a = *this;
        a.block = b;
        a.property = std::move(propertyName);
        return a;
    }
    Address with(std::string propertyName) const { return with(Block::None, std::move(propertyName)); }

    std::string str() const;    // the canonical text
    const KindDesc& desc() const { return describe(kind); }
    Address object() const;     // the same object, without block and property
    bool isProperty() const { return !property.empty(); }
    auto operator<=>(const Address&) const = default;

private:
    static Address make(ObjectKind k, uint32_t id, uint32_t candidate) {
        Address a;
        a.kind = k;
        a.id = id;
        a.candidate = candidate;
        return a;
    }
};

// The syntax only (no scene needed): "layers/x" or "sun/" are errors naming the address.
Result<Address> parseAddress(std::string_view text);
// The syntax and the target: the object exists in the scene (presets: in the library), the
// property in its table. "layers/9/spacing: no layer with id 9"; "sun/intensty: the sun has no
// property \"intensty\"". A scattered instance's candidate id is not checked here (the scene does
// not know a layer's candidates; World::resolve does).
Result<Address> resolveAddress(std::string_view text, const Scene& scene, const PresetLibrary* presets);
Status checkAddress(const Address& a, const Scene& scene, const PresetLibrary* presets);

// What an address's property is: its table row, and where its value lives in the document.
struct PropertyRef {
    const Property* property = nullptr;  // null for the "preset" of a deposit block (a name)
    void* object = nullptr;              // the struct the property's accessor takes
    DepositOverride* override = nullptr; // set for deposit blocks: values by mask (monostate: inherited)
    size_t index = 0;                    // the property's index in its table (deposit: the mask bit)
    bool presetName = false;             // the "preset" of a deposit block
    const BlockDesc* block = nullptr;    // the block's descriptor (scene/Kinds.h)
    bool missing = false;                // the storage does not exist yet (a scattered instance without an override record)
};

// Finds a property address's value in the document. For a scattered instance without an
// override record, `object` is null and reads give monostate (not overridden).
Result<PropertyRef> findProperty(const Address& a, Scene& scene, PresetLibrary* presets);
Result<PropValue> readAddress(const Address& a, const Scene& scene, const PresetLibrary* presets);
// The property's table entry (nullptr for deposit "preset" names).
Result<const Property*> propertyOf(const Address& a);

// What a timeline track may target (anim/Timeline.h): an animatable property of the scene's
// deposit, the terrain's, a layer's (deposit and variation), a scattered or hand-placed
// instance's deposit, a hand-placed instance's transform, the sun, the sky, a camera, the render
// exposure. The error says why not ("layers/1/spacing: \"spacing\" cannot be animated").
struct TrackTarget {
    Address address;
    const Property* property = nullptr;  // null: a deposit block's preset name (stepped)
};
Result<TrackTarget> trackTarget(std::string_view target, const Scene& s);

}  // namespace scree
