// The world: the scene document as the renderer draws it (docs/ARCHITECTURE.md, "The world"). It holds the document
// (scene and presets), the assets (world/AssetCache.h: cached by their inputs) and one flat
// instance table, a row per drawn instance — hand-placed ones, then each layer's scattered ones
// in id order, then the terrain — with its world matrix and its resolved deposit block, built by
// one resolution path (scene/DepositResolution.h).
//
// Edits go through apply(): the document changes (the inverse comes back, for undo) and only
// what the edit touches is recomputed, and marked changed for the renderer: one instance's
// coverage, one row; a layer's coverage, its rows; a rule, that layer re-thinned from its cached
// candidates (later layers only when their overlap changed); the sun or the sky, no rows.
//
//   Result<std::unique_ptr<World>> w = World::load("content/scenes/default.json");
//   Result<Edit> undo = (*w)->apply(setProperty(*parseAddress("layers/1/deposit/coverage"), 0.8f));
//   (*w)->apply(*undo);                        // as it was, bit for bit
//   const InstanceTable& t = (*w)->table();    // what the renderer uploads
#pragma once
#include <cstdint>
#include <deque>
#include <glm/mat4x4.hpp>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/Result.h"
#include "scatter/Scatter.h"
#include "scene/Address.h"
#include "scene/Edit.h"
#include "scene/Scene.h"
#include "world/AssetCache.h"

namespace scree {

enum class RowKind : uint8_t { Placed, Scattered, Terrain };
struct AnimationTrack;  // world/Animation.h

struct RowId {
    RowKind kind = RowKind::Placed;
    uint32_t layer = 0;  // Scattered: the layer's id
    uint32_t id = 0;     // Placed: the instance's id; Scattered: the candidate id
    bool operator==(const RowId&) const = default;
};

// Field bits of a row change: bit i for deposit parameter i (depositProperties() order), and:
namespace rowfield {
constexpr uint64_t kDeposit = (1ull << kDepositParamCount) - 1;
constexpr uint64_t kPreset = 1ull << 40;     // the preset (texture layer, mapping, colouriser)
constexpr uint64_t kTransform = 1ull << 41;  // the world matrix
constexpr uint64_t kShelter = 1ull << 42;    // the unvaried direction that picks a shelter map
constexpr uint64_t kAll = kDeposit | kPreset | kTransform | kShelter;
}  // namespace rowfield

// One row per drawn instance. Rows [0, placed) are hand-placed (scene order), then the scattered
// rows of layer i in [layerBegin[i], layerBegin[i + 1]), then the terrain's row (last).
struct InstanceTable {
    std::vector<RowId> ids;
    std::vector<glm::mat4> model;
    std::vector<DepositParams> deposit;     // resolved, variation included
    std::vector<int32_t> preset;            // index into the world's presets
    std::vector<glm::vec3> shelterDirection;// the direction before variation, normalised (selects a shelter map)
    std::vector<uint16_t> asset;            // the scene asset each row draws (index into Scene::assets; 0 for the terrain)
    size_t placed = 0;
    std::vector<size_t> layerBegin;         // per layer + 1, absolute row indices
    size_t size() const { return ids.size(); }
    size_t terrainRow() const { return ids.size() - 1; }  // valid when the scene has a terrain
    bool hasTerrain = false;
    bool operator==(const InstanceTable& o) const;  // row for row, bit for bit
};

// What changed since a revision: rows (by range and fields) and the rest.
struct WorldChanges {
    bool everything = false;       // the consumer is too far behind: take it all again
    bool rowsMoved = false;        // rows were added, removed or reordered from `movedFrom` on
    size_t movedFrom = SIZE_MAX;
    struct Rows {
        size_t begin, end;
        uint64_t fields;
    };
    std::vector<Rows> rows;
    bool rock = false, terrain = false, rockMaps = false, terrainMaps = false, presetMaps = false;
    bool sun = false, sky = false, render = false, cameras = false;
    bool any() const;
};

struct WorldStats {
    size_t rowsResolved = 0;   // by the last apply()
    size_t documentCopies = 0; // evaluated copies of the whole document the last apply() made (an animated level's edits make none)
    size_t layersPlaced = 0;   // layers re-thinned by the last apply()
    double applyMs = 0.0;
};

class World {
public:
    static Result<std::unique_ptr<World>> load(const std::string& scenePath);
    static Result<std::unique_ptr<World>> create(Scene scene);
    World(const World&) = delete;
    World& operator=(const World&) = delete;
    ~World();

