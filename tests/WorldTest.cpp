// The world: the incremental instance table against one built from scratch after every edit of a
// long random sequence, undo of all of it to the byte, what each edit marks changed, and the asset
// cache reloading nothing an edit did not change.
#include <gtest/gtest.h>

#include "RandomEdits.h"
#include "core/Json.h"
#include "world/World.h"

using namespace scree;
using namespace scree::test;

namespace {
const std::string kDefault = std::string(SCREE_CONTENT_DIR) + "/scenes/default.json";

std::unique_ptr<World> quickWorld(bool animated = true) {
    Result<Scene> s = loadScene(kDefault);
    EXPECT_TRUE(s) << s.error();
    Result<std::unique_ptr<World>> w = World::create(animated ? quickLevel(*s) : stillLevel(*s));
    EXPECT_TRUE(w) << w.error();
    return w ? std::move(*w) : nullptr;
}

// Which rows a change marks, over its row ranges.
size_t rowsMarked(const WorldChanges& c) {
    size_t n = 0;
    for (const auto& r : c.rows) n += r.end - r.begin;
    return n;
}
}  // namespace

TEST(World, TwoThousandRandomEditsKeepTheTableEqualToOneBuiltFromScratchAndUndoToTheByte) {
    std::unique_ptr<World> w = quickWorld();
    ASSERT_TRUE(w);
    const std::string original = documentText(*w);
    RandomEdits gen(2026);
    History history;
    auto apply = [&](const Edit& e) { return w->apply(e); };
    int applied = 0, refused = 0;
    for (int i = 0; i < 2000; ++i) {
        const Edit e = gen.next(*w);
        const std::string before = i % 50 == 0 ? documentText(*w) : std::string();
        Result<Edit> inv = w->apply(e);
        if (!inv) {
            ++refused;  // a refused edit changes nothing
            if (!before.empty()) { ASSERT_EQ(documentText(*w), before) << inv.error(); }
            continue;
        }
        ++applied;
        history.push(e, *inv, false);
        ASSERT_TRUE(w->table() == w->rebuiltTable()) << "after edit " << i << " (" << e.label << ")";
    }
    EXPECT_GT(applied, 1800) << refused << " refused";
    const std::string edited = documentText(*w);
    EXPECT_NE(edited, original);
    // Undo everything: the document is the original, byte for byte, and so is the table.
    int undone = 0;
    while (history.canUndo()) {
        ASSERT_TRUE(history.undo(apply));
        if (++undone % 97 == 0) { ASSERT_TRUE(w->table() == w->rebuiltTable()) << "after " << undone << " undos"; }
    }
    EXPECT_EQ(documentText(*w), original);
    ASSERT_TRUE(w->table() == w->rebuiltTable());
    Result<std::unique_ptr<World>> fresh = World::create(w->scene());
    ASSERT_TRUE(fresh) << fresh.error();
    EXPECT_TRUE(w->table() == (*fresh)->table()) << "the same table as a world loaded from the original";
    // Redo everything: the document before the undo, byte for byte.
    while (history.canRedo()) ASSERT_TRUE(history.redo(apply));
    EXPECT_EQ(documentText(*w), edited);
    ASSERT_TRUE(w->table() == w->rebuiltTable());
}

