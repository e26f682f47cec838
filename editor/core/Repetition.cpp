#include "Repetition.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <unordered_map>

#include "Tools.h"
#include "core/Rng.h"

namespace scree::editor {

namespace {

struct Look {
    glm::vec2 p;
    glm::quat q;
    glm::vec3 s;
    float coverage;
    glm::vec3 direction;
    glm::vec3 color;
    glm::vec2 tex;
    float texRot;
    int preset;
};

float like(float d, float tol) { return std::exp(-(d / tol) * (d / tol)); }

// The weights and tolerances of what a viewer sees (Repetition.h).
constexpr float kWeightOrientation = 0.30f, kWeightScale = 0.20f, kWeightCoverage = 0.10f, kWeightDirection = 0.05f, kWeightColor = 0.10f,
                kWeightTexture = 0.25f;
constexpr float kOtherPreset = 0.25f;

float similarity(const Look& a, const Look& b) {
    const float dq = std::min(1.f, std::fabs(glm::dot(a.q, b.q)));
    const float angle = glm::degrees(2.f * std::acos(dq));
    const glm::vec3 ls = glm::abs(glm::log(glm::max(a.s, glm::vec3(1e-6f)) / glm::max(b.s, glm::vec3(1e-6f))));
    const float ds = std::max({ls.x, ls.y, ls.z});
    const float dd = glm::degrees(std::acos(std::clamp(glm::dot(glm::normalize(a.direction), glm::normalize(b.direction)), -1.f, 1.f)));
    const glm::vec3 dc = glm::abs(a.color - b.color);
    glm::vec2 dt = glm::abs(a.tex - b.tex);
    dt = dt - glm::floor(dt);
    dt = glm::min(dt, glm::vec2(1.f) - dt);
    float dr = std::fmod(std::fabs(a.texRot - b.texRot), 360.f);
    dr = std::min(dr, 360.f - dr);
    const float s = kWeightOrientation * like(angle, 30.f) + kWeightScale * like(ds, 0.15f) + kWeightCoverage * like(std::fabs(a.coverage - b.coverage), 0.1f) +
                    kWeightDirection * like(dd, 10.f) + kWeightColor * like(std::max({dc.x, dc.y, dc.z}), 0.1f) +
                    kWeightTexture * like(std::max(dt.x, dt.y), 0.2f) * like(dr, 25.f);
    return a.preset == b.preset ? s : s * kOtherPreset;
}

struct LayerLooks {
    std::vector<Look> looks;
    std::vector<std::vector<uint32_t>> neighbours;  // per rock, up to k nearest (indices into looks)
    size_t begin = 0;                               // the layer's first scatter index
};

LayerLooks gather(const World& w, uint32_t layer, int k) {
    LayerLooks L;
    const int li = w.scene().layerIndex(layer);
    if (li < 0) return L;
    const ScatterResult& sr = w.scatter();
    const InstanceTable& t = w.table();
    const size_t b = sr.layerBegin[size_t(li)], e = sr.layerBegin[size_t(li) + 1];
    const size_t rb = t.layerBegin[size_t(li)];
    L.begin = b;
    L.looks.resize(e - b);
    glm::vec2 lo(1e30f), hi(-1e30f);
    for (size_t i = b; i < e; ++i) {
        const ScatterInstance& s = sr.instances[i];
        const DepositParams& d = t.deposit[rb + (i - b)];
        Look& l = L.looks[i - b];
        l.p = glm::vec2(s.position.x, s.position.z);
        l.q = s.rotation;
        l.s = s.scale;
        l.coverage = d.coverage;
        l.direction = glm::length(d.direction) > 1e-9f ? d.direction : glm::vec3(0, 1, 0);
        l.color = d.depositColor;
        l.tex = d.textureOffset;
        l.texRot = d.textureRotation;
        l.preset = t.preset[rb + (i - b)];
        lo = glm::min(lo, l.p);
        hi = glm::max(hi, l.p);
    }
    const size_t n = L.looks.size();
    L.neighbours.assign(n, {});
    if (n < 2) return L;
    // A grid of about two rocks per cell; rings grow until the k nearest are certain.
    const glm::vec2 ext = glm::max(hi - lo, glm::vec2(1e-3f));
    const float cell = std::max(std::sqrt(ext.x * ext.y / float(n) * 2.f), 1e-3f);
    const int nx = std::max(1, int(ext.x / cell) + 1), nz = std::max(1, int(ext.y / cell) + 1);
    std::vector<std::vector<uint32_t>> grid(size_t(nx) * size_t(nz));
    auto cellOf = [&](glm::vec2 p, int& cx, int& cz) {
        cx = std::clamp(int((p.x - lo.x) / cell), 0, nx - 1);
        cz = std::clamp(int((p.y - lo.y) / cell), 0, nz - 1);
    };
    for (size_t i = 0; i < n; ++i) {
        int cx, cz;
        cellOf(L.looks[i].p, cx, cz);
        grid[size_t(cz) * size_t(nx) + size_t(cx)].push_back(uint32_t(i));
    }
    const size_t want = std::min(size_t(k), n - 1);
    std::vector<std::pair<float, uint32_t>> found;
    for (size_t i = 0; i < n; ++i) {
        int cx, cz;
        cellOf(L.looks[i].p, cx, cz);
        found.clear();
        for (int r = 0;; ++r) {
            for (int z = cz - r; z <= cz + r; ++z)
                for (int x = cx - r; x <= cx + r; ++x) {
                    if (std::max(std::abs(x - cx), std::abs(z - cz)) != r || x < 0 || z < 0 || x >= nx || z >= nz) continue;
                    for (uint32_t j : grid[size_t(z) * size_t(nx) + size_t(x)])
                        if (j != i) found.push_back({glm::length(L.looks[j].p - L.looks[i].p), j});
                }
            if (found.size() >= want) {
                std::partial_sort(found.begin(), found.begin() + std::ptrdiff_t(want), found.end());
                // Everything within r cells is in; a nearer rock outside is impossible when the
                // k-th is within r * cell.
                if (found[want - 1].first <= float(r) * cell || r > std::max(nx, nz)) break;
            }
            if (r > std::max(nx, nz)) break;
        }
        std::sort(found.begin(), found.end());
        for (size_t m = 0; m < std::min(want, found.size()); ++m) L.neighbours[i].push_back(found[m].second);
    }
    return L;
}

float scoreOf(const LayerLooks& L, size_t i) {
    float s = 0.f;
    for (uint32_t j : L.neighbours[i]) s = std::max(s, similarity(L.looks[i], L.looks[j]));
    return s;
}

}  // namespace

RepetitionReport measureRepetition(const World& w, uint32_t layer, int k) {
    RepetitionReport r;
    const LayerLooks L = gather(w, layer, k);
    r.rocks = L.looks.size();
    r.score.resize(r.rocks);
    double sum = 0.0;
    size_t bad = 0;
    for (size_t i = 0; i < r.rocks; ++i) {
        r.score[i] = scoreOf(L, i);
        sum += r.score[i];
        bad += r.score[i] > 0.5f;
    }
    r.figure = r.rocks ? float(sum / double(r.rocks)) : 0.f;
    r.worstShare = r.rocks ? float(bad) / float(r.rocks) : 0.f;
    return r;
}

Edit decorrelate(const World& w, uint32_t layer, float share, float threshold, size_t* changed) {
    LayerLooks L = gather(w, layer, kRepetitionNeighbours);
    const int li = w.scene().layerIndex(layer);
    std::vector<Edit> edits;
    if (changed) *changed = 0;
    if (li < 0 || L.looks.empty()) return batch({}, "Decorrelate");
    const ScatterLayer& layerDesc = w.scene().layers[size_t(li)];
    const size_t n = L.looks.size();
    std::vector<std::pair<float, uint32_t>> order(n);
    for (size_t i = 0; i < n; ++i) order[i] = {scoreOf(L, i), uint32_t(i)};
    std::sort(order.begin(), order.end(), [](const auto& a, const auto& b) { return a.first != b.first ? a.first > b.first : a.second < b.second; });
    const size_t byShare = size_t(std::ceil(std::clamp(share, 0.f, 1.f) * float(n)));
    size_t touched = 0;
    for (size_t o = 0; o < n; ++o) {
        const auto [score, i] = order[o];
        if (!(o < byShare || score > threshold) || score <= 0.05f) break;
        const ScatterInstance& s = w.scatter().instances[L.begin + i];
        Rng rng((uint64_t(layerDesc.seed) << 32) ^ s.id ^ 0xDEC0'44E1'0000'0000ull, 0x5EEDull);
        Look best = L.looks[i];
        float bestScore = score;
        const float start = rng.uniform();
        for (int m = 0; m < 12; ++m) {
            Look c = L.looks[i];
            const float turn = (float(m) + start) / 12.f * 6.2831853f;
            c.q = glm::normalize(L.looks[i].q * glm::angleAxis(turn, glm::vec3(0.f, 1.f, 0.f)));
            c.tex = glm::vec2(rng.uniform(), rng.uniform());
            c.texRot = rng.uniform(0.f, 360.f);
            float sc = 0.f;
            for (uint32_t j : L.neighbours[i]) sc = std::max(sc, similarity(c, L.looks[j]));
            if (sc < bestScore) bestScore = sc, best = c;
        }
        if (bestScore >= score) continue;
        L.looks[i] = best;  // later offenders see the new look
        const Address a = Address::scattered(layer, s.id);
        edits.push_back(setProperty(a.with("rotation"), eulerDegrees(best.q)));
        edits.push_back(setProperty(a.with(Block::Deposit, "texture_offset"), best.tex));
        edits.push_back(setProperty(a.with(Block::Deposit, "texture_rotation"), best.texRot));
        ++touched;
    }
    if (changed) *changed = touched;
    return batch(std::move(edits), "Decorrelate " + std::to_string(touched) + " rocks");
}

}  // namespace scree::editor
