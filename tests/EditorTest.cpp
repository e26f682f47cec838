// The editor's logic without a window (editor/core): the document and its history, dirty state,
// saving and recovery, background terrain rebuilds, selection, the rock tools, the camera and its
// navigation presets, preferences, scripts and the inspector's model; the authoring tools: brushes,
// the timeline's operations and playback, preset operations, repetition and decorrelate.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <glm/gtc/quaternion.hpp>

#include "RandomEdits.h"
#include "anim/Curve.h"
#include "core/Brush.h"
#include "core/CameraNav.h"
#include "core/Document.h"
#include "core/FileIO.h"
#include "core/Inspect.h"
#include "core/PresetOps.h"
#include "core/Prefs.h"
#include "core/Repetition.h"
#include "core/Script.h"
#include "core/Selection.h"
#include "core/TimelineEdit.h"
#include "core/Tools.h"

using namespace scree;
using namespace scree::editor;
namespace fs = std::filesystem;

namespace {

const std::string kDefault = std::string(SCREE_CONTENT_DIR) + "/scenes/default.json";

// A scratch folder per test.
std::string scratch(const std::string& name) {
    const fs::path p = fs::temp_directory_path() / ("scree_editor_test_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(p);
    fs::create_directories(p);
    return p.string();
}

// The default level, still and quick to rebuild, saved into `dir` (paths made absolute).
std::string levelIn(const std::string& dir) {
    Result<Scene> s = loadScene(kDefault);
    EXPECT_TRUE(s) << s.error();
    Scene q = test::stillLevel(*s);
    rebaseScenePaths(q, "");
    const std::string path = dir + "/level.json";
    EXPECT_TRUE(saveScene(q, path));
    return path;
}

std::unique_ptr<Document> openLevel(const std::string& dir) {
    Result<std::unique_ptr<Document>> d = Document::open(levelIn(dir));
    EXPECT_TRUE(d) << d.error();
    return d ? std::move(*d) : nullptr;
}

Address firstScattered(const World& w, uint32_t layerId, size_t k = 0) {
    auto rocks = rocksOfLayer(w, layerId);
    EXPECT_GT(rocks.size(), k);
    return rocks.at(k);
}

}  // namespace

TEST(EditorDocument, UndoRedoDirtyStateAndMergedDrags) {
    const std::string dir = scratch("doc");
    auto d = openLevel(dir);
    ASSERT_TRUE(d);
    const std::string original = serializeScene(d->scene());
    EXPECT_FALSE(d->dirty());
    const Address cov = Address::layer(1).with(Block::Deposit, "coverage");
    // A slider drag: three merged sets are one step; the seal ends it.
    for (float v : {0.2f, 0.4f, 0.6f}) ASSERT_TRUE(d->apply(setProperty(cov, v), true));
    d->seal();
    EXPECT_EQ(d->history().undoSteps().size(), 1u);
    ASSERT_TRUE(d->apply(setProperty(Address::of(ObjectKind::Sun).with("intensity"), 2.f)));
    EXPECT_EQ(d->history().undoSteps().size(), 2u);
    EXPECT_TRUE(d->dirty());
    const std::string edited = serializeScene(d->scene());
    ASSERT_TRUE(d->undo());
    ASSERT_TRUE(d->undo());
    EXPECT_EQ(serializeScene(d->scene()), original);
    EXPECT_FALSE(d->dirty());  // back where it was saved
    EXPECT_FALSE(d->undo());   // nothing left: an error, not a crash
    ASSERT_TRUE(d->jumpTo(2));
    EXPECT_EQ(serializeScene(d->scene()), edited);
    EXPECT_TRUE(d->dirty());
    EXPECT_EQ(d->world().table(), d->world().rebuiltTable());
    // A bad edit leaves everything as it was.
    EXPECT_FALSE(d->apply(setProperty(cov, 7.f)));
    EXPECT_EQ(d->history().undoSteps().size(), 2u);
    EXPECT_EQ(serializeScene(d->scene()), edited);
}

TEST(EditorDocument, SaveIsAtomicAndCleanAndSaveAsKeepsTheFilesFound) {
    const std::string dir = scratch("save");
    auto d = openLevel(dir);
    ASSERT_TRUE(d);
    ASSERT_TRUE(d->apply(setProperty(Address::layer(2).with("spacing"), 2.5f)));
    ASSERT_TRUE(d->save());
    EXPECT_FALSE(d->dirty());
    Result<Scene> back = loadScene(d->path());
    ASSERT_TRUE(back) << back.error();
    EXPECT_FLOAT_EQ(back->layers[1].spacing, 2.5f);
    // Save As into another folder, with relative paths: the files are still found from there.
    Result<Scene> original = loadScene(kDefault);  // relative paths, from content/scenes
    ASSERT_TRUE(original);
    Scene rel = test::stillLevel(*original);
    rebaseScenePaths(rel, dir + "/rel.json");
    ASSERT_TRUE(saveScene(rel, dir + "/rel.json"));
    Result<std::unique_ptr<Document>> r = Document::open(dir + "/rel.json");
    ASSERT_TRUE(r) << r.error();
    EXPECT_FALSE(fs::path((*r)->scene().assets.front().mesh).is_absolute());
    fs::create_directories(dir + "/elsewhere/deeper");
    ASSERT_TRUE((*r)->saveAs(dir + "/elsewhere/deeper/copy.json"));
    Result<Scene> copy = loadScene(dir + "/elsewhere/deeper/copy.json");
    ASSERT_TRUE(copy) << copy.error();
    EXPECT_EQ(fs::weakly_canonical(copy->resolve(copy->assets.front().mesh)), fs::weakly_canonical(back->resolve(back->assets.front().mesh)));
    EXPECT_TRUE(fs::exists(copy->resolve(copy->assets.front().mesh)));
    EXPECT_TRUE(Document::open(dir + "/elsewhere/deeper/copy.json"));
    // A failed save (a full disk) keeps the document dirty and the file as it was.
    ASSERT_TRUE(d->apply(setProperty(Address::layer(2).with("spacing"), 3.f)));
    setFileFaultHook([](FileStep s, const std::string&, size_t) { return s == FileStep::Write ? ENOSPC : 0; });
    const Status failed = d->save();
    setFileFaultHook({});
    EXPECT_FALSE(failed);
    EXPECT_TRUE(d->dirty());
    EXPECT_FLOAT_EQ(loadScene(d->path())->layers[1].spacing, 2.5f);
}

TEST(EditorDocument, AutosaveWritesARecoveryFileThatBringsTheEditsBack) {
    const std::string dir = scratch("recovery");
    auto d = openLevel(dir);
    ASSERT_TRUE(d);
    EXPECT_FALSE(Document::hasRecovery(d->path()));
    ASSERT_TRUE(d->autosave());  // clean: nothing to write
    EXPECT_FALSE(fs::exists(d->recoveryPath()));
    ASSERT_TRUE(d->apply(setProperty(Address::layer(1).with(Block::Deposit, "coverage"), 0.9f)));
    ASSERT_TRUE(d->apply(Edit{InsertInstance{Instance{.id = 77, .position = {1, 2, 3}, .deposit = {}}, 0}, "Add"}));
    ASSERT_TRUE(d->autosave());
    EXPECT_EQ(d->recoveryPath(), d->path() + ".recovery");
    EXPECT_TRUE(Document::hasRecovery(d->path()));
    // The crash: the document is gone; the next start recovers.
    const std::string edited = serializeScene(d->scene());
    const std::string path = d->path();
    d.reset();
    Result<std::unique_ptr<Document>> r = Document::recover(path);
    ASSERT_TRUE(r) << r.error();
    EXPECT_EQ(serializeScene((*r)->scene()), edited);
    EXPECT_TRUE((*r)->dirty());        // not in the scene file yet
    EXPECT_EQ((*r)->path(), path);     // saving writes the scene, not the recovery file
    ASSERT_TRUE((*r)->save());
    EXPECT_FALSE(fs::exists(path + ".recovery"));
    EXPECT_FALSE(Document::hasRecovery(path));
    // A corrupt recovery file is an error that names it.
    { std::ofstream(path + ".recovery") << "{ not json"; }
    Result<std::unique_ptr<Document>> bad = Document::recover(path);
    ASSERT_FALSE(bad);
    EXPECT_NE(bad.error().find(path + ".recovery"), std::string::npos) << bad.error();
}

TEST(EditorDocument, TerrainEditsRebuildOnAWorkerThenApplyAsOneStep) {
    const std::string dir = scratch("terrain");
    auto d = openLevel(dir);
    ASSERT_TRUE(d);
    const Edit e = setProperty(Address::of(ObjectKind::Terrain).with(Block::Erosion, "droplets"), 20000, "droplets");
    EXPECT_TRUE(Document::needsBackground(e));
    EXPECT_FALSE(Document::needsBackground(setProperty(Address::of(ObjectKind::Terrain).with(Block::Deposit, "coverage"), 0.5f)));
    const size_t builds = d->world().cache().stats().terrainBuilds;
    const float before = d->world().terrain()->post(60, 60);
    ASSERT_TRUE(d->applyInBackground(e));
    EXPECT_TRUE(d->busy());
    EXPECT_EQ(d->scene().terrain.erosion.droplets, 0);  // not applied until it is built
    d->waitBackground();
    Result<bool> applied = d->pollBackground();
    ASSERT_TRUE(applied) << applied.error();
    EXPECT_TRUE(*applied);
    EXPECT_FALSE(d->busy());
    EXPECT_EQ(d->scene().terrain.erosion.droplets, 20000);
    EXPECT_EQ(d->history().undoSteps().size(), 1u);
    EXPECT_EQ(d->world().cache().stats().terrainBuilds, builds);  // the world took the worker's terrain
    EXPECT_NE(d->world().terrain()->post(60, 60), before);
    EXPECT_EQ(d->world().table(), d->world().rebuiltTable());
    ASSERT_TRUE(d->undo());
    EXPECT_EQ(d->world().terrain()->post(60, 60), before);
    // Cancelled: nothing changes.
    ASSERT_TRUE(d->applyInBackground(setProperty(Address::of(ObjectKind::Terrain).with(Block::Erosion, "droplets"), 400000)));
    d->cancelBackground();
    EXPECT_FALSE(d->busy());
    EXPECT_EQ(*d->pollBackground(), false);
    EXPECT_EQ(d->scene().terrain.erosion.droplets, 0);
}

TEST(EditorDocument, ProgressIsReportedAndCancelStopsTheBuild) {
    Result<Scene> s = loadScene(kDefault);
    ASSERT_TRUE(s);
    Progress p;
    p.cancel = true;
    const auto t0 = std::chrono::steady_clock::now();
    {
        ProgressScope scope(&p);
        (void)buildTerrain(*s);  // 200 000 droplets: stops at the first check
    }
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    Progress q;
    {
        ProgressScope scope(&q);
        Scene small = *s;
        small.terrain.resolution = 129;
        small.terrain.erosion.droplets = 20000;
        (void)buildTerrain(small);
    }
    EXPECT_GT(q.fraction.load(), 0.85f);
    EXPECT_EQ(currentProgress(), nullptr);
    Scene whole = *s;
    const auto t1 = std::chrono::steady_clock::now();
    (void)buildTerrain(whole);
    const double full = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t1).count();
    EXPECT_LT(ms, full * 0.6) << "a cancelled build took " << ms << " ms, a whole one " << full << " ms";
}

