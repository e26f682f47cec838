// Scatter layers: determinism, every rule checked on generated layouts (brute force), stability
// of other instances under edits, overrides through a save/load/regenerate cycle.
#include <gtest/gtest.h>

#include <functional>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <glm/geometric.hpp>
#include <tbb/global_control.h>

#include "core/Json.h"
#include "scatter/Scatter.h"
#include "scene/Scene.h"
#include "terrain/Heightfield.h"

using namespace scree;

namespace {

Heightfield flatField(float size = 64.f, int res = 65) {
    return Heightfield::fromPosts(res, size, std::vector<float>(size_t(res) * size_t(res), 0.f));
}

Heightfield hillyField() {
    return Heightfield::generate({.size = 64.f, .resolution = 129, .height = 14.f, .seed = 5, .octaves = 5,
                                  .frequency = 0.03f, .ridged = 0.4f, .warp = 4.f});
}

// A unit cube's corners as the asset: radius sqrt(3)/2 * 2 = sqrt(3) for a cube of side 2.
std::vector<glm::vec3> cubePoints() {
    std::vector<glm::vec3> p;
    for (int x : {-1, 1})
        for (int y : {-1, 1})
            for (int z : {-1, 1}) p.push_back(glm::vec3(float(x), float(y), float(z)) * 0.5f);
    return p;
}

ScatterInput inputFor(const Heightfield& field, size_t layers) {
    ScatterInput in;
    in.terrain = &field;
    in.supportPoints = cubePoints();
    in.assetRadius = boundingRadiusOf(in.supportPoints);
    in.masks.assign(layers, nullptr);
    return in;
}

ScatterLayer stones(uint32_t seed = 3) {
    ScatterLayer L;
    L.name = "stones";
    L.seed = seed;
    L.density = 20.f;
    L.spacing = 1.2f;
    L.scale = {0.4f, 0.9f};
    L.scaleJitter = glm::vec3(0.2f);
    L.rotation = RotationMode::Random;
    return L;
}

bool sameInstance(const ScatterInstance& a, const ScatterInstance& b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}

const ScatterInstance* findById(const ScatterResult& r, uint16_t layer, uint32_t id) {
    for (const ScatterInstance& s : r.instances)
        if (s.layer == layer && s.id == id) return &s;
    return nullptr;
}

}  // namespace

TEST(ScatterTest, PoissonDiskKeepsTheSpacingAndFillsTheSquare) {
    Result<std::vector<glm::vec2>> pts = poissonDisk(40.f, 1.f, 9);
    ASSERT_TRUE(pts) << pts.error();
    const auto& p = *pts;
    for (size_t i = 0; i < p.size(); ++i) {
        ASSERT_GE(p[i].x, -20.f);
        ASSERT_LT(p[i].x, 20.f);
        for (size_t j = i + 1; j < p.size(); ++j) ASSERT_GE(glm::distance(p[i], p[j]), 1.f) << i << " " << j;
    }
    // A maximal set: well above what random dart throwing stalls at (~0.55 / r²).
    EXPECT_GT(double(p.size()) / (40.0 * 40.0), 0.6);
    // Nowhere is there room for another point: every probe is within r of a sample.
    for (float x = -19.5f; x < 19.5f; x += 0.37f)
        for (float z = -19.5f; z < 19.5f; z += 0.41f) {
            float best = 1e9f;
            for (const glm::vec2& q : p) best = std::min(best, glm::distance(q, glm::vec2(x, z)));
            ASSERT_LT(best, 2.f) << x << " " << z;
        }
}

TEST(ScatterTest, PoissonDiskRefusesAbsurdSpacing) {
    Result<std::vector<glm::vec2>> r = poissonDisk(100000.f, 0.01f, 1);
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().find("raise the spacing"), std::string::npos) << r.error();
}

TEST(ScatterTest, SameSeedSameLayoutOtherSeedDiffers) {
    Heightfield f = hillyField();
    std::vector<ScatterLayer> layers{stones(3)};
    auto a = scatterLayers(layers, inputFor(f, 1));
    auto b = scatterLayers(layers, inputFor(f, 1));
    ASSERT_TRUE(a && b);
    ASSERT_GT(a->instances.size(), 500u);
    ASSERT_EQ(a->instances.size(), b->instances.size());
    for (size_t i = 0; i < a->instances.size(); ++i) ASSERT_TRUE(sameInstance(a->instances[i], b->instances[i])) << i;
    layers[0].seed = 4;
    auto c = scatterLayers(layers, inputFor(f, 1));
    ASSERT_TRUE(c);
    size_t same = 0;
    for (const ScatterInstance& s : c->instances)
        for (const ScatterInstance& t : a->instances)
            if (glm::distance(s.position, t.position) < 1e-3f) ++same;
    EXPECT_LT(same, a->instances.size() / 50);
}

