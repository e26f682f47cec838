// The kinds of object a scene holds, each described once (docs/ARCHITECTURE.md, "Object kinds"):
// how an address names it, its blocks and their property tables, where their values live in the
// document, what the world recomputes when one changes (its Scope, which is also what an animated
// track on it touches), which of its properties a timeline may key, and how the editor names it.
// Addresses (scene/Address.h), edits (scene/Edit.h), the world (world/World.cpp, Animation.cpp),
// the inspector and the outliner read these descriptors instead of switching on the kind.
//
//   const KindDesc& k = describe(ObjectKind::Layer);     // head "layers", identified by id
//   const BlockDesc* b = k.block(Block::Variation);       // variationProperties(), Scope::LayerVariation
//   std::string t = k.title(Address::layer(3), scene);    // "Layer stones"
//
// Adding a kind: its enumerator, its struct and tables, and one entry in Kinds.cpp.
#pragma once
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/Property.h"
#include "core/Result.h"

namespace scree {

struct Address;
struct Scene;
class PresetLibrary;
struct Property;

enum class ObjectKind : uint8_t { SceneDeposit, Terrain, Asset, Layer, LayerInstance, Instance, Sun, Sky, Camera, Render, Preset, Timeline };
constexpr size_t kObjectKindCount = 12;

// A part of an object with its own table: an address's middle segment (layers/3/deposit/coverage).
enum class Block : uint8_t { None, Deposit, Variation, Erosion, Heightmap, Textures, Terrain };
const char* blockName(Block b);                      // "" for None, "deposit", ...
std::optional<Block> blockNamed(std::string_view name);  // nullopt when no block has the name

// How an address names an object after its head.
enum class Ident : uint8_t {
    Single,     // "sun"
    Id,         // "layers/<id>", "instances/<id>"
    Candidate,  // "layers/<id>/instances/<candidate>"
    Name,       // "cameras/<name>", "presets/<name>"
};

// What a change of a block's properties makes the world recompute, and what an animated track
// on one of them touches (world/World.cpp, world/Animation.cpp).
enum class Scope : uint8_t {
    None,               // nothing drawn depends on it (a layer's name, the timeline's settings)
    Sun, Sky, Cameras, Render,  // no rows: the renderer's frame state
    AllRows,            // every row's deposit (the scene-wide deposit block)
    PresetRows,         // the rows drawn with the preset (its parameters, its mapping)
    PresetList,         // presets added or removed: every row's preset index may move
    Assets,             // the mesh, maps, the terrain: reloaded through the asset cache
    TerrainRow,         // the terrain's deposit
    PlacedTransform,    // a hand-placed instance's matrix
    PlacedDeposit,      // a hand-placed instance's deposit
    PlacedList,         // hand-placed instances added or removed
    LayerDeposit,       // a layer's deposit base: its rows
    LayerVariation,     // a layer's variation draws: its rows
    LayerPlacement,     // a layer's rules: re-thinned (placement properties only)
    LayerList,          // layers added, removed or reordered
    ScatteredDeposit,   // a scattered instance's deposit
    ScatteredPlacement, // a scattered instance moved, turned, scaled, deleted or released
};

// How an object is drawn: the instance table's row kinds (world/World.h).
enum class Drawn : uint8_t { No, Placed, Scattered, Terrain };

struct BlockDesc {
    Block block = Block::None;
    const PropertyTable& (*table)() = nullptr;  // null for deposit blocks: depositProperties() and "preset"
    bool deposit = false;                       // an override block: each value set here or inherited, and a preset name
    Scope scope = Scope::None;
    const char* section = nullptr;              // the inspector's section title (null: not shown)
    bool background = false;                    // the inspector applies it on release; rebuilt on a worker thread
    const char* notAnimated = nullptr;          // why its properties cannot be keyed (null: the animatable ones can)
    bool presetKeyable = true;                  // deposit blocks: whether its preset name may be keyed
    // Where its values live: the struct its table's accessors take (a DepositOverride for deposit
    // blocks); null when the object has none yet (a scattered instance without an override record).
    void* (*storage)(const Address& a, Scene& s, PresetLibrary* lib) = nullptr;

    const PropertyTable& properties() const;    // the table (depositProperties() for deposit blocks)
};

struct KindDesc {
    ObjectKind kind;
    const char* head;   // the address's first segment
    Ident ident;
    const char* noun;   // "a layer" (messages)
    std::vector<BlockDesc> blocks;  // in the inspector's order; several may share Block::None (a preset's own and its parameters)
    Scope objectScope = Scope::None;  // the object inserted or erased
    Drawn drawn = Drawn::No;
    std::optional<Block> ownDeposit = std::nullopt;  // the block where the object's own deposit lives (the preset's target)
    const char* sceneLabel = nullptr; // the outliner's "Scene" group (singletons); null: listed elsewhere
    const char* notAnimated = nullptr;  // why nothing of it can be keyed (null: its blocks say)
    bool propertyOnly = false;        // its addresses always name a property ("deposit/<parameter>")
    // The object exists in the document (the error names the address).
    Status (*exists)(const Address& a, const Scene& s, const PresetLibrary* lib) = nullptr;
    // A scattered instance gets its override record when a first property is set: makes it (false
    // when the layer holds the most records it can; null: the storage always exists).
    bool (*makeRecord)(const Address& a, Scene& s) = nullptr;
    // The kind's own rules for a value a table row cannot say (a layer's unique name, a camera's
    // far beyond its near), before the row's own checks. May rewrite the value and the address
    // the inverse names, and set `accepted` for a value the row's range does not hold (a layer's
    // count of -1: back to its density).
    Status (*checkSet)(const Address& a, const Property& p, PropValue& value, Address& inverse, bool& accepted, const Scene& s) = nullptr;
    // Names for people: "stones #12", "rock 3", "sun"; the inspector's heading "Layer stones".
    std::string (*name)(const Address& a, const Scene& s) = nullptr;
    std::string (*title)(const Address& a, const Scene& s) = nullptr;

    // The first block `b` whose table has `property` (any block `b` when `property` is empty).
    const BlockDesc* block(Block b, std::string_view property = {}) const;
};

const KindDesc& describe(ObjectKind k);
std::span<const KindDesc> objectKinds();

}  // namespace scree
