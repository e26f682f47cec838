// Addresses and edits: parsing and checking addresses, every kind of edit and its inverse, the
// history's undo, redo and merging.
#include <gtest/gtest.h>

#include "core/Json.h"
#include "scene/Address.h"
#include "scene/Edit.h"
#include "scene/Scene.h"
#include "world/World.h"

using namespace scree;

namespace {
const std::string kDefault = std::string(SCREE_CONTENT_DIR) + "/scenes/default.json";

// The default level without its timeline (tracks name layer ids these tests change).
Scene defaultScene() {
    Result<Scene> s = loadScene(kDefault);
    EXPECT_TRUE(s) << s.error();
    s->timeline = {};
    return *s;
}
PresetLibrary builtins() {
    PresetLibrary lib;
    EXPECT_TRUE(lib.addFolder(builtinPresetDirectory(), PresetOrigin::Builtin));
    return lib;
}
}  // namespace

TEST(Address, CanonicalTextRoundTrips) {
    for (const char* text : {"terrain", "terrain/height", "terrain/erosion/droplets", "terrain/heightmap/min_height", "terrain/textures/diffuse",
                             "terrain/deposit/coverage", "deposit/coverage", "deposit/preset", "asset/subdivision", "asset/textures/cavity",
                             "layers/3", "layers/3/spacing", "layers/3/deposit/coverage", "layers/3/variation/hue", "layers/3/instances/42",
                             "layers/3/instances/42/position", "layers/3/instances/42/deposit/preset", "instances/7", "instances/7/rotation",
                             "instances/7/deposit/crevice", "sun/intensity", "sky/ground_color", "render/exposure", "cameras/main/fov",
                             "presets/moss", "presets/moss/coverage", "presets/moss/terrain/coverage", "presets/moss/mapping",
                             "presets/moss/textures/diffuse"}) {
        Result<Address> a = parseAddress(text);
        ASSERT_TRUE(a) << text << ": " << a.error();
        EXPECT_EQ(a->str(), text);
    }
}

TEST(Address, AnAddressThatDoesNotExistIsAnErrorNamingIt) {
    Scene s = defaultScene();
    PresetLibrary lib = builtins();
    struct Case {
        const char* text;
        const char* message;
    };
    const Case cases[] = {
        {"layers/99/spacing", "layers/99/spacing: no layer with id 99"},
        {"instances/5/position", "instances/5/position: no instance with id 5"},
        {"sun/intensty", "sun/intensty: the sun has no property \"intensty\""},
        {"layers/1/deposit/coverge", "layers/1/deposit/coverge: a layer's deposit has no property \"coverge\""},
        {"cameras/nope/fov", "cameras/nope/fov: no camera named \"nope\""},
        {"presets/slush/coverage", "presets/slush/coverage: no preset named \"slush\""},
        {"layers/x", "layers/x: expected layers/<id>"},
        {"sun/", "sun/: empty part in the address"},
        {"moon/phase", "moon/phase: no such object"},
        {"layers/1/id", "layers/1/id: ids are fixed"},
        {"terrain/weather/rain", "terrain/weather/rain: too many parts"},
    };
    for (const Case& c : cases) {
        Result<Address> a = resolveAddress(c.text, s, &lib);
        ASSERT_FALSE(a) << c.text;
        EXPECT_EQ(a.error().rfind(c.message, 0), 0u) << a.error();
        EXPECT_EQ(a.error().find('\n'), std::string::npos);
    }
    // Layers are found by id, whatever their order or name.
    const uint32_t id = s.layers[1].id;
    s.layers[1].name = "renamed";
    std::swap(s.layers[0], s.layers[1]);
    Result<PropValue> v = readAddress(*resolveAddress("layers/" + std::to_string(id) + "/name", s, &lib), s, &lib);
    ASSERT_TRUE(v) << v.error();
    EXPECT_EQ(std::get<std::string>(*v), "renamed");
}