TEST(ScatterTest, EveryRuleHoldsOnAGeneratedLayout) {
    Heightfield f = hillyField();
    ScatterLayer L = stones();
    L.slope = {8.f, 30.f};
    L.altitude = {-3.f, 4.f};
    L.spacing = 1.5f;
    L.density = 1000.f;  // saturate: the rules alone decide
    auto r = scatterLayers({L}, inputFor(f, 1));
    ASSERT_TRUE(r) << r.error();
    ASSERT_GT(r->instances.size(), 100u);
    EXPECT_GT(r->stats[0].rejectedSlope, 0u);
    EXPECT_GT(r->stats[0].rejectedAltitude, 0u);
    auto cand = poissonDisk(f.size(), L.spacing, L.seed, L.poisson);
    ASSERT_TRUE(cand);
    std::vector<glm::vec2> ground;
    for (const ScatterInstance& s : r->instances) {
        glm::vec2 p = (*cand)[s.id];
        float slope = f.slopeDegrees(p.x, p.y), h = f.height(p.x, p.y);
        ASSERT_GE(slope, 8.f);
        ASSERT_LE(slope, 30.f);
        ASSERT_GE(h, -3.f);
        ASSERT_LE(h, 4.f);
        ground.push_back(p);
    }
    // Spacing and no overlap, every pair (brute force).
    const float assetR = boundingRadiusOf(cubePoints());
    for (size_t i = 0; i < ground.size(); ++i)
        for (size_t j = i + 1; j < ground.size(); ++j) {
            float d = glm::distance(ground[i], ground[j]);
            ASSERT_GE(d, L.spacing);
            const glm::vec3& si = r->instances[i].scale;
            const glm::vec3& sj = r->instances[j].scale;
            float ri = assetR * std::max({si.x, si.y, si.z}), rj = assetR * std::max({sj.x, sj.y, sj.z});
            ASSERT_GE(d, ri + rj) << i << " " << j;
        }
}

TEST(ScatterTest, NoOverlapAcrossLayers) {
    Heightfield f = flatField();
    ScatterLayer big = stones(1);
    big.name = "big";
    big.spacing = 4.f;
    big.scale = {2.f, 3.f};
    big.density = 100.f;
    ScatterLayer small = stones(2);
    small.name = "small";
    small.spacing = 0.6f;
    small.scale = {0.3f, 0.5f};
    small.density = 100.f;
    auto r = scatterLayers({big, small}, inputFor(f, 2));
    ASSERT_TRUE(r) << r.error();
    EXPECT_GT(r->stats[1].rejectedOverlap, 0u);
    const float assetR = boundingRadiusOf(cubePoints());
    std::vector<std::vector<glm::vec2>> cand;
    for (const ScatterLayer* L : {&big, &small}) cand.push_back(*poissonDisk(f.size(), L->spacing, L->seed, L->poisson));
    size_t pairs = 0;
    for (const ScatterInstance& a : r->instances) {
        if (a.layer != 0) continue;
        for (const ScatterInstance& b : r->instances) {
            if (b.layer != 1) continue;
            float d = glm::distance(cand[0][a.id], cand[1][b.id]);
            float ra = assetR * std::max({a.scale.x, a.scale.y, a.scale.z});
            float rb = assetR * std::max({b.scale.x, b.scale.y, b.scale.z});
            ASSERT_GE(d, ra + rb);
            ++pairs;
        }
    }
    EXPECT_GT(pairs, 1000u);
}

// A first layer whose footprints are under half its spacing skips its own overlap test (no two of
// its candidates can overlap); its footprints must still reach the layers after it.
TEST(ScatterTest, AFirstLayerThatCannotOverlapItselfStillKeepsTheNextClear) {
    Heightfield f = flatField();
    ScatterLayer pebbles = stones(4);
    pebbles.name = "pebbles";
    pebbles.spacing = 2.f;
    pebbles.scale = {0.3f, 0.5f};  // footprint at most 0.866 * 0.5 * 1.2 = 0.52 m, under 1 m
    pebbles.density = 100.f;
    ScatterLayer boulders = stones(5);
    boulders.name = "boulders";
    boulders.spacing = 3.f;
    boulders.scale = {1.f, 1.5f};
    boulders.density = 100.f;
    auto r = scatterLayers({pebbles, boulders}, inputFor(f, 2));
    ASSERT_TRUE(r) << r.error();
    EXPECT_EQ(r->stats[0].rejectedOverlap, 0u);
    EXPECT_GT(r->stats[1].rejectedOverlap, 0u);
    ASSERT_GT(r->stats[0].placed, 100u);
    ASSERT_GT(r->stats[1].placed, 10u);
    const float assetR = boundingRadiusOf(cubePoints());
    std::vector<std::vector<glm::vec2>> cand;
    for (const ScatterLayer* L : {&pebbles, &boulders}) cand.push_back(*poissonDisk(f.size(), L->spacing, L->seed, L->poisson));
    for (size_t i = 0; i < r->instances.size(); ++i)
        for (size_t j = i + 1; j < r->instances.size(); ++j) {
            const ScatterInstance &a = r->instances[i], &b = r->instances[j];
            float d = glm::distance(cand[a.layer][a.id], cand[b.layer][b.id]);
            float ra = assetR * std::max({a.scale.x, a.scale.y, a.scale.z});
            float rb = assetR * std::max({b.scale.x, b.scale.y, b.scale.z});
            ASSERT_GE(d, ra + rb) << i << " " << j;
        }
}