    // The document, as edits leave it and saving writes it.
    const Scene& scene() const { return mScene; }
    // The document at the current time: every track's value at time() written over the scene
    // (the scene itself when it has no tracks). The renderer and the tools read the sun, the sky,
    // the cameras and the render settings here.
    const Scene& evaluated() const { return mTimed ? *mTimed : mScene; }
    float time() const { return mTime; }
    // Evaluates the timeline at t (seconds): a pure function of the document and t, so scrubbing
    // backwards gives the same rows as playing forwards. Only the animated rows are written and
    // marked changed (with the fields their tracks touch), and the sun, sky, cameras or render
    // settings when a track animates them. A world starts at the timeline's "time".
    void evaluate(float t);
    const PresetLibrary& presets() const { return mPresets; }
    // When each rock of a layer starts the layer's spread track (seconds after the track's own
    // time; per rock in the layer's row order), for the editor's overlay: the track on `property`
    // (a deposit parameter), or the layer's first spread track when empty. Empty: no spread.
    std::vector<float> spreadOffsets(uint32_t layerId, const std::string& property = "") const;
    const InstanceTable& table() const { return mTable; }
    // The deposit parameters an object is drawn with at the current time, timeline included (what
    // the inspector shows for a value the object does not set): a rock's or the terrain's row; a
    // layer's base with its tracks at the time (a spread track's value at the time itself, which
    // its rocks play with their offsets); the scene's deposit; a preset's own parameters. Fails for
    // objects that have no deposit.
    Result<DepositParams> depositOf(const Address& object) const;
    const ScatterResult& scatter() const { return mScatter; }
    // The Poisson candidates layer `layer` (an index) thins (candidate k at [k]); null when the
    // layer has none (no terrain). What the editor's brush chooses among.
    const std::vector<glm::vec2>* candidatesOf(size_t layer) const;
    // Assets (shared with the cache; never null once created, but the terrain without one): one
    // rock and one map set per scene asset, in Scene::assets order; rock() is the first.
    size_t assetCount() const { return mRocks.size(); }
    const RockAsset& rock(size_t asset = 0) const { return *mRocks[asset]; }
    const RockAsset& rockOfRow(size_t row) const { return *mRocks[row < mTable.asset.size() ? mTable.asset[row] : 0]; }
    const Heightfield* terrain() const { return mTerrain.get(); }
    const MaterialImages& rockMaps(size_t asset = 0) const { return *mRockMaps[asset]; }
    const MaterialImages& terrainMaps() const { return *mTerrainMaps; }
    const std::vector<PresetImages>& presetMaps() const { return *mPresetMaps; }
    const AssetCache& cache() const { return mCache; }
    const WorldStats& stats() const { return mStats; }

    // Applies an edit to the document and updates the world; returns the inverse. On error
    // nothing changed.
    Result<Edit> apply(const Edit& e);
    // Hands the world a terrain built for `like`'s terrain settings (off the main thread), so that
    // the edit that makes the document's settings equal to those finds it in the cache.
    void adoptTerrain(const Scene& like, std::shared_ptr<const Heightfield> terrain) { mCache.adoptTerrain(like, std::move(terrain)); }
    // Replaces the preset library (the editor's preset preview takes the document's presets, edits
    // included): every row resolves again; not an edit (no inverse).
    Status replacePresets(PresetLibrary presets);
    // Saves preset `name` as <folder>/<name>.json (atomically) and remembers its new file.
    Status savePreset(const std::string& name, const std::string& folder) { return mPresets.savePreset(name, folder); }
    // Replaces the whole document (a file opened, a test's scene): assets come from the cache.
    Status reset(Scene scene);

    // The address of a row's object (instances/<id>, layers/<id>/instances/<k>, terrain).
    Address addressOf(size_t row) const;
    // The row of an object address; -1 when it is not drawn (a deleted or rule-rejected instance).
    long rowOf(const Address& a) const;
    // Syntax, existence in the document, and for scattered instances the candidate's existence.
    Result<Address> resolve(std::string_view address) const;

