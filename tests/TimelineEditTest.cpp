// The timeline a key at a time (scene/Edit.h: InsertKey, EraseKey, SetKey, SetSpread, the tracks):
// each edit has its inverse and names its key by id; a broken track refuses the whole edit; the
// world re-resolves only the rows of the track an edit touches, uploads only their fields, and
// copies no document on an animated level. Spread offsets against their documented formulas, by
// value. The object kinds' descriptors and the one deposit resolution, at the playhead.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <functional>

#include "RandomEdits.h"
#include "anim/Curve.h"
#include "asset/Image.h"
#include "core/Rng.h"
#include "scene/DepositResolution.h"
#include "scene/Scene.h"
#include "world/World.h"

using namespace scree;
using namespace scree::test;

namespace {
const std::string kDefault = std::string(SCREE_CONTENT_DIR) + "/scenes/default.json";
const std::string kStones = "layers/3/deposit/coverage";

std::unique_ptr<World> level(float time) {
    Result<Scene> s = loadScene(kDefault);
    EXPECT_TRUE(s) << s.error();
    Scene q = quickLevel(*s);
    q.timeline.time = time;
    Result<std::unique_ptr<World>> w = World::create(std::move(q));
    EXPECT_TRUE(w) << w.error();
    return w ? std::move(*w) : nullptr;
}
const Track& track(const World& w, const std::string& target) { return *findTrack(w.scene().timeline, target); }
Key keyAt(float t, float v) {
    Key k;
    k.time = t;
    k.value = v;
    return k;
}
size_t rowsMarked(const WorldChanges& c) {
    size_t n = 0;
    for (const auto& r : c.rows) n += r.end - r.begin;
    return n;
}
}  // namespace

TEST(KeyEdits, EachHasItsInverseAndNamesItsKeyById) {
    std::unique_ptr<World> w = level(3.f);
    ASSERT_TRUE(w);
    const std::string original = documentText(*w);
    // The reader numbers a file's keys 1, 2, ...
    ASSERT_EQ(track(*w, kStones).keys.size(), 2u);
    EXPECT_EQ(track(*w, kStones).keys[0].id, 1u);
    EXPECT_EQ(track(*w, kStones).keys[1].id, 2u);
    // Insert: the next free id, in time order (between the two keys).
    Result<Edit> ins = w->apply(Edit{InsertKey{kStones, keyAt(3.f, 0.25f)}, "Key"});
    ASSERT_TRUE(ins) << ins.error();
    ASSERT_EQ(track(*w, kStones).keys.size(), 3u);
    EXPECT_EQ(track(*w, kStones).keys[1].id, 3u);
    EXPECT_EQ(std::get<float>(track(*w, kStones).keys[1].value), 0.25f);
    ASSERT_TRUE(std::holds_alternative<EraseKey>(ins->op));
    EXPECT_EQ(std::get<EraseKey>(ins->op).key, 3u);
    // Set: moved past the last key, it is re-sorted and keeps its id.
    Key moved = track(*w, kStones).keys[1];
    moved.time = 5.f;
    Result<Edit> set = w->apply(Edit{SetKey{kStones, 3, moved}, "Move"});
    ASSERT_TRUE(set) << set.error();
    EXPECT_EQ(track(*w, kStones).keys.back().id, 3u);
    EXPECT_EQ(track(*w, kStones).keys.back().time, 5.f);
    // Undone in reverse: the document as it was, byte for byte, and the table from scratch.
    ASSERT_TRUE(w->apply(*set));
    ASSERT_TRUE(w->apply(*ins));
    EXPECT_EQ(documentText(*w), original);
    EXPECT_TRUE(w->table() == w->rebuiltTable());
    // Erasing every key takes the track, spread and all; the inverse brings it back whole.
    Result<Edit> e1 = w->apply(Edit{EraseKey{kStones, 1}, "Delete"});
    ASSERT_TRUE(e1);
    Result<Edit> e2 = w->apply(Edit{EraseKey{kStones, 2}, "Delete"});
    ASSERT_TRUE(e2);
    EXPECT_EQ(findTrack(w->scene().timeline, kStones), nullptr);
    ASSERT_TRUE(std::holds_alternative<InsertTrack>(e2->op));
    EXPECT_EQ(std::get<InsertTrack>(e2->op).track.spread.field, SpreadField::Altitude);
    ASSERT_TRUE(w->apply(*e2));
    ASSERT_TRUE(w->apply(*e1));
    EXPECT_EQ(documentText(*w), original);
    EXPECT_TRUE(w->table() == w->rebuiltTable());
    // A spread set, and back.
    Spread sp = track(*w, kStones).spread;
    sp.field = SpreadField::Random;
    Result<Edit> ss = w->apply(Edit{SetSpread{kStones, sp}, "Spread"});
    ASSERT_TRUE(ss);
    EXPECT_TRUE(w->table() == w->rebuiltTable());
    ASSERT_TRUE(w->apply(*ss));
    EXPECT_EQ(documentText(*w), original);
}

