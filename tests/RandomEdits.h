// A seeded generator of random, valid edits over a scene: property sets of every kind of object
// (values drawn within each property's range, from its table), instances and layers added,
// removed, duplicated, moved and renamed, scattered instances overridden and released, presets
// assigned. The undo and world oracle tests replay thousands of them.
#pragma once
#include <algorithm>
#include <string>
#include <vector>

#include "core/Rng.h"
#include "scene/Address.h"
#include "scene/Edit.h"
#include "world/World.h"

namespace scree::test {

// A scene that is quick to rebuild: the default level with a small, uneroded terrain.
// It keeps the level's timeline: edits and tracks are tested together.
inline Scene quickLevel(Scene s) {
    s.terrain.resolution = 129;
    s.terrain.erosion = {};
    return s;
}
// Without the timeline: what a test sets by hand stays set.
inline Scene stillLevel(Scene s) {
    s.timeline = {};
    return quickLevel(std::move(s));
}

class RandomEdits {
public:
    explicit RandomEdits(uint64_t seed) : mRng(seed, 0xED175) {}

    float uniform(float lo, float hi) { return mRng.uniform(lo, hi); }
    uint32_t below(uint32_t n) { return mRng.below(n); }

    // A value for `p`, inside its range (kept modest so rebuilds stay quick).
    PropValue valueFor(const Property& p) {
        auto num = [&] {
            const float hi = std::min(p.hi, p.lo + std::max(1.f, std::min(50.f, (p.hi - p.lo) * 0.1f)));
            return uniform(p.lo, hi);
        };
        switch (p.type) {
            case PropType::Bool: return below(2) == 1;
            case PropType::Int: return int(std::lround(std::clamp(num(), p.lo, p.hi)));
            case PropType::UInt: return uint32_t(below(1000));
            case PropType::Float: return num();
            case PropType::Vec2: return glm::vec2(num(), num());
            case PropType::Range: {
                float a = num(), b = num();
                return glm::vec2(std::min(a, b), std::max(a, b));
            }
            case PropType::Vec3:
            case PropType::Color:
            case PropType::ScalarOrVec3: return glm::vec3(num(), num(), num());
            case PropType::Direction: return glm::vec3(uniform(-1.f, 1.f), uniform(0.2f, 1.f), uniform(-1.f, 1.f));
            case PropType::OptVec3: return glm::vec3(num(), num(), num());
            case PropType::Enum: return p.enums[below(uint32_t(p.enums.size()))].value;
            case PropType::String:
            case PropType::Path: return std::string("x");
        }
        return std::monostate{};
    }

