// Several assets per level: the scene format (assets[], a layer's and a placed instance's asset,
// version 1-6 files), the edits that add, remove, rename and assign them, and the world that
// places and draws each layer with its own mesh.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "RandomEdits.h"
#include "scene/Edit.h"
#include "scene/Scene.h"
#include "world/World.h"

using namespace scree;
using namespace scree::test;
namespace fs = std::filesystem;

namespace {
const std::string kDefaultScenePath = std::string(SCREE_CONTENT_DIR) + "/scenes/default.json";

// A flat box (a slab) with one UV chart per side, as a second asset: w x h x d metres.
std::string writeBox(const std::string& name, float w, float h, float d) {
    const fs::path p = fs::path(testing::TempDir()) / name;
    std::ofstream f(p);
    const float x = w / 2, y = h / 2, z = d / 2;
    f << "v " << -x << " " << -y << " " << z << "\nv " << x << " " << -y << " " << z << "\nv " << x << " " << y << " " << z << "\nv " << -x
      << " " << y << " " << z << "\n";
    f << "v " << -x << " " << -y << " " << -z << "\nv " << x << " " << -y << " " << -z << "\nv " << x << " " << y << " " << -z << "\nv " << -x
      << " " << y << " " << -z << "\n";
    f << "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n";
    f << "f 1/1 2/2 3/3 4/4\nf 6/1 5/2 8/3 7/4\nf 5/1 1/2 4/3 8/4\nf 2/1 6/2 7/3 3/4\nf 4/1 3/2 7/3 8/4\nf 5/1 6/2 2/3 1/4\n";
    return p.string();
}

Scene twoAssetLevel() {
    Result<Scene> s = loadScene(kDefaultScenePath);
    EXPECT_TRUE(s) << s.error();
    Scene scene = quickLevel(*s);
    AssetDesc slab = scene.assets.front();
    slab.name = "plate";
    slab.mesh = writeBox("plate.obj", 3.f, 0.4f, 2.f);
    slab.subdivision = 2;
    scene.assets.push_back(slab);
    Instance placed;
    placed.id = scene.nextInstanceId();
    placed.position = {2.f, 0.5f, -3.f};
    placed.anchor = Anchor::Terrain;
    scene.instances.insert(scene.instances.begin(), placed);
    return scene;
}
}  // namespace

TEST(Assets, AVersionSixSceneWithOneAssetBlockLoadsAsItsOnlyAsset) {
    Result<Scene> s = parseScene(R"({"format": "scree-scene", "version": 6, "terrain": {"size": 16, "resolution": 33},
        "asset": {"name": "stone", "mesh": "r.obj", "textures": {"diffuse": "d.png", "specular": "s.png", "normal": "n.png",
                  "cavity": "c.png", "detail_diffuse": "dd.png", "detail_normal": "dn.png"}},
        "layers": [{"name": "a", "asset": "stone", "spacing": 1}]})",
                                 "/x/old.json");
    ASSERT_TRUE(s) << s.error();
    ASSERT_EQ(s->assets.size(), 1u);
    EXPECT_EQ(s->assets[0].name, "stone");
    EXPECT_EQ(s->assets[0].mesh, "r.obj");
    // Written back, it is a version 7 list that reads the same.
    const std::string text = serializeScene(*s);
    EXPECT_NE(text.find("\"assets\": ["), std::string::npos);
    Result<Scene> back = parseScene(text, "/x/old.json");
    ASSERT_TRUE(back) << back.error();
    EXPECT_TRUE(back->assets == s->assets);
    // The address scripts used before: asset/... names the first asset.
    Result<Address> a = resolveAddress("asset/subdivision", *s, nullptr);
    ASSERT_TRUE(a) << a.error();
    EXPECT_EQ(a->name, "stone");
}

TEST(Assets, BadAssetListsAreRefusedWithTheirPath) {
    const std::string tex = R"("textures": {"diffuse": "d.png", "specular": "s.png", "normal": "n.png", "cavity": "c.png", "detail_diffuse": "dd.png", "detail_normal": "dn.png"})";
    const std::string a = R"({"name": "a", "mesh": "a.obj", )" + tex + "}";
    const std::string b = R"({"name": "b", "mesh": "b.glb", )" + tex + "}";
    struct Case {
        std::string body, error;
    } cases[] = {
        {R"("assets": [])", "$.assets: needs at least one asset"},
        {R"("assets": [)" + a + "," + a + "]", "$.assets[1].name: duplicate asset name \"a\""},
        {R"("assets": [)" + a + R"(], "asset": )" + b, "both \"asset\" and \"assets\""},
        {R"("assets": [{"name": "x/y", "mesh": "a.obj", )" + tex + "}]", "$.assets[0].name: an asset's name must be non-empty, without '/'"},
        {R"("assets": [)" + a + "," + b + R"(], "instances": [{"id": 1, "position": [0, 0, 0], "asset": "c"}])", "$.instances[0].asset: no asset named \"c\""},
        {R"("assets": [)" + a + R"(], "terrain": {"size": 16, "resolution": 33}, "layers": [{"name": "l", "asset": "b", "spacing": 1}])",
         "$.layers[0].asset: no asset named \"b\""},
    };
    for (const Case& c : cases) {
        Result<Scene> s = parseScene(R"({"format": "scree-scene", "version": 7, )" + c.body + "}", "/x/bad.json");
        ASSERT_FALSE(s) << c.body;
        EXPECT_NE(s.error().find(c.error), std::string::npos) << s.error();
        EXPECT_EQ(s.error().find('\n'), std::string::npos) << "one line: " << s.error();
    }
}