TEST(World, AnEditMarksOnlyTheRowsItChanges) {
    std::unique_ptr<World> w = quickWorld(false);
    ASSERT_TRUE(w);
    const InstanceTable& t = w->table();
    const uint32_t layer = w->scene().layers[1].id;
    const size_t b = t.layerBegin[1], e = t.layerBegin[2];
    ASSERT_GT(e - b, 10u);
    const Address rock = w->addressOf(b + 3);
    ASSERT_TRUE(w->apply(setProperty(rock.with(Block::Deposit, "coverage"), 0.25f)));  // makes the override record
    uint64_t rev = w->revision();
    // One instance's coverage: its row, the coverage column.
    ASSERT_TRUE(w->apply(setProperty(rock.with(Block::Deposit, "coverage"), 0.75f)));
    WorldChanges c = w->changesSince(rev);
    EXPECT_EQ(rowsMarked(c), 1u);
    EXPECT_FALSE(c.rowsMoved);
    ASSERT_EQ(c.rows.size(), 1u);
    EXPECT_EQ(c.rows[0].begin, b + 3);
    EXPECT_EQ(c.rows[0].fields & rowfield::kDeposit, 1ull << depositProperties().indexOf("coverage"));
    EXPECT_FLOAT_EQ(t.deposit[b + 3].coverage, 0.75f);
    EXPECT_EQ(w->stats().rowsResolved, 1u);
    // One layer's coverage: its rows.
    rev = w->revision();
    ASSERT_TRUE(w->apply(setProperty(Address::layer(layer).with(Block::Deposit, "coverage"), 0.4f)));
    c = w->changesSince(rev);
    EXPECT_EQ(rowsMarked(c), e - b);
    EXPECT_EQ(c.rows[0].begin, b);
    EXPECT_EQ(w->stats().layersPlaced, 0u);
    // The sun, the sky, a camera: no rows at all.
    rev = w->revision();
    ASSERT_TRUE(w->apply(setProperty(*parseAddress("sun/direction"), glm::vec3(0.3f, 0.9f, 0.1f))));
    ASSERT_TRUE(w->apply(setProperty(*parseAddress("sky/intensity"), 0.9f)));
    c = w->changesSince(rev);
    EXPECT_EQ(rowsMarked(c), 0u);
    EXPECT_FALSE(c.rowsMoved);
    EXPECT_TRUE(c.sun);
    EXPECT_TRUE(c.sky);
    // A rule: that layer is re-thinned (and the later ones only if their overlap changed).
    rev = w->revision();
    ASSERT_TRUE(w->apply(setProperty(Address::layer(layer).with("slope"), glm::vec2(0.f, 12.f))));
    c = w->changesSince(rev);
    EXPECT_TRUE(c.rowsMoved);
    EXPECT_EQ(c.movedFrom, b) << "rows before the layer are untouched";
    EXPECT_GE(w->stats().layersPlaced, 1u);
    EXPECT_TRUE(w->table() == w->rebuiltTable());
    // A scene-wide parameter: every row.
    rev = w->revision();
    ASSERT_TRUE(w->apply(setProperty(*parseAddress("deposit/shadow_width"), 0.3f)));
    c = w->changesSince(rev);
    EXPECT_EQ(rowsMarked(c), t.size());
    // A consumer far behind is told to take everything.
    EXPECT_TRUE(w->changesSince(0).everything);
}

TEST(World, AnEditThatDoesNotChangeAnAssetsInputsNeverReloadsIt) {
    std::unique_ptr<World> w = quickWorld();
    ASSERT_TRUE(w);
    const AssetCache::Stats before = w->cache().stats();
    const RockAsset* rock = &w->rock();
    const Heightfield* terrain = w->terrain();
    for (const char* a : {"sun/intensity", "layers/1/deposit/coverage", "deposit/coverage", "sky/intensity"})
        ASSERT_TRUE(w->apply(setProperty(*parseAddress(a), 0.5f))) << a;
    ASSERT_TRUE(w->apply(setProperty(*parseAddress("layers/1/slope"), glm::vec2(0.f, 20.f))));
    const AssetCache::Stats& after = w->cache().stats();
    EXPECT_EQ(after.rockBuilds, before.rockBuilds);
    EXPECT_EQ(after.terrainBuilds, before.terrainBuilds);
    EXPECT_EQ(after.imageLoads, before.imageLoads);
    EXPECT_EQ(after.materialBuilds, before.materialBuilds);
    EXPECT_EQ(&w->rock(), rock);
    EXPECT_EQ(w->terrain(), terrain);
    // The terrain's height is an input of the terrain: built again, once; undone, the first one
    // comes back from the cache.
    Result<Edit> undo = w->apply(setProperty(*parseAddress("terrain/height"), 9.f));
    ASSERT_TRUE(undo) << undo.error();
    EXPECT_EQ(w->cache().stats().terrainBuilds, before.terrainBuilds + 1);
    EXPECT_NE(w->terrain(), terrain);
    ASSERT_TRUE(w->apply(*undo));
    EXPECT_EQ(w->cache().stats().terrainBuilds, before.terrainBuilds + 1);
    EXPECT_EQ(w->terrain(), terrain);
    EXPECT_EQ(w->cache().stats().rockBuilds, before.rockBuilds);
    // The mesh's level is an input of the rock.
    ASSERT_TRUE(w->apply(setProperty(*parseAddress("asset/subdivision"), 1)));
    EXPECT_EQ(w->cache().stats().rockBuilds, before.rockBuilds + 1);
    EXPECT_EQ(w->rock().subdivisionLods, 2);  // levels 1 and 0, then the simplified ones, each coarser
    ASSERT_GT(w->rock().lods.size(), 2u);
    for (size_t l = 1; l < w->rock().lods.size(); ++l) EXPECT_LT(w->rock().lods[l].triangleCount(), w->rock().lods[l - 1].triangleCount());
    EXPECT_EQ(w->rock().lodErrors.size(), w->rock().lods.size());
    EXPECT_TRUE(w->table() == w->rebuiltTable());
}