TEST(ScatterTest, ZeroMaskDensityMeansNoInstance) {
    Heightfield f = flatField();
    Image mask(64, 64, 1);
    for (int y = 0; y < 64; ++y)
        for (int x = 32; x < 64; ++x) mask.at(x, y)[0] = 1.f;  // left half (x < 0) is zero
    ScatterInput in = inputFor(f, 1);
    in.masks[0] = &mask;
    ScatterLayer L = stones();
    auto r = scatterLayers({L}, in);
    ASSERT_TRUE(r);
    ASSERT_GT(r->instances.size(), 200u);
    auto cand = poissonDisk(f.size(), L.spacing, L.seed, L.poisson);
    const float texel = f.size() / 64.f;
    for (const ScatterInstance& s : r->instances) ASSERT_GE((*cand)[s.id].x, -0.5f * texel) << s.id;
}

TEST(ScatterTest, DensityAndCountAreMet) {
    Heightfield f = flatField();
    ScatterLayer L = stones();
    L.density = 5.f;  // per 100 m²: 204.8 expected over 64 m x 64 m
    L.avoidOverlap = false;
    auto r = scatterLayers({L}, inputFor(f, 1));
    ASSERT_TRUE(r);
    EXPECT_NEAR(double(r->instances.size()), 204.8, 204.8 * 0.15);
    L.count = 137;
    r = scatterLayers({L}, inputFor(f, 1));
    ASSERT_TRUE(r);
    EXPECT_EQ(r->instances.size(), 137u);
}

TEST(ScatterTest, InstancesRestOnTheGround) {
    // A tilted plane: every instance's lowest point along the normal lies on the plane, at any
    // orientation, and a sink pushes it in by that fraction of its extent.
    const int res = 65;
    const float size = 64.f;
    std::vector<float> h(size_t(res) * size_t(res));
    for (int j = 0; j < res; ++j)
        for (int i = 0; i < res; ++i) h[size_t(j) * res + size_t(i)] = 0.3f * (-0.5f * size + float(i) * size / float(res - 1));
    Heightfield f = Heightfield::fromPosts(res, size, h);
    const glm::vec3 n = glm::normalize(glm::vec3(-0.3f, 1.f, 0.f));
    for (float sink : {0.f, 0.25f}) {
        ScatterLayer L = stones();
        L.sink = sink;
        auto r = scatterLayers({L}, inputFor(f, 1));
        ASSERT_TRUE(r);
        ASSERT_GT(r->instances.size(), 100u);
        for (const ScatterInstance& s : r->instances) {
            glm::mat4 m = s.matrix();
            float lo = 1e9f, hi = -1e9f;
            for (const glm::vec3& p : cubePoints()) {
                glm::vec3 w = glm::vec3(m * glm::vec4(p, 1.f));
                float d = glm::dot(w - glm::vec3(w.x, 0.3f * w.x, w.z), n);  // signed distance to the plane
                lo = std::min(lo, d);
                hi = std::max(hi, d);
            }
            ASSERT_NEAR(lo, -sink * (hi - lo), 1e-3f) << s.id;
        }
    }
}

TEST(ScatterTest, AlignAndYawKeepTheUpAxis) {
    Heightfield f = flatField();
    ScatterLayer L = stones();
    L.rotation = RotationMode::Yaw;
    auto r = scatterLayers({L}, inputFor(f, 1));
    ASSERT_TRUE(r);
    float minYaw = 10.f, maxYaw = -10.f;
    for (const ScatterInstance& s : r->instances) {
        glm::vec3 up = s.rotation * glm::vec3(0, 1, 0);
        ASSERT_NEAR(up.y, 1.f, 1e-4f);
        glm::vec3 x = s.rotation * glm::vec3(1, 0, 0);
        float yaw = std::atan2(x.z, x.x);
        minYaw = std::min(minYaw, yaw);
        maxYaw = std::max(maxYaw, yaw);
    }
    EXPECT_GT(maxYaw - minYaw, 5.f);  // yaw covers the circle
}

