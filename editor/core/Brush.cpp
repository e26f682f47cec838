#include "Brush.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "core/Rng.h"

namespace scree::editor {

float brushWeight(const BrushSettings& s, float d) {
    const float R = std::max(s.radius, 1e-4f);
    if (d > R) return 0.f;
    const float f = std::clamp(s.falloff, 0.f, 1.f);
    const float inner = (1.f - f) * R;
    if (d <= inner) return 1.f;
    const float t = std::clamp((R - d) / std::max(R - inner, 1e-6f), 0.f, 1.f);
    return t * t * (3.f - 2.f * t);
}

BrushStroke::BrushStroke(BrushTool tool, uint32_t layer, BrushSettings settings) : mTool(tool), mLayer(layer), mS(std::move(settings)) {}

namespace {

// A uniform number per (layer seed, candidate) for erasing a share of the rocks; independent of
// the density's acceptance number, so erasing thins evenly.
float eraseNumber(const ScatterLayer& L, uint32_t id) {
    return float(splitmix64((uint64_t(L.seed) << 32 | id) ^ 0xE7A5E5ull) >> 40) * (1.f / 16777216.f);
}

bool isPlaced(const ScatterResult& sr, size_t b, size_t e, uint32_t id) {
    auto first = sr.instances.begin() + std::ptrdiff_t(b), last = sr.instances.begin() + std::ptrdiff_t(e);
    auto it = std::lower_bound(first, last, id, [](const ScatterInstance& s, uint32_t v) { return s.id < v; });
    return it != last && it->id == id;
}

}  // namespace

Edit BrushStroke::dab(const World& w, glm::vec2 c) { return dabs(w, {c}); }

Edit BrushStroke::dabs(const World& w, const std::vector<glm::vec2>& centres) {
    std::vector<Edit> edits;
    Pending pending;
    for (glm::vec2 c : centres) dabInto(w, c, edits, pending);
    return batch(std::move(edits), mTool == BrushTool::Paint ? "Paint rocks" : mTool == BrushTool::Erase ? "Erase rocks" : "Paint deposit");
}

void BrushStroke::dabInto(const World& w, glm::vec2 c, std::vector<Edit>& edits, Pending& pending) {
    const char* label = mTool == BrushTool::Paint ? "Paint rocks" : mTool == BrushTool::Erase ? "Erase rocks" : "Paint deposit";
    const Scene& scene = w.scene();
    const int li = scene.layerIndex(mLayer);
    const Heightfield* T = w.terrain();
    if (li < 0 || !T) return;
    const ScatterLayer& L = scene.layers[size_t(li)];
    const ScatterResult& sr = w.scatter();
    const size_t b = sr.layerBegin[size_t(li)], e = sr.layerBegin[size_t(li) + 1];
    const float R = std::max(mS.radius, 1e-3f);

    if (mTool == BrushTool::Paint) {
        const std::vector<glm::vec2>* cand = w.candidatesOf(size_t(li));
        if (!cand || cand->empty()) return;
        const double area = double(T->size()) * double(T->size());
        const double candPer100 = double(cand->size()) / area * 100.0;
        const double perWeight = std::max(0.0, double(mS.strength)) / candPer100;
        const float cosMax = std::cos(glm::radians(L.slope.y)), cosMin = std::cos(glm::radians(L.slope.x));
        // Footprints near the brush, of this layer and the earlier ones (the no-overlap rule looks
        // at those; a later layer's rock makes way by its own rule when that layer re-thins).
        const float assetR = w.rock(size_t(std::max(scene.assetIndex(L.asset), 0))).radius;
        float reach = 0.f;
        for (size_t k = 0; k < e; ++k) reach = std::max(reach, sr.footprints[k].z);
        std::vector<glm::vec3> near;
        for (size_t k = 0; k < e; ++k) {
            const glm::vec3& f = sr.footprints[k];
            const float lim = R + f.z + 2.f * reach + 4.f * assetR * std::max(L.scale.y, 1.f);
            if (glm::length(glm::vec2(f.x, f.y) - c) < lim) near.push_back(f);
        }
        // What the earlier dabs of this edit painted (the world has not placed them yet).
        near.insert(near.end(), pending.footprints.begin(), pending.footprints.end());
        for (size_t k = 0; k < cand->size(); ++k) {
            const glm::vec2 p = (*cand)[k];
            const float d = glm::length(p - c);
            if (d > R) continue;
            const float wt = brushWeight(mS, d);
            if (wt <= 0.f) continue;
            float& wm = mWeight[uint32_t(k)];
            if (wt <= wm) continue;
            wm = wt;
            const uint32_t id = uint32_t(k);
            if (double(candidateAcceptance(L, id)) >= perWeight * double(wt)) continue;  // not at this strength
            if (isPlaced(sr, b, e, id) || pending.ids.count(id)) continue;
            const InstanceOverride* o = L.findOverride(id);
            if (o && o->painted && !o->deleted && !(mS.ignoreRules && !o->ignoreRules)) continue;  // painted, refused by a rule
            if (!mS.ignoreRules) {
                const float h = T->height(p.x, p.y);
                if (h < L.altitude.x || h > L.altitude.y) continue;
                const glm::vec3 n = T->normal(p.x, p.y);
                if (n.y < cosMax || n.y > cosMin) continue;
                if (L.avoidOverlap) {
                    const float r = candidateFootprint(L, id, assetR);
                    bool hit = false;
                    for (const glm::vec3& f : near) {
                        const glm::vec2 dd = glm::vec2(f.x, f.y) - p;
                        const float rr = f.z + r;
                        if (dd.x * dd.x + dd.y * dd.y < rr * rr) {
                            hit = true;
                            break;
                        }
                    }
                    if (hit) continue;
                    near.push_back({p.x, p.y, r});
                    pending.footprints.push_back({p.x, p.y, r});
                }
            } else if (L.avoidOverlap) {
                near.push_back({p.x, p.y, candidateFootprint(L, id, assetR)});
                pending.footprints.push_back(near.back());
            }
            pending.ids.insert(id);
            const Address a = Address::scattered(mLayer, id);
            if (o) {
                if (o->deleted) edits.push_back(setProperty(a.with("deleted"), false));
                if (!o->painted) edits.push_back(setProperty(a.with("painted"), true));
                if (mS.ignoreRules && !o->ignoreRules) edits.push_back(setProperty(a.with("ignore_rules"), true));
            } else {
                InstanceOverride rec;
                rec.id = id;
                rec.painted = true;
                rec.ignoreRules = mS.ignoreRules;
                edits.push_back(Edit{InsertOverride{mLayer, rec, L.overrides.size() + pending.inserted++}, label});
            }
        }
        return;
    }

    // Erase and deposit work on the rocks the layer places now.
    for (size_t k = b; k < e; ++k) {
        const ScatterInstance& s = sr.instances[k];
        const float d = glm::length(glm::vec2(s.position.x, s.position.z) - c);
        if (d > R) continue;
        const float wt = brushWeight(mS, d);
        if (wt <= 0.f) continue;
        float& wm = mWeight[s.id];
        const float before = wm;
        if (wt <= wm && mTool == BrushTool::Erase) continue;
        wm = std::max(wm, wt);
        const Address a = Address::scattered(mLayer, s.id);
        if (mTool == BrushTool::Erase) {
            if (!pending.ids.count(s.id) && eraseNumber(L, s.id) < std::clamp(mS.eraseShare, 0.f, 1.f) * wm) {
                edits.push_back(setProperty(a.with("deleted"), true));
                pending.ids.insert(s.id);
            }
            continue;
        }
        const InstanceOverride* o = s.overrideIndex >= 0 ? &L.overrides[size_t(s.overrideIndex)] : nullptr;
        if (mS.depositMode == DepositBrushMode::Preset) {
            if (mS.preset.empty() || (o && o->deposit.preset == mS.preset)) continue;
            edits.push_back(setProperty(a.with(Block::Deposit, "preset"), mS.preset));
            continue;
        }
        // Coverage: the rock's coverage when the stroke first reached it, plus the offset times
        // the largest weight the stroke gave it.
        const long row = w.rowOf(a);
        if (row < 0) continue;
        auto [it, fresh] = mStart.try_emplace(s.id, w.table().deposit[size_t(row)].coverage);
        if (!fresh && wm == before) continue;
        const float target = std::clamp(it->second + mS.coverage * wm, 0.f, 1.f);
        if (o && o->deposit.isSet(0) && o->deposit.values.coverage == target) continue;
        edits.push_back(setProperty(a.with(Block::Deposit, "coverage"), target));
    }
}

size_t layerRockCount(const World& w, uint32_t layer) {
    const int li = w.scene().layerIndex(layer);
    if (li < 0) return 0;
    return w.scatter().layerBegin[size_t(li) + 1] - w.scatter().layerBegin[size_t(li)];
}

std::vector<std::string> ruleViolations(const World& w, uint32_t layer) {
    std::vector<std::string> out;
    const int li = w.scene().layerIndex(layer);
    const Heightfield* T = w.terrain();
    if (li < 0 || !T) return out;
    const ScatterLayer& L = w.scene().layers[size_t(li)];
    const ScatterResult& sr = w.scatter();
    const std::vector<glm::vec2>* cand = w.candidatesOf(size_t(li));
    const size_t b = sr.layerBegin[size_t(li)], e = sr.layerBegin[size_t(li) + 1];
    const float cosMax = std::cos(glm::radians(L.slope.y)), cosMin = std::cos(glm::radians(L.slope.x));
    auto name = [&](uint32_t id) { return Address::scattered(layer, id).str(); };
    auto exempt = [&](const ScatterInstance& s) {
        if (s.overrideIndex < 0) return false;
        const InstanceOverride& o = L.overrides[size_t(s.overrideIndex)];
        return o.position.has_value() || (o.painted && o.ignoreRules);
    };
    struct Item {
        glm::vec2 p;
        float r;
        size_t index;
    };
    std::vector<Item> mine;
    for (size_t k = b; k < e; ++k) {
        const ScatterInstance& s = sr.instances[k];
        if (exempt(s)) continue;
        if (!cand || s.id >= cand->size()) {
            out.push_back(name(s.id) + ": not one of the layer's candidates");
            continue;
        }
        const glm::vec2 p = (*cand)[s.id];
        const float h = T->height(p.x, p.y);
        if (h < L.altitude.x || h > L.altitude.y)
            out.push_back(name(s.id) + ": altitude " + std::to_string(h) + " m outside [" + std::to_string(L.altitude.x) + ", " + std::to_string(L.altitude.y) + "]");
        const glm::vec3 n = T->normal(p.x, p.y);
        if (n.y < cosMax || n.y > cosMin)
            out.push_back(name(s.id) + ": slope " + std::to_string(glm::degrees(std::acos(std::clamp(n.y, -1.f, 1.f)))) + " deg outside [" +
                          std::to_string(L.slope.x) + ", " + std::to_string(L.slope.y) + "]");
        mine.push_back({p, sr.footprints[k].z, k});
    }
    // Spacing between this layer's rocks (their candidate points), and no overlap with any rock
    // of this or an earlier layer: a sweep along x.
    std::vector<Item> all;
    for (size_t k = 0; k < e; ++k) all.push_back({{sr.footprints[k].x, sr.footprints[k].y}, sr.footprints[k].z, k});
    float rmax = 0.f;
    for (const Item& it : all) rmax = std::max(rmax, it.r);
    std::sort(all.begin(), all.end(), [](const Item& x, const Item& y) { return x.p.x < y.p.x; });
    std::vector<Item> byX = mine;
    std::sort(byX.begin(), byX.end(), [](const Item& x, const Item& y) { return x.p.x < y.p.x; });
    const float sp2 = L.spacing * L.spacing * (1.f - 1e-5f);
    for (size_t i = 0; i < byX.size(); ++i)
        for (size_t j = i + 1; j < byX.size() && byX[j].p.x - byX[i].p.x < L.spacing; ++j) {
            const glm::vec2 d = byX[j].p - byX[i].p;
            if (d.x * d.x + d.y * d.y < sp2)
                out.push_back(name(sr.instances[byX[i].index].id) + " and " + name(sr.instances[byX[j].index].id) + ": closer than the spacing");
        }
    if (L.avoidOverlap)
        for (const Item& m : mine) {
            auto lo = std::lower_bound(all.begin(), all.end(), m.p.x - m.r - rmax, [](const Item& x, float v) { return x.p.x < v; });
            for (auto it = lo; it != all.end() && it->p.x <= m.p.x + m.r + rmax; ++it) {
                if (it->index == m.index) continue;
                const glm::vec2 d = it->p - m.p;
                const float rr = it->r + m.r;
                if (d.x * d.x + d.y * d.y < rr * rr * (1.f - 1e-5f))
                    out.push_back(name(sr.instances[m.index].id) + ": overlaps " +
                                  Address::scattered(w.scene().layers[sr.instances[it->index].layer].id, sr.instances[it->index].id).str());
            }
        }
    return out;
}

}  // namespace scree::editor