TEST(EditorSelection, ClickShiftCtrlAndPrune) {
    Selection s;
    const Address a = Address::instance(1), b = Address::scattered(2, 5), c = Address::scattered(2, 9);
    s.apply({a}, SelectMode::Replace);
    s.apply({b}, SelectMode::Add);
    s.apply({b}, SelectMode::Add);  // no duplicates
    EXPECT_EQ(s.size(), 2u);
    s.apply({a, c}, SelectMode::Toggle);
    ASSERT_EQ(s.size(), 2u);
    EXPECT_TRUE(s.contains(b));
    EXPECT_TRUE(s.contains(c));
    EXPECT_FALSE(s.contains(a));
    s.apply({}, SelectMode::Replace);
    EXPECT_TRUE(s.empty());
    // A property address selects its object; adding rocks to a layer's selection starts a rock selection.
    s.set({Address::layer(2).with("spacing")});
    EXPECT_TRUE(s.contains(Address::layer(2)));
    s.apply({a}, SelectMode::Add);
    EXPECT_EQ(s.size(), 1u);
    EXPECT_EQ(s.rocks().size(), 1u);
}

TEST(EditorTools, PosesOverridesDeleteDuplicateAndSnap) {
    const std::string dir = scratch("tools");
    auto d = openLevel(dir);
    ASSERT_TRUE(d);
    World& w = d->world();
    const Address rock = firstScattered(w, 1, 3);
    Result<Pose> p0 = poseOf(w, rock);
    ASSERT_TRUE(p0) << p0.error();
    // Move: the scattered rock gets an override record by id and lands exactly there.
    Pose moved = *p0;
    moved.position += glm::vec3(1.5f, 0.f, -2.f);
    const Edit e = setPoses(w, {{rock, moved}}, "Move");
    EXPECT_EQ(std::get<EditBatch>(e.op).edits.size(), 1u);  // only the position changes
    ASSERT_TRUE(d->apply(e));
    const ScatterLayer& L = w.scene().layers[size_t(w.scene().layerIndex(rock.id))];
    ASSERT_NE(L.findOverride(rock.candidate), nullptr);
    EXPECT_LT(glm::length(poseOf(w, rock)->position - moved.position), 1e-4f);
    // Rotate and scale.
    Pose turned = *poseOf(w, rock);
    turned.rotation = glm::angleAxis(0.7f, glm::vec3(0, 1, 0)) * turned.rotation;
    turned.scale *= 1.5f;
    ASSERT_TRUE(d->apply(setPoses(w, {{rock, turned}}, "Turn")));
    EXPECT_GT(std::fabs(glm::dot(poseOf(w, rock)->rotation, turned.rotation)), 1.f - 1e-5f);
    EXPECT_LT(glm::length(poseOf(w, rock)->scale - turned.scale), 1e-4f);
    // Snap to the ground: the lowest point touches the terrain.
    Pose up = *poseOf(w, rock);
    up.position.y += 3.f;
    ASSERT_TRUE(d->apply(setPoses(w, {{rock, up}}, "Up")));
    ASSERT_TRUE(d->apply(snapToGround(w, {rock})));
    Result<Pose> snapped = poseOf(w, rock);
    const float ground = w.terrain()->height(snapped->position.x, snapped->position.z);
    EXPECT_NEAR(snapped->position.y - restHeight(w, snapped->rotation, snapped->scale), ground, 1e-3f);
    // Duplicate: a hand-placed copy with the same pose.
    std::vector<Address> created;
    ASSERT_TRUE(d->apply(duplicateRocks(w, {rock}, glm::vec3(0.f), &created)));
    ASSERT_EQ(created.size(), 1u);
    EXPECT_EQ(created[0].kind, ObjectKind::Instance);
    EXPECT_LT(glm::length(poseOf(w, created[0])->position - snapped->position), 1e-3f);
    // Delete: the scattered rock is marked deleted by id (regeneration keeps it gone), the copy erased.
    ASSERT_TRUE(d->apply(deleteRocks(w, {rock, created[0]})));
    EXPECT_LT(w.rowOf(rock), 0);
    EXPECT_LT(w.rowOf(created[0]), 0);
    EXPECT_TRUE(L.findOverride(rock.candidate)->deleted);
    ASSERT_TRUE(d->apply(setProperty(Address::layer(rock.id).with("spacing"), L.spacing * 1.01f)));  // regenerate
    EXPECT_LT(w.rowOf(rock), 0);
    EXPECT_EQ(w.table(), w.rebuiltTable());
    // Undo everything: the document as opened.
    ASSERT_TRUE(d->jumpTo(0));
    EXPECT_EQ(w.scene().layers[size_t(w.scene().layerIndex(rock.id))].findOverride(rock.candidate), nullptr);
    EXPECT_LT(glm::length(poseOf(w, rock)->position - p0->position), 1e-6f);
}

