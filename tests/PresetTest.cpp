// Deposit presets (files, validation, the library, duplicate + save) and per-layer variation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <set>
#include <filesystem>
#include <fstream>
#include <glm/geometric.hpp>

#include "core/FileIO.h"
#include "deposit/Preset.h"
#include "scatter/Scatter.h"
#include "scene/Scene.h"
#include "deposit/DepositJson.h"
#include "world/World.h"

using namespace scree;
namespace fs = std::filesystem;

namespace {
const std::string kPresets = std::string(SCREE_CONTENT_DIR) + "/presets";
const std::string kDefault = std::string(SCREE_CONTENT_DIR) + "/scenes/default.json";

fs::path tempDir(const std::string& name) {
    fs::path d = fs::temp_directory_path() / ("scree_preset_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

PresetLibrary builtins() {
    PresetLibrary lib;
    Status s = lib.addFolder(kPresets, PresetOrigin::Builtin);
    EXPECT_TRUE(s) << s.error();
    return lib;
}

// The snow preset as text, with its texture paths made absolute so it works from anywhere.
std::string snowText(const std::string& name) {
    Result<DepositPreset> p = loadPreset(kPresets + "/snow.json");
    EXPECT_TRUE(p) << p.error();
    DepositPreset q = *p;
    for (std::string* t : {&q.textures.diffuse, &q.textures.normal, &q.textures.specular, &q.textures.packed})
        *t = fs::weakly_canonical(p->resolve(*t)).string();
    q.name = name;
    return serializePreset(q);
}
}  // namespace

TEST(Preset, BundledPresetsLoadWithTheirOwnLook) {
    PresetLibrary lib = builtins();
    EXPECT_EQ(lib.names(), "dust, moss, sand, snow");
    const DepositPreset *snow = lib.find("snow"), *moss = lib.find("moss"), *sand = lib.find("sand"), *dust = lib.find("dust");
    ASSERT_TRUE(snow && moss && sand && dust);
    // Each has its own generated maps, all present.
    std::set<std::string> diffuse;
    for (const DepositPreset& p : lib.presets()) {
        EXPECT_TRUE(fs::exists(p.resolve(p.textures.diffuse))) << p.name;
        EXPECT_TRUE(fs::exists(p.resolve(p.textures.packed))) << p.name;
        diffuse.insert(fs::weakly_canonical(p.resolve(p.textures.diffuse)).string());
    }
    EXPECT_EQ(diffuse.size(), 4u);
    // Moss is not green snow: it gathers in crevices and faces one side.
    EXPECT_GT(moss->params.crevice, 0.5f);
    EXPECT_EQ(snow->params.crevice, 0.f);
    EXPECT_LT(glm::normalize(moss->params.direction).y, 0.8f);
    // Sand and dust are thin and matte, and keep to gentle slopes (lower coverage than snow).
    for (const DepositPreset* p : {sand, dust}) {
        EXPECT_LT(p->params.thickness, 0.5f * snow->params.thickness) << p->name;
        EXPECT_LT(p->params.specularDepositStrength, 0.3f * snow->params.specularDepositStrength) << p->name;
        EXPECT_LT(p->params.coverage, snow->params.coverage) << p->name;
    }
    EXPECT_EQ(sand->mapping, DepositMapping::Triplanar);
    EXPECT_EQ(snow->mapping, DepositMapping::Uv);
}

TEST(Preset, SaveThenLoadRoundTrips) {
    fs::path dir = tempDir("roundtrip");
    PresetLibrary lib = builtins();
    for (const DepositPreset& p : lib.presets()) {
        const std::string path = (dir / (p.name + ".json")).string();
        ASSERT_TRUE(savePreset(p, path));
        Result<DepositPreset> back = loadPreset(path);
        ASSERT_TRUE(back) << back.error();
        EXPECT_EQ(serializePreset(*back), serializePreset([&] {
                      DepositPreset q = p;  // the paths were rebased: compare what they name
                      q.textures = back->textures;
                      return q;
                  }()));
        EXPECT_EQ(fs::weakly_canonical(back->resolve(back->textures.normal)), fs::weakly_canonical(p.resolve(p.textures.normal)));
        EXPECT_TRUE(back->terrain == p.terrain);
    }
    fs::remove_all(dir);
}

TEST(Preset, RoundTripKeepsEveryFieldOfAPresetWithNothingAtItsDefault) {
    // The parameters are set from their table below, whatever they are; the preset's own fields
    // (its name, textures, mapping...) are set by hand, so a new one must be added here.
    static_assert(sizeof(DepositPreset) - 2 * sizeof(DepositParams) == 280, "a preset field was added: set it here (sizes on x86-64)");
    fs::path dir = tempDir("full");
    for (const char* t : {"d.png", "n.png", "s.png", "p.png"}) std::ofstream(dir / t) << "x";  // only their presence is checked
    DepositPreset p;
    p.name = "full";
    p.description = "every field set";
    p.mapping = DepositMapping::Triplanar;
    p.textures = {"d.png", "n.png", "s.png", "p.png"};
    p.path = (dir / "full.json").string();
    p.origin = PresetOrigin::User;
    const DepositParams def;
    for (const Property& info : depositProperties().properties) {
        const float v = info.lo + (std::min(info.hi, info.lo + 10.f) - info.lo) * 0.37f;
        DepositOverride o;
        if (info.type == PropType::Color || info.type == PropType::Direction) o.set(info.name, glm::vec3(v, v * 0.5f + 0.01f, v * 0.25f + 0.02f));
        else if (info.type == PropType::Vec2) o.set(info.name, glm::vec2(v, -v));
        else if (info.type == PropType::Int) o.set(info.name, info.hi);
        else o.set(info.name, v);
        o.applyTo(p.params);
        o.applyTo(p.terrain.values);
        p.terrain.mask |= o.mask;
    }
    // Nothing at its default: each parameter differs from DepositParams{}'s.
    const OrderedJson a = writeDepositParams(p.params), b = writeDepositParams(def);
    for (const auto& [k, v] : a.items()) EXPECT_NE(v, b[k]) << k;
    ASSERT_TRUE(savePreset(p, p.path));
    Result<DepositPreset> back = loadPreset(p.path);
    ASSERT_TRUE(back) << back.error();
    back->origin = PresetOrigin::User;  // the library sets it, not the file
    EXPECT_EQ(back->name, p.name);
    EXPECT_EQ(back->description, p.description);
    EXPECT_EQ(back->mapping, p.mapping);
    EXPECT_TRUE(back->params == p.params) << writeDepositParams(back->params).dump();
    EXPECT_TRUE(back->terrain == p.terrain);
    EXPECT_TRUE(back->textures == p.textures);
    EXPECT_TRUE(*back == p);
    fs::remove_all(dir);
}

TEST(Preset, DuplicateAndSaveUnderANewName) {
    fs::path dir = tempDir("dup");
    PresetLibrary lib = builtins();
    Result<const DepositPreset*> copy = lib.duplicate("moss", "wet_moss");
    ASSERT_TRUE(copy) << copy.error();
    EXPECT_EQ((*copy)->origin, PresetOrigin::User);
    EXPECT_FALSE(lib.duplicate("moss", "wet_moss"));   // the name is taken
    EXPECT_FALSE(lib.duplicate("nothing", "x"));       // no such preset
    EXPECT_FALSE(lib.duplicate("moss", "Wet Moss"));   // not a preset name
    const std::string folder = (dir / "presets").string();
    ASSERT_TRUE(lib.savePreset("wet_moss", folder));
    EXPECT_TRUE(fs::exists(dir / "presets" / "wet_moss.json"));
    // A fresh library with the user folder sees it, with moss's parameters and textures.
    PresetLibrary again = builtins();
    ASSERT_TRUE(again.addFolder(folder, PresetOrigin::User));
    const DepositPreset* wet = again.find("wet_moss");
    ASSERT_NE(wet, nullptr);
    EXPECT_EQ(wet->params.crevice, lib.find("moss")->params.crevice);
    EXPECT_EQ(fs::weakly_canonical(wet->resolve(wet->textures.diffuse)),
              fs::weakly_canonical(lib.find("moss")->resolve(lib.find("moss")->textures.diffuse)));
    fs::remove_all(dir);
}

TEST(Preset, UserPresetNextToTheSceneReplacesABuiltinAndIsUsed) {
    fs::path dir = tempDir("user");
    Result<Scene> s = loadScene(kDefault);
    ASSERT_TRUE(s) << s.error();
    fs::create_directories(dir / "presets");
    std::string text = snowText("snow");
    // Same name as the built-in: the user's wins.
    const std::string from = "\"crevice\": 0.0";
    size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos);
    text.replace(at, from.size(), "\"crevice\": 0.7");
    ASSERT_TRUE(writeFileAtomic((dir / "presets" / "snow.json").string(), text));
    PresetLibrary lib = builtins();
    ASSERT_TRUE(lib.addFolder(userPresetDirectory((dir / "scene.json").string()), PresetOrigin::User));
    EXPECT_FLOAT_EQ(lib.find("snow")->params.crevice, 0.7f);
    EXPECT_EQ(lib.find("snow")->origin, PresetOrigin::User);
    fs::remove_all(dir);
}

struct BadPreset {
    const char* name;
    std::string (*edit)(std::string);
    const char* expect;
};

class PresetBadInput : public ::testing::TestWithParam<BadPreset> {};

TEST_P(PresetBadInput, IsRefusedWithTheFileAndWhat) {
    const BadPreset& c = GetParam();
    fs::path dir = tempDir(c.name);
    const std::string path = (dir / (std::string(c.name) + ".json")).string();
    std::ofstream(path) << c.edit(snowText(c.name));
    Result<DepositPreset> p = loadPreset(path);
    ASSERT_FALSE(p);
    EXPECT_NE(p.error().find(path), std::string::npos) << p.error();
    EXPECT_NE(p.error().find(c.expect), std::string::npos) << p.error();
    EXPECT_EQ(p.error().find('\n'), std::string::npos);
    // A folder with the bad file fails as a whole, naming it.
    PresetLibrary lib;
    Status st = lib.addFolder(dir.string(), PresetOrigin::User);
    ASSERT_FALSE(st);
    EXPECT_NE(st.error().find(path), std::string::npos);
    fs::remove_all(dir);
}

std::string replaceOnce(std::string s, const std::string& from, const std::string& to) {
    size_t at = s.find(from);
    if (at != std::string::npos) s.replace(at, from.size(), to);
    return s;
}

INSTANTIATE_TEST_SUITE_P(All, PresetBadInput, ::testing::Values(
    BadPreset{"truncated", [](std::string s) { return s.substr(0, s.size() / 2); }, "invalid JSON"},
    BadPreset{"unknown_key", [](std::string s) { return replaceOnce(s, "\"coverage\"", "\"shine\": 1, \"coverage\""); }, "$.params.shine: unknown field"},
    BadPreset{"range", [](std::string s) { return replaceOnce(s, "\"coverage\": 0.5,", "\"coverage\": 4,"); }, "$.params.coverage"},
    BadPreset{"mapping", [](std::string s) { return replaceOnce(s, "\"mapping\": \"uv\"", "\"mapping\": \"cubic\""); }, "$.mapping"},
    BadPreset{"format", [](std::string s) { return replaceOnce(s, "scree-preset", "scree-scene"); }, "$.format"},
    BadPreset{"version", [](std::string s) { return replaceOnce(s, "\"version\": 1", "\"version\": 2"); }, "newer than this program"},
    BadPreset{"mismatch", [](std::string s) { return replaceOnce(s, "\"name\": \"mismatch\"", "\"name\": \"other\""); }, "does not match the file name"},
    BadPreset{"texture", [](std::string s) { return replaceOnce(s, "snow_normal.png", "no_such_normal.png"); }, "no such file"},
    BadPreset{"direction", [](std::string s) { return replaceOnce(s, "\"direction\": [\n      0.0,\n      1.0,", "\"direction\": [\n      0.0,\n      0.0,"); }, "zero vector"},
    BadPreset{"terrain_preset", [](std::string s) { return replaceOnce(s, "\"terrain\": {", "\"terrain\": {\"preset\": \"moss\","); }, "$.terrain.preset"},
    BadPreset{"duplicate_key", [](std::string s) { return replaceOnce(s, "\"coverage\"", "\"thickness\": 1, \"coverage\""); }, "appears twice"}),
    [](const ::testing::TestParamInfo<BadPreset>& i) { return std::string(i.param.name); });

TEST(Preset, SceneNamesAreResolvedAndCheckedAgainstTheLibrary) {
    Result<Scene> s = loadScene(kDefault);
    ASSERT_TRUE(s) << s.error();
    PresetLibrary lib = builtins();
    EXPECT_TRUE(s->checkPresets(lib));
    // The terrain gets its preset's terrain block; a layer and an instance override name others.
    ResolvedDeposit t = s->terrainDepositParams(lib);
    EXPECT_EQ(t.preset, lib.indexOf("snow"));
    EXPECT_FLOAT_EQ(t.params.coverage, lib.find("snow")->terrain.values.coverage);
    s->layers[1].deposit.preset = "moss";
    ScatterLayer& L = s->layers[1];
    L.overrideFor(42).deposit.preset = "sand";
    ScatterInstance a, b;
    a.layer = b.layer = 1;
    a.id = 7;
    b.id = 42;
    b.overrideIndex = int16_t(L.overrides.size() - 1);
    EXPECT_EQ(s->scatteredDeposit(a, lib).preset, lib.indexOf("moss"));
    EXPECT_EQ(s->scatteredDeposit(b, lib).preset, lib.indexOf("sand"));
    // Through the file and back, the names stay.
    Result<Scene> again = parseScene(serializeScene(*s), s->path);
    ASSERT_TRUE(again) << again.error();
    EXPECT_EQ(again->scatteredDeposit(b, lib).preset, lib.indexOf("sand"));
    // An unknown name is an error with its JSON path.
    s->layers[0].overrideFor(3).deposit.preset = "slush";
    Status st = s->checkPresets(lib);
    ASSERT_FALSE(st);
    EXPECT_NE(st.error().find("$.layers[0].overrides["), std::string::npos) << st.error();
    EXPECT_NE(st.error().find("unknown preset \"slush\" (known: dust, moss, sand, snow)"), std::string::npos) << st.error();
}

TEST(Preset, DirectionPerSceneLayerAndInstance) {
    Result<Scene> s = loadScene(kDefault);
    ASSERT_TRUE(s) << s.error();
    PresetLibrary lib = builtins();
    for (ScatterLayer& L : s->layers) L.variation = {};
    s->deposit.set("direction", glm::vec3(1.f, 1.f, 0.f));
    s->layers[1].deposit.set("direction", glm::vec3(0.f, 1.f, 1.f));
    s->layers[1].overrideFor(9).deposit.set("direction", glm::vec3(-1.f, 1.f, 0.f));
    s->layers[1].overrideFor(10).deposit.set("profile", 1.f);  // the FAQ's smoothstep profile
    ScatterInstance a, b, c, d;
    a.layer = 0;
    b.layer = c.layer = d.layer = 1;
    b.id = 8;
    c.id = 9;
    c.overrideIndex = 0;
    d.id = 10;
    d.overrideIndex = 1;
    EXPECT_EQ(s->scatteredDeposit(a, lib).params.direction, glm::vec3(1.f, 1.f, 0.f));   // the scene's
    EXPECT_EQ(s->scatteredDeposit(b, lib).params.direction, glm::vec3(0.f, 1.f, 1.f));   // the layer's
    EXPECT_EQ(s->scatteredDeposit(c, lib).params.direction, glm::vec3(-1.f, 1.f, 0.f));  // the instance's
    EXPECT_EQ(s->scatteredDeposit(d, lib).params.profile, 1);
    EXPECT_EQ(s->scatteredDeposit(b, lib).params.profile, lib.find("snow")->params.profile);
    EXPECT_EQ(s->terrainDepositParams(lib).params.direction, glm::vec3(1.f, 1.f, 0.f));
}

TEST(Variation, NeighboursDifferWhileTheLayoutStaysPut) {
    Result<Scene> s = loadScene(kDefault);
    ASSERT_TRUE(s) << s.error();
    Result<std::unique_ptr<World>> w = World::create(*s);
    ASSERT_TRUE(w) << w.error();
    const InstanceTable& withVar = (*w)->table();
    // Deterministic: the same scene gives the same values, bit for bit.
    EXPECT_TRUE(withVar == (*w)->rebuiltTable());

    // Two neighbouring instances of one layer: the closest pair of the first layer.
    const ScatterLayer& L = s->layers[0];
    ASSERT_TRUE(L.variation.any());
    const ScatterResult& sc = (*w)->scatter();
    std::vector<size_t> idx;
    for (size_t i = sc.layerBegin[0]; i < sc.layerBegin[1]; ++i) idx.push_back(i);
    ASSERT_GT(idx.size(), 10u);
    size_t bi = 0, bj = 0;
    float best = 1e30f;
    for (size_t i = 0; i < idx.size(); ++i)
        for (size_t j = i + 1; j < idx.size(); ++j) {
            float d = glm::length(sc.instances[idx[i]].position - sc.instances[idx[j]].position);
            if (d < best) best = d, bi = idx[i], bj = idx[j];
        }
    const size_t first = withVar.placed;  // table rows: hand-placed ones first
    const DepositParams& p = withVar.deposit[first + bi];
    const DepositParams& q = withVar.deposit[first + bj];
    EXPECT_NE(p.coverage, q.coverage);
    EXPECT_GT(std::acos(std::clamp(glm::dot(glm::normalize(p.direction), glm::normalize(q.direction)), -1.f, 1.f)), glm::radians(0.2f));
    EXPECT_NE(p.depositColor, q.depositColor);
    EXPECT_NE(p.textureOffset, q.textureOffset);
    EXPECT_NE(p.textureRotation, q.textureRotation);
    // The table's cached layer bases and draws give what the scene's full resolution gives.
    for (size_t i : {bi, bj, idx.back()}) {
        DepositParams full = s->scatteredDeposit(sc.instances[i], (*w)->presets()).params;
        EXPECT_EQ(std::memcmp(&full, &withVar.deposit[first + i], sizeof full), 0);
    }
    // Within the ranges asked for.
    const DepositParams base = s->resolveDeposit((*w)->presets(), {&L.deposit}).params;
    for (size_t i : idx) {
        const DepositParams& r = withVar.deposit[first + i];
        EXPECT_LE(std::fabs(r.coverage - base.coverage), L.variation.coverage + 1e-6f);
        float angle = glm::degrees(std::acos(std::clamp(glm::dot(glm::normalize(r.direction), glm::normalize(base.direction)), -1.f, 1.f)));
        EXPECT_LE(angle, L.variation.direction + 0.01f);
        EXPECT_LE(std::fabs(r.textureRotation - base.textureRotation), L.variation.textureRotation + 1e-3f);
    }
    // The variation does not move anything: the layout without it is bit-identical.
    Scene plain = *s;
    for (ScatterLayer& l : plain.layers) l.variation = {};
    Result<std::unique_ptr<World>> b = World::create(plain);
    ASSERT_TRUE(b) << b.error();
    ASSERT_EQ((*b)->scatter().instances.size(), sc.instances.size());
    for (size_t i = 0; i < sc.instances.size(); ++i)
        ASSERT_EQ(std::memcmp(&(*b)->scatter().instances[i], &sc.instances[i], sizeof(ScatterInstance)), 0);
    EXPECT_EQ((*b)->table().deposit[first + bi].coverage, base.coverage);
    EXPECT_EQ((*b)->table().model[first + bi], withVar.model[first + bi]);
}

TEST(Variation, HueTurnsAColourAndKeepsWhite) {
    glm::vec3 white = rotateHue(glm::vec3(1.f), 40.f);
    EXPECT_NEAR(white.x, 1.f, 1e-5f);
    EXPECT_NEAR(white.z, 1.f, 1e-5f);
    glm::vec3 red = rotateHue(glm::vec3(1.f, 0.f, 0.f), 120.f);  // a third of the way round: green
    EXPECT_NEAR(red.x, 0.f, 1e-5f);
    EXPECT_NEAR(red.y, 1.f, 1e-5f);
    EXPECT_NEAR(red.z, 0.f, 1e-5f);
}

TEST(Variation, EachJitterActsOnItsOwnFieldWithinItsRange) {
    DepositParams base;
    base.depositColor = {0.8f, 0.5f, 0.3f};  // not grey: a hue turn shows (white stays white)
    base.direction = glm::normalize(glm::vec3(0.2f, 1.f, 0.1f));
    auto varied = [&](DepositVariation v, uint32_t id) {
        DepositParams p = base;
        v.apply(p, 17, id);
        return p;
    };
    auto others = [&](const DepositParams& p, std::initializer_list<const char*> allowed) {
        for (const Property& q : depositProperties().properties) {
            bool ok = false;
            for (const char* a : allowed) ok |= std::string_view(a) == q.name;
            if (!ok) { EXPECT_TRUE(sameValue(getValue(q, &p), getValue(q, &base))) << q.name << " moved"; }
        }
    };
    int hueMoved = 0, valueMoved = 0, covMoved = 0;
    for (uint32_t id = 0; id < 64; ++id) {
        // Hue alone: the colour turns about the grey axis (its grey level stays), nothing else moves.
        DepositParams h = varied({.hue = 30.f}, id);
        others(h, {"deposit_color"});
        EXPECT_NEAR(h.depositColor.r + h.depositColor.g + h.depositColor.b, 1.6f, 2e-3f);
        const float ratio = h.depositColor.r / h.depositColor.b, baseRatio = 0.8f / 0.3f;
        hueMoved += std::fabs(ratio - baseRatio) > 0.05f;
        // Value alone: the colour scales, its hue stays.
        DepositParams v = varied({.value = 0.2f}, id);
        others(v, {"deposit_color"});
        EXPECT_NEAR(v.depositColor.r / v.depositColor.b, baseRatio, 1e-3f);
        EXPECT_LE(std::fabs(v.depositColor.g / 0.5f - 1.f), 0.2f + 1e-5f);
        valueMoved += std::fabs(v.depositColor.g - 0.5f) > 1e-3f;
        // Coverage alone: within +- the amount, both ways.
        DepositParams c = varied({.coverage = 0.1f}, id);
        others(c, {"coverage"});
        EXPECT_LE(std::fabs(c.coverage - base.coverage), 0.1f + 1e-6f);
        covMoved += c.coverage < base.coverage ? -1 : 1;
        // Direction alone: a tilt within the cone.
        DepositParams d = varied({.direction = 10.f}, id);
        others(d, {"direction"});
        EXPECT_LE(glm::degrees(std::acos(std::clamp(glm::dot(glm::normalize(d.direction), base.direction), -1.f, 1.f))), 10.01f);
        // Texture offset and rotation alone.
        DepositParams t = varied({.textureOffset = 1.f, .textureRotation = 90.f}, id);
        others(t, {"texture_offset", "texture_rotation"});
        EXPECT_LE(std::fabs(t.textureRotation), 90.f);
        EXPECT_GE(t.textureOffset.x, 0.f);
        EXPECT_LE(t.textureOffset.x, 1.f);
    }
    EXPECT_GT(hueMoved, 48) << "the hue jitter turns the colour";
    EXPECT_GT(valueMoved, 48);
    EXPECT_LT(std::abs(covMoved), 32) << "coverage goes both ways";
}
