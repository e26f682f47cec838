// Scene document: round trip, strict validation with JSON paths, version handling, save-as.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/FileIO.h"
#include "scene/Scene.h"
#include "scene/SceneAssets.h"

using namespace scree;
namespace fs = std::filesystem;

namespace {
const std::string kDefault = std::string(SCREE_CONTENT_DIR) + "/scenes/default.json";

std::string minimalScene(const std::string& extra = "") {
    return R"({"format": "scree-scene", "version": 1,
      "asset": {"mesh": "rock.obj", "textures": {"diffuse": "d.png", "specular": "s.png", "normal": "n.png",
                "cavity": "c.png", "detail_diffuse": "dd.png", "detail_normal": "dn.png"}},
      "deposit_textures": {"diffuse": "sd.png", "normal": "sn.png", "specular": "ss.png"})" +
           extra + "}";
}

fs::path tempDir(const std::string& name) {
    fs::path d = fs::temp_directory_path() / ("scree_test_" + name + "_" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d;
}
}  // namespace

TEST(Scene, DefaultSceneLoadsWithEveryPart) {
    Result<Scene> s = loadScene(kDefault);
    ASSERT_TRUE(s) << s.error();
    EXPECT_TRUE(s->hasTerrain);
    EXPECT_GT(s->terrain.erosion.droplets, 0);
    EXPECT_GE(s->layers.size(), 2u);
    EXPECT_FALSE(s->cameras.empty());
    // Some layer tumbles its rocks: the deposit must stay on top whatever the orientation.
    bool tumbled = false, yawOnly = false;
    for (const ScatterLayer& l : s->layers) {
        tumbled |= l.rotation == RotationMode::Random;
        yawOnly |= l.rotation == RotationMode::Yaw;
    }
    EXPECT_TRUE(tumbled);
    EXPECT_TRUE(yawOnly);
    Result<SceneAssets> a = loadSceneAssets(*s);
    ASSERT_TRUE(a) << a.error();
    EXPECT_GE(a->scatter.instances.size(), 2000u);  // a few thousand rocks
    EXPECT_LE(a->scatter.instances.size(), 10000u);
    for (size_t i = 0; i < s->layers.size(); ++i) EXPECT_GT(a->scatter.stats[i].placed, 10u) << s->layers[i].name;
}

TEST(Scene, RoundTripGivesTheSameDocument) {
    Result<Scene> a = loadScene(kDefault);
    ASSERT_TRUE(a) << a.error();
    std::string first = serializeScene(*a);
    Result<Scene> b = parseScene(first, kDefault);
    ASSERT_TRUE(b) << b.error();
    EXPECT_EQ(first, serializeScene(*b));
    ASSERT_EQ(a->instances.size(), b->instances.size());
    for (size_t i = 0; i < a->instances.size(); ++i) {
        EXPECT_EQ(a->instances[i].id, b->instances[i].id);
        EXPECT_EQ(a->instances[i].position, b->instances[i].position);
        EXPECT_EQ(a->instances[i].rotation, b->instances[i].rotation);
        EXPECT_EQ(a->instances[i].scale, b->instances[i].scale);
        EXPECT_TRUE(a->instances[i].deposit == b->instances[i].deposit);
    }
}

TEST(Scene, SaveThenLoadFromDiskRoundTrips) {
    fs::path dir = tempDir("save");
    Result<Scene> a = loadScene(kDefault);
    ASSERT_TRUE(a) << a.error();
    ASSERT_FALSE(a->layers.empty());
    ScatterLayer& L = a->layers[0];
    L.overrideFor(5).deposit.set("coverage", 0.91f);
    L.overrideFor(5).deposit.set("direction", glm::vec3(0.3f, 1.f, 0.f));
    std::string out = (dir / "copy.json").string();
    ASSERT_TRUE(saveScene(*a, out));
    Result<Scene> b = loadScene(out);
    ASSERT_TRUE(b) << b.error();
    ScatterInstance si;
    si.id = 5;
    si.overrideIndex = 0;
    EXPECT_FLOAT_EQ(b->scatteredDeposit(si, PresetLibrary{}).params.coverage, 0.91f);
    EXPECT_FLOAT_EQ(b->scatteredDeposit(si, PresetLibrary{}).params.direction.x, 0.3f);
    for (size_t i = 0; i < a->layers.size(); ++i) {
        if (a->layers[i].densityMask.empty()) continue;
        EXPECT_EQ(fs::weakly_canonical(b->resolve(b->layers[i].densityMask)), fs::weakly_canonical(a->resolve(a->layers[i].densityMask)));
    }
    // Saved elsewhere, relative paths were rebased: they still name the same files.
    EXPECT_EQ(fs::weakly_canonical(b->resolve(b->asset.mesh)), fs::weakly_canonical(a->resolve(a->asset.mesh)));
    EXPECT_TRUE(fs::exists(b->resolve(b->asset.textures.diffuse)));
    fs::remove_all(dir);
}