TEST(EditorTools, EulerAnglesRoundTripInTheScenesConvention) {
    test::RandomEdits rng(7);
    for (int i = 0; i < 200; ++i) {
        const glm::vec3 deg(rng.uniform(-170, 170), rng.uniform(-85, 85), rng.uniform(-170, 170));
        const glm::quat q = fromEulerDegrees(deg);
        // The scene's matrix: Rz * Ry * Rx.
        Instance inst;
        inst.rotation = deg;
        const glm::mat3 m(instanceMatrix(inst, nullptr));
        const glm::mat3 mq = glm::mat3_cast(q);
        for (int c = 0; c < 3; ++c) EXPECT_LT(glm::length(m[c] - mq[c]), 1e-4f) << i;
        const glm::vec3 back = eulerDegrees(q);
        EXPECT_GT(std::fabs(glm::dot(fromEulerDegrees(back), q)), 1.f - 1e-6f) << i;
    }
}

TEST(EditorTools, RaycastFindsTheGroundAndFramingBoundsHoldTheRocks) {
    const Heightfield t = Heightfield::fromPosts(3, 10.f, {0, 0, 0, 0, 2, 0, 0, 0, 0});
    std::optional<glm::vec3> hit = raycastTerrain(t, glm::vec3(0.f, 10.f, 0.f), glm::vec3(0, -1, 0));
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->y, 2.f, 1e-3f);
    hit = raycastTerrain(t, glm::vec3(-20.f, 5.f, 2.5f), glm::vec3(1, -0.2f, 0));
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->y, t.height(hit->x, hit->z), 1e-3f);
    EXPECT_FALSE(raycastTerrain(t, glm::vec3(0.f, 10.f, 0.f), glm::vec3(0, 1, 0)));  // up, into the sky
    const std::string dir = scratch("bounds");
    auto d = openLevel(dir);
    ASSERT_TRUE(d);
    const World& w = d->world();
    const std::vector<Address> rocks = rocksOfLayer(w, 1);
    const Bounds b = boundsOf(w, {Address::layer(1)});
    ASSERT_TRUE(b.valid);
    for (const Address& a : rocks) EXPECT_LE(glm::length(poseOf(w, a)->position - b.center), b.radius + 1e-3f);
    ViewCamera cam;
    cam.frame(b.center, b.radius);
    EXPECT_GE(cam.distance * std::sin(glm::radians(cam.fov) * 0.5f), b.radius * 0.999f);
}

TEST(EditorCamera, NavigationPresetsMoveTheCameraAsTheyShould) {
    const Camera c{"c", {10.f, 8.f, 20.f}, {0.f, 1.f, 0.f}, 50.f};
    ViewCamera v = ViewCamera::fromCamera(c);
    const Camera back = v.toCamera();
    EXPECT_LT(glm::length(back.position - c.position), 1e-3f);
    EXPECT_LT(glm::length(back.target - c.target), 1e-4f);
    // Unreal: right mouse looks about the eye (the eye stays), W flies forward.
    ViewCamera u = v;
    NavInput in;
    in.right = in.dragging = in.hovered = true;
    in.mouseDelta = {30.f, -10.f};
    EXPECT_TRUE(navigate(u, Navigation::Unreal, in));
    EXPECT_LT(glm::length(u.eye() - v.eye()), 1e-3f);
    EXPECT_GT(glm::length(u.pivot - v.pivot), 0.1f);
    ViewCamera f = v;
    in.mouseDelta = {0.f, 0.f};
    in.forward = true;
    in.dt = 0.5f;
    navigate(f, Navigation::Unreal, in);
    EXPECT_NEAR(glm::dot(f.eye() - v.eye(), v.forward()), v.flySpeed * 0.5f, 1e-3f);
    // Alt + left orbits about the pivot (distance kept); middle pans (the pivot moves in the view plane).
    ViewCamera o = v;
    NavInput alt;
    alt.left = alt.alt = alt.dragging = alt.hovered = true;
    alt.mouseDelta = {40.f, 0.f};
    navigate(o, Navigation::Unreal, alt);
    EXPECT_LT(glm::length(o.pivot - v.pivot), 1e-5f);
    EXPECT_NEAR(glm::length(o.eye() - o.pivot), v.distance, 1e-3f);
    EXPECT_GT(glm::length(o.eye() - v.eye()), 0.5f);
    // Blender: middle orbits, Shift+middle pans, the wheel zooms toward the pivot.
    ViewCamera b = v;
    NavInput mid;
    mid.middle = mid.dragging = mid.hovered = true;
    mid.mouseDelta = {40.f, 0.f};
    navigate(b, Navigation::Blender, mid);
    EXPECT_LT(glm::length(b.pivot - v.pivot), 1e-5f);
    EXPECT_GT(glm::length(b.eye() - v.eye()), 0.5f);
    ViewCamera p = v;
    mid.shift = true;
    navigate(p, Navigation::Blender, mid);
    EXPECT_GT(glm::length(p.pivot - v.pivot), 0.01f);
    EXPECT_NEAR(glm::dot(p.pivot - v.pivot, v.forward()), 0.f, 1e-4f);
    ViewCamera z = v;
    NavInput wheel;
    wheel.hovered = true;
    wheel.wheel = 2.f;
    navigate(z, Navigation::Blender, wheel);
    EXPECT_LT(z.distance, v.distance);
    EXPECT_LT(glm::length(z.pivot - v.pivot), 1e-5f);
    // The right button does nothing in Blender's preset.
    ViewCamera n = v;
    EXPECT_FALSE(navigate(n, Navigation::Blender, in));
}

