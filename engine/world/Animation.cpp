// The world's timeline: compiles the scene's tracks, writes their values at the current time into
// the evaluated copy of the document, and gives the row resolution its two hooks — a spread
// track's value per instance at the layer's level, a scattered instance's own keys at its own
// level (they win over the layer's). See World::evaluate.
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
}  // namespace

Status World::prepareAnimation() {
    mAnim.reset();
    mTimed.reset();
    if (mScene.timeline.empty()) return okStatus();
    auto A = std::make_unique<Animation>();
    const size_t nl = mScene.layers.size();
    A->spreadByLayer.assign(nl, {});
    A->layerHasOwn.assign(nl, 0);
    A->layerBase.assign(nl, 0);
    A->layerDraws.assign(nl, 0);
    A->layerFields.assign(nl, 0);
    for (const Track& track : mScene.timeline.tracks) {
        // A target that an edit removed (a deleted layer) waits: undo may bring it back.
        Result<TrackTarget> tt = trackTarget(track.target, mScene);
        if (!tt) continue;
        Result<Curve> curve = tt->property ? Curve::compile(track.keys, *tt->property) : Curve::compileStepped(track.keys);
        if (!curve) continue;  // the reader refused these already
        Animation::Compiled c;
        c.address = tt->address;
        c.property = tt->property;
        c.curve = std::move(*curve);
        const Address& a = c.address;
        const bool deposit = a.kind == ObjectKind::SceneDeposit || a.block == "deposit";
        c.fields = deposit ? depositRowFields(a) : a.block == "variation" ? variationRowFields(a.property) : rowfield::kTransform;
        if (deposit && tt->property) c.param = depositProperties().indexOf(a.property);
        const int index = int(A->tracks.size());
        switch (a.kind) {
            case ObjectKind::SceneDeposit:
                A->allRows = true;
                A->allFields |= c.fields;
                std::fill(A->layerBase.begin(), A->layerBase.end(), 1);
                break;
            case ObjectKind::Terrain:
                A->terrainRow = true;
                A->terrainFields |= c.fields;
                break;
            case ObjectKind::Layer: {
                const size_t li = size_t(mScene.layerIndex(a.id));
                c.layer = li;
                A->layerFields[li] |= c.fields;
                if (a.block == "variation") {
                    A->layerDraws[li] = 1;
                } else if (track.spread.field != SpreadField::None && c.param >= 0) {
                    c.level = Animation::Level::Spread;
                    c.spread = track.spread;
                    if (c.spread.field == SpreadField::Image) {
                        Result<std::shared_ptr<const Image>> img = mCache.image(mScene.path, mScene.resolve(c.spread.image), 1);
                        if (!img) return img.takeError();
                        c.image = *img;
                    }
                    A->spreadByLayer[li].push_back(index);
                } else {
                    A->layerBase[li] = 1;
                }
                break;
            }
            case ObjectKind::LayerInstance: {
                if (c.param < 0) continue;  // the reader refuses a scattered instance's preset track
                const size_t li = size_t(mScene.layerIndex(a.id));
                c.layer = li;
                c.level = Animation::Level::Scattered;
                A->own[key(li, a.candidate)].push_back(index);
                A->layerHasOwn[li] = 1;
                A->scattered.push_back({a.object(), c.fields});
                break;
            }
            case ObjectKind::Instance:
                A->placed.push_back({size_t(mScene.instanceIndex(a.id)), c.fields});
                break;
            case ObjectKind::Sun: A->sun = true; break;
            case ObjectKind::Sky: A->sky = true; break;
            case ObjectKind::Camera: A->cameras = true; break;
            case ObjectKind::Render: A->render = true; break;
            default: continue;
        }
        A->tracks.push_back(std::move(c));
    }
    if (A->tracks.empty()) return okStatus();
    mAnim = std::move(A);
    mTimed = std::make_unique<Scene>(mScene);
    writeTrackValues();
    computeSpreadOffsets();  // for the layout there is (a layout change recomputes them)
    return okStatus();
}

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

// Each instance's offset: the field's value in [0, 1] (over the terrain's extent and height
// range), reversed on request, times the spread's duration.
void World::computeSpreadOffsets() {
    if (!mAnim) return;
    // Before the first layout, or while an edit has changed the layer list but not yet the layout.
    if (mScatter.layerBegin.size() != mScene.layers.size() + 1) return;
    for (Animation::Compiled& c : mAnim->tracks) {
        if (c.level != Animation::Level::Spread) continue;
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
                case SpreadField::Direction:
                    u = dmax > dmin ? (glm::dot(glm::vec2(s.position.x, s.position.z), dir) - dmin) / (dmax - dmin) : 0.f;
                    break;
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
    computeSpreadOffsets();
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
