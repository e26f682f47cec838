// Scene document: round trip, strict validation with JSON paths, version handling, save-as.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <glm/vec2.hpp>

#include "core/FileIO.h"
#include "scene/Edit.h"
#include "scene/Scene.h"
#include "core/Json.h"
#include "world/World.h"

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
    Result<std::unique_ptr<World>> w = World::create(*s);
    ASSERT_TRUE(w) << w.error();
    EXPECT_GE((*w)->scatter().instances.size(), 2000u);  // a few thousand rocks
    EXPECT_LE((*w)->scatter().instances.size(), 10000u);
    for (size_t i = 0; i < s->layers.size(); ++i) EXPECT_GT((*w)->scatter().stats[i].placed, 10u) << s->layers[i].name;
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

namespace {
// A document in which every field the format has is set, and none to its default (checked below
// against the default's serialization): the oracle for "a field forgotten by the writer or the
// reader". A new field changes a struct's size: the asserts make whoever adds it set it here.
static_assert(sizeof(Sun) == 28 && sizeof(Sky) == 40 && sizeof(RenderSettings) == 20, "a field was added: set it in fullDocument()");
static_assert(sizeof(ErosionDesc) == 56 && sizeof(TerrainDesc) == 92 && sizeof(HeightmapImport) == 12, "a field was added: set it in fullDocument()");
static_assert(sizeof(Camera) == 72 && sizeof(Instance) == 48 + sizeof(std::string) + sizeof(DepositOverride), "a field was added: set it in fullDocument()");
static_assert(sizeof(DepositVariation) == 24 && sizeof(InstanceOverride) == 56 + sizeof(DepositOverride), "a field was added: set it in fullDocument()");
static_assert(sizeof(SurfaceTextures) == 9 * sizeof(std::string) && sizeof(AssetDesc) == 3 * sizeof(std::string) + 8 + sizeof(SurfaceTextures),
              "a field was added: set it in fullDocument()");

DepositOverride everyParameter(float k) {
    // Each parameter of the table set to a value no preset or default has.
    DepositOverride o;
    for (const Property& p : depositProperties().properties) {
        const float v = p.lo + (std::min(p.hi, p.lo + 10.f) - p.lo) * (0.31f + 0.01f * k);
        if (p.type == PropType::Color || p.type == PropType::Direction) o.set(p.name, glm::vec3(v, v * 0.5f + 0.01f, v * 0.25f + 0.02f));
        else if (p.type == PropType::Vec2) o.set(p.name, glm::vec2(v, -v));
        else if (p.type == PropType::Int) o.set(p.name, p.hi);
        else o.set(p.name, v);
    }
    return o;
}

SurfaceTextures textures(const std::string& prefix) {
    SurfaceTextures t;
    std::string* all[] = {&t.diffuse, &t.specular, &t.normal, &t.cavity, &t.detailDiffuse, &t.detailNormal,
                          &t.diffuseSpecular, &t.normalCavity, &t.detailPacked};
    int i = 0;
    for (std::string* x : all) *x = prefix + "_" + std::to_string(i++) + ".png";
    return t;
}

Scene fullDocument(bool heightmap) {
    Scene s;
    s.path = "/somewhere/full.json";
    TerrainDesc& t = s.terrain;
    if (!heightmap) {  // with a heightmap, size and resolution come from the image
        t.size = 77.f;
        t.resolution = 65;
    }
    t.height = 9.5f;
    t.seed = 42;
    t.octaves = 3;
    t.frequency = 0.031f;
    t.ridged = 0.65f;
    t.warp = 2.5f;
    t.textureTiling = 0.4f;
    t.erosion = {.droplets = 1234, .maxSteps = 33, .inertia = 0.11f, .capacity = 5.5f, .minSlope = 0.02f, .erodeRate = 0.4f,
                 .depositRate = 0.35f, .evaporation = 0.03f, .gravity = 6.f, .radius = 3, .thermalIterations = 7,
                 .talusDegrees = 33.f, .thermalRate = 0.27f, .seed = 99};
    if (heightmap) {
        s.terrainHeightmap = "../maps/h.png";
        s.heightmapImport = {.metresPerPixel = 0.75f, .minHeight = -3.f, .maxHeight = 21.f};
    }
    s.terrainTextures = textures("ground");
    s.terrainDeposit = everyParameter(1);
    s.terrainDeposit.preset = "sand";
    s.assets = {{.name = "boulder", .mesh = "../meshes/boulder.obj", .object = "Boulder_low", .subdivision = 4, .textures = textures("rock")},
                {.name = "slab", .mesh = "../meshes/slab.glb", .object = "", .subdivision = 3, .textures = textures("slab")}};
    s.depositTextures = {"legacy_d.png", "legacy_n.png", "legacy_s.png"};
    s.deposit = everyParameter(2);
    s.deposit.preset = "moss";
    for (uint32_t k = 0; k < 2; ++k) {
        Instance i;
        i.id = 7 + k;
        i.position = {1.5f + float(k), 2.25f, -3.f};
        i.rotation = {10.f, -20.f, 30.f + float(k)};
        i.scale = {1.5f, 0.75f, 1.25f};
        i.anchor = Anchor::Terrain;
        i.asset = k == 0 ? "slab" : "boulder";
        i.deposit = everyParameter(3 + float(k));
        i.deposit.preset = "dust";
        s.instances.push_back(i);
    }
    for (int k = 0; k < 2; ++k) {
        ScatterLayer L;
        L.id = 21 + uint32_t(k);
        L.poisson = PoissonMode::Sweep;  // the default is tiles
        L.name = "layer" + std::to_string(k);
        L.asset = "boulder";
        L.seed = 11 + uint32_t(k);
        if (k == 0) L.density = 7.5f;
        else L.count = 321;
        L.densityMask = "../textures/mask" + std::to_string(k) + ".png";
        L.spacing = 2.5f;
        L.slope = {5.f, 40.f};
        L.altitude = {-7.f, 70.f};
        L.scale = {0.5f, 1.75f};
        L.scaleJitter = {0.1f, 0.2f, 0.3f};
        L.align = 0.45f;
        L.rotation = RotationMode::Random;
        L.sink = 0.12f;
        L.avoidOverlap = false;
        L.deposit = everyParameter(5 + float(k));
        L.deposit.preset = "snow";
        L.variation = {.coverage = 0.05f, .direction = 7.f, .hue = 4.f, .value = 0.06f, .textureOffset = 0.5f, .textureRotation = 90.f};
        InstanceOverride a;
        a.id = 3;
        a.deleted = true;
        InstanceOverride b;
        b.id = 40;
        b.position = glm::vec3(3.f, 1.25f, -8.f);
        b.rotation = glm::vec3(0.f, 90.f, 5.f);
        b.scale = glm::vec3(1.5f, 1.25f, 1.75f);
        b.deposit = everyParameter(8);
        b.deposit.preset = "sand";
        L.overrides = {a, b};
        s.layers.push_back(L);
    }
    s.sun = {.direction = {0.25f, 0.5f, -0.75f}, .color = {0.9f, 0.8f, 0.7f}, .intensity = 2.5f};
    s.sky = {.color = {0.1f, 0.2f, 0.3f}, .groundColor = {0.4f, 0.3f, 0.2f}, .intensity = 0.35f, .background = {0.5f, 0.6f, 0.7f}};
    s.cameras = {Camera{"wide", {10.f, 20.f, 30.f}, {1.f, 2.f, 3.f}, 55.f, 0.5f, 900.f},
                 Camera{"close", {-1.f, 2.f, -3.f}, {0.f, 1.f, 0.f}, 30.f, 0.25f, 250.f}};
    s.render = {.width = 640, .height = 360, .samples = 8, .exposure = 1.5f, .tonemap = Tonemap::None};
    return s;
}

// Every leaf of `doc` (array elements compared with the first element of the default's array)
// differs from the default document's value at the same place.
void expectNoDefaults(const Json& doc, const Json& def, const std::string& path, std::vector<std::string>& same) {
    if (doc.is_object()) {
        for (auto it = doc.begin(); it != doc.end(); ++it)
            if (def.is_object() && def.contains(it.key())) expectNoDefaults(it.value(), def[it.key()], path + "." + it.key(), same);
    } else if (doc.is_array() && !doc.empty() && (doc[0].is_object() || doc[0].is_array())) {
        for (size_t i = 0; i < doc.size(); ++i)
            if (def.is_array() && !def.empty()) expectNoDefaults(doc[i], def[0], path + "[" + std::to_string(i) + "]", same);
    } else if (doc == def) {
        same.push_back(path);
    }
}

// Which part of two scenes differs, for the message.
std::string whatDiffers(const Scene& a, const Scene& b) {
    std::string d;
    auto check = [&](bool same, const std::string& what) {
        if (!same) d += (d.empty() ? "" : ", ") + what;
    };
    check(a.version == b.version, "version");
    check(a.hasTerrain == b.hasTerrain, "hasTerrain");
    check(a.terrain.erosion == b.terrain.erosion, "terrain.erosion");
    check(a.terrain == b.terrain, "terrain");
    check(a.terrainHeightmap == b.terrainHeightmap, "terrain.heightmap.path");
    check(a.heightmapImport == b.heightmapImport, "terrain.heightmap");
    check(a.terrainTextures == b.terrainTextures, "terrain.textures");
    check(a.terrainDeposit == b.terrainDeposit, "terrain.deposit");
    check(a.assets == b.assets, "assets");
    check(a.depositTextures == b.depositTextures, "deposit_textures");
    check(a.deposit == b.deposit, "deposit");
    check(a.instances.size() == b.instances.size(), "instances (count)");
    for (size_t i = 0; i < std::min(a.instances.size(), b.instances.size()); ++i)
        check(a.instances[i] == b.instances[i], "instances[" + std::to_string(i) + "]");
    check(a.layers.size() == b.layers.size(), "layers (count)");
    for (size_t i = 0; i < std::min(a.layers.size(), b.layers.size()); ++i) {
        const ScatterLayer &x = a.layers[i], &y = b.layers[i];
        check(x.overrides == y.overrides, "layers[" + std::to_string(i) + "].overrides");
        check(x.variation == y.variation, "layers[" + std::to_string(i) + "].variation");
        check(x.deposit == y.deposit, "layers[" + std::to_string(i) + "].deposit");
        check(x == y, "layers[" + std::to_string(i) + "]");
    }
    check(a.sun == b.sun, "sun");
    check(a.sky == b.sky, "sky");
    check(a.cameras == b.cameras, "cameras");
    check(a.render == b.render, "render");
    check(a.path == b.path, "path");
    return d;
}
}  // namespace