TEST(EditorPrefs, DefaultsRoundTripXdgAndBadFiles) {
    const std::string dir = scratch("prefs");
    setenv("XDG_CONFIG_HOME", dir.c_str(), 1);
    EXPECT_EQ(prefsPath(), dir + "/scree/editor.json");
    Result<Prefs> none = loadPrefs(prefsPath());
    ASSERT_TRUE(none);
    EXPECT_EQ(*none, Prefs{});
    Prefs p;
    p.navigation = Navigation::Blender;
    p.autosaveSeconds = 30.f;
    p.uiScale = 1.5f;
    for (int i = 0; i < 12; ++i) p.addRecent(dir + "/level" + std::to_string(i % 11) + ".json");
    EXPECT_EQ(p.recent.size(), 10u);
    EXPECT_EQ(p.recent.front(), dir + "/level0.json");
    ASSERT_TRUE(savePrefs(p, prefsPath()));
    Result<Prefs> back = loadPrefs(prefsPath());
    ASSERT_TRUE(back) << back.error();
    EXPECT_EQ(*back, p);
    { std::ofstream(prefsPath()) << R"({"navigation": "maya"})"; }
    Result<Prefs> bad = loadPrefs(prefsPath());
    ASSERT_FALSE(bad);
    EXPECT_EQ(bad.error(), prefsPath() + ": navigation: \"maya\" is not \"unreal\" or \"blender\"");
    { std::ofstream(prefsPath()) << R"({"autosave_seconds": -4})"; }
    EXPECT_FALSE(loadPrefs(prefsPath()));
    { std::ofstream(prefsPath()) << R"({"ui_scal": 2})"; }
    EXPECT_EQ(loadPrefs(prefsPath()).error(), prefsPath() + ": unknown key \"ui_scal\"");
    unsetenv("XDG_CONFIG_HOME");
}

TEST(EditorScript, ParsesWordsQuotesAndComments) {
    Result<std::vector<ScriptCommand>> s = parseScript("# a test\nopen \"my level.json\"  # opens\n\n  vclick 10 20 shift\n", "t.txt");
    ASSERT_TRUE(s) << s.error();
    ASSERT_EQ(s->size(), 2u);
    EXPECT_EQ((*s)[0].verb, "open");
    ASSERT_EQ((*s)[0].args.size(), 1u);
    EXPECT_EQ((*s)[0].args[0], "my level.json");
    EXPECT_EQ((*s)[1].line, 4);
    EXPECT_EQ((*s)[1].args, (std::vector<std::string>{"10", "20", "shift"}));
    Result<std::vector<ScriptCommand>> bad = parseScript("open \"x\nwait 1\n", "t.txt");
    ASSERT_FALSE(bad);
    EXPECT_EQ(bad.error(), "t.txt:1: a quote is not closed");
}

TEST(EditorInspector, SectionsMixedValuesMultiEditAndReset) {
    const std::string dir = scratch("inspect");
    auto d = openLevel(dir);
    ASSERT_TRUE(d);
    World& w = d->world();
    const Address a = firstScattered(w, 1, 0), b = firstScattered(w, 1, 1);
    std::vector<Section> secs = sectionsFor(w, {a, b});
    ASSERT_EQ(secs.size(), 2u);
    EXPECT_EQ(secs[0].title, "Scattered rock");
    const Section& dep = secs[1];
    ASSERT_TRUE(dep.deposit);
    const Property& cov = *depositProperties().find("coverage");
    // Inherited: the value shown is what the rock is drawn with.
    FieldState f = readField(w, dep, cov);
    EXPECT_FALSE(f.anySet);
    EXPECT_EQ(std::get<float>(f.value), w.table().deposit[size_t(w.rowOf(a))].coverage);
    // One rock set: mixed.
    ASSERT_TRUE(d->apply(setProperty(a.with(Block::Deposit, "coverage"), 0.95f)));
    f = readField(w, dep, cov);
    EXPECT_TRUE(f.mixed);
    EXPECT_TRUE(f.anySet);
    EXPECT_FALSE(f.allSet);
    // Both at once: one step, no longer mixed.
    ASSERT_TRUE(d->apply(setField(dep, cov, 0.3f)));
    f = readField(w, dep, cov);
    EXPECT_FALSE(f.mixed);
    EXPECT_TRUE(f.allSet);
    EXPECT_FLOAT_EQ(std::get<float>(f.value), 0.3f);
    EXPECT_EQ(d->history().undoSteps().size(), 2u);
    ASSERT_TRUE(d->apply(setPresetField(dep, "moss")));
    EXPECT_EQ(std::get<std::string>(readPreset(w, dep).value), "moss");
    // Reset: both inherit again.
    ASSERT_TRUE(d->apply(resetField(dep, cov)));
    f = readField(w, dep, cov);
    EXPECT_FALSE(f.anySet);
    // Kinds: a layer shows rules, deposit and variation; the terrain rebuilds in the background.
    secs = sectionsFor(w, {Address::layer(1)});
    ASSERT_EQ(secs.size(), 3u);
    EXPECT_EQ(secs[2].block, Block::Variation);
    secs = sectionsFor(w, {Address::of(ObjectKind::Terrain)});
    ASSERT_GE(secs.size(), 2u);
    EXPECT_TRUE(secs[0].background);
    EXPECT_TRUE(secs[1].background);
    // Rocks of both kinds share their deposit only.
    ASSERT_TRUE(d->apply(Edit{InsertInstance{Instance{.id = 5, .deposit = {}}, 0}, "Add"}));
    secs = sectionsFor(w, {a, Address::instance(5)});
    ASSERT_EQ(secs.size(), 1u);
    EXPECT_TRUE(secs[0].deposit);
    // The scene deposit, sun, sky, render and camera sections read their tables.
    for (ObjectKind k : {ObjectKind::SceneDeposit, ObjectKind::Sun, ObjectKind::Sky, ObjectKind::Render}) {
        secs = sectionsFor(w, {Address::of(k)});
        ASSERT_EQ(secs.size(), 1u);
        for (const Property& p : secs[0].table->properties) {
            const FieldState s = readField(w, secs[0], p);
            EXPECT_FALSE(std::holds_alternative<std::monostate>(s.value)) << secs[0].title << " " << p.name;
        }
    }
}

TEST(EditorEdits, CameraBookmarksAndBatchMerging) {
    const std::string dir = scratch("bookmark");
    auto d = openLevel(dir);
    ASSERT_TRUE(d);
    const size_t n = d->scene().cameras.size();
    Camera c;
    c.name = "";
    const Edit e = addCamera(d->scene(), c);
    ASSERT_TRUE(d->apply(e));
    ASSERT_EQ(d->scene().cameras.size(), n + 1);
    EXPECT_EQ(d->scene().cameras.back().name, "view 1");
    ASSERT_TRUE(d->apply(addCamera(d->scene(), c)));
    EXPECT_EQ(d->scene().cameras.back().name, "view 2");
    EXPECT_FALSE(d->apply(Edit{InsertCamera{d->scene().cameras.back(), 0}, "dup"}));  // the name is taken
    ASSERT_TRUE(d->undo());
    ASSERT_TRUE(d->undo());
    EXPECT_EQ(d->scene().cameras.size(), n);
    // Two rocks dragged together: frames of the same batch shape merge into one step.
    const Address a = firstScattered(d->world(), 2, 0), b = firstScattered(d->world(), 2, 1);
    for (int i = 1; i <= 3; ++i) {
        std::vector<std::pair<Address, Pose>> poses;
        for (const Address& r : {a, b}) {
            Pose p = *poseOf(d->world(), r);
            p.position.x += 0.1f;
            poses.emplace_back(r, p);
        }
        ASSERT_TRUE(d->apply(setPoses(d->world(), poses, "Move 2 rocks", posefield::kPosition), true));
    }
    d->seal();
    EXPECT_EQ(d->history().undoSteps().size(), 1u);
    ASSERT_TRUE(d->undo());
    EXPECT_EQ(d->scene().layers[1].overrides.size(), 0u);
}

