// [SECTION] index: A timeline's change as key edits · Finding keys, frames · The ruler's view · Key operations · Tracks of a selection, labels, playback
#include "TimelineEdit.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "anim/Curve.h"

namespace scree::editor {

namespace {
float halfFrame(const Timeline& t) { return 0.5f / std::max(t.fps, 1.f); }
bool steppedTarget(const Scene& scene, const std::string& target) {
    Result<TrackTarget> tt = trackTarget(target, scene);
    if (!tt || !tt->property) return true;
    const Property& p = *tt->property;
    return p.interp == Interp::Step || p.type == PropType::Bool || p.type == PropType::Int || p.type == PropType::UInt || p.type == PropType::Enum ||
           p.type == PropType::String || p.type == PropType::Path;
}
}  // namespace

// [SECTION] A timeline's change as key edits
Edit timelineEdit(const Timeline& before, const Timeline& after, const std::string& label) {
    std::vector<Edit> erase, set, insert;
    auto keyOf = [](const Track& t, uint32_t id) -> const Key* {
        for (const Key& k : t.keys)
            if (k.id == id && id != 0) return &k;
        return nullptr;
    };
    for (size_t i = 0; i < before.tracks.size(); ++i) {
        const Track& b = before.tracks[i];
        const Track* a = findTrack(after, b.target);
        if (!a) {
            erase.push_back(Edit{EraseTrack{b.target}, label});
            continue;
        }
        for (const Key& k : b.keys)
            if (!keyOf(*a, k.id)) erase.push_back(Edit{EraseKey{b.target, k.id}, label});
        uint32_t next = std::max(nextKeyId(b), nextKeyId(*a));
        for (const Key& k : a->keys) {
            const Key* old = keyOf(b, k.id);
            if (!old) {
                Key fresh = k;
                if (fresh.id == 0 || keyOf(b, fresh.id) != nullptr) fresh.id = next++;
                insert.push_back(Edit{InsertKey{b.target, fresh}, label});
            } else if (!(*old == k)) {
                set.push_back(Edit{SetKey{b.target, k.id, k}, label});
            }
        }
        if (!(a->spread == b.spread)) set.push_back(Edit{SetSpread{b.target, a->spread}, label});
    }
    size_t tracks = before.tracks.size();
    for (const Edit& e : erase) tracks -= std::holds_alternative<EraseTrack>(e.op) ? 1 : 0;
    for (size_t i = 0; i < after.tracks.size(); ++i)
        if (!findTrack(before, after.tracks[i].target)) insert.push_back(Edit{InsertTrack{after.tracks[i], tracks++}, label});
    const Address tl = Address::of(ObjectKind::Timeline);
    if (after.duration != before.duration) set.push_back(setProperty(tl.with("duration"), after.duration, label));
    if (after.fps != before.fps) set.push_back(setProperty(tl.with("fps"), after.fps, label));
    if (after.loop != before.loop) set.push_back(setProperty(tl.with("loop"), after.loop, label));
    std::vector<Edit> all = std::move(erase);
    for (Edit& e : set) all.push_back(std::move(e));
    for (Edit& e : insert) all.push_back(std::move(e));
    if (all.size() == 1) {
        all.front().label = label;
        return std::move(all.front());
    }
    return batch(std::move(all), label);
}

// [SECTION] Finding keys, frames
int trackIndex(const Timeline& t, const std::string& target) {
    for (size_t i = 0; i < t.tracks.size(); ++i)
        if (t.tracks[i].target == target) return int(i);
    return -1;
}

int keyNear(const Timeline& t, size_t track, float time) {
    if (track >= t.tracks.size()) return -1;
    const auto& keys = t.tracks[track].keys;
    for (size_t k = 0; k < keys.size(); ++k)
        if (std::fabs(keys[k].time - time) < halfFrame(t)) return int(k);
    return -1;
}

float snapToFrame(const Timeline& t, float time) {
    const float fps = std::max(t.fps, 1.f);
    return std::round(time * fps) / fps;
}

namespace {
// [SECTION] The ruler's view
// The narrowest view: two frames, or (far along a very long timeline, where floats are coarse)
// a width that still spans many representable times.
float narrowestView(const Timeline& t) {
    const float d = std::max(t.duration, 0.1f);
    return std::min(d, std::max(2.f / std::max(t.fps, 1.f), d * 2e-6f));
}
}  // namespace

TimeView resolvedView(TimeView v, const Timeline& t) {
    const float d = std::max(t.duration, 0.1f);
    const float least = narrowestView(t);
    if (!(v.t1 > v.t0) || !std::isfinite(v.t0) || !std::isfinite(v.t1)) return {0.f, d};
    float w = std::clamp(v.t1 - v.t0, least, d);
    float t0 = std::clamp(v.t0, 0.f, d - w);
    return {t0, t0 + w};
}

TimeView zoomedView(TimeView v, const Timeline& t, float anchor, float factor) {
    const TimeView r = resolvedView(v, t);
    if (!(factor > 0.f) || !std::isfinite(factor)) return r;
    const float d = std::max(t.duration, 0.1f);
    const float least = narrowestView(t);
    const float a = std::clamp(anchor, r.t0, r.t1);
    const float w = std::clamp((r.t1 - r.t0) * factor, least, d);
    const float share = (a - r.t0) / (r.t1 - r.t0);  // where the anchor sits across the view
    return resolvedView({a - share * w, a - share * w + w}, t);
}

TimeView pannedView(TimeView v, const Timeline& t, float seconds) {
    const TimeView r = resolvedView(v, t);
    return resolvedView({r.t0 + seconds, r.t1 + seconds}, t);
}

// [SECTION] Key operations
Timeline withKey(const Timeline& t, const Scene& scene, const std::string& target, float time, const PropValue& value) {
    Timeline out = t;
    const bool stepped = steppedTarget(scene, target);
    int ti = trackIndex(out, target);
    if (ti < 0) {
        Track tr;
        tr.target = target;
        out.tracks.push_back(tr);
        ti = int(out.tracks.size() - 1);
    }
    Track& tr = out.tracks[size_t(ti)];
    const int k = keyNear(out, size_t(ti), time);
    if (k >= 0) {
        tr.keys[size_t(k)].value = value;
        return out;
    }
    Key key;
    key.time = time;
    key.value = value;
    key.interp = stepped ? KeyInterp::Constant : KeyInterp::Bezier;
    auto it = std::lower_bound(tr.keys.begin(), tr.keys.end(), time, [](const Key& a, float v) { return a.time < v; });
    tr.keys.insert(it, key);
    return out;
}

Timeline withKeyOnCurve(const Timeline& t, const Scene& scene, const std::string& target, float time) {
    const int ti = trackIndex(t, target);
    if (ti < 0) return t;
    Result<TrackTarget> tt = trackTarget(target, scene);
    if (!tt) return t;
    const Track& tr = t.tracks[size_t(ti)];
    Result<Curve> c = tt->property ? Curve::compile(tr.keys, *tt->property) : Curve::compileStepped(tr.keys);
    if (!c) return t;
    const PropValue value = c->sample(time);
    const bool existing = keyNear(t, size_t(ti), time) >= 0;
    Timeline out = withKey(t, scene, target, time, value);
    if (existing) return out;
    std::vector<Key>& keys = out.tracks[size_t(ti)].keys;
    size_t k = 0;
    while (k < keys.size() && !(keys[k].id == 0 && keys[k].time == time)) ++k;
    if (k == 0 || k + 1 >= keys.size()) return out;  // before the first key or after the last: the curve holds there
    Key& prev = keys[k - 1];
    Key& key = keys[k];
    Key& next = keys[k + 1];
    key.interp = prev.interp;
    const bool numeric = tt->property && tt->property->type != PropType::Direction && !c->isStepped();
    if (prev.interp == KeyInterp::Bezier && numeric) {
        // The neighbours' tangents as they are now (an automatic one would follow the new key),
        // and the curve's slope here on the new key: a cubic cut in two is the same two cubics.
        const size_t p = k - 1;  // prev's index in the track before the key; next's is p + 1
        if (!prev.inSlope) prev.inSlope = c->inSlope(p);
        if (!prev.outSlope) prev.outSlope = c->outSlope(p);
        if (!next.inSlope) next.inSlope = c->inSlope(p + 1);
        if (!next.outSlope) next.outSlope = c->outSlope(p + 1);
        const float h = std::max(1e-5f, std::min(1e-3f, (next.time - prev.time) * 1e-3f));
        const glm::vec3 slope = (c->sampleVec(time + h) - c->sampleVec(time - h)) / (2.f * h);
        key.inSlope = key.outSlope = slope;
    }
    return out;
}

Timeline withoutKeys(const Timeline& t, const std::vector<KeyRef>& keys) {
    Timeline out = t;
    std::vector<KeyRef> sorted = keys;
    std::sort(sorted.begin(), sorted.end());
    for (auto it = sorted.rbegin(); it != sorted.rend(); ++it)
        if (it->track < out.tracks.size() && it->key < out.tracks[it->track].keys.size())
            out.tracks[it->track].keys.erase(out.tracks[it->track].keys.begin() + std::ptrdiff_t(it->key));
    out.tracks.erase(std::remove_if(out.tracks.begin(), out.tracks.end(), [](const Track& tr) { return tr.keys.empty(); }), out.tracks.end());
    return out;
}

Timeline movedKeys(const Timeline& t, const std::vector<KeyRef>& keys, float dt, bool snap, std::vector<KeyRef>* moved) {
    Timeline out = t;
    std::map<size_t, std::vector<size_t>> byTrack;
    for (const KeyRef& r : keys)
        if (r.track < t.tracks.size() && r.key < t.tracks[r.track].keys.size()) byTrack[r.track].push_back(r.key);
    if (moved) moved->clear();
    for (auto& [ti, ks] : byTrack) {
        std::sort(ks.begin(), ks.end());
        ks.erase(std::unique(ks.begin(), ks.end()), ks.end());
        const auto& src = t.tracks[ti].keys;
        std::vector<std::pair<Key, bool>> all;  // key, moved
        for (size_t k = 0; k < src.size(); ++k) {
            Key key = src[k];
            const bool m = std::binary_search(ks.begin(), ks.end(), k);
            if (m) {
                float nt = std::clamp(key.time + dt, 0.f, std::max(t.duration, 0.f));
                if (snap) nt = std::clamp(snapToFrame(t, nt), 0.f, std::max(t.duration, 0.f));
                key.time = nt;
            }
            all.push_back({key, m});
        }
        // A moved key that lands on another: the moved one stays (two moved keys: the later one).
        std::stable_sort(all.begin(), all.end(), [](const auto& a, const auto& b) { return a.first.time < b.first.time; });
        std::vector<std::pair<Key, bool>> kept;
        for (auto& e : all) {
            if (!kept.empty() && std::fabs(kept.back().first.time - e.first.time) < 1e-6f) {
                if (e.second || !kept.back().second) kept.back() = e;
                continue;
            }
            kept.push_back(e);
        }
        Track& tr = out.tracks[ti];
        tr.keys.clear();
        for (size_t k = 0; k < kept.size(); ++k) {
            tr.keys.push_back(kept[k].first);
            if (kept[k].second && moved) moved->push_back({ti, k});
        }
    }
    return out;
}

Timeline withKeyValue(const Timeline& t, KeyRef key, const PropValue& value) {
    Timeline out = t;
    if (key.track < out.tracks.size() && key.key < out.tracks[key.track].keys.size()) out.tracks[key.track].keys[key.key].value = value;
    return out;
}

Timeline withInterp(const Timeline& t, const std::vector<KeyRef>& keys, KeyInterp interp, const Scene& scene) {
    Timeline out = t;
    for (const KeyRef& r : keys) {
        if (r.track >= out.tracks.size() || r.key >= out.tracks[r.track].keys.size()) continue;
        if (steppedTarget(scene, out.tracks[r.track].target)) continue;  // stepped properties stay constant
        out.tracks[r.track].keys[r.key].interp = interp;
    }
    return out;
}

Timeline withSlopes(const Timeline& t, KeyRef key, std::optional<float> in, std::optional<float> out) {
    Timeline o = t;
    if (key.track >= o.tracks.size() || key.key >= o.tracks[key.track].keys.size()) return o;
    Key& k = o.tracks[key.track].keys[key.key];
    auto set = [](std::optional<glm::vec3>& slot, std::optional<float> v) {
        if (!v) {
            slot.reset();
            return;
        }
        glm::vec3 s = slot.value_or(glm::vec3(0.f));
        s.x = *v;
        slot = s;
    };
    set(k.inSlope, in);
    set(k.outSlope, out);
    return o;
}

// [SECTION] Tracks of a selection, labels, playback
std::vector<size_t> tracksOf(const Timeline& t, const std::vector<Address>& selection, bool all) {
    std::vector<size_t> out;
    for (size_t i = 0; i < t.tracks.size(); ++i) {
        Result<Address> a = parseAddress(t.tracks[i].target);
        if (!a) continue;
        const Address obj = a->object();
        bool mine = selection.empty();  // nothing selected: every track
        for (const Address& s : selection) {
            if (s.object() == obj) mine = true;
            if (s.kind == ObjectKind::LayerInstance && obj.kind == ObjectKind::Layer && obj.id == s.id) mine = true;  // the rock's layer
            if (s.kind == ObjectKind::Layer && obj.kind == ObjectKind::LayerInstance && obj.id == s.id) mine = true;  // the layer's rocks
        }
        if (all) mine = true;
        if (mine) out.push_back(i);
    }
    return out;
}

std::string trackLabel(const Scene& scene, const Track& track) {
    Result<Address> a = parseAddress(track.target);
    if (!a) return track.target;
    const std::string who = a->desc().name(*a, scene);
    std::string what = a->property;
    if (a->block == Block::Variation) what = "variation " + what;
    std::replace(what.begin(), what.end(), '_', ' ');
    return who + " \xC2\xB7 " + what + (track.spread.field != SpreadField::None ? " (spread)" : "");
}

float advancePlayhead(Playback& p, const Timeline& t, double exact, double dt, double* exactOut) {
    double lo = 0.0, hi = std::max(double(t.duration), 0.0);
    if (t.loop.y > t.loop.x) lo = t.loop.x, hi = t.loop.y;
    double next = exact;
    if (p.playing) {
        next = exact + dt * double(p.speed);
        if (p.speed >= 0.f && next >= hi) {
            if (p.loop && hi > lo) next = lo + std::fmod(next - lo, hi - lo);
            else next = hi, p.playing = false;
        } else if (p.speed < 0.f && next <= lo) {
            if (p.loop && hi > lo) next = hi - std::fmod(hi - next, hi - lo);
            else next = lo, p.playing = false;
        }
    }
    if (exactOut) *exactOut = next;
    const double fps = std::max(double(t.fps), 1.0);
    return float(std::floor(next * fps + 1e-6) / fps);
}

}  // namespace scree::editor