    // The next edit, valid for `w`'s document (sometimes one that is refused: the caller checks).
    Edit next(const World& w) {
        const Scene& s = w.scene();
        const PresetLibrary& lib = w.presets();
        const uint32_t pick = below(100);
        auto depositSet = [&](Address a) {
            if (below(6) == 0) {
                const std::vector<DepositPreset>& ps = lib.presets();
                return setProperty(a.with(a.block, "preset"), below(4) == 0 ? std::string() : ps[below(uint32_t(ps.size()))].name);
            }
            const Property& p = depositProperties().properties[below(uint32_t(kDepositParamCount))];
            return setProperty(a.with(a.block, p.name), below(5) == 0 ? PropValue(std::monostate{}) : valueFor(p));
        };
        if (pick < 12) return depositSet(Address::of(ObjectKind::SceneDeposit).with(""));
        if (pick < 18 && s.hasTerrain) return depositSet(Address::of(ObjectKind::Terrain).with(Block::Deposit, ""));
        if (pick < 34 && !s.layers.empty()) {
            const ScatterLayer& L = s.layers[below(uint32_t(s.layers.size()))];
            const uint32_t k = below(10);
            if (k < 4) return depositSet(Address::layer(L.id).with(Block::Deposit, ""));
            if (k < 6) {
                const Property& p = variationProperties().properties[below(uint32_t(variationProperties().size()))];
                return setProperty(Address::layer(L.id).with(Block::Variation, p.name), valueFor(p));
            }
            // A rule that keeps rebuilds quick: ranges, density, scale, sink, align, seed, rotation.
            const char* rules[] = {"slope", "altitude", "density", "scale", "sink", "align", "seed", "rotation", "avoid_overlap", "scale_jitter"};
            const char* name = rules[below(uint32_t(std::size(rules)))];
            const Property& p = *layerProperties().find(name);
            PropValue v = valueFor(p);
            if (std::string_view(name) == "density") v = uniform(0.1f, 6.f);
            if (std::string_view(name) == "altitude") v = glm::vec2(uniform(-20.f, 0.f), uniform(0.f, 30.f));
            if (std::string_view(name) == "scale") v = glm::vec2(uniform(0.2f, 0.6f), uniform(0.6f, 1.5f));
            return setProperty(Address::layer(L.id).with(name), v);
        }
        if (pick < 50 && !s.layers.empty() && !w.scatter().instances.empty()) {
            // A scattered instance: moved, turned, scaled, deleted, its deposit, or released.
            const ScatterInstance& si = w.scatter().instances[below(uint32_t(w.scatter().instances.size()))];
            const ScatterLayer& L = s.layers[si.layer];
            const Address a = Address::scattered(L.id, si.id);
            const uint32_t k = below(8);
            // Released: one of the layer's records, wherever it is in the list.
            if (k == 0 && !L.overrides.empty()) return Edit{EraseOverride{L.id, L.overrides[below(uint32_t(L.overrides.size()))].id}, "Release"};
            if (k < 3) return depositSet(a.with(Block::Deposit, ""));
            const char* fields[] = {"position", "rotation", "scale", "deleted"};
            const char* f = fields[below(4)];
            if (std::string_view(f) == "position") return setProperty(a.with(f), si.position + glm::vec3(uniform(-2.f, 2.f), 0.f, uniform(-2.f, 2.f)));
            if (std::string_view(f) == "rotation") return setProperty(a.with(f), glm::vec3(uniform(-180.f, 180.f), uniform(-180.f, 180.f), 0.f));
            if (std::string_view(f) == "scale") return setProperty(a.with(f), glm::vec3(uniform(0.3f, 1.5f)));
            return setProperty(a.with(f), below(2) == 1);
        }
        if (pick < 62) {
            // Hand-placed instances: added, duplicated, removed, moved, turned, their deposit.
            if (s.instances.empty() || below(4) == 0) {
                Instance inst;
                inst.position = {uniform(-40.f, 40.f), uniform(0.f, 2.f), uniform(-40.f, 40.f)};
                inst.rotation = {uniform(-90.f, 90.f), uniform(-180.f, 180.f), 0.f};
                inst.scale = glm::vec3(uniform(0.5f, 2.f));
                inst.anchor = below(2) ? Anchor::Terrain : Anchor::World;
                return addInstance(s, inst);
            }
            const Instance& inst = s.instances[below(uint32_t(s.instances.size()))];
            const uint32_t k = below(6);
            if (k == 0) return Edit{EraseInstance{inst.id}, "Delete"};
            if (k == 1) return duplicateInstance(s, inst.id);
            if (k == 2) return depositSet(Address::instance(inst.id).with(Block::Deposit, ""));
            const char* fields[] = {"position", "rotation", "scale", "anchor"};
            const Property& p = *instanceProperties().find(fields[below(4)]);
            PropValue v = valueFor(p);
            if (std::string_view(p.name) == "position") v = glm::vec3(uniform(-40.f, 40.f), uniform(0.f, 3.f), uniform(-40.f, 40.f));
            return setProperty(Address::instance(inst.id).with(p.name), v);
        }
        if (pick < 68) {
            // Layers: added, removed, moved, renamed.
            const uint32_t k = below(4);
            if ((k == 0 && s.layers.size() < 5) || s.layers.empty()) {
                ScatterLayer L;
                L.name = "extra";
                L.seed = below(100);
                L.spacing = uniform(1.5f, 4.f);
                L.density = uniform(0.5f, 4.f);
                L.scale = {0.3f, 0.8f};
                L.poisson = below(2) ? PoissonMode::Tiles : PoissonMode::Sweep;
                L.variation.coverage = below(2) ? 0.1f : 0.f;
                return addLayer(s, L);
            }
            const ScatterLayer& L = s.layers[below(uint32_t(s.layers.size()))];
            if (k == 1 && s.layers.size() > 1) return Edit{EraseLayer{L.id}, "Delete layer"};
            if (k == 2) return Edit{MoveLayer{L.id, below(uint32_t(s.layers.size()))}, "Move layer"};
            return setProperty(Address::layer(L.id).with("name"), std::string("renamed ") + std::to_string(below(1000)));
        }
        if (pick < 76) {
            const Property& p = sunProperties().properties[below(uint32_t(sunProperties().size()))];
            return setProperty(Address::of(ObjectKind::Sun).with(p.name), valueFor(p));
        }
        if (pick < 82) {
            const Property& p = skyProperties().properties[below(uint32_t(skyProperties().size()))];
            return setProperty(Address::of(ObjectKind::Sky).with(p.name), valueFor(p));
        }
        if (pick < 86) {
            const char* names[] = {"exposure", "tonemap", "samples"};
            const Property& p = *renderProperties().find(names[below(3)]);
            return setProperty(Address::of(ObjectKind::Render).with(p.name), valueFor(p));
        }
        if (pick < 90 && !s.cameras.empty()) {
            const Camera& c = s.cameras[below(uint32_t(s.cameras.size()))];
            Address a = Address::of(ObjectKind::Camera);
            a.name = c.name;
            const char* names[] = {"fov", "position", "target"};
            const Property& p = *cameraProperties().find(names[below(3)]);
            return setProperty(a.with(p.name), valueFor(p));
        }
        if (pick < 95) {
            // A preset's parameter (the world's presets are part of what undo restores).
            const DepositPreset& p = lib.presets()[below(uint32_t(lib.size()))];
            Address a = Address::of(ObjectKind::Preset);
            a.name = p.name;
            const Property& q = depositProperties().properties[below(uint32_t(kDepositParamCount))];
            return setProperty(a.with(q.name), valueFor(q));
        }
        // A batch: a gizmo drag over a few instances, one step.
        std::vector<Edit> edits;
        for (const Instance& inst : s.instances)
            if (edits.size() < 3) edits.push_back(setProperty(Address::instance(inst.id).with("position"), inst.position + glm::vec3(0.5f, 0.f, 0.f)));
        return batch(std::move(edits), "Move");
    }

private:
    Rng mRng;
};

// Everything undo must restore: the scene as written, and every preset as written.
inline std::string documentText(const World& w) {
    std::string t = serializeScene(w.scene());
    for (const DepositPreset& p : w.presets().presets()) t += serializePreset(p);
    return t;
}

}  // namespace scree::test