TEST(KeyEdits, ABrokenTrackRefusesTheWholeEditAndABatchMayPassKeysOverEachOther) {
    std::unique_ptr<World> w = level(3.f);
    ASSERT_TRUE(w);
    const std::string original = documentText(*w);
    // Two keys at one time: refused, nothing changed, the message names the track.
    Key k = track(*w, kStones).keys[1];
    k.time = track(*w, kStones).keys[0].time;
    Result<Edit> r = w->apply(Edit{SetKey{kStones, k.id, k}, "Move"});
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().find(kStones), std::string::npos) << r.error();
    EXPECT_NE(r.error().find("two keys"), std::string::npos) << r.error();
    EXPECT_EQ(documentText(*w), original);
    // A value of the wrong type or range, an unknown key: refused.
    Key bad = track(*w, kStones).keys[0];
    bad.value = 3.f;  // coverage is within [0, 1]
    EXPECT_FALSE(w->apply(Edit{SetKey{kStones, bad.id, bad}, "Value"}));
    EXPECT_FALSE(w->apply(Edit{EraseKey{kStones, 99}, "Delete"}));
    EXPECT_FALSE(w->apply(Edit{InsertKey{"layers/3/spacing", keyAt(1.f, 2.f)}, "Key"}));  // not animatable
    EXPECT_EQ(documentText(*w), original);
    // Both keys moved by the spacing between them: the first lands on the second's old time
    // mid-batch; the batch is checked once applied, and it holds.
    const std::vector<Key> keys = track(*w, kStones).keys;
    const float d = keys[1].time - keys[0].time;
    Key a = keys[0], b = keys[1];
    a.time += d, b.time += d;
    Result<Edit> both = w->apply(batch({Edit{SetKey{kStones, a.id, a}, "Move"}, Edit{SetKey{kStones, b.id, b}, "Move"}}, "Move keys"));
    ASSERT_TRUE(both) << both.error();
    EXPECT_EQ(track(*w, kStones).keys[0].time, keys[1].time);
    ASSERT_TRUE(w->apply(*both));
    EXPECT_EQ(documentText(*w), original);
}

TEST(KeyEdits, AKeyDragOverAnotherKeyIsOneUndoStepThatGivesItBack) {
    std::unique_ptr<World> w = level(3.f);
    ASSERT_TRUE(w);
    const std::string original = documentText(*w);
    History h;
    auto apply = [&](const Edit& e) { return w->apply(e); };
    const std::vector<Key> keys = track(*w, kStones).keys;
    // Frame 1: key 2 moves a little. Frame 2: it lands on key 1 (which goes). Frame 3: it moves
    // on, past where key 1 was (which comes back). Merged: one step.
    Key k = keys[1];
    k.time = keys[1].time - 0.5f;
    Result<Edit> f1 = w->apply(Edit{SetKey{kStones, k.id, k}, "Move keys"});
    ASSERT_TRUE(f1);
    h.push(Edit{SetKey{kStones, k.id, k}, "Move keys"}, *f1, true);
    k.time = keys[0].time;
    const Edit onto = batch({Edit{EraseKey{kStones, keys[0].id}, "Move keys"}, Edit{SetKey{kStones, k.id, k}, "Move keys"}}, "Move keys");
    Result<Edit> f2 = w->apply(onto);
    ASSERT_TRUE(f2) << f2.error();
    h.push(onto, *f2, true);
    EXPECT_EQ(track(*w, kStones).keys.size(), 1u);
    k.time = keys[0].time + 0.25f;
    const Edit back = batch({Edit{InsertKey{kStones, keys[0]}, "Move keys"}, Edit{SetKey{kStones, k.id, k}, "Move keys"}}, "Move keys");
    Result<Edit> f3 = w->apply(back);
    ASSERT_TRUE(f3) << f3.error();
    h.push(back, *f3, true);
    h.seal();
    ASSERT_EQ(h.undoSteps().size(), 1u);
    EXPECT_EQ(track(*w, kStones).keys.size(), 2u);
    const std::string dragged = documentText(*w);
    ASSERT_TRUE(h.undo(apply));
    EXPECT_EQ(documentText(*w), original);
    EXPECT_TRUE(w->table() == w->rebuiltTable());
    ASSERT_TRUE(h.redo(apply));
    EXPECT_EQ(documentText(*w), dragged);
    EXPECT_TRUE(w->table() == w->rebuiltTable());
}

