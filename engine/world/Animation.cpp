// The world's timeline: compiles the scene's tracks, writes their values at the current time into
// the evaluated copy of the document, and gives the row resolution its two hooks — a spread
// track's value per instance at the layer's level, a scattered instance's own keys at its own
// level (they win over the layer's). See World::evaluate.
//
// [SECTION] index: Row fields · Compiling · Values at a time · Spreads · Following edits · Evaluating
//
// Edits keep the evaluated document in step by being applied to it too (followTimeline): it is
// copied from the document only when the world is reset, when the whole timeline is replaced, or
// when the two could not take the same edit. A key edit recompiles its own track and touches the
// rows of that track's target, nothing else.
#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "core/Rng.h"
#include "world/Animation.h"

namespace scree {

namespace {
// A curve's value for a property's field: numbers clamped to the property's range (tangents
// given by hand may overshoot), directions as they come (unit).
PropValue clampTo(const Property& p, PropValue v) {
    auto c = [&](float x) { return std::clamp(x, p.lo, p.hi); };
    if (float* f = std::get_if<float>(&v)) *f = c(*f);
    else if (glm::vec2* v2 = std::get_if<glm::vec2>(&v)) *v2 = glm::vec2(c(v2->x), c(v2->y));
    else if (glm::vec3* v3 = std::get_if<glm::vec3>(&v); v3 && p.type != PropType::Direction) *v3 = glm::vec3(c(v3->x), c(v3->y), c(v3->z));
    return v;
}

void storeParam(int param, const Curve& curve, float t, DepositParams& params) {
    const Property& p = depositProperties().properties[size_t(param)];
    if (curve.isScalar()) {
        *static_cast<float*>(p.field(&params)) = std::clamp(curve.sampleScalar(t), p.lo, p.hi);
        return;
    }
    (void)setValue(p, &params, clampTo(p, curve.sample(t)));
}

uint64_t key(size_t layer, uint32_t candidate) { return (uint64_t(layer) << 32) | candidate; }

Scope scopeOf(const Address& a) {
    const KindDesc& k = a.desc();
    if (a.property.empty() && a.block == Block::None) return k.objectScope;
    const BlockDesc* b = k.block(a.block, a.property);
    return b ? b->scope : k.objectScope;
}
}  // namespace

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
uint64_t rowFieldsOf(const Address& a) {
    switch (scopeOf(a)) {
        case Scope::AllRows:
        case Scope::TerrainRow:
        case Scope::PlacedDeposit:
        case Scope::LayerDeposit:
        case Scope::ScatteredDeposit: return depositRowFields(a);
        case Scope::LayerVariation: return variationRowFields(a.property);
        case Scope::PlacedTransform: return rowfield::kTransform;
        default: return 0;
    }
}

// [SECTION] Compiling
// One track into `c`; false when its target is gone (a deleted layer: undo may bring it back) or
// its keys do not compile (the reader refused those already).
bool World::compileTrack(const Track& track, AnimationTrack& c) const {
    Result<TrackTarget> tt = trackTarget(track.target, mScene);
    if (!tt) return false;
    Result<Curve> curve = tt->property ? Curve::compile(track.keys, *tt->property) : Curve::compileStepped(track.keys);
    if (!curve) return false;
    c = {};
    c.target = track.target;
    c.address = tt->address;
    c.property = tt->property;
    c.curve = std::move(*curve);
    c.scope = scopeOf(c.address);
    c.fields = rowFieldsOf(c.address);
    const Address& a = c.address;
    const bool deposit = c.scope == Scope::AllRows || c.scope == Scope::TerrainRow || c.scope == Scope::LayerDeposit ||
                         c.scope == Scope::PlacedDeposit || c.scope == Scope::ScatteredDeposit;
    if (deposit && tt->property) c.param = depositProperties().indexOf(a.property);
    if (a.desc().drawn == Drawn::Scattered || c.scope == Scope::LayerDeposit || c.scope == Scope::LayerVariation)
        c.layer = size_t(mScene.layerIndex(a.id));
    if (c.scope == Scope::LayerDeposit && track.spread.field != SpreadField::None && c.param >= 0) {
        c.level = Animation::Level::Spread;
        c.spread = track.spread;
    }
    if (c.scope == Scope::ScatteredDeposit) {
        if (c.param < 0) return false;  // the reader refuses a scattered instance's preset track
        c.level = Animation::Level::Scattered;
    }
    return true;
}

Status World::compileAnimation(const Animation* previous) {
    auto A = std::make_unique<Animation>();
    const size_t nl = mScene.layers.size();
    A->spreadByLayer.assign(nl, {});
    A->layerHasOwn.assign(nl, 0);
    A->layerBase.assign(nl, 0);
    A->layerDraws.assign(nl, 0);
    A->layerFields.assign(nl, 0);
    for (const Track& track : mScene.timeline.tracks) {
        Animation::Compiled c;
        if (!compileTrack(track, c)) continue;
        if (c.level == Animation::Level::Spread) {
            if (c.spread.field == SpreadField::Image) {
                Result<std::shared_ptr<const Image>> img = mCache.image(mScene.path, mScene.resolve(c.spread.image), 1);
                if (!img) return img.takeError();
                c.image = *img;
            }
            // The offsets of the same spread over the same rows are still good.
            if (previous)
                if (auto it = previous->byTarget.find(c.target); it != previous->byTarget.end()) {
                    const Animation::Compiled& p = previous->tracks[size_t(it->second)];
                    if (p.spread == c.spread && p.layer == c.layer && p.level == c.level) c.offsets = p.offsets;
                }
        }
        const int index = int(A->tracks.size());
        switch (c.scope) {
            case Scope::AllRows:
                A->allRows = true;
                A->allFields |= c.fields;
                std::fill(A->layerBase.begin(), A->layerBase.end(), 1);
                break;
            case Scope::TerrainRow:
                A->terrainRow = true;
                A->terrainFields |= c.fields;
                break;
            case Scope::LayerDeposit:
            case Scope::LayerVariation:
                A->layerFields[c.layer] |= c.fields;
                if (c.scope == Scope::LayerVariation) A->layerDraws[c.layer] = 1;
                else if (c.level == Animation::Level::Spread) A->spreadByLayer[c.layer].push_back(index);
                else A->layerBase[c.layer] = 1;
                break;
            case Scope::ScatteredDeposit:
                A->own[key(c.layer, c.address.candidate)].push_back(index);
                A->layerHasOwn[c.layer] = 1;
                A->scattered.push_back({c.address.object(), c.fields});
                break;
            case Scope::PlacedTransform:
            case Scope::PlacedDeposit: A->placed.push_back({size_t(mScene.instanceIndex(c.address.id)), c.fields}); break;
            case Scope::Sun: A->sun = true; break;
            case Scope::Sky: A->sky = true; break;
            case Scope::Cameras: A->cameras = true; break;
            case Scope::Render: A->render = true; break;
            default: continue;
        }
        A->byTarget[c.target] = index;
        A->tracks.push_back(std::move(c));
    }
    mAnim = A->tracks.empty() ? nullptr : std::move(A);
    computeSpreadOffsets(false);
    return okStatus();
}

Status World::prepareAnimation() {
    mAnim.reset();
    mTimed.reset();
    if (mScene.timeline.empty()) return okStatus();
    if (Status s = compileAnimation(nullptr); !s) return s;
    if (!mAnim) return okStatus();
    mTimed = std::make_unique<Scene>(mScene);
    ++mStats.documentCopies;
    writeTrackValues();
    return okStatus();
}

// [SECTION] Values at a time
void World::writeTrackValues() {
    mTimed->timeline.time = mTime;
    for (const Animation::Compiled& c : mAnim->tracks) {
        if (c.level != Animation::Level::Document) continue;
        PropValue v = c.curve.sample(mTime);
        Result<PropertyRef> ref = findProperty(c.address, *mTimed, nullptr);
        if (!ref) continue;
        if (ref->presetName) {
            if (ref->override) ref->override->preset = std::get<std::string>(v);
            continue;
        }
        v = clampTo(*c.property, std::move(v));
        if (ref->override) (void)ref->override->setValue(ref->index, v);
        else if (ref->object) (void)setValue(*c.property, ref->object, v);
    }
}

// A property of the evaluated document back to the document's value (its track went).
void World::restoreUnanimated(const Address& a) {
    if (!mTimed) return;
    Result<PropValue> v = readAddress(a, mScene, nullptr);
    Result<PropertyRef> ref = findProperty(a, *mTimed, nullptr);
    if (!v || !ref) return;
    if (ref->presetName) {
        if (ref->override) ref->override->preset = std::get<std::string>(*v);
    } else if (ref->override) {
        (void)ref->override->setValue(ref->index, *v);
    } else if (ref->object && !std::holds_alternative<std::monostate>(*v)) {
        (void)setValue(*ref->property, ref->object, *v);
    }
}

// [SECTION] Spreads
// Each instance's offset: the field's value in [0, 1] (over the terrain's extent and height
// range), reversed on request, times the spread's duration.
void World::computeOffsets(AnimationTrack& c) const {
    const size_t b = mScatter.layerBegin[c.layer], e = mScatter.layerBegin[c.layer + 1];
    const ScatterLayer& L = mScene.layers[c.layer];
    const float size = mTerrain ? mTerrain->size() : 1.f, half = 0.5f * size;
    const float hmin = mTerrain ? mTerrain->minHeight() : 0.f, hmax = mTerrain ? mTerrain->maxHeight() : 1.f;
    glm::vec2 dir(c.spread.vector.x, c.spread.vector.z);
    if (glm::length(dir) > 1e-6f) dir = glm::normalize(dir);
    float dmin = 1e30f, dmax = -1e30f, rmax = 0.f;
    for (float cx : {-half, half})
        for (float cz : {-half, half}) {
            const float d = glm::dot(glm::vec2(cx, cz), dir);
            dmin = std::min(dmin, d);
            dmax = std::max(dmax, d);
            rmax = std::max(rmax, glm::length(glm::vec2(cx, cz) - glm::vec2(c.spread.vector.x, c.spread.vector.z)));
        }
    c.offsets.resize(e - b);
    for (size_t k = b; k < e; ++k) {
        const ScatterInstance& s = mScatter.instances[k];
        float u = 0.f;
        switch (c.spread.field) {
            case SpreadField::None: break;
            case SpreadField::Random: {
                Rng rng(splitmix64((uint64_t(L.seed) << 32) ^ s.id ^ 0x7469'6d65'0000'0000ull));
                u = rng.uniform();
                break;
            }
            case SpreadField::Altitude: u = hmax > hmin ? (hmax - s.position.y) / (hmax - hmin) : 0.f; break;
            case SpreadField::Direction: u = dmax > dmin ? (glm::dot(glm::vec2(s.position.x, s.position.z), dir) - dmin) / (dmax - dmin) : 0.f; break;
            case SpreadField::Point:
                u = rmax > 0.f ? glm::length(glm::vec2(s.position.x, s.position.z) - glm::vec2(c.spread.vector.x, c.spread.vector.z)) / rmax : 0.f;
                break;
            case SpreadField::Image: u = c.image ? sampleMask(*c.image, size, s.position.x, s.position.z) : 0.f; break;
        }
        u = std::clamp(u, 0.f, 1.f);
        if (c.spread.reverse) u = 1.f - u;
        c.offsets[k - b] = u * c.spread.duration;
    }
}

// After the layout changed (`all`), or for the spread tracks whose offsets are missing.
void World::computeSpreadOffsets(bool all) {
    if (!mAnim) return;
    // Before the first layout, or while an edit has changed the layer list but not yet the layout.
    if (mScatter.layerBegin.size() != mScene.layers.size() + 1) return;
    for (Animation::Compiled& c : mAnim->tracks) {
        if (c.level != Animation::Level::Spread) continue;
        if (all || c.offsets.size() != mScatter.layerBegin[c.layer + 1] - mScatter.layerBegin[c.layer]) computeOffsets(c);
    }
}

std::vector<float> World::spreadOffsets(uint32_t layerId, const std::string& property) const {
    if (!mAnim) return {};
    const int li = mScene.layerIndex(layerId);
    if (li < 0 || size_t(li) >= mAnim->spreadByLayer.size()) return {};
    for (int ti : mAnim->spreadByLayer[size_t(li)]) {
        const Animation::Compiled& c = mAnim->tracks[size_t(ti)];
        if (property.empty() || c.address.property == property) return c.offsets;
    }
    return {};
}

void World::layerLevelValues(size_t li, size_t k, DepositParams& p) const {
    for (int ti : mAnim->spreadByLayer[li]) {
        const Animation::Compiled& c = mAnim->tracks[size_t(ti)];
        const float offset = k < c.offsets.size() ? c.offsets[k] : 0.f;
        storeParam(c.param, c.curve, mTime - offset, p);
    }
}

void World::ownLevelValues(size_t li, uint32_t candidate, DepositParams& p) const {
    auto it = mAnim->own.find(key(li, candidate));
    if (it == mAnim->own.end()) return;
    for (int ti : it->second) {
        const Animation::Compiled& c = mAnim->tracks[size_t(ti)];
        storeParam(c.param, c.curve, mTime, p);
    }
}

// [SECTION] Following edits
namespace {
// The edit without what lives outside the scene (presets: one library serves both documents).
std::optional<Edit> sceneOnly(const Edit& e) {
    if (const auto* b = std::get_if<EditBatch>(&e.op)) {
        EditBatch out;
        for (const Edit& x : b->edits)
            if (std::optional<Edit> y = sceneOnly(x)) out.edits.push_back(std::move(*y));
        if (out.edits.empty()) return std::nullopt;
        return Edit{std::move(out), e.label};
    }
    if (std::holds_alternative<InsertPreset>(e.op) || std::holds_alternative<ErasePreset>(e.op)) return std::nullopt;
    if (const auto* s = std::get_if<SetProperty>(&e.op); s && s->address.kind == ObjectKind::Preset) return std::nullopt;
    return e;
}
// Edits that move what the compiled tracks index (layers, hand-placed instances, cameras).
bool movesIndices(const Edit& e) {
    if (const auto* b = std::get_if<EditBatch>(&e.op)) return std::any_of(b->edits.begin(), b->edits.end(), movesIndices);
    if (const auto* s = std::get_if<SetProperty>(&e.op)) return s->address.kind == ObjectKind::Camera && s->address.property == "name";
    return std::holds_alternative<InsertLayer>(e.op) || std::holds_alternative<EraseLayer>(e.op) || std::holds_alternative<MoveLayer>(e.op) ||
           std::holds_alternative<InsertInstance>(e.op) || std::holds_alternative<EraseInstance>(e.op) || std::holds_alternative<InsertCamera>(e.op) ||
           std::holds_alternative<EraseCamera>(e.op);
}
}  // namespace

// Brings the timeline's side of the world after an edit the document has taken: the evaluated
// document takes the same edit (no copy), the tracks it touched are compiled again and their
// values written; `targets` receives the addresses whose rows their values reach.
Status World::followTimeline(const Edit& e, std::vector<Address>& targets) {
    std::vector<std::string> tracks;
    bool trackSet = false;
    editTracks(e, tracks, &trackSet);
    auto reach = [&](const std::string& target) {
        if (Result<Address> a = parseAddress(target)) targets.push_back(*a);
    };
    for (const std::string& t : tracks) reach(t);
    if (mScene.timeline.empty()) {
        // The last track went: the document is what is drawn again.
        mAnim.reset();
        mTimed.reset();
        return okStatus();
    }
    if (touchesTimeline(e)) return prepareAnimation();  // update() builds every row again
    if (!mTimed) {
        // The level was still: its first track makes the evaluated copy.
        if (Status s = prepareAnimation(); !s) return s;
        if (mAnim)
            for (const Animation::Compiled& c : mAnim->tracks) targets.push_back(c.address);
        return okStatus();
    }
    if (std::optional<Edit> mine = sceneOnly(e))
        if (Result<Edit> r = applyEdit(*mTimed, nullptr, *mine); !r) {
            // The two documents could not take the same edit (an animated value made it
            // invalid in the evaluated one): copy the document again.
            if (mAnim)
                for (const Animation::Compiled& c : mAnim->tracks) targets.push_back(c.address);
            return prepareAnimation();
        }
    mTimed->timeline.time = mTime;
    if (trackSet || movesIndices(e)) {
        // Tracks came or went, or what they index moved: compile them again (offsets kept where
        // they still hold); a target that lost its track shows the document's value again.
        std::unique_ptr<Animation> previous = std::move(mAnim);
        for (const std::string& t : tracks)
            if (!findTrack(mScene.timeline, t))
                if (Result<Address> a = parseAddress(t)) restoreUnanimated(*a);
        if (Status s = compileAnimation(previous.get()); !s) return s;
    } else {
        for (const std::string& t : tracks)
            if (Status s = recompileTrack(t); !s) return s;
    }
    if (mAnim) writeTrackValues();
    return okStatus();
}

// A track whose keys or spread changed, compiled again in its place (its offsets again when its
// spread changed); the whole animation when it changed its level (a spread given or taken away).
Status World::recompileTrack(const std::string& target) {
    if (!mAnim) return compileAnimation(nullptr);
    auto it = mAnim->byTarget.find(target);
    const Track* track = findTrack(mScene.timeline, target);
    if (it == mAnim->byTarget.end() || !track) return compileAnimation(mAnim.get());
    Animation::Compiled& old = mAnim->tracks[size_t(it->second)];
    Animation::Compiled c;
    if (!compileTrack(*track, c) || c.level != old.level) {
        std::unique_ptr<Animation> previous = std::move(mAnim);
        return compileAnimation(previous.get());
    }
    if (c.level == Animation::Level::Spread) {
        if (c.spread == old.spread) {
            c.image = old.image;
            c.offsets = std::move(old.offsets);
        } else {
            if (c.spread.field == SpreadField::Image) {
                Result<std::shared_ptr<const Image>> img = mCache.image(mScene.path, mScene.resolve(c.spread.image), 1);
                if (!img) return img.takeError();
                c.image = *img;
            }
            if (mScatter.layerBegin.size() == mScene.layers.size() + 1) computeOffsets(c);
        }
    }
    old = std::move(c);
    return okStatus();
}

// [SECTION] Evaluating
void World::resolveAnimatedRows(bool noteChanges) {
    const Animation& A = *mAnim;
    const size_t n = mTable.size();
    for (size_t li = 0; li < mScene.layers.size() && li < A.layerBase.size(); ++li) {
        if (A.layerBase[li]) refreshLayerBase(li);
        if (A.layerDraws[li]) refreshDraws(li);
    }
    for (const auto& [i, fields] : A.placed)
        if (fields & rowfield::kTransform) mTable.model[i] = instanceMatrix(doc().instances[i], mTerrain.get());
    if (A.allRows) {
        uint64_t f = A.allFields | A.terrainFields;
        for (uint64_t lf : A.layerFields) f |= lf;
        for (const auto& p : A.placed) f |= p.second;
        for (const auto& s : A.scattered) f |= s.second;
        resolveRows(mTable, 0, n);
        if (noteChanges) note({0, n, f});
    } else {
        for (const auto& [i, fields] : A.placed) {
            if (fields & ~rowfield::kTransform) resolveRows(mTable, i, i + 1);
            if (noteChanges) note({i, i + 1, fields});
        }
        for (size_t li = 0; li < A.layerFields.size() && li + 1 < mTable.layerBegin.size(); ++li) {
            if (!A.layerFields[li]) continue;
            const size_t b = mTable.layerBegin[li], e = mTable.layerBegin[li + 1];
            resolveRows(mTable, b, e);
            if (noteChanges) note({b, e, A.layerFields[li]});
        }
        for (const auto& [address, fields] : A.scattered) {
            const long row = rowOf(address);
            if (row < 0) continue;
            resolveRows(mTable, size_t(row), size_t(row) + 1);
            if (noteChanges) note({size_t(row), size_t(row) + 1, fields});
        }
        if (A.terrainRow && mTable.hasTerrain) {
            resolveRows(mTable, mTable.terrainRow(), n);
            if (noteChanges) note({mTable.terrainRow(), n, A.terrainFields});
        }
    }
    if (noteChanges) {
        mPending.sun |= A.sun;
        mPending.sky |= A.sky;
        mPending.cameras |= A.cameras;
        mPending.render |= A.render;
    }
}

// An edit leaves the animated values in place (the rows it re-resolves read the document at the
// current time), except where it moved a spread layer's instances: their offsets change.
void World::refreshSpreadRows() {
    computeSpreadOffsets(true);
    for (size_t li = 0; li < mAnim->spreadByLayer.size() && li + 1 < mTable.layerBegin.size(); ++li) {
        if (mAnim->spreadByLayer[li].empty()) continue;
        const size_t b = mTable.layerBegin[li], e = mTable.layerBegin[li + 1];
        resolveRows(mTable, b, e);
        note({b, e, mAnim->layerFields[li]});
    }
}

void World::evaluate(float t) {
    mTime = t;
    if (!mAnim) return;
    mStats = {};
    writeTrackValues();
    resolveAnimatedRows(true);
    logPending();
}

}  // namespace scree
