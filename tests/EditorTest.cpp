// The editor's logic without a window (editor/core): the document and its history, dirty state,
// saving and recovery, background terrain rebuilds, selection, the rock tools, the camera and its
// navigation presets, preferences, scripts and the inspector's model.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <glm/gtc/quaternion.hpp>

#include "RandomEdits.h"
#include "core/CameraNav.h"
#include "core/Document.h"
#include "core/FileIO.h"
#include "core/Inspect.h"
#include "core/Prefs.h"
#include "core/Script.h"
#include "core/Selection.h"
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
    const Address cov = Address::layer(1).with("deposit", "coverage");
    // A slider drag: three merged sets are one step; the seal ends it.
    for (float v : {0.2f, 0.4f, 0.6f}) ASSERT_TRUE(d->apply(setProperty(cov, v), true));
    d->seal();
    EXPECT_EQ(d->history().undoSteps().size(), 1u);
    ASSERT_TRUE(d->apply(setProperty(Address::of(ObjectKind::Sun).with("", "intensity"), 2.f)));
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
    ASSERT_TRUE(d->apply(setProperty(Address::layer(2).with("", "spacing"), 2.5f)));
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
    EXPECT_FALSE(fs::path((*r)->scene().asset.mesh).is_absolute());
    fs::create_directories(dir + "/elsewhere/deeper");
    ASSERT_TRUE((*r)->saveAs(dir + "/elsewhere/deeper/copy.json"));
    Result<Scene> copy = loadScene(dir + "/elsewhere/deeper/copy.json");
    ASSERT_TRUE(copy) << copy.error();
    EXPECT_EQ(fs::weakly_canonical(copy->resolve(copy->asset.mesh)), fs::weakly_canonical(back->resolve(back->asset.mesh)));
    EXPECT_TRUE(fs::exists(copy->resolve(copy->asset.mesh)));
    EXPECT_TRUE(Document::open(dir + "/elsewhere/deeper/copy.json"));
    // A failed save (a full disk) keeps the document dirty and the file as it was.
    ASSERT_TRUE(d->apply(setProperty(Address::layer(2).with("", "spacing"), 3.f)));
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
    ASSERT_TRUE(d->apply(setProperty(Address::layer(1).with("deposit", "coverage"), 0.9f)));
    ASSERT_TRUE(d->apply(Edit{InsertInstance{Instance{.id = 77, .position = {1, 2, 3}}, 0}, "Add"}));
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
    const Edit e = setProperty(Address::of(ObjectKind::Terrain).with("erosion", "droplets"), 20000, "droplets");
    EXPECT_TRUE(Document::needsBackground(e));
    EXPECT_FALSE(Document::needsBackground(setProperty(Address::of(ObjectKind::Terrain).with("deposit", "coverage"), 0.5f)));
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
    ASSERT_TRUE(d->applyInBackground(setProperty(Address::of(ObjectKind::Terrain).with("erosion", "droplets"), 400000)));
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
    s.set({Address::layer(2).with("", "spacing")});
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
    ASSERT_TRUE(d->apply(setProperty(Address::layer(rock.id).with("", "spacing"), L.spacing * 1.01f)));  // regenerate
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
    ASSERT_TRUE(d->apply(setProperty(a.with("deposit", "coverage"), 0.95f)));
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
    EXPECT_EQ(secs[2].block, "variation");
    secs = sectionsFor(w, {Address::of(ObjectKind::Terrain)});
    ASSERT_GE(secs.size(), 2u);
    EXPECT_TRUE(secs[0].background);
    EXPECT_TRUE(secs[1].background);
    // Rocks of both kinds share their deposit only.
    ASSERT_TRUE(d->apply(Edit{InsertInstance{Instance{.id = 5}, 0}, "Add"}));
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