TEST(Assets, AddRemoveRenameAndAssignAreEditsWithExactInverses) {
    Scene s = twoAssetLevel();
    s.assets.pop_back();
    const std::string before = serializeScene(s);
    AssetDesc d = s.assets.front();
    d.name = s.assets.front().name;  // taken: gets a unique one
    const size_t count = s.assets.size();
    Result<Edit> undoAdd = applyEdit(s, nullptr, addAsset(s, d));
    ASSERT_TRUE(undoAdd) << undoAdd.error();
    ASSERT_EQ(s.assets.size(), count + 1);
    const std::string added = s.assets.back().name;
    EXPECT_EQ(added, s.assets[0].name + " 2");
    // Assign it to a layer; now it cannot go or be renamed.
    const uint32_t layer = s.layers.front().id;
    Result<Edit> undoAssign = applyEdit(s, nullptr, setProperty(Address::layer(layer).with(Block::None, "asset"), added));
    ASSERT_TRUE(undoAssign) << undoAssign.error();
    Result<Edit> erase = applyEdit(s, nullptr, Edit{EraseAsset{added}, "Remove"});
    ASSERT_FALSE(erase);
    EXPECT_NE(erase.error().find("layer " + s.layers.front().name + " uses it"), std::string::npos) << erase.error();
    Address named = Address::of(ObjectKind::Asset);
    named.name = added;
    EXPECT_FALSE(applyEdit(s, nullptr, setProperty(named.with(Block::None, "name"), std::string("other"))));
    // A layer cannot name an asset that is not there.
    EXPECT_FALSE(applyEdit(s, nullptr, setProperty(Address::layer(layer).with(Block::None, "asset"), std::string("nothing"))));
    // Unassigned, it can be renamed (the inverse names it by its new name) and removed.
    ASSERT_TRUE(applyEdit(s, nullptr, *undoAssign));
    Result<Edit> undoRename = applyEdit(s, nullptr, setProperty(named.with(Block::None, "name"), std::string("flagstone")));
    ASSERT_TRUE(undoRename) << undoRename.error();
    EXPECT_EQ(s.assets.back().name, "flagstone");
    ASSERT_TRUE(applyEdit(s, nullptr, *undoRename));
    Result<Edit> undoErase = applyEdit(s, nullptr, Edit{EraseAsset{added}, "Remove"});
    ASSERT_TRUE(undoErase) << undoErase.error();
    EXPECT_EQ(s.assets.size(), count);
    EXPECT_EQ(serializeScene(s), before);
    ASSERT_TRUE(applyEdit(s, nullptr, *undoErase));  // back again, where it was
    EXPECT_EQ(s.assets.back().name, added);
    ASSERT_TRUE(applyEdit(s, nullptr, *undoAdd));
    EXPECT_EQ(serializeScene(s), before);
    // The only asset stays.
    Scene one = s;
    one.assets.resize(1);
    one.layers.clear();
    one.instances.clear();
    EXPECT_FALSE(applyEdit(one, nullptr, Edit{EraseAsset{one.assets.front().name}, "Remove"}));
}

TEST(Assets, EachLayerIsPlacedAndDrawnWithItsOwnAsset) {
    Result<std::unique_ptr<World>> made = World::create(twoAssetLevel());
    ASSERT_TRUE(made) << made.error();
    World& w = **made;
    const size_t plate = w.assetCount() - 1;
    ASSERT_EQ(w.assetCount(), w.scene().assets.size());
    EXPECT_NE(w.rock(0).radius, w.rock(plate).radius);
    const Scene& s = w.scene();
    const size_t li = 0;
    const uint32_t layer = s.layers[li].id;
    for (size_t r = w.table().layerBegin[li]; r < w.table().layerBegin[li + 1]; ++r) ASSERT_EQ(w.table().asset[r], 0u);
    // The layer takes the plate: its rows draw asset 1, their footprints are the plate's.
    ASSERT_TRUE(w.apply(setProperty(Address::layer(layer).with(Block::None, "asset"), std::string("plate"))));
    const size_t b = w.table().layerBegin[li], e = w.table().layerBegin[li + 1];
    ASSERT_LT(b, e);
    for (size_t r = b; r < e; ++r) {
        ASSERT_EQ(w.table().asset[r], plate) << r;
        EXPECT_EQ(&w.rockOfRow(r), &w.rock(plate));
    }
    const ScatterResult& sc = w.scatter();
    for (size_t k = sc.layerBegin[li]; k < sc.layerBegin[li + 1]; ++k) {
        const float r = candidateFootprint(s.layers[li], sc.instances[k].id, w.rock(plate).radius);
        ASSERT_FLOAT_EQ(sc.footprints[k].z, r) << k;
    }
    EXPECT_TRUE(w.table() == w.rebuiltTable());
    // A placed instance takes it too (its row only).
    ASSERT_FALSE(s.instances.empty());
    const uint32_t id = s.instances.front().id;
    ASSERT_TRUE(w.apply(setProperty(Address::instance(id).with(Block::None, "asset"), std::string("plate"))));
    EXPECT_EQ(w.table().asset[0], plate);
    EXPECT_TRUE(w.table() == w.rebuiltTable());
    ASSERT_TRUE(w.apply(setProperty(Address::instance(id).with(Block::None, "asset"), std::string())));
    EXPECT_EQ(w.table().asset[0], 0u);
    // Removing a used asset is refused, and the world is as it was.
    const std::string text = serializeScene(w.scene());
    EXPECT_FALSE(w.apply(Edit{EraseAsset{"plate"}, "Remove"}));
    EXPECT_EQ(serializeScene(w.scene()), text);
}