// [Authoring] The brush, computed independently: the candidates within the dab that the strength
// asks for (acceptance under strength / candidates per 100 m²), not placed yet, inside the
// layer's slope and altitude, and clear of every footprint of this and earlier layers (and of
// each other, in id order).
TEST(EditorBrush, ADabPaintsExactlyTheCandidatesTheStrengthAndTheRulesAllow) {
    const std::string dir = scratch("brush");
    auto doc = openLevel(dir);
    ASSERT_TRUE(doc);
    World& w = doc->world();
    const uint32_t layer = 1;
    const int li = w.scene().layerIndex(layer);
    ASSERT_GE(li, 0);
    const ScatterLayer L = w.scene().layers[size_t(li)];
    const std::vector<glm::vec2> cand = *w.candidatesOf(size_t(li));
    const Heightfield& T = *w.terrain();
    const glm::vec2 c(0.f, 6.f);
    BrushSettings bs;
    bs.radius = 12.f;
    bs.strength = 30.f;
    bs.falloff = 0.f;
    // The expectation, from the layer's data.
    const double per100 = double(cand.size()) / (double(T.size()) * T.size()) * 100.0;
    const ScatterResult before = w.scatter();
    const size_t b = before.layerBegin[size_t(li)], e = before.layerBegin[size_t(li) + 1];
    std::vector<glm::vec3> fp(before.footprints.begin(), before.footprints.begin() + std::ptrdiff_t(e));
    std::vector<uint32_t> expected;
    for (uint32_t k = 0; k < cand.size(); ++k) {
        const glm::vec2 p = cand[k];
        if (glm::length(p - c) > bs.radius) continue;
        if (candidateAcceptance(L, k) >= bs.strength / per100) continue;
        bool placed = false;
        for (size_t i = b; i < e; ++i) placed |= before.instances[i].id == k;
        if (placed) continue;
        const float h = T.height(p.x, p.y);
        const float slope = glm::degrees(std::acos(T.normal(p.x, p.y).y));
        if (h < L.altitude.x || h > L.altitude.y || slope > L.slope.y + 1e-3f || slope < L.slope.x - 1e-3f) continue;
        const float r = candidateFootprint(L, k, w.rock().radius);
        bool hit = false;
        for (const glm::vec3& f : fp) hit |= glm::length(glm::vec2(f.x, f.y) - p) < f.z + r;
        if (hit) continue;
        fp.push_back({p.x, p.y, r});
        expected.push_back(k);
    }
    ASSERT_GE(expected.size(), 3u) << "the test needs a dab that paints several rocks";
    BrushStroke stroke(BrushTool::Paint, layer, bs);
    Edit dab = stroke.dab(w, c);
    ASSERT_TRUE(doc->applyGrouped(dab, dab.label));
    // The same dab again within the stroke adds nothing (the strength is a density, not a rate).
    Edit again = stroke.dab(w, c);
    EXPECT_TRUE(std::get<EditBatch>(again.op).edits.empty());
    doc->seal();
    EXPECT_EQ(layerRockCount(w, layer), (e - b) + expected.size());
    for (uint32_t k : expected) EXPECT_GE(w.rowOf(Address::scattered(layer, k)), 0) << "candidate " << k << " was not painted";
    EXPECT_TRUE(ruleViolations(w, layer).empty()) << ruleViolations(w, layer).front();
    for (const ScatterLayer& other : w.scene().layers) EXPECT_TRUE(ruleViolations(w, other.id).empty()) << other.name;
    EXPECT_EQ(w.scatter().stats[size_t(li)].painted, expected.size());
    // Painted rocks are kept by id: saved and loaded, and after a re-thin of the layer.
    ASSERT_TRUE(doc->save());
    Result<std::unique_ptr<World>> back = World::load(doc->path());
    ASSERT_TRUE(back) << back.error();
    EXPECT_EQ(layerRockCount(**back, layer), layerRockCount(w, layer));
    ASSERT_TRUE(doc->apply(setProperty(*parseAddress("layers/1/altitude"), glm::vec2(-100.f, 99.f))));
    EXPECT_EQ(layerRockCount(w, layer), (e - b) + expected.size());
    // One undo step for the stroke (after the rule edit's).
    ASSERT_TRUE(doc->undo());
    ASSERT_TRUE(doc->undo());
    EXPECT_EQ(layerRockCount(w, layer), e - b);
    EXPECT_EQ(w.table(), w.rebuiltTable());
}

// A frame's dabs are one edit (the world re-thins once a frame): the later dabs see what the
// earlier ones painted or erased — no candidate twice, no painted rock on another — and the
// layer after it is the one a re-thin from scratch gives.
TEST(EditorBrush, AFramesDabsAreOneEditThatPaintsAndErasesEachRockOnce) {
    const std::string dir = scratch("dabs");
    auto doc = openLevel(dir);
    ASSERT_TRUE(doc);
    World& w = doc->world();
    const uint32_t layer = 3;  // stones: many, small
    const int li = w.scene().layerIndex(layer);
    ASSERT_GE(li, 0);
    BrushSettings bs;
    bs.radius = 5.f;
    bs.strength = 60.f;
    bs.falloff = 0.7f;  // the weight under a candidate grows from dab to dab
    const std::vector<glm::vec2> path{{-6.f, 2.f}, {-5.f, 2.4f}, {-4.f, 2.8f}, {-3.f, 3.2f}, {-2.f, 3.6f}};
    const size_t before = layerRockCount(w, layer);
    BrushStroke paint(BrushTool::Paint, layer, bs);
    Edit e = paint.dabs(w, path);
    std::set<uint32_t> ids;
    size_t inserts = 0;
    for (const Edit& x : std::get<EditBatch>(e.op).edits)
        if (const auto* ins = std::get_if<InsertOverride>(&x.op)) {
            EXPECT_TRUE(ids.insert(ins->record.id).second) << "candidate " << ins->record.id << " painted twice";
            ++inserts;
        }
    ASSERT_GE(inserts, 4u) << "the test needs a stroke that paints several rocks";
    ASSERT_TRUE(doc->applyGrouped(e, e.label));
    EXPECT_EQ(w.scatter().stats[size_t(li)].painted, inserts) << "every painted rock is placed";
    EXPECT_TRUE(ruleViolations(w, layer).empty()) << ruleViolations(w, layer).front();
    EXPECT_EQ(w.table(), w.rebuiltTable());
    doc->seal();
    // Erase along the same path: each rock once, and all of them under a share of 1.
    bs.eraseShare = 1.f;
    BrushStroke erase(BrushTool::Erase, layer, bs);
    Edit er = erase.dabs(w, path);
    std::set<std::string> erased;
    for (const Edit& x : std::get<EditBatch>(er.op).edits) {
        const auto* set = std::get_if<SetProperty>(&x.op);
        ASSERT_TRUE(set);
        EXPECT_TRUE(erased.insert(set->address.str()).second) << set->address.str() << " erased twice";
    }
    ASSERT_GE(erased.size(), 4u);
    const size_t beforeErase = layerRockCount(w, layer);
    ASSERT_TRUE(doc->applyGrouped(er, er.label));
    EXPECT_EQ(layerRockCount(w, layer), beforeErase - erased.size());
    doc->seal();
    ASSERT_TRUE(doc->undo());
    ASSERT_TRUE(doc->undo());
    EXPECT_EQ(layerRockCount(w, layer), before);
    EXPECT_EQ(w.table(), w.rebuiltTable());
    // With the rules off no overlap test stops a candidate the stroke already painted.
    bs.ignoreRules = true;
    BrushStroke free(BrushTool::Paint, layer, bs);
    Edit f = free.dabs(w, path);
    ids.clear();
    for (const Edit& x : std::get<EditBatch>(f.op).edits)
        if (const auto* ins = std::get_if<InsertOverride>(&x.op)) {
            EXPECT_TRUE(ids.insert(ins->record.id).second) << "candidate " << ins->record.id << " painted twice";
        }
    ASSERT_GE(ids.size(), 4u);
    ASSERT_TRUE(doc->applyGrouped(f, f.label));
    EXPECT_EQ(w.scatter().stats[size_t(li)].painted, ids.size());
}