TEST(Address, OlderFilesGetLayerIdsInOrderAndNewOnesKeepTheirs) {
    Scene s = defaultScene();
    ASSERT_GE(s.layers.size(), 3u);
    std::string v3 = serializeScene(s);
    // The same file as a version 3 writer would have written it: no ids, no generator.
    Json j = Json::parse(v3);
    j["version"] = 3;
    for (Json& L : j["layers"]) {
        L.erase("id");
        L.erase("poisson");
    }
    Result<Scene> old = parseScene(j.dump(), "old.json");
    ASSERT_TRUE(old) << old.error();
    for (size_t i = 0; i < old->layers.size(); ++i) {
        EXPECT_EQ(old->layers[i].id, uint32_t(i + 1));
        EXPECT_EQ(old->layers[i].poisson, PoissonMode::Sweep) << "older layouts keep their generator";
    }
    // Written and read again, ids stay; a duplicate id is refused.
    s.layers[0].id = 40;
    s.layers[1].id = 7;
    Result<Scene> back = parseScene(serializeScene(s), "s.json");
    ASSERT_TRUE(back) << back.error();
    EXPECT_EQ(back->layers[0].id, 40u);
    EXPECT_EQ(back->layers[1].id, 7u);
    s.layers[2].id = 7;
    Result<Scene> dup = parseScene(serializeScene(s), "s.json");
    ASSERT_FALSE(dup);
    EXPECT_NE(dup.error().find("$.layers[2].id: duplicate id 7"), std::string::npos) << dup.error();
}

TEST(Edit, EveryKindHasAnInverseThatRestoresTheDocument) {
    Scene s = defaultScene();
    PresetLibrary lib = builtins();
    const std::string original = serializeScene(s);
    const uint32_t layer = s.layers[0].id;
    std::vector<Edit> edits = {
        setProperty(*parseAddress("sun/intensity"), 1.25f),
        setProperty(*parseAddress("deposit/coverage"), 0.8f),
        setProperty(*parseAddress("deposit/crevice"), std::monostate{}),  // unset something not set: no change
        setProperty(*parseAddress("deposit/preset"), std::string("moss")),
        setProperty(Address::layer(layer).with(Block::Deposit, "coverage"), 0.3f),
        setProperty(Address::layer(layer).with(Block::Variation, "hue"), 20.f),
        setProperty(Address::layer(layer).with("slope"), glm::vec2(3.f, 30.f)),
        setProperty(Address::layer(layer).with("name"), std::string("cliffs")),
        setProperty(Address::scattered(layer, 12).with("position"), glm::vec3(1.f, 2.f, 3.f)),  // makes a record
        setProperty(Address::scattered(layer, 12).with(Block::Deposit, "coverage"), 0.9f),
        setProperty(Address::scattered(layer, 30).with("deleted"), true),  // two more records
        setProperty(Address::scattered(layer, 45).with("scale"), glm::vec3(1.5f)),
        Edit{EraseOverride{layer, 30}, "Release"},  // the middle one: undo puts it back in its place
        addInstance(s, [] { Instance i; i.position = {1.f, 2.f, 3.f}; return i; }()),
        addLayer(s, [] { ScatterLayer l; l.name = "new"; return l; }()),
        Edit{MoveLayer{layer, 2}, "Move"},
        setProperty(*parseAddress("cameras/main/name"), std::string("hero")),
        setProperty(*parseAddress("presets/moss/coverage"), 0.1f),
        setProperty(*parseAddress("terrain/height"), 20.f),
    };
    std::vector<Edit> inverses;
    for (const Edit& e : edits) {
        const std::string before = serializeScene(s);
        Result<Edit> inv = applyEdit(s, &lib, e);
        ASSERT_TRUE(inv) << e.label << ": " << inv.error();
        inverses.push_back(*inv);
        // Its inverse restores the document exactly; redoing it gives the same as the first time.
        const std::string after = serializeScene(s);
        Result<Edit> redo = applyEdit(s, &lib, *inv);
        ASSERT_TRUE(redo) << redo.error();
        EXPECT_EQ(serializeScene(s), before) << e.label;
        ASSERT_TRUE(applyEdit(s, &lib, *redo));
        EXPECT_EQ(serializeScene(s), after) << e.label;
    }
    EXPECT_FLOAT_EQ(lib.find("moss")->params.coverage, 0.1f);
    EXPECT_EQ(s.cameras[0].name, "hero");
    for (auto it = inverses.rbegin(); it != inverses.rend(); ++it) ASSERT_TRUE(applyEdit(s, &lib, *it));
    EXPECT_EQ(serializeScene(s), original);
    EXPECT_FLOAT_EQ(lib.find("moss")->params.coverage, builtins().find("moss")->params.coverage);
}