    // Changes since `revision` (0: everything); revision() is the current one.
    uint64_t revision() const { return mRevision; }
    WorldChanges changesSince(uint64_t revision) const;

    // The table as it would be built from scratch from the current document (the oracle of the
    // incremental updates; tests compare the two).
    InstanceTable rebuiltTable() const;

private:
    World();
    Status loadAssets();
    Status placeLayers(size_t first, bool laterUnchanged, std::vector<bool>* changed);
    void buildTable(InstanceTable& t) const;
    void resolveRows(InstanceTable& t, size_t begin, size_t end) const;
    void refreshLayerBase(size_t layer);
    void refreshDraws(size_t layer);
    void note(WorldChanges::Rows r);
    void noteMoved(size_t from);
    void resolveRow(InstanceTable& t, size_t row) const;
    static void layerLevelHook(const void* context, DepositParams& p);  // DepositChain's hooks
    static void ownLevelHook(const void* context, DepositParams& p);
    ScatterInput scatterInput();
    Status update(const Edit& e, const std::vector<Address>& targets);
    // The timeline (world/Animation.cpp): compiled tracks, the evaluated copy of the document,
    // the per-instance offsets of spread tracks, and the hooks the row resolution calls.
    const Scene& doc() const { return mTimed ? *mTimed : mScene; }
    struct Animation;
    bool compileTrack(const Track& track, AnimationTrack& c) const;
    Status compileAnimation(const Animation* previous);  // the tracks (offsets kept where they hold); no copy
    Status prepareAnimation();        // compiles the tracks, copies the document, writes values at mTime
    Status followTimeline(const Edit& e, std::vector<Address>& targets);  // after an edit (Animation.cpp)
    Status recompileTrack(const std::string& target);
    void restoreUnanimated(const Address& a);
    void writeTrackValues();          // into mTimed
    void computeOffsets(AnimationTrack& c) const;
    void computeSpreadOffsets(bool all);  // all: after the layout changed; else the missing ones
    void resolveAnimatedRows(bool noteChanges);
    void refreshSpreadRows();         // after an edit that changed the layout: new offsets, their rows
    void layerLevelValues(size_t layer, size_t k, DepositParams& p) const;
    void ownLevelValues(size_t layer, uint32_t candidate, DepositParams& p) const;
    void logPending();

    Scene mScene;
    PresetLibrary mPresets;
    AssetCache mCache;
    std::vector<std::shared_ptr<const RockAsset>> mRocks;          // per scene asset
    std::shared_ptr<const Heightfield> mTerrain;
    std::vector<std::shared_ptr<const MaterialImages>> mRockMaps;  // per scene asset
    std::shared_ptr<const MaterialImages> mTerrainMaps;
    std::shared_ptr<const std::vector<PresetImages>> mPresetMaps;
    std::vector<std::shared_ptr<const Image>> mMasks;  // per layer (null: none)
    ScatterCache mScatterCache;
    // What the cache's layer plans were made from, held so that no other terrain or mask can take
    // its address while a plan compares against it.
    std::shared_ptr<const Heightfield> mPlanTerrain;
    std::vector<std::shared_ptr<const Image>> mPlanMasks;
    ScatterResult mScatter;
    // Per layer: its base block (before variation and the instance's own override), and per
    // scattered row of the layer its variation draw (empty when the layer has no variation).
    std::vector<ResolvedDeposit> mLayerBase;
    std::vector<std::vector<VariationDraw>> mDraws;
    InstanceTable mTable;
    mutable WorldStats mStats;
    // The change log: (revision, change) entries; consumers ask for the changes since theirs.
    struct LogEntry {
        uint64_t revision;
        WorldChanges change;
    };
    std::deque<LogEntry> mLog;
    uint64_t mRevision = 1, mOldest = 1;
    WorldChanges mPending;
    std::unique_ptr<Animation> mAnim;  // null: no tracks
    std::unique_ptr<Scene> mTimed;     // the document at mTime (only with tracks)
    float mTime = 0.f;
    bool mLayoutChanged = false;       // placeLayers ran (since apply() began)
};

}  // namespace scree
