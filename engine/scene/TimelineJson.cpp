// [SECTION] index: Targets · Values and slopes · Spreads · Reading · Writing · A track's checks
#include "scene/TimelineJson.h"

#include <cmath>
#include <glm/common.hpp>
#include <glm/vector_relational.hpp>
#include <set>

#include "anim/Curve.h"
#include "core/PropertyJson.h"
#include "deposit/Preset.h"
#include "scene/Address.h"

namespace scree {

// [SECTION] Targets
Result<TrackTarget> trackTarget(std::string_view text, const Scene& s) {
    const std::string t(text);
    Result<Address> a = parseAddress(text);
    if (!a) return a.takeError();
    const KindDesc& k = a->desc();
    if (k.notAnimated) return makeError(t + ": " + k.notAnimated);
    if (Status ok = checkAddress(*a, s, nullptr); !ok) return ok.takeError();
    if (!a->isProperty()) return makeError(t + ": names an object, not a property");
    Result<const Property*> p = propertyOf(*a);
    if (!p) return p.takeError();
    const BlockDesc* b = k.block(a->block, a->property);
    if (b->notAnimated) return makeError(t + ": " + b->notAnimated);
    if (*p && !(*p)->animatable()) return makeError(t + ": \"" + a->property + "\" cannot be animated");
    if (!*p && !b->presetKeyable)
        return makeError(t + ": " + k.noun + "'s preset is not animated (override it, or key the layer's preset)");
    return TrackTarget{*a, *p};
}

namespace {
void* identity(void* o) { return o; }

// [SECTION] Values and slopes
// A key's value, read as the target property's type.
bool readValue(JsonObject& k, const TrackTarget& target, PropValue& out) {
    if (!target.property) {
        std::string name;
        if (!k.string("value", name, true)) return false;
        if (!validPresetName(name)) {
            k.errors().fail(k.pathOf("value"), "\"" + name + "\" is not a preset name (1-64 of a-z, 0-9, _ and -)");
            return false;
        }
        out = name;
        return true;
    }
    Property p = *target.property;
    p.name = "value";
    p.field = identity;
    p.flags = prop::kRequired;
    // Storage of the property's type (its default's type), read in place.
    PropValue v;
    switch (p.type) {
        case PropType::Float: v = 0.f; break;
        case PropType::Vec2:
        case PropType::Range: v = glm::vec2(0.f); break;
        case PropType::Int:
        case PropType::Enum: v = 0; break;
        case PropType::UInt: v = uint32_t(0); break;
        case PropType::Bool: v = false; break;
        case PropType::String:
        case PropType::Path: v = std::string(); break;
        default: v = glm::vec3(0.f); break;
    }
    bool ok = false;
    std::visit(
        [&](auto& x) {
            using T = std::decay_t<decltype(x)>;
            if constexpr (!std::is_same_v<T, std::monostate>) ok = readProperty(k, p, &x);
        },
        v);
    if (ok) out = std::move(v);
    return ok;
}

// By the value's own type (a track whose target an edit removed keeps its keys).
OrderedJson plainJson(const PropValue& v) {
    OrderedJson j;
    std::visit(
        [&](const auto& x) {
            using T = std::decay_t<decltype(x)>;
            if constexpr (std::is_same_v<T, glm::vec2>) j = OrderedJson::array({x.x, x.y});
            else if constexpr (std::is_same_v<T, glm::vec3>) j = OrderedJson::array({x.x, x.y, x.z});
            else if constexpr (!std::is_same_v<T, std::monostate>) j = x;
        },
        v);
    return j;
}

OrderedJson valueJson(const TrackTarget& target, const PropValue& v) {
    if (!target.property) return plainJson(v);
    Property p = *target.property;
    p.field = identity;
    PropValue copy = v;
    OrderedJson j;
    std::visit(
        [&](auto& x) {
            using T = std::decay_t<decltype(x)>;
            if constexpr (!std::is_same_v<T, std::monostate>) j = propertyJson(p, &x);
        },
        copy);
    return j;
}

bool isStepped(const TrackTarget& t) {
    if (!t.property) return true;
    const Property& p = *t.property;
    return p.interp == Interp::Step || p.type == PropType::Bool || p.type == PropType::Int || p.type == PropType::UInt ||
           p.type == PropType::Enum || p.type == PropType::String || p.type == PropType::Path;
}

int components(const TrackTarget& t) {
    if (!t.property) return 0;
    switch (t.property->type) {
        case PropType::Float: return 1;
        case PropType::Vec2:
        case PropType::Range: return 2;
        case PropType::Direction: return 1;  // degrees per second along the path
        case PropType::Vec3:
        case PropType::Color:
        case PropType::ScalarOrVec3: return 3;
        default: return 0;
    }
}

bool readSlope(JsonObject& k, const char* key, int comps, std::optional<glm::vec3>& out) {
    if (!k.has(key)) return true;
    if (comps == 0) {
        k.errors().fail(k.pathOf(key), "a stepped property has no tangents");
        return false;
    }
    glm::vec3 v(0.f);
    if (comps == 1) {
        if (!k.number(key, v.x, -1e9f, 1e9f)) return false;
    } else if (comps == 2) {
        glm::vec2 w(0.f);
        if (!k.vec2(key, w, -1e9f, 1e9f)) return false;
        v = glm::vec3(w, 0.f);
    } else {
        if (!k.vec3(key, v, -1e9f, 1e9f)) return false;
    }
    out = v;
    return true;
}

OrderedJson slopeJson(int comps, const glm::vec3& v) {
    if (comps == 1) return v.x;
    if (comps == 2) return OrderedJson::array({v.x, v.y});
    return OrderedJson::array({v.x, v.y, v.z});
}

// What is wrong with a track's spread (field: the spread's key that is wrong, "" the spread itself).
struct SpreadProblem {
    const char* field = "";
    const char* what = nullptr;
};
// [SECTION] Spreads
SpreadProblem spreadProblem(const Spread& sp, const TrackTarget& target) {
    const BlockDesc* b = target.address.desc().block(target.address.block, target.address.property);
    if (!b || b->scope != Scope::LayerDeposit) return {"", "only a layer's deposit properties spread over its instances"};
    if (!target.property) return {"", "the preset does not spread (key it per layer)"};
    if (sp.field == SpreadField::Image && sp.image.empty()) return {"image", "the image field needs an image"};
    if (sp.field == SpreadField::Direction && sp.vector.x * sp.vector.x + sp.vector.z * sp.vector.z < 1e-12f)
        return {"vector", "the direction needs a non-zero x or z"};
    return {};
}
}  // namespace

// [SECTION] Reading
void readTimeline(JsonObject& root, Scene& s, JsonErrors& errs) {
    std::optional<JsonObject> tl = root.object("timeline");
    if (!tl) return;
    readProperties(*tl, timelineProperties(), &s.timeline);
    Timeline& T = s.timeline;
    if (!errs.failed() && T.loop != glm::vec2(0.f) && T.loop.y > T.duration + 1e-6f)
        errs.fail(tl->pathOf("loop"), "ends after the duration");
    const Json* arr = tl->array("tracks");
    if (arr && !errs.failed()) {
        if (arr->size() > kMaxTracks)
            errs.fail(tl->pathOf("tracks"), std::to_string(arr->size()) + " tracks, over the limit of " + std::to_string(kMaxTracks));
        std::set<Address> targets;
        for (size_t i = 0; i < arr->size() && !errs.failed(); ++i) {
            const std::string tp = tl->pathOf("tracks") + "[" + std::to_string(i) + "]";
            JsonObject o((*arr)[i], tp, errs);
            if (!o.valid()) break;
            Track track;
            if (!o.string("target", track.target, true)) break;
            Result<TrackTarget> target = trackTarget(track.target, s);
            if (!target) {
                errs.fail(o.pathOf("target"), target.error());
                break;
            }
            if (!targets.insert(target->address).second) {
                errs.fail(o.pathOf("target"), "a second track for " + track.target);
                break;
            }
            const bool stepped = isStepped(*target);
            const int comps = components(*target);
            const Json* keys = o.array("keys", true);
            if (!keys) break;
            if (keys->empty()) errs.fail(o.pathOf("keys"), "a track needs at least one key");
            if (keys->size() > kMaxKeysPerTrack)
                errs.fail(o.pathOf("keys"), std::to_string(keys->size()) + " keys, over the limit of " + std::to_string(kMaxKeysPerTrack));
            for (size_t k = 0; k < keys->size() && !errs.failed(); ++k) {
                JsonObject ko((*keys)[k], o.pathOf("keys") + "[" + std::to_string(k) + "]", errs);
                if (!ko.valid()) break;
                Key key;
                key.interp = stepped ? KeyInterp::Constant : KeyInterp::Bezier;
                if (!ko.number("t", key.time, -1e6f, 1e6f, true)) break;
                if (!track.keys.empty()) {
                    const float prev = track.keys.back().time;
                    if (key.time == prev) {
                        errs.fail(ko.pathOf("t"), "duplicate time " + formatValue(PropValue(key.time)) + " (keys[" + std::to_string(k - 1) + "] has it)");
                        break;
                    }
                    if (key.time < prev) {
                        errs.fail(ko.pathOf("t"), "keys out of order: " + formatValue(PropValue(key.time)) + " comes after " +
                                                      formatValue(PropValue(prev)));
                        break;
                    }
                }
                if (!readValue(ko, *target, key.value)) break;
                if (ko.has("interp")) {
                    std::string name;
                    if (!ko.string("interp", name)) break;
                    bool found = false;
                    for (const EnumName& e : keyInterpNames())
                        if (name == e.name) key.interp = KeyInterp(e.value), found = true;
                    if (!found) {
                        errs.fail(ko.pathOf("interp"), "expected \"constant\", \"linear\" or \"bezier\", got \"" + name + "\"");
                        break;
                    }
                    if (stepped && key.interp != KeyInterp::Constant) {
                        errs.fail(ko.pathOf("interp"), track.target + " is stepped: only \"constant\"");
                        break;
                    }
                }
                if (!readSlope(ko, "in", stepped ? 0 : comps, key.inSlope)) break;
                if (!readSlope(ko, "out", stepped ? 0 : comps, key.outSlope)) break;
                ko.finish();
                key.id = uint32_t(track.keys.size() + 1);
                track.keys.push_back(std::move(key));
            }
            if (errs.failed()) break;
            // What the curve refuses that the reader did not already say (a zero direction).
            if (target->property) {
                Result<Curve> c = Curve::compile(track.keys, *target->property);
                if (!c) {
                    errs.fail(o.pathOf("keys"), c.error());
                    break;
                }
            }
            if (auto sp = o.object("spread")) {
                readProperties(*sp, spreadProperties(), &track.spread);
                sp->finish();
                if (!errs.failed())
                    if (SpreadProblem p = spreadProblem(track.spread, *target); p.what)
                        errs.fail(*p.field ? sp->pathOf(p.field) : o.pathOf("spread"), p.what);
            }
            o.finish();
            T.tracks.push_back(std::move(track));
        }
    }
    tl->finish();
}

// [SECTION] Writing
OrderedJson writeTimeline(const Timeline& t, const Scene& s) {
    OrderedJson j = OrderedJson::object();
    writeProperties(j, timelineProperties(), &t);
    OrderedJson tracks = OrderedJson::array();
    for (const Track& tr : t.tracks) {
        OrderedJson tj = OrderedJson::object();
        tj["target"] = tr.target;
        Result<TrackTarget> target = trackTarget(tr.target, s);
        const bool stepped = !target || isStepped(*target);
        const int comps = target ? components(*target) : 0;
        OrderedJson keys = OrderedJson::array();
        for (const Key& k : tr.keys) {
            OrderedJson kj = OrderedJson::object();
            kj["t"] = k.time;
            kj["value"] = target ? valueJson(*target, k.value) : plainJson(k.value);
            if (!stepped && k.interp != KeyInterp::Bezier) kj["interp"] = keyInterpNames()[size_t(k.interp)].name;
            if (!stepped && k.inSlope) kj["in"] = slopeJson(comps, *k.inSlope);
            if (!stepped && k.outSlope) kj["out"] = slopeJson(comps, *k.outSlope);
            keys.push_back(kj);
        }
        tj["keys"] = keys;
        if (tr.spread.field != SpreadField::None) {
            OrderedJson sj = OrderedJson::object();
            writeProperties(sj, spreadProperties(), &tr.spread);
            tj["spread"] = sj;
        }
        tracks.push_back(tj);
    }
    j["tracks"] = tracks;
    return j;
}


// [SECTION] A track's checks (edits)
Status checkTrack(const Track& track, const Scene& s) {
    const std::string& t = track.target;
    Result<TrackTarget> target = trackTarget(t, s);
    if (!target) return target.takeError();
    if (track.keys.empty()) return makeError(t + ": a track needs at least one key");
    if (track.keys.size() > kMaxKeysPerTrack)
        return makeError(t + ": " + std::to_string(track.keys.size()) + " keys, over the limit of " + std::to_string(kMaxKeysPerTrack));
    const bool stepped = isStepped(*target);
    for (size_t k = 0; k < track.keys.size(); ++k) {
        const Key& key = track.keys[k];
        if (!std::isfinite(key.time) || key.time < -1e6f || key.time > 1e6f) return makeError(t + ": a key's time " + formatValue(PropValue(key.time)) + " is outside [-1e6, 1e6] s");
        if (k > 0 && !(key.time > track.keys[k - 1].time))
            return makeError(t + ": two keys at " + formatValue(PropValue(key.time)) + " s (a track's keys need distinct times)");
        if (stepped && (key.interp != KeyInterp::Constant || key.inSlope || key.outSlope))
            return makeError(t + " is stepped: its keys are constant, without tangents");
        for (const auto* slope : {&key.inSlope, &key.outSlope})
            if (*slope && !(glm::all(glm::lessThanEqual(glm::abs(**slope), glm::vec3(1e9f)))))
                return makeError(t + ": a tangent outside +-1e9");
    }
    Result<Curve> c = target->property ? Curve::compile(track.keys, *target->property) : Curve::compileStepped(track.keys);
    if (!c) return makeError(t + ": " + c.error());
    if (track.spread.field != SpreadField::None || !(track.spread == Spread{}))
        if (SpreadProblem p = spreadProblem(track.spread, *target); p.what) return makeError(t + ": spread: " + p.what);
    return okStatus();
}

}  // namespace scree