TEST(ScatterTest, EditingOneLayerNeverMovesAnotherLayersInstances) {
    Heightfield f = hillyField();
    ScatterLayer a = stones(1), b = stones(2);
    a.name = "a";
    b.name = "b";
    a.spacing = 3.f;
    a.scale = {1.f, 1.5f};
    auto before = scatterLayers({a, b}, inputFor(f, 2));
    ASSERT_TRUE(before);
    // Change the later layer: the earlier is bit-identical.
    ScatterLayer b2 = b;
    b2.density = 3.f;
    b2.seed = 99;
    b2.slope = {0.f, 20.f};
    auto after = scatterLayers({a, b2}, inputFor(f, 2));
    ASSERT_TRUE(after);
    size_t na = 0;
    for (const ScatterInstance& s : before->instances) {
        if (s.layer != 0) continue;
        const ScatterInstance* t = findById(*after, 0, s.id);
        ASSERT_TRUE(t && sameInstance(s, *t)) << s.id;
        ++na;
    }
    EXPECT_EQ(na, before->stats[0].placed);
    EXPECT_EQ(after->stats[0].placed, before->stats[0].placed);
    // Change the earlier layer: the later one gains or loses instances where the earlier one's
    // footprints moved away or arrived, but none of its instances moves.
    for (float density : {8.f, 60.f}) {
        ScatterLayer a2 = a;
        a2.density = density;
        a2.seed = 77;
        auto after2 = scatterLayers({a2, b}, inputFor(f, 2));
        ASSERT_TRUE(after2);
        size_t kept = 0;
        for (const ScatterInstance& s : after2->instances) {
            if (s.layer != 1) continue;
            if (const ScatterInstance* t = findById(*before, 1, s.id)) {
                ASSERT_TRUE(sameInstance(s, *t)) << s.id;
                ++kept;
            }
        }
        EXPECT_GT(kept, 10u);
        EXPECT_NE(after2->stats[1].placed, before->stats[1].placed);
    }
    // Tightening a rule of a layer removes its instances there (and may let one through that
    // a removed neighbour's footprint had blocked); nothing that stays moves.
    ScatterLayer b3 = b;
    b3.slope = {0.f, 15.f};
    auto after3 = scatterLayers({a, b3}, inputFor(f, 2));
    ASSERT_TRUE(after3);
    EXPECT_LT(after3->stats[1].placed, before->stats[1].placed);
    size_t kept = 0;
    for (const ScatterInstance& s : after3->instances) {
        if (const ScatterInstance* t = findById(*before, s.layer, s.id)) {
            ASSERT_TRUE(sameInstance(s, *t)) << s.id;
            ++kept;
        }
    }
    EXPECT_GT(kept, after3->instances.size() * 9 / 10);
}

namespace {
const char* kLayerScene = R"({
  "format": "scree-scene", "version": 2,
  "terrain": {"size": 48, "resolution": 97, "height": 8, "seed": 4},
  "asset": {"name": "rock", "mesh": "rock.obj", "subdivision": 1,
            "textures": {"diffuse": "d.png", "specular": "s.png", "normal": "n.png", "cavity": "c.png",
                         "detail_diffuse": "dd.png", "detail_normal": "dn.png"}},
  "deposit_textures": {"diffuse": "a.png", "normal": "b.png", "specular": "c.png"},
  "layers": [
    {"name": "stones", "asset": "rock", "seed": 5, "density": 12, "spacing": 1.0, "slope": [0, 40],
     "scale": [0.3, 0.6], "rotation": "random", "sink": 0.1, "deposit": {"coverage": 0.7}}
  ]
})";
}  // namespace

TEST(ScatterTest, OverridesSurviveSaveLoadAndRegeneration) {
    Result<Scene> scene = parseScene(kLayerScene, "layers.json");
    ASSERT_TRUE(scene) << scene.error();
    Heightfield f = Heightfield::generate(scene->terrain);
    auto first = scatterLayers(scene->layers, inputFor(f, 1));
    ASSERT_TRUE(first);
    ASSERT_GT(first->instances.size(), 50u);
    const uint32_t delId = first->instances[3].id, moveId = first->instances[7].id, tuneId = first->instances[11].id;
    ScatterLayer& L = scene->layers[0];
    L.overrideFor(delId).deleted = true;
    L.overrideFor(moveId).position = glm::vec3(1.f, 2.f, 3.f);
    L.overrideFor(moveId).rotation = glm::vec3(0.f, 90.f, 0.f);
    L.overrideFor(tuneId).deposit.set("coverage", 0.1f);

    // Through the file and back.
    Result<Scene> loaded = parseScene(serializeScene(*scene), "layers.json");
    ASSERT_TRUE(loaded) << loaded.error();
    ASSERT_EQ(loaded->layers[0].overrides, scene->layers[0].overrides);
    auto check = [&](const ScatterResult& r, const Scene& s) {
        EXPECT_EQ(findById(r, 0, delId), nullptr);
        const ScatterInstance* moved = findById(r, 0, moveId);
        ASSERT_NE(moved, nullptr);
        EXPECT_EQ(moved->position, glm::vec3(1.f, 2.f, 3.f));
        EXPECT_NEAR((moved->rotation * glm::vec3(1, 0, 0)).z, -1.f, 1e-5f);
        const ScatterInstance* tuned = findById(r, 0, tuneId);
        ASSERT_NE(tuned, nullptr);
        EXPECT_FLOAT_EQ(s.scatteredDeposit(*tuned, PresetLibrary{}).params.coverage, 0.1f);
        const ScatterInstance* other = findById(r, 0, first->instances[20].id);
        ASSERT_NE(other, nullptr);
        EXPECT_FLOAT_EQ(s.scatteredDeposit(*other, PresetLibrary{}).params.coverage, 0.7f);
        EXPECT_TRUE(sameInstance(*other, first->instances[20]));
    };
    auto again = scatterLayers(loaded->layers, inputFor(f, 1));
    ASSERT_TRUE(again);
    check(*again, *loaded);
    EXPECT_EQ(again->instances.size(), first->instances.size() - 1);

    // Regenerate with another density: the overrides still hold for the ids that remain.
    loaded->layers[0].density = 20.f;
    auto denser = scatterLayers(loaded->layers, inputFor(f, 1));
    ASSERT_TRUE(denser);
    EXPECT_GT(denser->instances.size(), again->instances.size());
    check(*denser, *loaded);
}