TEST(KeyEdits, TheWorldResolvesOnlyTheTracksRowsAndCopiesNoDocument) {
    std::unique_ptr<World> w = level(3.f);
    ASSERT_TRUE(w);
    const InstanceTable& t = w->table();
    const size_t b = t.layerBegin[2], e = t.layerBegin[3];  // the stones
    const uint64_t rev = w->revision();
    Key k = track(*w, kStones).keys[1];
    k.time -= 1.f / 24.f;
    ASSERT_TRUE(w->apply(Edit{SetKey{kStones, k.id, k}, "Move keys"}));
    EXPECT_EQ(w->stats().rowsResolved, e - b);
    EXPECT_EQ(w->stats().documentCopies, 0u);
    const WorldChanges c = w->changesSince(rev);
    EXPECT_FALSE(c.everything);
    EXPECT_FALSE(c.rowsMoved);
    EXPECT_EQ(rowsMarked(c), e - b);
    for (const auto& r : c.rows) {
        EXPECT_GE(r.begin, b);
        EXPECT_LE(r.end, e);
        EXPECT_EQ(r.fields, 1ull << depositProperties().indexOf("coverage"));  // only the coverage column goes up
    }
    EXPECT_TRUE(w->table() == w->rebuiltTable());
    // Other edits of the animated level copy no document either: a rule, a preset, a rock.
    ASSERT_TRUE(w->apply(setProperty(Address::layer(2).with("spacing"), 1.9f)));
    EXPECT_EQ(w->stats().documentCopies, 0u);
    ASSERT_TRUE(w->apply(setProperty(Address::layer(1).with(Block::Deposit, "preset"), std::string("moss"))));
    EXPECT_EQ(w->stats().documentCopies, 0u);
    ASSERT_TRUE(w->apply(addInstance(w->scene(), Instance{})));
    EXPECT_EQ(w->stats().documentCopies, 0u);
    EXPECT_TRUE(w->table() == w->rebuiltTable());
    // An edit of an animated property keeps the track's value (the track wins) and copies nothing.
    const size_t sb = w->table().layerBegin[2];  // the rows moved: a rock was added
    const float before = w->table().deposit[sb].coverage;
    ASSERT_TRUE(w->apply(setProperty(Address::layer(3).with(Block::Deposit, "coverage"), 0.9f)));
    EXPECT_EQ(w->stats().documentCopies, 0u);
    EXPECT_EQ(w->table().deposit[sb].coverage, before);
    EXPECT_TRUE(w->table() == w->rebuiltTable());
}

TEST(KeyEdits, RandomKeyEditsOnAnAnimatedLevelKeepTheTableAsIfBuiltFromScratch) {
    std::unique_ptr<World> w = level(2.5f);
    ASSERT_TRUE(w);
    Rng rng(44, 0x6E1);
    int applied = 0;
    for (int i = 0; i < 300; ++i) {
        const Timeline& tl = w->scene().timeline;
        if (tl.tracks.empty()) break;
        const Track& tr = tl.tracks[rng.below(uint32_t(tl.tracks.size()))];
        const Key& any = tr.keys[rng.below(uint32_t(tr.keys.size()))];
        Edit e;
        switch (rng.below(4)) {
            case 0: {
                Key k = any;
                k.id = 0;
                k.time = rng.uniform(0.f, 8.f);
                k.inSlope.reset(), k.outSlope.reset();
                e = Edit{InsertKey{tr.target, k}, "Key"};
                break;
            }
            case 1:
                if (tr.keys.size() < 2) continue;
                e = Edit{EraseKey{tr.target, any.id}, "Delete"};
                break;
            case 2: {
                Key k = any;
                k.time = std::clamp(k.time + rng.uniform(-1.f, 1.f), 0.f, 8.f);
                e = Edit{SetKey{tr.target, k.id, k}, "Move"};
                break;
            }
            default: {
                if (tr.spread.field == SpreadField::None) continue;
                Spread sp = tr.spread;
                sp.duration = rng.uniform(0.f, 4.f);
                sp.reverse = rng.below(2) == 1;
                e = Edit{SetSpread{tr.target, sp}, "Spread"};
                break;
            }
        }
        if (!w->apply(e)) continue;  // two keys at one time: refused, nothing changed
        ++applied;
        EXPECT_EQ(w->stats().documentCopies, 0u);
        ASSERT_TRUE(w->table() == w->rebuiltTable()) << "after key edit " << i;
        if (i % 37 == 0) w->evaluate(rng.uniform(0.f, 8.f));
    }
    EXPECT_GT(applied, 150);
}