TEST(EditorBrush, EraseMarksRocksDeletedByIdAndIgnoreRulesPaintsAnySlope) {
    const std::string dir = scratch("erase");
    auto doc = openLevel(dir);
    ASSERT_TRUE(doc);
    World& w = doc->world();
    const uint32_t layer = 3;  // stones: many, small
    const int li = w.scene().layerIndex(layer);
    BrushSettings bs;
    bs.radius = 6.f;
    bs.eraseShare = 1.f;
    bs.falloff = 0.f;
    const glm::vec2 c(-4.f, 4.f);
    std::vector<uint32_t> under;
    for (size_t k = w.scatter().layerBegin[size_t(li)]; k < w.scatter().layerBegin[size_t(li) + 1]; ++k) {
        const ScatterInstance& s = w.scatter().instances[k];
        if (glm::length(glm::vec2(s.position.x, s.position.z) - c) <= bs.radius) under.push_back(s.id);
    }
    ASSERT_GE(under.size(), 2u);
    const size_t before = layerRockCount(w, layer);
    BrushStroke erase(BrushTool::Erase, layer, bs);
    ASSERT_TRUE(doc->applyGrouped(erase.dab(w, c), "Erase rocks"));
    doc->seal();
    EXPECT_EQ(layerRockCount(w, layer), before - under.size());
    for (uint32_t k : under) {
        const InstanceOverride* o = w.scene().layers[size_t(li)].findOverride(k);
        ASSERT_TRUE(o);
        EXPECT_TRUE(o->deleted);
    }
    // A re-thin keeps them erased.
    ASSERT_TRUE(doc->apply(setProperty(*parseAddress("layers/3/density"), 18.f)));
    for (uint32_t k : under) EXPECT_LT(w.rowOf(Address::scattered(layer, k)), 0);
    ASSERT_TRUE(doc->undo());
    ASSERT_TRUE(doc->undo());
    EXPECT_EQ(layerRockCount(w, layer), before);
    // Ignore rules: a steep patch the layer refuses (stones want under 28 degrees) gets rocks.
    const Heightfield& T = *w.terrain();
    glm::vec2 steep(1e9f);
    for (float z = -50.f; z <= 50.f && steep.x > 1e8f; z += 2.f)
        for (float x = -50.f; x <= 50.f; x += 2.f)
            if (glm::degrees(std::acos(T.normal(x, z).y)) > 40.f) {
                steep = {x, z};
                break;
            }
    ASSERT_LT(steep.x, 1e8f) << "no steep ground on the default level";
    BrushSettings paint = bs;
    paint.radius = 1.5f;
    paint.strength = 100.f;
    BrushStroke refused(BrushTool::Paint, layer, paint);
    const size_t n0 = layerRockCount(w, layer);
    ASSERT_TRUE(doc->applyGrouped(refused.dab(w, steep), "Paint"));
    doc->seal();
    const size_t n1 = layerRockCount(w, layer);
    paint.ignoreRules = true;
    BrushStroke free(BrushTool::Paint, layer, paint);
    ASSERT_TRUE(doc->applyGrouped(free.dab(w, steep), "Paint"));
    doc->seal();
    EXPECT_GT(layerRockCount(w, layer), n1) << "ignore rules painted nothing on a " << glm::degrees(std::acos(T.normal(steep.x, steep.y).y)) << " degree slope";
    EXPECT_LE(n1 - n0, layerRockCount(w, layer) - n1);
    EXPECT_TRUE(ruleViolations(w, layer).empty());  // rocks painted with the rules off are exempt
}

TEST(EditorBrush, DepositBrushOffsetsCoverageOnceAndPaintsPresets) {
    const std::string dir = scratch("depbrush");
    auto doc = openLevel(dir);
    ASSERT_TRUE(doc);
    World& w = doc->world();
    const uint32_t layer = 3;
    BrushSettings bs;
    bs.radius = 5.f;
    bs.falloff = 0.f;
    bs.coverage = 0.3f;
    const glm::vec2 c(-4.f, 4.f);
    const Address rock = [&] {
        for (const Address& a : rocksOfLayer(w, layer)) {
            const long r = w.rowOf(a);
            const glm::vec3 p(w.table().model[size_t(r)][3]);
            if (glm::length(glm::vec2(p.x, p.z) - c) < 2.f) return a;
        }
        return Address();
    }();
    ASSERT_EQ(rock.kind, ObjectKind::LayerInstance);
    const float c0 = w.table().deposit[size_t(w.rowOf(rock))].coverage;
    BrushStroke stroke(BrushTool::Deposit, layer, bs);
    ASSERT_TRUE(doc->applyGrouped(stroke.dab(w, c), "Paint deposit"));
    Edit again = stroke.dab(w, c + glm::vec2(0.5f, 0.f));  // the same rock, a second dab: no more
    if (!std::get<EditBatch>(again.op).edits.empty()) {
        ASSERT_TRUE(doc->applyGrouped(again, "Paint deposit"));
    }
    doc->seal();
    EXPECT_NEAR(w.table().deposit[size_t(w.rowOf(rock))].coverage, std::min(1.f, c0 + 0.3f), 1e-5f);
    EXPECT_EQ(doc->history().undoSteps().size(), 1u);
    bs.depositMode = DepositBrushMode::Preset;
    bs.preset = "moss";
    BrushStroke presets(BrushTool::Deposit, layer, bs);
    ASSERT_TRUE(doc->applyGrouped(presets.dab(w, c), "Paint deposit"));
    doc->seal();
    EXPECT_EQ(w.table().preset[size_t(w.rowOf(rock))], w.presets().indexOf("moss"));
    ASSERT_TRUE(doc->undo());
    ASSERT_TRUE(doc->undo());
    EXPECT_NEAR(w.table().deposit[size_t(w.rowOf(rock))].coverage, c0, 1e-6f);
}