TEST(ScatterTest, BadLayersAreRefusedWithAPath) {
    struct Case {
        const char* edit;  // merged into the layer
        const char* message;
    };
    const Case cases[] = {
        {R"({"count": 10})", "$.layers[0].count: give either"},
        {R"({"slope": [40, 10]})", "$.layers[0].slope: minimum is above maximum"},
        {R"({"asset": "tree"})", "$.layers[0].asset: no asset named \"tree\""},
        {R"({"rotation": "tumble"})", "$.layers[0].rotation: expected \"yaw\" or \"random\""},
        {R"({"spacing": -1})", "$.layers[0].spacing: value -1"},
        {R"({"overrides": [{"id": 1}, {"id": 1}]})", "$.layers[0].overrides[1].id: duplicate id 1"},
        {R"({"scale_jitter": 2})", "$.layers[0].scale_jitter: value 2"},
        {R"({"name": ""})", "$.layers[0].name: must not be empty"},
        {R"({"density_mask": ""})", "$.layers[0].density_mask: path must not be empty"},
    };
    for (const Case& c : cases) {
        Json doc = Json::parse(kLayerScene);
        doc["layers"][0].merge_patch(Json::parse(c.edit));
        Result<Scene> s = parseScene(doc.dump(), "bad.json");
        ASSERT_FALSE(s) << c.edit;
        EXPECT_NE(s.error().find(c.message), std::string::npos) << s.error();
        EXPECT_EQ(s.error().rfind("bad.json: ", 0), 0u) << s.error();
    }
    Json doc = Json::parse(kLayerScene);
    doc["layers"].push_back(Json::parse(R"({"name": "stones", "spacing": 2})"));
    Result<Scene> s = parseScene(doc.dump(), "bad.json");
    ASSERT_FALSE(s);
    EXPECT_NE(s.error().find("duplicate layer name \"stones\""), std::string::npos) << s.error();
    doc = Json::parse(kLayerScene);
    doc.erase("terrain");
    s = parseScene(doc.dump(), "bad.json");
    ASSERT_FALSE(s);
    EXPECT_NE(s.error().find("$.layers: scatter layers need a terrain"), std::string::npos) << s.error();
}

TEST(ScatterTest, CachedCandidatesGiveTheSameLayout) {
    Heightfield f = hillyField();
    ScatterLayer a = stones(1), b = stones(2);
    a.name = "a";
    b.name = "b";
    auto plain = scatterLayers({a, b}, inputFor(f, 2));
    ScatterCache cache;
    ScatterInput in = inputFor(f, 2);
    in.cache = &cache;
    auto first = scatterLayers({a, b}, in);
    auto second = scatterLayers({a, b}, in);  // from the cache
    ASSERT_TRUE(plain && first && second);
    EXPECT_EQ(cache.candidates.size(), 2u);
    ASSERT_EQ(plain->instances.size(), second->instances.size());
    for (size_t i = 0; i < plain->instances.size(); ++i) {
        ASSERT_TRUE(sameInstance(plain->instances[i], first->instances[i])) << i;
        ASSERT_TRUE(sameInstance(plain->instances[i], second->instances[i])) << i;
    }
    // A new seed for b: its old candidates are dropped, a's are kept.
    b.seed = 9;
    in.masks.assign(2, nullptr);
    ASSERT_TRUE(scatterLayers({a, b}, in));
    EXPECT_EQ(cache.candidates.size(), 2u);
    EXPECT_EQ(cache.candidates.count({2, b.spacing, f.size(), int(b.poisson)}), 0u);
    EXPECT_EQ(cache.candidates.count({9, b.spacing, f.size(), int(b.poisson)}), 1u);
}