TEST(Spread, EveryFieldsOffsetIsItsFormulaByValueReversedOrNot) {
    // The stones (layer 3), spread over 2.5 s by each field; the offset of every rock computed
    // here from the field's documented formula (anim/Timeline.h, world/Animation.cpp).
    std::unique_ptr<World> w = level(0.f);
    ASSERT_TRUE(w);
    const Heightfield& T = *w->terrain();
    const ScatterLayer& L = w->scene().layers[2];
    const float half = 0.5f * T.size(), hmin = T.minHeight(), hmax = T.maxHeight(), dur = 2.5f;
    const ScatterResult& sc = w->scatter();
    Image mask(8, 8, 1);
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x) mask.at(x, y)[0] = float((x * 3 + y * 5) % 8) / 7.f;
    ASSERT_TRUE(saveImage(testing::TempDir() + "/spread_mask.png", mask));
    Result<Image> loaded = loadImage(testing::TempDir() + "/spread_mask.png");  // as the world reads it (8 bits)
    ASSERT_TRUE(loaded) << loaded.error();
    const glm::vec2 dir = glm::normalize(glm::vec2(1.f, 2.f));
    const glm::vec2 point(10.f, -20.f);
    struct Case {
        SpreadField field;
        std::function<float(const ScatterInstance&)> u;  // the field's value in [0, 1]
    };
    const Case cases[] = {
        {SpreadField::Random, [&](const ScatterInstance& s) {
             Rng rng(splitmix64((uint64_t(L.seed) << 32) ^ s.id ^ 0x7469'6d65'0000'0000ull));
             return rng.uniform();
         }},
        {SpreadField::Altitude, [&](const ScatterInstance& s) { return (hmax - s.position.y) / (hmax - hmin); }},
        {SpreadField::Direction, [&](const ScatterInstance& s) {
             // Along the direction, over the terrain square's extent along it.
             const float ext = std::abs(dir.x) * half + std::abs(dir.y) * half;
             return (glm::dot(glm::vec2(s.position.x, s.position.z), dir) + ext) / (2.f * ext);
         }},
        {SpreadField::Point, [&](const ScatterInstance& s) {
             // By distance from the point, over the farthest corner's.
             float rmax = 0.f;
             for (float cx : {-half, half})
                 for (float cz : {-half, half}) rmax = std::max(rmax, glm::length(glm::vec2(cx, cz) - point));
             return glm::length(glm::vec2(s.position.x, s.position.z) - point) / rmax;
         }},
        {SpreadField::Image, [&](const ScatterInstance& s) { return sampleMask(*loaded, T.size(), s.position.x, s.position.z); }},
    };
    for (const Case& c : cases)
        for (bool reverse : {false, true}) {
            Spread sp;
            sp.field = c.field;
            sp.duration = dur;
            sp.reverse = reverse;
            sp.vector = c.field == SpreadField::Point ? glm::vec3(point.x, 0.f, point.y) : glm::vec3(dir.x, 0.f, dir.y);
            if (c.field == SpreadField::Image) sp.image = testing::TempDir() + "/spread_mask.png";
            ASSERT_TRUE(w->apply(Edit{SetSpread{kStones, sp}, "Spread"})) << int(c.field);
            const std::vector<float> off = w->spreadOffsets(3, "coverage");
            ASSERT_EQ(off.size(), sc.layerBegin[3] - sc.layerBegin[2]);
            for (size_t k = 0; k < off.size(); ++k) {
                const float u = std::clamp(c.u(sc.instances[sc.layerBegin[2] + k]), 0.f, 1.f);
                ASSERT_NEAR(off[k], (reverse ? 1.f - u : u) * dur, 2e-5f) << "field " << int(c.field) << (reverse ? " reversed" : "") << ", rock " << k;
            }
        }
}

TEST(Kinds, EveryKindsAddressesRoundTripAndNameTheirBlocks) {
    Result<Scene> s = loadScene(kDefault);
    ASSERT_TRUE(s);
    PresetLibrary lib;
    ASSERT_TRUE(lib.addFolder(builtinPresetDirectory(), PresetOrigin::Builtin));
    s->instances.push_back(Instance{});
    s->instances.back().id = 7;
    size_t properties = 0;
    for (const KindDesc& k : objectKinds()) {
        Address a = Address::of(k.kind);
        if (k.ident == Ident::Id || k.ident == Ident::Candidate) a.id = k.kind == ObjectKind::Instance ? 7 : 1;
        if (k.ident == Ident::Candidate) a.candidate = 4;
        if (k.ident == Ident::Name) a.name = k.kind == ObjectKind::Camera ? "main" : k.kind == ObjectKind::Asset ? s->assets.front().name : "snow";
        EXPECT_TRUE(k.exists(a, *s, &lib)) << a.str();
        for (const BlockDesc& b : k.blocks)
            for (const Property& p : b.properties().properties) {
                if (std::string_view(p.name) == "id") continue;
                const Address pa = a.with(b.block, p.name);
                Result<Address> back = parseAddress(pa.str());
                ASSERT_TRUE(back) << pa.str() << ": " << back.error();
                EXPECT_EQ(*back, pa) << pa.str();
                Result<const Property*> q = propertyOf(pa);
                ASSERT_TRUE(q) << q.error();
                EXPECT_EQ(std::string((*q)->name), p.name);
                if (k.kind != ObjectKind::LayerInstance) {
                    EXPECT_TRUE(readAddress(pa, *s, &lib)) << pa.str();
                }
                ++properties;
            }
    }
    EXPECT_GT(properties, 200u);
    // The timeline's settings are a kind too: an edit with an inverse, checked by its rule.
    Result<Edit> inv = applyEdit(*s, &lib, setProperty(*parseAddress("timeline/duration"), 12.f));
    ASSERT_TRUE(inv) << inv.error();
    EXPECT_EQ(s->timeline.duration, 12.f);
    EXPECT_FALSE(applyEdit(*s, &lib, setProperty(*parseAddress("timeline/loop"), glm::vec2(1.f, 20.f))));  // past the duration
    ASSERT_TRUE(applyEdit(*s, &lib, *inv));
    EXPECT_EQ(s->timeline.duration, 8.f);
    EXPECT_FALSE(trackTarget("timeline/duration", *s));
}

TEST(DepositResolution, WhatTheInspectorInheritsIsWhatEachKindIsDrawnWithAtThePlayhead) {
    // The scene's deposit line is animated: at 3 s every object that does not set the line itself
    // inherits the curve's value there, the terrain, a layer, a scattered rock and a hand-placed one.
    std::unique_ptr<World> w = level(3.f);
    ASSERT_TRUE(w);
    ASSERT_TRUE(w->apply(addInstance(w->scene(), Instance{})));
    const Track& line = track(*w, "deposit/line");
    Result<Curve> c = Curve::compile(line.keys, *depositProperties().find("line"));
    ASSERT_TRUE(c);
    const float want = c->sampleScalar(3.f);
    ASSERT_NE(want, w->scene().deposit.values.line);  // the document's own value is another
    const Address objects[] = {Address::of(ObjectKind::Terrain), Address::layer(1), w->addressOf(w->table().layerBegin[0]),
                               Address::instance(w->scene().instances.back().id)};
    for (const Address& a : objects) {
        Result<DepositParams> p = w->depositOf(a);
        ASSERT_TRUE(p) << a.str() << ": " << p.error();
        EXPECT_FLOAT_EQ(p->line, want) << a.str();
    }
    // A layer's spread track: the layer shows the track's value at the playhead itself.
    Result<Curve> cov = Curve::compile(track(*w, kStones).keys, *depositProperties().find("coverage"));
    ASSERT_TRUE(cov);
    EXPECT_FLOAT_EQ(w->depositOf(Address::layer(3))->coverage, cov->sampleScalar(3.f));
    // The scene's own helpers and the world's rows compose the same chain: a still level.
    Scene still = w->scene();
    still.timeline = {};
    Result<std::unique_ptr<World>> sw = World::create(still);
    ASSERT_TRUE(sw);
    const ScatterInstance& si = (*sw)->scatter().instances[(*sw)->scatter().layerBegin[1]];
    const DepositParams byScene = still.scatteredDeposit(si, (*sw)->presets()).params;
    EXPECT_EQ(std::memcmp(&byScene, &(*sw)->table().deposit[(*sw)->table().layerBegin[1]], sizeof(DepositParams)), 0);
    const DepositParams terrain = still.terrainDepositParams((*sw)->presets()).params;
    EXPECT_EQ(std::memcmp(&terrain, &(*sw)->table().deposit.back(), sizeof(DepositParams)), 0);
}
