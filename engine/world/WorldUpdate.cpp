// World::apply: an edit to the document, then only what it touches recomputed and noted for the
// renderer. What a changed address touches is its block's Scope (scene/Kinds.h): the kinds say
// it, this file does it. A timeline edit reaches the rows of its tracks' targets the same way
// (followTimeline, world/Animation.cpp).
#include <algorithm>
#include <chrono>

#include "world/Animation.h"

namespace scree {

namespace {
constexpr size_t kLogEntries = 512;

Scope scopeOfTarget(const Address& a) {
    const KindDesc& k = a.desc();
    if (a.property.empty() && a.block == Block::None) return k.objectScope;
    const BlockDesc* b = k.block(a.block, a.property);
    return b ? b->scope : k.objectScope;
}
}  // namespace

Result<Edit> World::apply(const Edit& e) {
    const auto t0 = std::chrono::steady_clock::now();
    mStats = {};
    Result<Edit> inverse = applyEdit(mScene, &mPresets, e);
    if (!inverse) return inverse;
    std::vector<Address> targets;
    editTargets(e, targets);
    // With a timeline, the rows resolve from the document at the current time: the evaluated
    // document takes the edit too, and the tracks it touched are compiled again; their targets'
    // rows are resolved with the rest.
    mLayoutChanged = false;
    Status ok = followTimeline(e, targets);
    if (ok) ok = update(e, targets);
    if (!ok) {
        // The document changed but the world could not follow (a file the edit names is
        // missing): undo the edit, so document and world stay in step.
        (void)applyEdit(mScene, &mPresets, *inverse);
        (void)prepareAnimation();
        (void)update(*inverse, targets);
        if (mAnim) refreshSpreadRows();
        mPending = {};
        return ok.takeError();
    }
    if (mAnim && mLayoutChanged) refreshSpreadRows();
    logPending();
    mStats.applyMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return inverse;
}

void World::logPending() {
    if (mPending.any()) {
        mLog.push_back({++mRevision, mPending});
        while (mLog.size() > kLogEntries) {
            mLog.pop_front();
            mOldest = mLog.front().revision;
        }
    }
    mPending = {};
}

Status World::update(const Edit& e, const std::vector<Address>& targets) {
    const size_t placed = mScene.instances.size();
    bool all = false;              // rebuild the whole table
    bool presetList = false;       // presets added or removed: every row's preset index may move
    size_t relayer = SIZE_MAX;     // re-thin from this layer (later layers unchanged)
    size_t relist = SIZE_MAX;      // the layer list changed from here
    bool placedChanged = false;    // hand-placed instances added or removed
    bool reloadAssets = false;
    auto layerRows = [&](size_t li, uint64_t fields) {
        const size_t b = mTable.layerBegin[li], e = mTable.layerBegin[li + 1];
        resolveRows(mTable, b, e);
        note({b, e, fields});
    };
    for (const Address& a : targets) {
        switch (scopeOfTarget(a)) {
            case Scope::None: break;
            case Scope::Sun: mPending.sun = true; break;
            case Scope::Sky: mPending.sky = true; break;
            case Scope::Render: mPending.render = true; break;
            case Scope::Cameras: mPending.cameras = true; break;
            case Scope::AllRows:
                for (size_t i = 0; i < mScene.layers.size(); ++i) refreshLayerBase(i);
                resolveRows(mTable, 0, mTable.size());
                note({0, mTable.size(), depositRowFields(a)});
                break;
            case Scope::PresetRows: {
                // A preset's parameters or mapping: every row that uses it (found by resolving).
                if (mPresets.indexOf(a.name) < 0) break;
                for (size_t i = 0; i < mScene.layers.size(); ++i) refreshLayerBase(i);
                const int p = mPresets.indexOf(a.name);
                resolveRows(mTable, 0, mTable.size());
                size_t b = SIZE_MAX, e = 0;
                for (size_t r = 0; r < mTable.size(); ++r)
                    if (mTable.preset[r] == p) b = std::min(b, r), e = r + 1;
                const uint64_t f = a.property == "mapping" ? rowfield::kPreset : depositRowFields(a);
                if (b < e) note({b, e, f});
                break;
            }
            case Scope::PresetList: presetList = true; break;
            case Scope::Assets: reloadAssets = true; break;
            case Scope::TerrainRow:
                if (mScene.hasTerrain) {
                    resolveRows(mTable, mTable.terrainRow(), mTable.size());
                    note({mTable.terrainRow(), mTable.size(), depositRowFields(a)});
                }
                break;
            case Scope::PlacedTransform:
            case Scope::PlacedDeposit: {
                if (mScene.instanceIndex(a.id) < 0 || mTable.placed != placed) {
                    placedChanged = true;
                    break;
                }
                const size_t row = size_t(mScene.instanceIndex(a.id));
                if (scopeOfTarget(a) == Scope::PlacedDeposit) {
                    resolveRows(mTable, row, row + 1);
                    note({row, row + 1, depositRowFields(a)});
                } else {
                    mTable.model[row] = instanceMatrix(doc().instances[row], mTerrain.get());
                    mTable.asset[row] = uint16_t(std::max(mScene.assetIndex(mScene.instances[row].asset), 0));
                    note({row, row + 1, rowfield::kTransform});
                }
                break;
            }
            case Scope::PlacedList: placedChanged = true; break;
            case Scope::LayerDeposit:
            case Scope::LayerVariation:
            case Scope::LayerPlacement: {
                const int li = mScene.layerIndex(a.id);
                if (li < 0) {  // gone (its rows go with the layer list)
                    relist = 0;
                    break;
                }
                const Scope s = scopeOfTarget(a);
                if (s == Scope::LayerDeposit) {
                    refreshLayerBase(size_t(li));
                    layerRows(size_t(li), depositRowFields(a));
                } else if (s == Scope::LayerVariation) {
                    refreshDraws(size_t(li));
                    layerRows(size_t(li), variationRowFields(a.property));
                } else if (const Property* p = layerProperties().find(a.property); p && isPlacementProperty(*p)) {
                    relayer = std::min(relayer, size_t(li));
                }
                break;
            }
            case Scope::LayerList: relist = 0; break;
            case Scope::ScatteredDeposit: {
                const int li = mScene.layerIndex(a.id);
                if (li < 0) break;
                // Placement does not change, but the record may be new (its index moved).
                const ScatterLayer& L = mScene.layers[size_t(li)];
                std::vector<std::pair<uint32_t, int16_t>> byId;
                for (size_t o = 0; o < L.overrides.size(); ++o) byId.push_back({L.overrides[o].id, int16_t(o)});
                std::sort(byId.begin(), byId.end());
                const size_t b = mScatter.layerBegin[size_t(li)], e = mScatter.layerBegin[size_t(li) + 1];
                for (size_t k = b; k < e; ++k) {
                    auto it = std::lower_bound(byId.begin(), byId.end(), std::pair<uint32_t, int16_t>{mScatter.instances[k].id, int16_t(-1)});
                    mScatter.instances[k].overrideIndex = it != byId.end() && it->first == mScatter.instances[k].id ? it->second : int16_t(-1);
                }
                const long row = rowOf(a.object());
                if (row >= 0) {
                    resolveRows(mTable, size_t(row), size_t(row) + 1);
                    note({size_t(row), size_t(row) + 1, depositRowFields(a)});
                }
                break;
            }
            case Scope::ScatteredPlacement: {
                const int li = mScene.layerIndex(a.id);
                if (li >= 0) relayer = std::min(relayer, size_t(li));  // moved, turned, scaled, deleted, released
                break;
            }
        }
    }
    if (reloadAssets) {
        const size_t oldAssetCount = mRocks.size();
        const auto oldRock = mRocks;
        const auto oldTerrain = mTerrain;
        const auto oldRockMaps = mRockMaps;
        const auto oldTerrainMaps = mTerrainMaps;
        const auto oldPresetMaps = mPresetMaps;
        PresetLibrary edited = mPresets;  // the world's presets carry edits: keep them
        if (Status s = loadAssets(); !s) return s;
        mPresets = std::move(edited);
        Result<std::shared_ptr<const std::vector<PresetImages>>> maps = mCache.presetMaps(mPresets);
        if (!maps) return maps.takeError();
        mPresetMaps = *maps;
        mPending.rock |= mRocks != oldRock;
        mPending.terrain |= mTerrain != oldTerrain;
        mPending.rockMaps |= mRockMaps != oldRockMaps;
        mPending.terrainMaps |= mTerrainMaps != oldTerrainMaps;
        mPending.presetMaps |= mPresetMaps != oldPresetMaps;
        // Another asset list, mesh or terrain: every layer is placed again (footprints and
        // resting points come from the meshes) and every row's asset index is taken again.
        if (mRocks != oldRock || mTerrain != oldTerrain || mScene.assets.size() != oldAssetCount) all = true;
        if (mPresetMaps != oldPresetMaps) note({0, mTable.size(), rowfield::kPreset});
    }
    if (presetList && !reloadAssets) {
        // A preset added or removed: the texture arrays hold one layer per preset, in order.
        Result<std::shared_ptr<const std::vector<PresetImages>>> maps = mCache.presetMaps(mPresets);
        if (!maps) return maps.takeError();
        mPending.presetMaps |= *maps != mPresetMaps;
        mPresetMaps = *maps;
    }
    if (presetList || touchesTimeline(e)) {
        // Every row again from the document (at the current time); the layout stays.
        for (size_t i = 0; i < mScene.layers.size(); ++i) refreshLayerBase(i), refreshDraws(i);
        InstanceTable t;
        buildTable(t);
        uint64_t fields = rowfield::kDeposit | rowfield::kPreset | rowfield::kShelter;
        for (size_t r = 0; r < t.size() && r < mTable.size(); ++r)
            if (t.model[r] != mTable.model[r]) {
                fields |= rowfield::kTransform;
                break;
            }
        mTable = std::move(t);
        note({0, mTable.size(), fields});
        if (touchesTimeline(e)) mPending.sun = mPending.sky = mPending.cameras = mPending.render = true;
    }
    if (all || relist != SIZE_MAX) {
        if (Status s = placeLayers(0, false, nullptr); !s) return s;
        buildTable(mTable);
        noteMoved(all ? 0 : mTable.placed);
    } else if (relayer != SIZE_MAX) {
        std::vector<bool> changed;
        if (Status s = placeLayers(relayer, true, &changed); !s) return s;
        const std::vector<size_t> oldBegin = mTable.layerBegin;
        InstanceTable t;
        buildTable(t);
        // The rows from the re-thinned layer on: moved when a count changed, else changed in place.
        const size_t from = t.layerBegin[relayer];
        bool moved = oldBegin != t.layerBegin;
        mTable = std::move(t);
        if (moved) {
            noteMoved(from);
        } else {
            for (size_t li = relayer; li < mScene.layers.size(); ++li)
                if (changed[li] || li == relayer) note({mTable.layerBegin[li], mTable.layerBegin[li + 1], rowfield::kAll});
        }
    }
    if (placedChanged) {
        buildTable(mTable);
        noteMoved(0);
    }
    return okStatus();
}

}  // namespace scree