TEST(ScatterTest, TiledPoissonKeepsTheSpacingFillsTheSquareWhateverTheThreads) {
    std::vector<glm::vec2> first;
    for (int threads : {1, 2, 7}) {
        tbb::global_control limit(tbb::global_control::max_allowed_parallelism, size_t(threads));
        Result<std::vector<glm::vec2>> pts = poissonDisk(60.f, 1.f, 9, PoissonMode::Tiles);
        ASSERT_TRUE(pts) << pts.error();
        if (first.empty()) {
            first = *pts;
            continue;
        }
        ASSERT_EQ(pts->size(), first.size()) << threads << " threads";
        EXPECT_EQ(std::memcmp(pts->data(), first.data(), first.size() * sizeof(glm::vec2)), 0) << threads << " threads";
    }
    const auto& p = first;
    ASSERT_GT(p.size(), 2000u);
    for (size_t i = 0; i < p.size(); ++i) {
        ASSERT_GE(p[i].x, -30.f);
        ASSERT_LT(p[i].x, 30.f);
        for (size_t j = i + 1; j < p.size(); ++j) ASSERT_GE(glm::distance(p[i], p[j]), 1.f) << i << " " << j;
    }
    // As dense as the sweep, seams between tiles included, and nowhere room for another point.
    EXPECT_GT(double(p.size()) / (60.0 * 60.0), 0.6);
    for (float x = -29.5f; x < 29.5f; x += 0.37f)
        for (float z = -29.5f; z < 29.5f; z += 0.41f) {
            float best = 1e9f;
            for (const glm::vec2& q : p) best = std::min(best, glm::distance(q, glm::vec2(x, z)));
            ASSERT_LT(best, 2.f) << x << " " << z;
        }
}

// On squares of several hundred metres, a point on a tile's edge could round into the next
// tile's grid cell (world-unit edges against the grid's cell index) and was filed in a bucket row
// outside its tile: memory corruption, a crash at the 10^6 bench. Candidate ids run tile by tile
// (cells of r/sqrt(2), 32 to a tile side, row-major), so a point filed under the wrong tile shows
// as a step back in the tile order. Spacing checked through a bin grid on the side of r.
TEST(ScatterTest, TiledPoissonOnLargeSquaresFilesEveryPointUnderItsTile) {
    for (auto [size, r] : {std::pair{600.f, 1.3f}, std::pair{600.f, 1.f}, std::pair{800.f, 0.8f}}) {
        Result<std::vector<glm::vec2>> pts = poissonDisk(size, r, 4, PoissonMode::Tiles);
        ASSERT_TRUE(pts) << pts.error();
        const auto& p = *pts;
        EXPECT_GT(double(p.size()) * double(r) * double(r) / (double(size) * double(size)), 0.6) << size;
        const float half = 0.5f * size, invCell = 1.f / (r / std::sqrt(2.f));
        const int cells = int(std::ceil(size / (r / std::sqrt(2.f)))), tiles = (cells + 31) / 32;
        auto tileOf = [&](glm::vec2 q) {
            const int cx = std::clamp(int((q.x + half) * invCell), 0, cells - 1), cy = std::clamp(int((q.y + half) * invCell), 0, cells - 1);
            return (cy / 32) * tiles + cx / 32;
        };
        size_t backwards = 0;
        for (size_t i = 1; i < p.size(); ++i) backwards += tileOf(p[i]) < tileOf(p[i - 1]);
        EXPECT_EQ(backwards, 0u) << size << " m, r " << r;
        const int n = int(std::ceil(size / r));
        std::vector<std::vector<uint32_t>> bins(size_t(n) * size_t(n));
        auto bin = [&](float v) { return std::clamp(int((v + half) / r), 0, n - 1); };
        for (uint32_t i = 0; i < p.size(); ++i) {
            ASSERT_TRUE(p[i].x >= -half && p[i].x < half && p[i].y >= -half && p[i].y < half) << i;
            bins[size_t(bin(p[i].y)) * size_t(n) + size_t(bin(p[i].x))].push_back(i);
        }
        size_t close = 0;
        for (uint32_t i = 0; i < p.size(); ++i) {
            const int bx = bin(p[i].x), by = bin(p[i].y);
            for (int y = std::max(by - 1, 0); y <= std::min(by + 1, n - 1); ++y)
                for (int x = std::max(bx - 1, 0); x <= std::min(bx + 1, n - 1); ++x)
                    for (uint32_t j : bins[size_t(y) * size_t(n) + size_t(x)])
                        if (j > i && glm::distance(p[i], p[j]) < r) ++close;
        }
        EXPECT_EQ(close, 0u) << size << " m, r " << r;
    }
}

TEST(ScatterTest, LayoutIsBitIdenticalWithOneTwoAndSevenThreads) {
    Heightfield f = hillyField();
    ScatterLayer a = stones(1), b = stones(2);
    a.name = "a";
    b.name = "b";
    b.count = 300;  // the exact-count path too
    Image mask(32, 32, 1);
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 32; ++x) mask.at(x, y)[0] = float((x * 7 + y * 3) % 11) / 10.f;
    ScatterInput in = inputFor(f, 2);
    in.masks[0] = &mask;
    std::vector<ScatterInstance> first;
    std::vector<ScatterLayerStats> firstStats;
    for (int threads : {1, 2, 7}) {
        tbb::global_control limit(tbb::global_control::max_allowed_parallelism, size_t(threads));
        auto r = scatterLayers({a, b}, in);
        ASSERT_TRUE(r) << r.error();
        if (first.empty()) {
            first = r->instances;
            firstStats = r->stats;
            ASSERT_GT(first.size(), 300u);
            continue;
        }
        ASSERT_EQ(r->instances.size(), first.size()) << threads << " threads";
        EXPECT_EQ(std::memcmp(r->instances.data(), first.data(), first.size() * sizeof(ScatterInstance)), 0) << threads << " threads";
        EXPECT_TRUE(r->stats == firstStats) << threads << " threads";
    }
}