TEST(Scene, InstanceOverridesOnlyTheFieldsItSets) {
    Result<Scene> s = parseScene(minimalScene(R"(, "deposit": {"coverage": 0.2, "transition": 9},
        "instances": [{"id": 4, "position": [1,2,3], "deposit": {"coverage": 0.8}}])"), "t.json");
    ASSERT_TRUE(s) << s.error();
    DepositParams p = s->instanceDeposit(s->instances[0], PresetLibrary{}).params;
    EXPECT_FLOAT_EQ(p.coverage, 0.8f);
    EXPECT_FLOAT_EQ(p.transition, 9.f);
}

struct BadCase {
    const char* name;
    std::string text;
    const char* expect;  // substring of the message
};

class SceneBadInput : public ::testing::TestWithParam<BadCase> {};

TEST_P(SceneBadInput, IsRefusedWithPathAndReason) {
    const BadCase& c = GetParam();
    Result<Scene> s = parseScene(c.text, "bad.json");
    ASSERT_FALSE(s) << c.name;
    EXPECT_EQ(s.error().rfind("bad.json: ", 0), 0u) << s.error();
    EXPECT_NE(s.error().find(c.expect), std::string::npos) << s.error();
    EXPECT_EQ(s.error().find('\n'), std::string::npos) << "one line: " << s.error();
}

INSTANTIATE_TEST_SUITE_P(
    All, SceneBadInput,
    ::testing::Values(
        BadCase{"invalid_json", "{\"format\": ", "invalid JSON"},
        BadCase{"not_object", "[1,2]", "$: expected an object"},
        BadCase{"wrong_format", R"({"format": "other", "version": 1})", "$.format"},
        BadCase{"newer_version", R"({"format": "scree-scene", "version": 99})", "newer than this program"},
        BadCase{"unknown_top", minimalScene(R"(, "colour": 1)"), "$.colour: unknown field"},
        BadCase{"unknown_nested", minimalScene(R"(, "sun": {"intensity": 2, "dir": [0,1,0]})"), "$.sun.dir: unknown field"},
        BadCase{"wrong_type", minimalScene(R"(, "instances": [{"id": 1, "position": [0,0,0], "scale": "big"}])"),
                "$.instances[0].scale: expected an array of 3 numbers, got a string"},
        BadCase{"vec_len", minimalScene(R"(, "instances": [{"id": 1, "position": [0,0]}])"),
                "$.instances[0].position: expected an array of 3"},
        BadCase{"missing_required", minimalScene(R"(, "instances": [{"id": 1}])"), "$.instances[0].position: required"},
        BadCase{"duplicate_id", minimalScene(R"(, "instances": [{"id": 1, "position": [0,0,0]}, {"id": 1, "position": [1,0,0]}])"),
                "duplicate id"},
        BadCase{"range", minimalScene(R"(, "deposit": {"coverage": 1.5})"), "$.deposit.coverage: value 1.5 is outside"},
        BadCase{"subdiv_20", R"({"format": "scree-scene", "version": 1, "asset": {"mesh": "r.obj", "subdivision": 20}})",
                "$.asset.subdivision"},
        BadCase{"zero_direction", minimalScene(R"(, "deposit": {"direction": [0,0,0]})"), "zero vector"},
        BadCase{"bad_anchor", minimalScene(R"(, "instances": [{"id": 1, "position": [0,0,0], "anchor": "sky"}])"), "anchor"},
        BadCase{"negative_size", minimalScene(R"(, "terrain": {"size": -5})"), "$.terrain.size"},
        BadCase{"huge_resolution", minimalScene(R"(, "terrain": {"resolution": 1000000})"), "$.terrain.resolution"},
        BadCase{"zero_width", minimalScene(R"(, "render": {"width": 0})"), "$.render.width: value 0 is outside"},
        BadCase{"resolution_1", minimalScene(R"(, "terrain": {"resolution": 1})"), "$.terrain.resolution: value 1 is outside"},
        BadCase{"version_0", R"({"format": "scree-scene", "version": 0})", "$.version: value 0 is outside"},
        BadCase{"duplicate_key", minimalScene(R"(, "instances": [{"id": 1, "position": [0,0,0]}], "instances": [])"),
                "key \"instances\" appears twice"},
        BadCase{"empty_path", R"({"format": "scree-scene", "version": 1, "asset": {"mesh": ""}})", "$.asset.mesh: path must not be empty"},
        BadCase{"terrain_zero_direction", minimalScene(R"(, "terrain": {"deposit": {"direction": [0,0,0]}})"), "$.terrain.deposit.direction"},
        BadCase{"newline_in_key", minimalScene(R"(, "sun": {"a\nb": 1})"), "$.sun.a?b: unknown field"},
        BadCase{"newline_in_format", R"({"format": "scree-sc\ne", "version": 1})", "$.format: expected \"scree-scene\", got \"scree-sc?e\""},
        BadCase{"missing_asset", R"({"format": "scree-scene", "version": 1})", "$.asset: required"}),
    [](const ::testing::TestParamInfo<BadCase>& i) { return std::string(i.param.name); });

TEST(Scene, MissingFileIsAClearError) {
    Result<Scene> s = loadScene("/nonexistent/scene.json");
    ASSERT_FALSE(s);
    EXPECT_EQ(s.error(), "/nonexistent/scene.json: file not found");
}
