// [SECTION] index: Creation · Rows · Addresses · Changes (edits: WorldUpdate.cpp, the timeline: Animation.cpp)
#include "world/World.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <glm/geometric.hpp>

#include "scene/DepositResolution.h"
#include "world/Animation.h"

namespace scree {

namespace {
template <class T>
bool sameBits(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}
}  // namespace

bool InstanceTable::operator==(const InstanceTable& o) const {
    return ids == o.ids && sameBits(model, o.model) && sameBits(deposit, o.deposit) && preset == o.preset && asset == o.asset &&
           sameBits(shelterDirection, o.shelterDirection) && placed == o.placed && layerBegin == o.layerBegin && hasTerrain == o.hasTerrain;
}

bool WorldChanges::any() const {
    return everything || rowsMoved || !rows.empty() || rock || terrain || rockMaps || terrainMaps || presetMaps || sun || sky || render || cameras;
}

World::World() = default;
World::~World() = default;

// [SECTION] Creation
Result<std::unique_ptr<World>> World::load(const std::string& scenePath) {
    Result<Scene> s = loadScene(scenePath);
    if (!s) return s.takeError();
    return create(std::move(*s));
}

Result<std::unique_ptr<World>> World::create(Scene scene) {
    std::unique_ptr<World> w(new World());
    if (Status s = w->reset(std::move(scene)); !s) return s.takeError();
    return w;
}

Status World::reset(Scene scene) {
    Scene previous = std::move(mScene);
    mScene = std::move(scene);
    assignKeyIds(mScene.timeline);  // keys of a timeline built in code
    mTime = mScene.timeline.time;
    if (Status s = loadAssets(); !s) {
        mScene = std::move(previous);
        (void)prepareAnimation();
        return s;
    }
    if (Status s = prepareAnimation(); !s) {
        mScene = std::move(previous);
        (void)prepareAnimation();
        return s;
    }
    mScatter = {};
    if (Status s = placeLayers(0, false, nullptr); !s) {
        mScene = std::move(previous);
        (void)prepareAnimation();
        return s;
    }
    computeSpreadOffsets(true);
    buildTable(mTable);
    mCache.trim();
    mPending = {};
    mPending.everything = true;
    mLog.clear();
    mOldest = ++mRevision;
    mLog.push_back({mRevision, mPending});
    mPending = {};
    return okStatus();
}

// In the order the tools have always reported problems: the mesh, its maps, the terrain and its
// maps, the presets, the layers' masks.
Status World::loadAssets() {
    const Scene& s = mScene;
    if (s.assets.empty()) return makeError(s.path + ": the scene has no asset");
    std::vector<std::shared_ptr<const RockAsset>> rocks;
    std::vector<std::shared_ptr<const MaterialImages>> rockMaps;
    for (size_t i = 0; i < s.assets.size(); ++i) {
        const AssetDesc& a = s.assets[i];
        const std::string where = "assets[" + std::to_string(i) + "] (\"" + a.name + "\").mesh";
        Result<std::shared_ptr<const RockAsset>> rock = mCache.rock(s.path, s.resolve(a.mesh), a.subdivision, a.object, where);
        if (!rock) return rock.takeError();
        if ((*rock)->lods.empty() || (*rock)->lods.front().vertices.empty()) return makeError(s.path + ": " + where + ": the mesh is empty");
        Result<std::shared_ptr<const MaterialImages>> maps = mCache.material(s, a.textures);
        if (!maps) return maps.takeError();
        rocks.push_back(*rock);
        rockMaps.push_back(*maps);
    }
    std::shared_ptr<const Heightfield> terrain;
    std::shared_ptr<const MaterialImages> terrainMaps = rockMaps.front();
    if (s.hasTerrain) {
        Result<std::shared_ptr<const Heightfield>> t = mCache.terrain(s);
        if (!t) return t.takeError();
        terrain = *t;
        Result<std::shared_ptr<const MaterialImages>> tm =
            mCache.material(s, s.terrainTextures.diffuse.empty() ? s.assets.front().textures : s.terrainTextures);
        if (!tm) return tm.takeError();
        terrainMaps = *tm;
    }
    Result<PresetLibrary> lib = mCache.presets(s);
    if (!lib) return lib.takeError();
    if (Status c = s.checkPresets(*lib); !c) return c;
    Result<std::shared_ptr<const std::vector<PresetImages>>> maps = mCache.presetMaps(*lib);
    if (!maps) return maps.takeError();
    if ((*maps)->empty()) return makeError(s.path + ": no deposit presets loaded");
    mRocks = std::move(rocks);
    mRockMaps = std::move(rockMaps);
    mTerrain = terrain;
    mTerrainMaps = terrainMaps;
    mPresets = std::move(*lib);
    mPresetMaps = *maps;
    return okStatus();
}

ScatterInput World::scatterInput() {
    ScatterInput in;
    in.cache = &mScatterCache;
    in.terrain = mTerrain.get();
    in.assetRadius = mRocks.front()->radius;
    in.supportPoints = mRocks.front()->supportPoints;
    for (const ScatterLayer& L : mScene.layers) {
        const RockAsset& r = *mRocks[size_t(std::max(mScene.assetIndex(L.asset), 0))];
        in.layerShapes.push_back({r.radius, r.supportPoints});
    }
    for (const auto& m : mMasks) in.masks.push_back(m.get());
    return in;
}

Status World::placeLayers(size_t first, bool laterUnchanged, std::vector<bool>* changed) {
    mLayoutChanged = true;
    mMasks.assign(mScene.layers.size(), nullptr);
    for (size_t i = 0; i < mScene.layers.size(); ++i) {
        if (mScene.layers[i].densityMask.empty()) continue;
        Result<std::shared_ptr<const Image>> img = mCache.image(mScene.path, mScene.resolve(mScene.layers[i].densityMask), 1);
        if (!img) return img.takeError();
        mMasks[i] = *img;
    }
    if (!laterUnchanged || mPlanTerrain != mTerrain || mPlanMasks != mMasks) {
        mScatterCache.plans.clear();
        mPlanTerrain = mTerrain;
        mPlanMasks = mMasks;
    }
    std::vector<bool> layerChanged;
    ScatterResult next = mScatter;
    if (Status s = rescatterFrom(mScene.layers, scatterInput(), first, next, &layerChanged, laterUnchanged); !s)
        return makeError(mScene.path + ": " + s.error());
    mScatter = std::move(next);
    mLayerBase.resize(mScene.layers.size());
    mDraws.resize(mScene.layers.size());
    mStats.layersPlaced = 0;
    for (size_t i = 0; i < mScene.layers.size(); ++i) {
        const bool redo = i >= first && (!laterUnchanged || layerChanged[i] || i == first);
        if (i >= first) refreshLayerBase(i);
        if (redo || mDraws[i].size() != mScatter.layerBegin[i + 1] - mScatter.layerBegin[i]) refreshDraws(i);
        mStats.layersPlaced += layerChanged[i];
    }
    if (changed) *changed = layerChanged;
    return okStatus();
}

void World::refreshLayerBase(size_t li) {
    const Scene& S = doc();
    mLayerBase[li] = resolveDeposit(S, mPresets, {.block = &S.layers[li].deposit});
}

void World::refreshDraws(size_t li) {
    const ScatterLayer& L = doc().layers[li];
    const size_t b = mScatter.layerBegin[li], e = mScatter.layerBegin[li + 1];
    std::vector<VariationDraw>& d = mDraws[li];
    if (!L.variation.any()) {
        d.clear();
        return;
    }
    d.resize(e - b);
    tbb::parallel_for(tbb::blocked_range<size_t>(0, e - b, 4096), [&](const tbb::blocked_range<size_t>& r) {
        for (size_t k = r.begin(); k != r.end(); ++k) d[k] = drawVariation(L.variation, L.seed, mScatter.instances[b + k].id);
    });
}

// [SECTION] Rows: each row's chain, composed by the one resolution (scene/DepositResolution.h)
namespace {
struct RowContext {
    const World* world;
    size_t layer, k;
    uint32_t candidate;
};
}  // namespace

void World::layerLevelHook(const void* context, DepositParams& p) {
    const auto* c = static_cast<const RowContext*>(context);
    c->world->layerLevelValues(c->layer, c->k, p);
}

void World::ownLevelHook(const void* context, DepositParams& p) {
    const auto* c = static_cast<const RowContext*>(context);
    c->world->ownLevelValues(c->layer, c->candidate, p);
}

void World::resolveRow(InstanceTable& t, size_t row) const {
    const Scene& S = doc();
    const RowId& id = t.ids[row];
    DepositChain c;
    RowContext context{this, 0, 0, 0};
    if (id.kind == RowKind::Placed) {
        c.own = &S.instances[row].deposit;
    } else if (id.kind == RowKind::Terrain) {
        c.block = &S.terrainDeposit;
        c.terrain = true;
    } else {
        // The layer of a scattered row: the last layerBegin at or before it.
        const size_t li = size_t(std::upper_bound(t.layerBegin.begin(), t.layerBegin.end(), row) - t.layerBegin.begin()) - 1;
        const size_t k = row - t.layerBegin[li];
        const ScatterLayer& L = S.layers[li];
        const ScatterInstance& s = mScatter.instances[mScatter.layerBegin[li] + k];
        c.block = &L.deposit;
        c.base = &mLayerBase[li];
        c.own = s.overrideIndex >= 0 ? &L.overrides[size_t(s.overrideIndex)].deposit : nullptr;
        c.draw = mDraws[li].empty() ? nullptr : &mDraws[li][k];
        context = {this, li, k, s.id};
        c.context = &context;
        if (mAnim && li < mAnim->spreadByLayer.size() && !mAnim->spreadByLayer[li].empty()) c.layerLevel = layerLevelHook;
        if (mAnim && li < mAnim->layerHasOwn.size() && mAnim->layerHasOwn[li]) c.ownLevel = ownLevelHook;
    }
    const ResolvedDeposit r = resolveDeposit(S, mPresets, c);
    t.deposit[row] = r.params;
    t.preset[row] = std::max(r.preset, 0);
    t.shelterDirection[row] = r.shelterDirection;
}

Result<DepositParams> World::depositOf(const Address& object) const {
    const Address a = object.object();
    if (const long row = rowOf(a); row >= 0) return mTable.deposit[size_t(row)];
    const KindDesc& k = a.desc();
    const Scene& S = doc();
    Scene& mutableDoc = const_cast<Scene&>(S);  // the storage functions only look
    PresetLibrary* lib = const_cast<PresetLibrary*>(&mPresets);
    if (Status s = k.exists(a, S, &mPresets); !s) return s.takeError();
    // A block that holds the parameters themselves (a preset's).
    for (const BlockDesc& b : k.blocks)
        if (!b.deposit && b.table == depositProperties)
            if (const void* p = b.storage(a, mutableDoc, lib)) return *static_cast<const DepositParams*>(p);
    if (!k.ownDeposit) return makeError(a.str() + ": " + k.noun + " has no deposit");
    const BlockDesc* b = k.block(*k.ownDeposit);
    const auto* own = static_cast<const DepositOverride*>(b->storage(a, mutableDoc, lib));
    DepositChain c;
    VariationDraw draw;
    RowContext context{this, 0, SIZE_MAX, 0};
    if (k.drawn == Drawn::Scattered) {
        // A rock its layer does not draw now (deleted, or refused by a rule): as it would be drawn.
        const ScatterLayer& L = S.layers[size_t(S.layerIndex(a.id))];
        c.block = &L.deposit;
        c.own = own;
        draw = drawVariation(L.variation, L.seed, a.candidate);
        if (L.variation.any()) c.draw = &draw;
    } else {
        // A layer, the scene: its block, with a layer's spread tracks at the time itself.
        c.block = own;
        if (b->scope == Scope::LayerDeposit && mAnim) {
            context.layer = size_t(S.layerIndex(a.id));
            if (context.layer < mAnim->spreadByLayer.size() && !mAnim->spreadByLayer[context.layer].empty()) {
                c.layerLevel = layerLevelHook;
                c.context = &context;
            }
        }
    }
    return resolveDeposit(S, mPresets, c).params;
}

void World::buildTable(InstanceTable& t) const {
    const size_t placed = mScene.instances.size(), scattered = mScatter.instances.size();
    const size_t n = placed + scattered + (mScene.hasTerrain ? 1 : 0);
    t = {};
    t.ids.resize(n);
    t.model.resize(n);
    t.deposit.resize(n);
    t.preset.resize(n);
    t.shelterDirection.resize(n);
    t.asset.assign(n, 0);
    t.placed = placed;
    t.hasTerrain = mScene.hasTerrain;
    t.layerBegin.resize(mScene.layers.size() + 1);
    for (size_t i = 0; i <= mScene.layers.size(); ++i) t.layerBegin[i] = placed + mScatter.layerBegin[std::min(i, mScatter.layerBegin.size() - 1)];
    for (size_t i = 0; i < placed; ++i) {
        t.ids[i] = {RowKind::Placed, 0, mScene.instances[i].id};
        t.model[i] = instanceMatrix(doc().instances[i], mTerrain.get());
        t.asset[i] = uint16_t(std::max(mScene.assetIndex(mScene.instances[i].asset), 0));
    }
    for (size_t li = 0; li < mScene.layers.size(); ++li) {
        const uint16_t asset = uint16_t(std::max(mScene.assetIndex(mScene.layers[li].asset), 0));
        for (size_t k = mScatter.layerBegin[li]; k < mScatter.layerBegin[li + 1]; ++k) {
            t.asset[placed + k] = asset;
            t.ids[placed + k] = {RowKind::Scattered, mScene.layers[li].id, mScatter.instances[k].id};
            t.model[placed + k] = mScatter.instances[k].matrix();
        }
    }
    if (mScene.hasTerrain) {
        t.ids[n - 1] = {RowKind::Terrain, 0, 0};
        t.model[n - 1] = glm::mat4(1.f);
    }
    // Deposit blocks, in parallel (each row on its own).
    resolveRows(t, 0, n);
}

void World::resolveRows(InstanceTable& t, size_t begin, size_t end) const {
    end = std::min(end, t.size());
    if (begin >= end) return;
    auto one = [&](size_t row) { resolveRow(t, row); };
    if (end - begin < 2048) {
        for (size_t row = begin; row < end; ++row) one(row);
    } else {
        tbb::parallel_for(tbb::blocked_range<size_t>(begin, end, 2048), [&](const tbb::blocked_range<size_t>& r) {
            for (size_t row = r.begin(); row != r.end(); ++row) one(row);
        });
    }
    mStats.rowsResolved += end - begin;
}

InstanceTable World::rebuiltTable() const {
    // A world made afresh from this document, sharing only the assets (they are keyed by their
    // inputs); the scatter, the layer bases and the draws are computed from nothing.
    World fresh;
    fresh.mScene = mScene;
    fresh.mPresets = mPresets;
    fresh.mRocks = mRocks;
    fresh.mTerrain = mTerrain;
    fresh.mRockMaps = mRockMaps;
    fresh.mTerrainMaps = mTerrainMaps;
    fresh.mPresetMaps = mPresetMaps;
    fresh.mMasks = mMasks;
    fresh.mTime = mTime;
    if (Status st = fresh.prepareAnimation(); !st) return {};
    ScatterInput in = fresh.scatterInput();
    in.cache = nullptr;
    Result<ScatterResult> sr = scatterLayers(fresh.mScene.layers, in);
    if (!sr) return {};
    fresh.mScatter = std::move(*sr);
    fresh.computeSpreadOffsets(true);
    fresh.mLayerBase.resize(fresh.mScene.layers.size());
    fresh.mDraws.resize(fresh.mScene.layers.size());
    for (size_t i = 0; i < fresh.mScene.layers.size(); ++i) {
        fresh.refreshLayerBase(i);
        fresh.refreshDraws(i);
    }
    InstanceTable t;
    fresh.buildTable(t);
    return t;
}

// [SECTION] Addresses
Status World::replacePresets(PresetLibrary presets) {
    Result<std::shared_ptr<const std::vector<PresetImages>>> maps = mCache.presetMaps(presets);
    if (!maps) return maps.takeError();
    mPresets = std::move(presets);
    mPending.presetMaps |= *maps != mPresetMaps;
    mPresetMaps = *maps;
    if (mAnim || !mScene.timeline.empty())
        if (Status s = prepareAnimation(); !s) return s;
    for (size_t i = 0; i < mScene.layers.size(); ++i) refreshLayerBase(i);
    buildTable(mTable);
    note({0, mTable.size(), rowfield::kDeposit | rowfield::kPreset | rowfield::kShelter});
    logPending();
    return okStatus();
}

const std::vector<glm::vec2>* World::candidatesOf(size_t layer) const {
    if (layer >= mScene.layers.size() || !mTerrain) return nullptr;
    const ScatterLayer& L = mScene.layers[layer];
    const auto it = mScatterCache.candidates.find({L.seed, L.spacing, mTerrain->size(), int(L.poisson)});
    return it == mScatterCache.candidates.end() ? nullptr : &it->second;
}

Address World::addressOf(size_t row) const {
    const RowId& id = mTable.ids[row];
    switch (id.kind) {
        case RowKind::Placed: return Address::instance(id.id);
        case RowKind::Scattered: return Address::scattered(id.layer, id.id);
        case RowKind::Terrain: return Address::of(ObjectKind::Terrain);
    }
    return Address::of(ObjectKind::Terrain);
}

long World::rowOf(const Address& a) const {
    switch (a.kind) {
        case ObjectKind::Instance: {
            const int i = mScene.instanceIndex(a.id);
            return i < 0 ? -1 : long(i);
        }
        case ObjectKind::LayerInstance: {
            const int li = mScene.layerIndex(a.id);
            if (li < 0) return -1;
            const auto b = mScatter.instances.begin() + std::ptrdiff_t(mScatter.layerBegin[size_t(li)]);
            const auto e = mScatter.instances.begin() + std::ptrdiff_t(mScatter.layerBegin[size_t(li) + 1]);
            auto it = std::lower_bound(b, e, a.candidate, [](const ScatterInstance& s, uint32_t id) { return s.id < id; });
            if (it == e || it->id != a.candidate) return -1;
            return long(mTable.placed + size_t(it - mScatter.instances.begin()));
        }
        case ObjectKind::Terrain: return mScene.hasTerrain ? long(mTable.terrainRow()) : -1;
        default: return -1;
    }
}

Result<Address> World::resolve(std::string_view address) const {
    Result<Address> a = resolveAddress(address, mScene, &mPresets);
    if (!a) return a;
    if (a->kind == ObjectKind::LayerInstance) {
        const ScatterLayer& L = mScene.layers[size_t(mScene.layerIndex(a->id))];
        const auto it = mScatterCache.candidates.find({L.seed, L.spacing, mTerrain ? mTerrain->size() : 0.f, int(L.poisson)});
        if (it != mScatterCache.candidates.end() && a->candidate >= it->second.size())
            return makeError(a->str() + ": layer " + std::to_string(a->id) + " has no candidate " + std::to_string(a->candidate) + " (it has " +
                             std::to_string(it->second.size()) + ")");
    }
    return a;
}

// [SECTION] Changes
void World::note(WorldChanges::Rows r) {
    if (r.begin >= r.end) return;
    if (!mPending.rows.empty()) {
        WorldChanges::Rows& last = mPending.rows.back();
        if (last.begin == r.begin && last.end == r.end) {
            last.fields |= r.fields;
            return;
        }
    }
    mPending.rows.push_back(r);
}

void World::noteMoved(size_t from) {
    mPending.rowsMoved = true;
    mPending.movedFrom = std::min(mPending.movedFrom, from);
}

WorldChanges World::changesSince(uint64_t revision) const {
    WorldChanges out;
    if (revision == 0 || revision + 1 < mOldest) {
        out.everything = true;
        return out;
    }
    for (const LogEntry& e : mLog) {
        if (e.revision <= revision) continue;
        const WorldChanges& c = e.change;
        out.everything |= c.everything;
        if (c.rowsMoved) {
            out.rowsMoved = true;
            out.movedFrom = std::min(out.movedFrom, c.movedFrom);
        }
        out.rows.insert(out.rows.end(), c.rows.begin(), c.rows.end());
        out.rock |= c.rock;
        out.terrain |= c.terrain;
        out.rockMaps |= c.rockMaps;
        out.terrainMaps |= c.terrainMaps;
        out.presetMaps |= c.presetMaps;
        out.sun |= c.sun;
        out.sky |= c.sky;
        out.render |= c.render;
        out.cameras |= c.cameras;
    }
    return out;
}

}  // namespace scree