TEST(ScatterTest, RescatterFromAnEditedLayerEqualsAScatterFromScratch) {
    Heightfield f = hillyField();
    ScatterLayer a = stones(1), b = stones(2), c = stones(3);
    a.name = "a";
    b.name = "b";
    c.name = "c";
    a.spacing = 2.5f;
    a.scale = {1.f, 1.6f};
    c.avoidOverlap = false;
    ScatterCache cache;
    ScatterInput in = inputFor(f, 3);
    in.cache = &cache;
    std::vector<ScatterLayer> layers{a, b, c};
    ScatterResult kept;
    ASSERT_TRUE(rescatterFrom(layers, in, 0, kept));
    auto same = [](const ScatterResult& x, const ScatterResult& y) {
        return x.instances.size() == y.instances.size() &&
               std::memcmp(x.instances.data(), y.instances.data(), x.instances.size() * sizeof(ScatterInstance)) == 0 && x.stats == y.stats &&
               x.layerBegin == y.layerBegin;
    };
    // The first layer's slope: it is re-thinned, b follows (it avoids overlap), c keeps its own.
    layers[0].slope = {0.f, 20.f};
    std::vector<bool> changed;
    ASSERT_TRUE(rescatterFrom(layers, in, 0, kept, &changed));
    ScatterInput fresh = inputFor(f, 3);
    auto scratch = scatterLayers(layers, fresh);
    ASSERT_TRUE(scratch);
    EXPECT_TRUE(same(kept, *scratch));
    EXPECT_TRUE(changed[0]);
    EXPECT_TRUE(changed[1]);
    EXPECT_FALSE(changed[2]) << "a layer that does not avoid overlap does not depend on the others";
    // The last layer alone: the others are kept as they were.
    layers[2].density = 8.f;
    ASSERT_TRUE(rescatterFrom(layers, in, 2, kept, &changed));
    scratch = scatterLayers(layers, fresh);
    EXPECT_TRUE(same(kept, *scratch));
    EXPECT_FALSE(changed[0]);
    EXPECT_FALSE(changed[1]);
    // A layer removed from the middle: the list changed, everything after it is placed again.
    layers.erase(layers.begin() + 1);
    ASSERT_TRUE(rescatterFrom(layers, in, 1, kept, &changed, false));
    scratch = scatterLayers(layers, fresh);
    EXPECT_TRUE(same(kept, *scratch));
}