TEST(World, AddressesOfRowsAndRowsOfAddresses) {
    std::unique_ptr<World> w = quickWorld();
    ASSERT_TRUE(w);
    const InstanceTable& t = w->table();
    for (size_t row : {t.layerBegin[0], t.layerBegin[1] + 2, t.terrainRow()}) {
        const Address a = w->addressOf(row);
        EXPECT_EQ(w->rowOf(a), long(row)) << a.str();
        EXPECT_TRUE(w->resolve(a.str())) << a.str();
    }
    EXPECT_EQ(w->addressOf(t.terrainRow()).str(), "terrain");
    // A candidate the layer does not have is an error naming it; one the rules rejected is not
    // drawn, but it can be overridden (pinned) all the same.
    Result<Address> far = w->resolve("layers/1/instances/99999999");
    ASSERT_FALSE(far);
    EXPECT_NE(far.error().find("has no candidate 99999999"), std::string::npos) << far.error();
}

// The editor's edits at the engine's level (built without editor/, so they run under the
// sanitizers too): a painted override places a candidate the density refused and the layer's
// rules still decide; a painted rock with the rules off ignores them; a whole timeline set and
// undone; a preset inserted, given to a layer, refused deletion while used, erased; every step
// checked against a table built from scratch, and undone to the byte.
TEST(World, PaintedRocksTimelinesAndPresetEditsMatchARebuildAndUndoToTheByte) {
    std::unique_ptr<World> w = quickWorld(false);
    ASSERT_TRUE(w);
    const std::string original = documentText(*w);
    std::vector<Edit> undo;
    auto apply = [&](const Edit& e) {
        Result<Edit> inv = w->apply(e);
        EXPECT_TRUE(inv) << (inv ? "" : inv.error());
        if (inv) undo.push_back(*inv);
        EXPECT_EQ(w->table(), w->rebuiltTable());
        return bool(inv);
    };
    // A candidate of layer 3 the density refused, on ground its rules allow, clear of others.
    const int li = w->scene().layerIndex(3);
    const ScatterLayer& L = w->scene().layers[size_t(li)];
    const std::vector<glm::vec2>& cand = *w->candidatesOf(size_t(li));
    const double per100 = double(cand.size()) / (double(w->terrain()->size()) * w->terrain()->size()) * 100.0;
    uint32_t pick = UINT32_MAX;
    for (uint32_t k = 0; k < cand.size() && pick == UINT32_MAX; ++k) {
        if (candidateAcceptance(L, k) < L.density / per100) continue;  // the density places it already
        const glm::vec2 p = cand[k];
        const float slope = glm::degrees(std::acos(w->terrain()->normal(p.x, p.y).y));
        if (slope > L.slope.y - 2.f) continue;
        const float r = candidateFootprint(L, k, w->rock().radius);
        bool clear = true;
        const size_t e = w->scatter().layerBegin[size_t(li) + 1];
        for (size_t i = 0; i < e && clear; ++i)
            clear = glm::length(glm::vec2(w->scatter().footprints[i].x, w->scatter().footprints[i].y) - p) >= w->scatter().footprints[i].z + r;
        if (clear) pick = k;
    }
    ASSERT_NE(pick, UINT32_MAX);
    const size_t before = w->scatter().stats[size_t(li)].placed;
    InstanceOverride rec;
    rec.id = pick;
    rec.painted = true;
    ASSERT_TRUE(apply(Edit{InsertOverride{3, rec, L.overrides.size()}, "paint"}));
    EXPECT_EQ(w->scatter().stats[size_t(li)].placed, before + 1);
    EXPECT_EQ(w->scatter().stats[size_t(li)].painted, 1u);
    EXPECT_GE(w->rowOf(Address::scattered(3, pick)), 0);
    // Saved and read back, it is still painted.
    Result<Scene> back = parseScene(serializeScene(w->scene()), w->scene().path);
    ASSERT_TRUE(back) << back.error();
    ASSERT_TRUE(back->layers[size_t(li)].findOverride(pick));
    EXPECT_TRUE(back->layers[size_t(li)].findOverride(pick)->painted);
    // On a slope the layer refuses, painting places nothing unless the rules are off.
    uint32_t steep = UINT32_MAX;
    for (uint32_t k = 0; k < cand.size() && steep == UINT32_MAX; ++k) {
        const glm::vec2 p = cand[k];
        if (glm::degrees(std::acos(w->terrain()->normal(p.x, p.y).y)) > L.slope.y + 5.f && !w->scene().layers[size_t(li)].findOverride(k)) steep = k;
    }
    ASSERT_NE(steep, UINT32_MAX);
    rec.id = steep;
    ASSERT_TRUE(apply(Edit{InsertOverride{3, rec, w->scene().layers[size_t(li)].overrides.size()}, "paint"}));
    EXPECT_LT(w->rowOf(Address::scattered(3, steep)), 0) << "the slope rule still holds for a painted rock";
    ASSERT_TRUE(apply(setProperty(Address::scattered(3, steep).with("ignore_rules"), true)));
    EXPECT_GE(w->rowOf(Address::scattered(3, steep)), 0) << "ignore_rules places it";
    // A timeline set as a whole; what the reader refuses is refused.
    Timeline t;
    Track tr;
    tr.target = "layers/3/deposit/coverage";
    Key k0, k1;
    k0.time = 0.f, k0.value = 0.f;
    k1.time = 4.f, k1.value = 1.f;
    tr.keys = {k0, k1};
    tr.spread.field = SpreadField::Altitude;
    tr.spread.duration = 1.f;
    t.tracks.push_back(tr);
    ASSERT_TRUE(apply(Edit{SetTimeline{t}, "keys"}));
    w->evaluate(2.f);
    EXPECT_EQ(w->table(), w->rebuiltTable());
    EXPECT_EQ(w->spreadOffsets(3).size(), w->scatter().stats[size_t(li)].placed);
    Timeline bad = t;
    bad.tracks[0].keys[1].time = 0.f;  // a duplicate time
    EXPECT_FALSE(w->apply(Edit{SetTimeline{bad}, "bad"}));
    // A preset: inserted, given to the layer, refused deletion while used.
    DepositPreset p = *w->presets().find("snow");
    p.name = "ice";
    p.origin = PresetOrigin::User;
    p.params.depositColor = glm::vec3(0.7f, 0.85f, 1.f);
    ASSERT_TRUE(apply(Edit{InsertPreset{p, w->presets().size()}, "preset"}));
    ASSERT_TRUE(apply(setProperty(Address::layer(3).with(Block::Deposit, "preset"), std::string("ice"))));
    EXPECT_EQ(w->table().preset[w->table().layerBegin[size_t(li)]], w->presets().indexOf("ice"));
    Result<Edit> refused = w->apply(Edit{ErasePreset{"ice"}, "erase"});
    ASSERT_FALSE(refused);
    EXPECT_NE(refused.error().find("layers/3/deposit/preset"), std::string::npos) << refused.error();
    EXPECT_FALSE(w->apply(Edit{ErasePreset{"snow"}, "erase"})) << "a built-in cannot be deleted";
    // Undo everything: the document as it was, the table as built from scratch.
    for (auto it = undo.rbegin(); it != undo.rend(); ++it) {
        Result<Edit> r = w->apply(*it);
        ASSERT_TRUE(r) << r.error();
    }
    EXPECT_EQ(documentText(*w), original);
    EXPECT_EQ(w->table(), w->rebuiltTable());
    EXPECT_FALSE(w->presets().find("ice"));
}