TEST(EditorTimeline, KeysMoveSnapDeleteAndEditsValidate) {
    const std::string dir = scratch("timeline");
    auto doc = openLevel(dir);
    ASSERT_TRUE(doc);
    World& w = doc->world();
    ASSERT_TRUE(doc->apply(setProperty(*parseAddress("layers/3/variation/coverage"), 0.f)));  // rows then take the curve's value as it is
    Timeline t = w.scene().timeline;
    t.fps = 24.f;
    t.duration = 10.f;
    const std::string target = "layers/3/deposit/coverage";
    t = withKey(t, w.scene(), target, 0.f, 0.f);
    t = withKey(t, w.scene(), target, 5.f, 1.f);
    t = withKey(t, w.scene(), target, 5.01f, 0.8f);  // within half a frame: replaces
    ASSERT_EQ(t.tracks.size(), 1u);
    ASSERT_EQ(t.tracks[0].keys.size(), 2u);
    EXPECT_EQ(std::get<float>(t.tracks[0].keys[1].value), 0.8f);
    ASSERT_TRUE(doc->apply(Edit{SetTimeline{t}, "Key"}));
    EXPECT_NEAR(w.table().deposit[w.table().layerBegin[2]].coverage, w.table().deposit[w.table().layerBegin[2]].coverage, 0.f);
    w.evaluate(2.5f);
    {
        Result<Curve> c = Curve::compile(t.tracks[0].keys, *depositProperties().find("coverage"));
        ASSERT_TRUE(c);
        // Rows of the layer take the curve's value (no spread).
        EXPECT_NEAR(w.table().deposit[w.table().layerBegin[2]].coverage, c->sampleScalar(2.5f), 1e-5f);
    }
    // Moving snaps to frames; landing on another key replaces it; delete drops empty tracks.
    std::vector<KeyRef> moved;
    Timeline m = movedKeys(t, {{0, 1}}, 0.3f, true, &moved);
    EXPECT_FLOAT_EQ(m.tracks[0].keys[1].time, std::round(5.3f * 24.f) / 24.f);
    ASSERT_EQ(moved.size(), 1u);
    Timeline onto = movedKeys(t, {{0, 1}}, -5.f, true, &moved);
    ASSERT_EQ(onto.tracks[0].keys.size(), 1u);
    EXPECT_EQ(std::get<float>(onto.tracks[0].keys[0].value), 0.8f);
    EXPECT_TRUE(withoutKeys(t, {{0, 0}, {0, 1}}).tracks.empty());
    // Interpolation and slopes.
    Timeline lin = withInterp(t, {{0, 0}}, KeyInterp::Linear, w.scene());
    EXPECT_EQ(lin.tracks[0].keys[0].interp, KeyInterp::Linear);
    Timeline sl = withSlopes(t, {0, 0}, 0.5f, 0.25f);
    ASSERT_TRUE(sl.tracks[0].keys[0].outSlope);
    EXPECT_EQ(sl.tracks[0].keys[0].outSlope->x, 0.25f);
    // The edit validates as the reader does: keys out of order, unknown targets.
    Timeline bad = t;
    std::swap(bad.tracks[0].keys[0].time, bad.tracks[0].keys[1].time);
    Result<Edit> r = w.apply(Edit{SetTimeline{bad}, "bad"});
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().find("out of order"), std::string::npos) << r.error();
    Timeline ghost = t;
    ghost.tracks[0].target = "layers/99/deposit/coverage";
    EXPECT_FALSE(w.apply(Edit{SetTimeline{ghost}, "bad"}));
    // Undo restores the timeline and the rows.
    ASSERT_TRUE(doc->undo());
    EXPECT_TRUE(w.scene().timeline.tracks.empty());
    EXPECT_EQ(w.table(), w.rebuiltTable());
}

TEST(EditorTimeline, PlaybackFollowsTheClockInWholeFramesLoopsAndStops) {
    Timeline t;
    t.fps = 24.f;
    t.duration = 2.f;
    Playback p;
    p.playing = true;
    p.loop = true;
    double exact = 0.0;
    // A slow frame (0.3 s) drops frames: time keeps the clock, shown on a whole frame.
    float shown = advancePlayhead(p, t, exact, 0.3, &exact);
    EXPECT_NEAR(exact, 0.3, 1e-9);
    EXPECT_FLOAT_EQ(shown, std::floor(0.3f * 24.f) / 24.f);
    shown = advancePlayhead(p, t, exact, 1.9, &exact);  // past the end: wraps into the loop
    EXPECT_NEAR(exact, 0.2, 1e-6);
    EXPECT_TRUE(p.playing);
    t.loop = {0.5f, 1.5f};
    exact = 1.4;
    shown = advancePlayhead(p, t, exact, 0.2, &exact);
    EXPECT_NEAR(exact, 0.6, 1e-6);
    p.loop = false;
    exact = 1.4;
    shown = advancePlayhead(p, t, exact, 0.2, &exact);
    EXPECT_FALSE(p.playing);
    EXPECT_FLOAT_EQ(shown, 1.5f);
    // Half speed: half the time.
    p = {true, true, 0.5f};
    t.loop = {0.f, 0.f};
    exact = 0.0;
    advancePlayhead(p, t, exact, 1.0, &exact);
    EXPECT_NEAR(exact, 0.5, 1e-9);
    // 150 script frames of 1/60 s land exactly on 2.5 s (frame 60 at 24 fps).
    exact = 0.0;
    p = {true, true, 1.f};
    t.duration = 10.f;
    for (int i = 0; i < 150; ++i) shown = advancePlayhead(p, t, exact, 1.0 / 60.0, &exact);
    EXPECT_FLOAT_EQ(shown, 2.5f);
}

TEST(EditorTimeline, TheRulerZoomsAboutTheCursorAndPansInsideTheDuration) {
    Timeline t;
    t.fps = 24.f;
    t.duration = 10.f;
    // Empty: the whole duration.
    EXPECT_EQ(resolvedView({}, t), (TimeView{0.f, 10.f}));
    // Zooming in twice about 7.5 s keeps 7.5 s at the same place across the ruler (75 %).
    TimeView v = zoomedView({}, t, 7.5f, 0.5f);
    EXPECT_FLOAT_EQ(v.t1 - v.t0, 5.f);
    EXPECT_NEAR((7.5f - v.t0) / (v.t1 - v.t0), 0.75f, 1e-5f);
    v = zoomedView(v, t, 7.5f, 0.5f);
    EXPECT_FLOAT_EQ(v.t1 - v.t0, 2.5f);
    EXPECT_NEAR((7.5f - v.t0) / (v.t1 - v.t0), 0.75f, 1e-5f);
    // Panning stops at the ends and keeps the width.
    TimeView p = pannedView(v, t, 100.f);
    EXPECT_EQ(p, (TimeView{7.5f, 10.f}));
    p = pannedView(v, t, -100.f);
    EXPECT_EQ(p, (TimeView{0.f, 2.5f}));
    // Never narrower than two frames, never wider than the duration, whatever the factor.
    for (int i = 0; i < 40; ++i) v = zoomedView(v, t, 9.99f, 0.5f);
    EXPECT_NEAR(v.t1 - v.t0, 2.f / 24.f, 1e-5f);
    EXPECT_LE(v.t1, 10.f);
    for (int i = 0; i < 40; ++i) v = zoomedView(v, t, 3.f, 2.f);
    EXPECT_EQ(v, (TimeView{0.f, 10.f}));
    // A view made for a longer timeline is clamped into a shorter one.
    t.duration = 4.f;
    EXPECT_EQ(resolvedView({6.f, 9.f}, t), (TimeView{1.f, 4.f}));
    EXPECT_EQ(zoomedView({2.f, 3.f}, t, 2.5f, std::nanf("")), (TimeView{2.f, 3.f}));
    // Far along a very long timeline at a high frame rate (floats 1/16 s apart there), the view
    // still has a width: the ruler never divides by zero.
    t.duration = 6e5f;
    t.fps = 1000.f;
    v = {};
    for (int i = 0; i < 200; ++i) v = zoomedView(v, t, 599999.f, 0.5f);
    EXPECT_GT(v.t1 - v.t0, 1.f);
    EXPECT_LE(v.t1, 6e5f);
    EXPECT_GE(v.t0, 0.f);
}