// A brush stroke's re-thins replay the layer's kept plan (ScatterCache::plans): each must equal a
// scatter from scratch bit for bit, whatever the overrides — painted (with and without the
// rules), erased, moved, re-scaled — in density and exact-count layers, and after an earlier
// layer's footprints changed under the plan.
TEST(ScatterTest, ReplayedPlansGiveTheSameLayoutAsAScatterFromScratch) {
    Heightfield f = hillyField();
    ScatterLayer a = stones(1), b = stones(2);
    a.name = "a";
    a.spacing = 2.5f;
    a.scale = {1.f, 1.6f};
    b.name = "b";
    b.count = 400;
    b.spacing = 0.9f;
    b.slope = {0.f, 30.f};
    ScatterCache cache;
    ScatterInput in = inputFor(f, 2);
    in.cache = &cache;
    std::vector<ScatterLayer> layers{a, b};
    ScatterResult kept;
    ASSERT_TRUE(rescatterFrom(layers, in, 0, kept));
    const ScatterInput fresh = inputFor(f, 2);
    auto check = [&](const char* step) {
        auto scratch = scatterLayers(layers, fresh);
        ASSERT_TRUE(scratch) << step;
        ASSERT_EQ(kept.instances.size(), scratch->instances.size()) << step;
        EXPECT_EQ(std::memcmp(kept.instances.data(), scratch->instances.data(), kept.instances.size() * sizeof(ScatterInstance)), 0) << step;
        EXPECT_TRUE(kept.stats == scratch->stats) << step;
        EXPECT_TRUE(kept.footprints == scratch->footprints) << step;
        EXPECT_EQ(kept.layerBegin, scratch->layerBegin) << step;
    };
    const std::vector<glm::vec2>& candB = cache.candidates.at({b.seed, b.spacing, f.size(), int(b.poisson)});
    auto placedIn = [&](size_t li) {
        std::vector<uint32_t> ids;
        for (size_t k = kept.layerBegin[li]; k < kept.layerBegin[li + 1]; ++k) ids.push_back(kept.instances[k].id);
        return ids;
    };
    // Candidates of b that are not placed: paint a run of them (some land on rocks, some on steep
    // ground), one with the rules off.
    std::vector<uint32_t> placedB = placedIn(1), unplaced;
    for (uint32_t id = 0; id < candB.size() && unplaced.size() < 40; id += 7)
        if (!std::binary_search(placedB.begin(), placedB.end(), id)) unplaced.push_back(id);
    ASSERT_GE(unplaced.size(), 40u);
    for (size_t k = 0; k < 30; ++k) {
        InstanceOverride& o = layers[1].overrideFor(unplaced[k]);
        o.painted = true;
        o.ignoreRules = k == 5;
        ASSERT_TRUE(rescatterFrom(layers, in, 1, kept));
        if (k % 6 == 0) check(("painted " + std::to_string(k)).c_str());
    }
    ASSERT_EQ(cache.plans.count(1), 1u);
    const std::shared_ptr<ScatterCache::LayerPlan> planB = cache.plans.at(1);
    // Erased, moved (pinned), re-scaled (a big footprint over its neighbours) and a painted one erased.
    placedB = placedIn(1);
    layers[1].overrideFor(placedB[3]).deleted = true;
    ASSERT_TRUE(rescatterFrom(layers, in, 1, kept));
    check("erased");
    layers[1].overrideFor(placedB[10]).position = kept.instances[kept.layerBegin[1] + 40].position + glm::vec3(0.3f, 0.f, 0.2f);
    ASSERT_TRUE(rescatterFrom(layers, in, 1, kept));
    check("moved onto another rock");
    layers[1].overrideFor(placedB[20]).scale = glm::vec3(3.f);
    layers[1].overrideFor(placedB[21]).scale = glm::vec3(0.1f);
    ASSERT_TRUE(rescatterFrom(layers, in, 1, kept));
    check("re-scaled");
    layers[1].overrideFor(unplaced[2]).deleted = true;
    ASSERT_TRUE(rescatterFrom(layers, in, 1, kept));
    check("a painted rock erased");
    EXPECT_EQ(cache.plans.at(1), planB) << "override edits replay the same plan";
    // The first layer painted and erased: b is re-thinned against a's new footprints with its plan.
    const std::vector<glm::vec2>& candA = cache.candidates.at({a.seed, a.spacing, f.size(), int(a.poisson)});
    std::vector<uint32_t> placedA = placedIn(0);
    for (uint32_t id = 1; id < candA.size(); id += 5)
        if (!std::binary_search(placedA.begin(), placedA.end(), id)) {
            layers[0].overrideFor(id).painted = true;
            break;
        }
    layers[0].overrideFor(placedA[2]).deleted = true;
    std::vector<bool> changed;
    ASSERT_TRUE(rescatterFrom(layers, in, 0, kept, &changed));
    EXPECT_TRUE(changed[0]);
    check("the first layer edited");
    EXPECT_EQ(cache.plans.at(1), planB);
    // A rule edit makes a new plan; the density layer the same way.
    layers[1].slope = {0.f, 25.f};
    ASSERT_TRUE(rescatterFrom(layers, in, 1, kept));
    check("b's slope");
    EXPECT_NE(cache.plans.at(1), planB);
    layers[0].overrideFor(placedA[7]).scale = glm::vec3(2.5f);
    ASSERT_TRUE(rescatterFrom(layers, in, 0, kept));
    check("a re-scaled");
    layers[0].density = 12.f;
    ASSERT_TRUE(rescatterFrom(layers, in, 0, kept));
    check("a's density");
    // Every placement field of the layer makes a new plan (planRules copies each): change one at a
    // time on the painted layer b, re-thin from its kept plan, compare with a scatter from scratch.
    const std::vector<std::pair<const char*, std::function<void(ScatterLayer&)>>> fields{
        {"seed", [](ScatterLayer& l) { l.seed = 77; }},
        {"count", [](ScatterLayer& l) { l.count = 250; }},
        {"density", [](ScatterLayer& l) { l.count = -1, l.density = 30.f; }},
        {"spacing", [](ScatterLayer& l) { l.spacing = 1.3f; }},
        {"slope", [](ScatterLayer& l) { l.slope = {5.f, 28.f}; }},
        {"altitude", [](ScatterLayer& l) { l.altitude = {-100.f, 4.f}; }},
        {"scale", [](ScatterLayer& l) { l.scale = {0.6f, 1.2f}; }},
        {"scale_jitter", [](ScatterLayer& l) { l.scaleJitter = glm::vec3(0.4f, 0.f, 0.1f); }},
        {"align", [](ScatterLayer& l) { l.rotation = RotationMode::Yaw, l.align = 0.8f; }},
        {"rotation", [](ScatterLayer& l) { l.rotation = RotationMode::Random; }},
        {"sink", [](ScatterLayer& l) { l.sink = 0.3f; }},
        {"avoid_overlap", [](ScatterLayer& l) { l.avoidOverlap = false; }},
        {"avoid_overlap back", [](ScatterLayer& l) { l.avoidOverlap = true; }},
        {"poisson", [](ScatterLayer& l) { l.poisson = l.poisson == PoissonMode::Tiles ? PoissonMode::Sweep : PoissonMode::Tiles; }},
    };
    for (const auto& [name, change] : fields) {
        ASSERT_TRUE(rescatterFrom(layers, in, 1, kept));  // the plan of b as it is
        change(layers[1]);
        ASSERT_TRUE(rescatterFrom(layers, in, 1, kept));
        check(name);
    }
}
