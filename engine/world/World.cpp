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
glm::vec3 unitOrUp(const glm::vec3& d) { return glm::length(d) > 1e-6f ? glm::normalize(d) : glm::vec3(0, 1, 0); }

constexpr size_t kLogEntries = 512;
}  // namespace

bool InstanceTable::operator==(const InstanceTable& o) const {
    return ids == o.ids && sameBits(model, o.model) && sameBits(deposit, o.deposit) && preset == o.preset &&
           sameBits(shelterDirection, o.shelterDirection) && placed == o.placed && layerBegin == o.layerBegin && hasTerrain == o.hasTerrain;
}

bool WorldChanges::any() const {
    return everything || rowsMoved || !rows.empty() || rock || terrain || rockMaps || terrainMaps || presetMaps || sun || sky || render || cameras;
}

// [SECTION] Row fields
// Which row fields a deposit block's property changes (its bit; a new direction also moves the
// shelter map; a preset changes every parameter and the texture layer).
uint64_t depositRowFields(const Address& a) {
    if (a.property == "preset") return rowfield::kDeposit | rowfield::kPreset | rowfield::kShelter;
    const int i = depositProperties().indexOf(a.property);
    if (i < 0) return rowfield::kAll;
    uint64_t f = 1ull << i;
    if (a.property == "direction" || a.property == "shelter") f |= rowfield::kShelter;
    return f;
}
uint64_t variationRowFields(const std::string& p) {
    auto bit = [](const char* n) { return 1ull << depositProperties().indexOf(n); };
    if (p == "coverage") return bit("coverage");
    if (p == "direction") return bit("direction");
    if (p == "hue" || p == "value") return bit("deposit_color");
    if (p == "texture_offset") return bit("texture_offset");
    if (p == "texture_rotation") return bit("texture_rotation");
    return rowfield::kDeposit;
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
    computeSpreadOffsets();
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
    Result<std::shared_ptr<const RockAsset>> rock = mCache.rock(s.path, s.resolve(s.asset.mesh), s.asset.subdivision);
    if (!rock) return rock.takeError();
    if ((*rock)->lods.empty() || (*rock)->lods.front().vertices.empty()) return makeError(s.path + ": the rock mesh is empty");
    Result<std::shared_ptr<const MaterialImages>> rockMaps = mCache.material(s, s.asset.textures);
    if (!rockMaps) return rockMaps.takeError();
    std::shared_ptr<const Heightfield> terrain;
    std::shared_ptr<const MaterialImages> terrainMaps = *rockMaps;
    if (s.hasTerrain) {
        Result<std::shared_ptr<const Heightfield>> t = mCache.terrain(s);
        if (!t) return t.takeError();
        terrain = *t;
        Result<std::shared_ptr<const MaterialImages>> tm = mCache.material(s, s.terrainTextures.diffuse.empty() ? s.asset.textures : s.terrainTextures);
        if (!tm) return tm.takeError();
        terrainMaps = *tm;
    }
    Result<PresetLibrary> lib = mCache.presets(s);
    if (!lib) return lib.takeError();
    if (Status c = s.checkPresets(*lib); !c) return c;
    Result<std::shared_ptr<const std::vector<PresetImages>>> maps = mCache.presetMaps(*lib);
    if (!maps) return maps.takeError();
    if ((*maps)->empty()) return makeError(s.path + ": no deposit presets loaded");
    mRock = *rock;
    mRockMaps = *rockMaps;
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
    in.assetRadius = mRock->radius;
    in.supportPoints = mRock->supportPoints;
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
    const ScatterLayer& L = S.layers[li];
    mLayerBase[li] = resolveBase(S, mPresets, presetFor(S, &L.deposit, nullptr), &L.deposit, false);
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

// [SECTION] Rows: the one resolution path
void World::resolvePlaced(size_t i, ResolvedDeposit& r, glm::vec3& shelter) const {
    const Scene& S = doc();
    const Instance& inst = S.instances[i];
    r = resolveBase(S, mPresets, presetFor(S, nullptr, &inst.deposit), nullptr, false);
    finishResolve(r, nullptr, &inst.deposit);
    shelter = unitOrUp(r.params.direction);
}

void World::resolveTerrain(ResolvedDeposit& r, glm::vec3& shelter) const {
    const Scene& S = doc();
    r = resolveBase(S, mPresets, presetFor(S, &S.terrainDeposit, nullptr), &S.terrainDeposit, true);
    shelter = unitOrUp(r.params.direction);
}

void World::resolveScattered(size_t, size_t li, size_t k, ResolvedDeposit& r, glm::vec3& shelter) const {
    const Scene& S = doc();
    const ScatterLayer& L = S.layers[li];
    const ScatterInstance& s = mScatter.instances[mScatter.layerBegin[li] + k];
    const DepositOverride* own = s.overrideIndex >= 0 ? &L.overrides[size_t(s.overrideIndex)].deposit : nullptr;
    // The layer's base unless the instance names a preset of its own.
    if (own && !own->preset.empty())
        r = resolveBase(S, mPresets, presetFor(S, &L.deposit, own), &L.deposit, false);
    else
        r = mLayerBase[li];
    // A spread track's value for this instance, at the layer's level.
    if (mAnim && li < mAnim->spreadByLayer.size() && !mAnim->spreadByLayer[li].empty()) layerLevelValues(li, k, r.params);
    // The shelter map follows the direction an override names, not the jitter.
    if (own) {
        DepositParams unvaried = r.params;
        own->applyTo(unvaried);
        shelter = unitOrUp(unvaried.direction);
    } else {
        shelter = unitOrUp(r.params.direction);
    }
    finishResolve(r, mDraws[li].empty() ? nullptr : &mDraws[li][k], own);
    // The instance's own keys win over everything.
    if (mAnim && li < mAnim->layerHasOwn.size() && mAnim->layerHasOwn[li]) ownLevelValues(li, s.id, r.params);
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
    t.placed = placed;
    t.hasTerrain = mScene.hasTerrain;
    t.layerBegin.resize(mScene.layers.size() + 1);
    for (size_t i = 0; i <= mScene.layers.size(); ++i) t.layerBegin[i] = placed + mScatter.layerBegin[std::min(i, mScatter.layerBegin.size() - 1)];
    for (size_t i = 0; i < placed; ++i) {
        t.ids[i] = {RowKind::Placed, 0, mScene.instances[i].id};
        t.model[i] = instanceMatrix(doc().instances[i], mTerrain.get());
    }
    for (size_t li = 0; li < mScene.layers.size(); ++li)
        for (size_t k = mScatter.layerBegin[li]; k < mScatter.layerBegin[li + 1]; ++k) {
            t.ids[placed + k] = {RowKind::Scattered, mScene.layers[li].id, mScatter.instances[k].id};
            t.model[placed + k] = mScatter.instances[k].matrix();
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
    auto one = [&](size_t row) {
        ResolvedDeposit r;
        glm::vec3 shelter;
        const RowId& id = t.ids[row];
        if (id.kind == RowKind::Placed) {
            resolvePlaced(row, r, shelter);
        } else if (id.kind == RowKind::Terrain) {
            resolveTerrain(r, shelter);
        } else {
            // The layer of a scattered row: the last layerBegin at or before it.
            const size_t li = size_t(std::upper_bound(t.layerBegin.begin(), t.layerBegin.end(), row) - t.layerBegin.begin()) - 1;
            resolveScattered(row, li, row - t.layerBegin[li], r, shelter);
        }
        t.deposit[row] = r.params;
        t.preset[row] = std::max(r.preset, 0);
        t.shelterDirection[row] = shelter;
    };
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
    fresh.mRock = mRock;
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
    fresh.computeSpreadOffsets();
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

// [SECTION] Edits
Result<Edit> World::apply(const Edit& e) {
    const auto t0 = std::chrono::steady_clock::now();
    mStats = {};
    Result<Edit> inverse = applyEdit(mScene, &mPresets, e);
    if (!inverse) return inverse;
    std::vector<Address> targets;
    editTargets(e, targets);
    // With a timeline, the rows resolve from the document at the current time: bring it up to
    // date first (the tracks may name what the edit changed), then the animated rows after.
    const bool animated = mAnim || !mScene.timeline.empty();
    mLayoutChanged = false;
    Status ok = animated ? prepareAnimation() : okStatus();
    if (ok) ok = update(e, targets);
    if (!ok) {
        // The document changed but the world could not follow (a file the edit names is
        // missing): undo the edit, so document and world stay in step.
        (void)applyEdit(mScene, &mPresets, *inverse);
        if (animated) (void)prepareAnimation();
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
    for (const Address& a : targets) {
        switch (a.kind) {
            case ObjectKind::Sun: mPending.sun = true; break;
            case ObjectKind::Sky: mPending.sky = true; break;
            case ObjectKind::Render: mPending.render = true; break;
            case ObjectKind::Camera: mPending.cameras = true; break;
            case ObjectKind::SceneDeposit: {
                for (size_t i = 0; i < mScene.layers.size(); ++i) refreshLayerBase(i);
                resolveRows(mTable, 0, mTable.size());
                note({0, mTable.size(), depositRowFields(a)});
                break;
            }
            case ObjectKind::Asset:
            case ObjectKind::Preset:
                if (a.kind == ObjectKind::Preset && a.block != "textures") {
                    // A preset's parameters or mapping: every row that uses it (found by resolving).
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
                if (a.kind == ObjectKind::Preset && a.property.empty() && a.block.empty()) presetList = true;
                reloadAssets = true;
                break;
            case ObjectKind::Terrain:
                if (a.block == "deposit") {
                    if (mScene.hasTerrain) {
                        resolveRows(mTable, mTable.terrainRow(), mTable.size());
                        note({mTable.terrainRow(), mTable.size(), depositRowFields(a)});
                    }
                } else {
                    reloadAssets = true;
                }
                break;
            case ObjectKind::Instance: {
                if (a.property.empty() || mScene.instanceIndex(a.id) < 0 || mTable.placed != placed) {
                    placedChanged = true;
                    break;
                }
                const size_t row = size_t(mScene.instanceIndex(a.id));
                if (a.block == "deposit") {
                    resolveRows(mTable, row, row + 1);
                    note({row, row + 1, depositRowFields(a)});
                } else {
                    mTable.model[row] = instanceMatrix(doc().instances[row], mTerrain.get());
                    note({row, row + 1, rowfield::kTransform});
                }
                break;
            }
            case ObjectKind::Layer: {
                const int li = mScene.layerIndex(a.id);
                if (li < 0 || a.property.empty()) {  // added, removed or moved
                    relist = 0;
                    break;
                }
                if (a.block == "deposit") {
                    refreshLayerBase(size_t(li));
                    const size_t b = mTable.layerBegin[size_t(li)], e = mTable.layerBegin[size_t(li) + 1];
                    resolveRows(mTable, b, e);
                    note({b, e, depositRowFields(a)});
                } else if (a.block == "variation") {
                    refreshDraws(size_t(li));
                    const size_t b = mTable.layerBegin[size_t(li)], e = mTable.layerBegin[size_t(li) + 1];
                    resolveRows(mTable, b, e);
                    note({b, e, variationRowFields(a.property)});
                } else {
                    const Property* p = layerProperties().find(a.property);
                    if (p && isPlacementProperty(*p)) relayer = std::min(relayer, size_t(li));
                }
                break;
            }
            case ObjectKind::LayerInstance: {
                const int li = mScene.layerIndex(a.id);
                if (li < 0) break;
                if (a.block == "deposit" && !a.property.empty()) {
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
                } else {
                    relayer = std::min(relayer, size_t(li));  // moved, turned, scaled, deleted, released
                }
                break;
            }
        }
    }
    if (reloadAssets) {
        const auto oldRock = mRock;
        const auto oldTerrain = mTerrain;
        const auto oldRockMaps = mRockMaps, oldTerrainMaps = mTerrainMaps;
        const auto oldPresetMaps = mPresetMaps;
        PresetLibrary edited = mPresets;  // the world's presets carry edits: keep them
        if (Status s = loadAssets(); !s) return s;
        mPresets = std::move(edited);
        Result<std::shared_ptr<const std::vector<PresetImages>>> maps = mCache.presetMaps(mPresets);
        if (!maps) return maps.takeError();
        mPresetMaps = *maps;
        mPending.rock |= mRock != oldRock;
        mPending.terrain |= mTerrain != oldTerrain;
        mPending.rockMaps |= mRockMaps != oldRockMaps;
        mPending.terrainMaps |= mTerrainMaps != oldTerrainMaps;
        mPending.presetMaps |= mPresetMaps != oldPresetMaps;
        if (mRock != oldRock || mTerrain != oldTerrain) all = true;
        if (mPresetMaps != oldPresetMaps) note({0, mTable.size(), rowfield::kPreset});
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