TEST(Scene, RoundTripKeepsEveryFieldOfADocumentWithNothingAtItsDefault) {
    // The defaults, as the writer writes them, with one element in every array.
    Scene def;
    def.assets.front().textures = textures("x");
    def.instances.push_back(Instance{});
    def.instances.back().asset = "rock";
    def.layers.push_back(ScatterLayer{});
    def.layers[0].overrides.push_back(InstanceOverride{});
    def.layers[0].overrides[0].position = glm::vec3(0.f);
    def.layers[0].overrides[0].rotation = glm::vec3(0.f);
    def.layers[0].overrides[0].scale = glm::vec3(1.f);
    def.layers[0].variation = {.coverage = 0.01f};
    def.layers[0].deposit.set("coverage", 0.5f);
    def.cameras.push_back(Camera{});
    def.terrain.erosion.droplets = 1;
    const Json defDoc = Json::parse(serializeScene(def));
    for (bool heightmap : {false, true}) {
        SCOPED_TRACE(heightmap ? "heightmap terrain" : "generated terrain");
        const Scene original = fullDocument(heightmap);
        EXPECT_EQ(original.deposit.mask, (1ull << depositProperties().size()) - 1) << "every deposit parameter is set";
        const std::string text = serializeScene(original);
        std::vector<std::string> same;
        expectNoDefaults(Json::parse(text), defDoc, "$", same);
        std::erase_if(same, [&](const std::string& p) {
            return p == "$.format" || p == "$.version" || (heightmap && (p == "$.terrain.size" || p == "$.terrain.resolution"));
        });
        EXPECT_TRUE(same.empty()) << "at their default: " << ::testing::PrintToString(same);
        Result<Scene> back = parseScene(text, original.path);
        ASSERT_TRUE(back) << back.error();
        EXPECT_EQ(whatDiffers(original, *back), "");
        EXPECT_TRUE(original == *back);
        // Through a file on disk too (saveScene: atomic write, then loadScene).
        fs::path dir = tempDir(heightmap ? "full_h" : "full_g");
        Scene inDir = original;
        inDir.path = (dir / "full.json").string();
        ASSERT_TRUE(saveScene(inDir, inDir.path));
        Result<Scene> disk = loadScene(inDir.path);
        ASSERT_TRUE(disk) << disk.error();
        EXPECT_EQ(whatDiffers(inDir, *disk), "");
        fs::remove_all(dir);
    }
    // A scene without a terrain stays without one.
    Scene bare = fullDocument(false);
    bare.hasTerrain = false;
    bare.layers.clear();
    bare.terrain = {};
    bare.terrainTextures = {};
    bare.terrainDeposit = {};
    Result<Scene> back = parseScene(serializeScene(bare), bare.path);
    ASSERT_TRUE(back) << back.error();
    EXPECT_EQ(whatDiffers(bare, *back), "");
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
    EXPECT_EQ(fs::weakly_canonical(b->resolve(b->assets.front().mesh)), fs::weakly_canonical(a->resolve(a->assets.front().mesh)));
    EXPECT_TRUE(fs::exists(b->resolve(b->assets.front().textures.diffuse)));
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

namespace {
glm::vec3 apply(const glm::mat4& m, glm::vec3 v, float w = 0.f) { return glm::vec3(m * glm::vec4(v, w)); }
void expectNear(glm::vec3 a, glm::vec3 b, const char* what) {
    EXPECT_NEAR(glm::distance(a, b), 0.f, 1e-5f) << what << ": (" << a.x << ", " << a.y << ", " << a.z << ") against (" << b.x << ", "
                                                << b.y << ", " << b.z << ")";
}
}  // namespace

TEST(Scene, RotationIsRightHandedDegreesAboutXThenYThenZ) {
    // Right-handed, Y up (glTF): +90° about X takes +Y to +Z, about Y takes +Z to +X, about Z
    // takes +X to +Y.
    Instance i;
    i.rotation = {90.f, 0.f, 0.f};
    expectNear(apply(instanceMatrix(i, nullptr), {0, 1, 0}), {0, 0, 1}, "X 90");
    i.rotation = {0.f, 90.f, 0.f};
    expectNear(apply(instanceMatrix(i, nullptr), {0, 0, 1}), {1, 0, 0}, "Y 90");
    i.rotation = {0.f, 0.f, 90.f};
    expectNear(apply(instanceMatrix(i, nullptr), {1, 0, 0}), {0, 1, 0}, "Z 90");
    // X first, then Z: +Y -> (X) +Z -> (Z) +Z, and +X -> (X) +X -> (Z) +Y. Z first would take +Y to -X.
    i.rotation = {90.f, 0.f, 90.f};
    expectNear(apply(instanceMatrix(i, nullptr), {0, 1, 0}), {0, 0, 1}, "X then Z, +Y");
    expectNear(apply(instanceMatrix(i, nullptr), {1, 0, 0}), {0, 1, 0}, "X then Z, +X");
    // X then Y: +Y -> +Z -> +X.
    i.rotation = {90.f, 90.f, 0.f};
    expectNear(apply(instanceMatrix(i, nullptr), {0, 1, 0}), {1, 0, 0}, "X then Y");
    // Scale before rotation, translation last; a terrain anchor lifts by the ground height.
    i.rotation = {0.f, 0.f, 90.f};
    i.scale = {2.f, 3.f, 4.f};
    i.position = {10.f, 1.f, -5.f};
    expectNear(apply(instanceMatrix(i, nullptr), {1, 0, 0}, 1.f), {10.f, 3.f, -5.f}, "scale, rotate, translate");
    Heightfield flat = Heightfield::fromPosts(2, 100.f, {7.f, 7.f, 7.f, 7.f});
    i.anchor = Anchor::Terrain;
    expectNear(apply(instanceMatrix(i, &flat), {0, 0, 0}, 1.f), {10.f, 8.f, -5.f}, "terrain anchor");
}

TEST(Scene, ScatterOverrideRotationUsesTheInstanceConvention) {
    // A scattered instance whose override sets a rotation turns exactly like a hand-placed one.
    Result<Scene> s = loadScene(kDefault);
    ASSERT_TRUE(s) << s.error();
    s->instances.clear();
    ScatterLayer& L = s->layers[0];
    L.count = 5;
    L.density = 1.f;
    L.densityMask.clear();
    L.overrides.clear();
    Result<std::unique_ptr<World>> w = World::create(*s);
    ASSERT_TRUE(w) << w.error();
    ASSERT_FALSE((*w)->scatter().instances.empty());
    const uint32_t id = (*w)->scatter().instances[0].id;
    const Address a = Address::scattered(L.id, id);
    Instance same;
    same.position = {1.f, 2.f, 3.f};
    same.rotation = {25.f, -60.f, 110.f};
    same.scale = {1.5f, 0.5f, 2.f};
    ASSERT_TRUE((*w)->apply(setProperty(a.with("rotation"), same.rotation)));
    ASSERT_TRUE((*w)->apply(setProperty(a.with("position"), same.position)));
    ASSERT_TRUE((*w)->apply(setProperty(a.with("scale"), same.scale)));
    const long row = (*w)->rowOf(a);
    ASSERT_GE(row, 0);
    const glm::mat4 want = instanceMatrix(same, nullptr), got = (*w)->table().model[size_t(row)];
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) EXPECT_NEAR(got[c][r], want[c][r], 1e-5f) << c << "," << r;
}