TEST(EditorPresets, DuplicateRenameDeleteAssignAndSaveBesideTheScene) {
    const std::string dir = scratch("presets");
    auto doc = openLevel(dir);
    ASSERT_TRUE(doc);
    World& w = doc->world();
    ASSERT_EQ(freePresetName(w.presets(), "snow"), "snow_copy");
    Result<Edit> dup = duplicatePresetEdit(w, "snow", "my_moss");
    ASSERT_TRUE(dup);
    ASSERT_TRUE(doc->apply(*dup));
    ASSERT_TRUE(w.presets().find("my_moss"));
    ASSERT_TRUE(doc->apply(setProperty(*parseAddress("presets/my_moss/deposit_color"), glm::vec3(0.3f, 0.5f, 0.2f))));
    const long row = long(w.table().layerBegin[1]);
    const glm::vec3 colour0 = w.table().deposit[size_t(row)].depositColor;
    ASSERT_TRUE(doc->apply(assignPresetEdit({Address::layer(2)}, "my_moss")));
    EXPECT_EQ(w.table().preset[size_t(row)], w.presets().indexOf("my_moss"));
    EXPECT_EQ(w.presets().find("my_moss")->params.depositColor, glm::vec3(0.3f, 0.5f, 0.2f));
    EXPECT_GT(glm::length(w.table().deposit[size_t(row)].depositColor - colour0), 0.2f) << "the layer's rocks take the new colour (with their hue variation)";
    // Used: delete is refused, with who uses it.
    Result<Edit> del = deletePresetEdit(w, "my_moss");
    ASSERT_FALSE(del);
    EXPECT_NE(del.error().find("layers/2/deposit/preset"), std::string::npos) << del.error();
    EXPECT_FALSE(deletePresetEdit(w, "snow")) << "a built-in cannot be deleted";
    EXPECT_FALSE(renamePresetEdit(w, "snow", "ice")) << "a built-in keeps its name";
    // Rename: the layer follows.
    Result<Edit> ren = renamePresetEdit(w, "my_moss", "green");
    ASSERT_TRUE(ren) << ren.error();
    ASSERT_TRUE(doc->apply(*ren));
    EXPECT_FALSE(w.presets().find("my_moss"));
    EXPECT_EQ(w.scene().layers[1].deposit.preset, "green");
    EXPECT_EQ(w.table().preset[size_t(row)], w.presets().indexOf("green"));
    EXPECT_TRUE(doc->presetUnsaved("green"));
    // Saving the scene saves the preset into presets/ (atomically, read back).
    ASSERT_TRUE(doc->save());
    EXPECT_TRUE(fs::exists(dir + "/presets/green.json"));
    EXPECT_FALSE(doc->presetUnsaved("green"));
    Result<std::unique_ptr<Document>> again = Document::open(doc->path());
    ASSERT_TRUE(again) << again.error();
    const DepositPreset* g = (*again)->world().presets().find("green");
    ASSERT_TRUE(g);
    EXPECT_EQ(g->params.depositColor, glm::vec3(0.3f, 0.5f, 0.2f));
    EXPECT_EQ(g->origin, PresetOrigin::User);
    // Delete (once nothing uses it): the file steps aside on save, nothing is lost.
    ASSERT_TRUE(doc->apply(assignPresetEdit({Address::layer(2)}, "moss")));
    Result<Edit> gone = deletePresetEdit(w, "green");
    ASSERT_TRUE(gone) << gone.error();
    ASSERT_TRUE(doc->apply(*gone));
    ASSERT_TRUE(doc->save());
    EXPECT_FALSE(fs::exists(dir + "/presets/green.json"));
    EXPECT_TRUE(fs::exists(dir + "/presets/green.json.deleted"));
    // And undo brings the preset back in the document.
    ASSERT_TRUE(doc->undo());
    EXPECT_TRUE(w.presets().find("green"));
    EXPECT_EQ(w.table(), w.rebuiltTable());
}

TEST(EditorRepetition, CopiesScoreOneDecorrelateLowersTheFigureInOneStep) {
    const std::string dir = scratch("repetition");
    auto doc = openLevel(dir);
    ASSERT_TRUE(doc);
    World& w = doc->world();
    const uint32_t layer = 3;
    const RepetitionReport r0 = measureRepetition(w, layer);
    ASSERT_GT(r0.rocks, 100u);
    ASSERT_EQ(r0.score.size(), r0.rocks);
    for (float s : r0.score) ASSERT_TRUE(s >= 0.f && s <= 1.f);
    // Copies: every rock given the same rotation and texture look: the figure goes to ~1.
    std::vector<Edit> same;
    for (const Address& a : rocksOfLayer(w, layer)) {
        same.push_back(setProperty(a.with("rotation"), glm::vec3(0.f, 30.f, 0.f)));
        same.push_back(setProperty(a.with("scale"), glm::vec3(0.3f)));
    }
    ASSERT_TRUE(doc->apply(batch(std::move(same), "copies")));
    const RepetitionReport copies = measureRepetition(w, layer);
    EXPECT_GT(copies.figure, 0.5f) << "rocks of one rotation and scale must score high (their deposit variation still differs)";
    EXPECT_GT(copies.figure, r0.figure + 0.1f);
    size_t changed = 0;
    const Edit e = decorrelate(w, layer, 0.25f, 0.5f, &changed);
    EXPECT_GT(changed, 0u);
    const size_t steps = doc->history().undoSteps().size();
    ASSERT_TRUE(doc->apply(e));
    EXPECT_EQ(doc->history().undoSteps().size(), steps + 1);
    const RepetitionReport after = measureRepetition(w, layer);
    EXPECT_LT(after.figure, copies.figure * 0.9f) << copies.figure << " -> " << after.figure;
    EXPECT_EQ(layerRockCount(w, layer), copies.rocks) << "decorrelate keeps every rock";
    ASSERT_TRUE(doc->undo());
    EXPECT_NEAR(measureRepetition(w, layer).figure, copies.figure, 1e-6f);
}