TEST(Edit, BadEditsAreRefusedAndChangeNothing) {
    Scene s = defaultScene();
    PresetLibrary lib = builtins();
    const std::string original = serializeScene(s);
    const uint32_t layer = s.layers[0].id;
    struct Case {
        Edit edit;
        const char* message;
    };
    const Case cases[] = {
        {setProperty(*parseAddress("deposit/coverage"), 1.5f), "deposit/coverage: value 1.5 is outside the allowed range [0, 1]"},
        {setProperty(*parseAddress("sun/direction"), glm::vec3(0.f)), "sun/direction: direction must not be the zero vector"},
        {setProperty(*parseAddress("deposit/preset"), std::string("slush")), "deposit/preset: unknown preset \"slush\""},
        {setProperty(*parseAddress("sun/intensity"), std::string("bright")), "sun/intensity: expected a number"},
        {setProperty(Address::layer(layer).with("name"), std::string(s.layers[1].name)), "a layer named"},
        {setProperty(Address::layer(layer).with("slope"), glm::vec2(40.f, 10.f)), "minimum is above maximum"},
        {setProperty(*parseAddress("cameras/main/near"), 900.f), "far must be greater than near"},
        {Edit{EraseInstance{77}, ""}, "instances/77: no instance with id 77"},
        {Edit{EraseOverride{layer, 99999}, ""}, "the instance has no override record"},
        // A batch that fails half-way leaves nothing of its first half.
        {batch({setProperty(*parseAddress("sun/intensity"), 2.f), setProperty(*parseAddress("deposit/coverage"), 7.f)}, "Both"), "deposit/coverage"},
    };
    for (const Case& c : cases) {
        Result<Edit> r = applyEdit(s, &lib, c.edit);
        ASSERT_FALSE(r) << c.message;
        EXPECT_NE(r.error().find(c.message), std::string::npos) << r.error();
        EXPECT_EQ(serializeScene(s), original) << c.message;
    }
}

TEST(History, UndoRedoAndASliderDragIsOneStep) {
    Scene s = defaultScene();
    PresetLibrary lib = builtins();
    History h;
    auto apply = [&](const Edit& e) { return applyEdit(s, &lib, e); };
    auto push = [&](const Edit& e, bool merge) {
        Result<Edit> inv = apply(e);
        ASSERT_TRUE(inv) << inv.error();
        h.push(e, *inv, merge);
    };
    const std::string original = serializeScene(s);
    const float sun = s.sun.intensity;
    const Address cov = *parseAddress("deposit/coverage");
    for (float v = 0.1f; v < 0.95f; v += 0.1f) push(setProperty(cov, v), true);  // one drag
    h.seal();
    push(setProperty(*parseAddress("sun/intensity"), 4.f), false);
    push(setProperty(cov, 0.2f), true);  // a new drag after the seal: its own step
    EXPECT_EQ(h.undoSteps().size(), 3u);
    ASSERT_TRUE(h.undo(apply));
    ASSERT_TRUE(h.undo(apply));
    EXPECT_FLOAT_EQ(s.sun.intensity, sun);
    EXPECT_NEAR(s.deposit.values.coverage, 0.9f, 1e-5f);
    ASSERT_TRUE(h.undo(apply));  // the whole first drag
    EXPECT_EQ(serializeScene(s), original);
    EXPECT_FALSE(h.canUndo());
    ASSERT_TRUE(h.redo(apply));
    EXPECT_NEAR(s.deposit.values.coverage, 0.9f, 1e-5f);
    // A new edit after an undo drops the redo steps.
    push(setProperty(*parseAddress("sky/intensity"), 1.f), false);
    EXPECT_FALSE(h.canRedo());
}
