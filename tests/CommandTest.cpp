// The editor's command layer without a window (editor/core): every menu item, toolbar button,
// context menu entry, default key and script verb resolves to one registered command; the keymap
// takes the user's overrides from the preferences, and refuses a conflict or an unknown id with
// one line naming the file, the key and both commands; the palette's search; commands that say
// why they cannot run, and change the document only through edits; the session's timeline
// edits are per key; the gizmo's handles and drags.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <glm/gtc/quaternion.hpp>
#include <set>

#include "CommandRegistry.h"
#include "RandomEdits.h"
#include "anim/Curve.h"
#include "core/CameraNav.h"
#include "core/Commands.h"
#include "core/Gizmo.h"
#include "core/Menus.h"
#include "core/ScriptVerbs.h"
#include "core/Session.h"
#include "export/LevelExport.h"

using namespace scree;
using namespace scree::editor;
namespace fs = std::filesystem;

namespace {
const std::string kDefault = std::string(SCREE_CONTENT_DIR) + "/scenes/default.json";

std::string scratch(const std::string& name) {
    const fs::path p = fs::temp_directory_path() / ("scree_command_test_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(p);
    fs::create_directories(p);
    return p.string();
}

using scree::editor::cmdtest::registry;

// A session on the default level (quick to rebuild), saved into `dir`, its timeline kept.
struct Fixture {
    Session s;
    explicit Fixture(const std::string& dir, bool animated = false) {
        s.scripted = true;
        s.commands = &registry();
        s.applyPreferences(Prefs{});
        s.view.size = glm::vec2(800, 500);
        Result<Scene> sc = loadScene(kDefault);
        EXPECT_TRUE(sc) << sc.error();
        Scene q = animated ? test::quickLevel(*sc) : test::stillLevel(*sc);
        rebaseScenePaths(q, "");
        EXPECT_TRUE(saveScene(q, dir + "/level.json"));
        EXPECT_TRUE(s.openDocument(dir + "/level.json"));
    }
    Status run(const std::string& id, const CommandArgs& a = {}) { return registry().run(id, s, a); }
};
}  // namespace

TEST(Commands, EveryMenuToolbarContextMenuKeyAndScriptVerbIsARegisteredCommand) {
    const CommandRegistry& r = registry();
    std::set<std::string> ids;
    for (const Command& c : r.all()) {
        EXPECT_TRUE(ids.insert(c.id).second) << c.id << " registered twice";
        EXPECT_NE(c.id.find('.'), std::string::npos) << c.id << ": ids are family.action";
        EXPECT_FALSE(c.label.empty()) << c.id;
        EXPECT_TRUE(c.run) << c.id;
        for (const std::string& k : c.keys) EXPECT_TRUE(parseChord(k)) << c.id << ": " << k;
    }
    size_t items = 0;
    for (const Menu& m : menuBar())
        for (const MenuItem& i : m.items)
            if (!i.command.empty()) {
                EXPECT_TRUE(r.find(i.command)) << m.title << " > " << i.command;
                ++items;
            }
    EXPECT_GT(items, 50u);
    for (const auto* list : {&toolbarCommands(), &layerMenuCommands(), &cameraMenuCommands(), &keyMenuCommands(), &transportCommands()})
        for (const std::string& id : *list)
            if (!id.empty()) {
                EXPECT_TRUE(r.find(id)) << id;
            }
    // The lists a menu fills: a recent file, a camera.
    EXPECT_TRUE(r.find("file.open_recent"));
    EXPECT_TRUE(r.find("view.camera"));
    // Every default key of both navigation presets names a command; no chord runs two commands in
    // one context.
    for (Navigation n : {Navigation::Unreal, Navigation::Blender}) {
        const Keymap k = Keymap::defaults(r, n);
        EXPECT_GE(k.bindings().size(), 35u);
        for (size_t i = 0; i < k.bindings().size(); ++i) {
            const Binding& b = k.bindings()[i];
            EXPECT_TRUE(r.find(b.command)) << b.command;
            for (size_t j = i + 1; j < k.bindings().size(); ++j)
                EXPECT_FALSE(b.chord == k.bindings()[j].chord && b.where == k.bindings()[j].where)
                    << chordText(b.chord) << ": " << b.command << " and " << k.bindings()[j].command;
        }
    }
    // Every script verb: an action runs registered commands; input, checks and the session's verbs run none.
    for (const ScriptVerb& v : scriptVerbs()) {
        if (v.family != VerbFamily::Action) {
            EXPECT_TRUE(v.commands.empty()) << v.verb;
            continue;
        }
        for (const std::string& c : v.commands) EXPECT_TRUE(r.find(c)) << v.verb << " -> " << c;
        if (std::string_view(v.verb) != "run") {
            EXPECT_FALSE(v.commands.empty()) << v.verb;
        }
    }
    // And its words resolve to one of them.
    struct Line {
        const char* text;
        const char* command;
    };
    const Line lines[] = {{"save", "file.save"}, {"save out.json", "file.save_as"}, {"gizmo rotate", "gizmo.rotate"}, {"tool paint", "tool.paint"},
                          {"tab left presets", "panel.presets"}, {"tab bottom history", "panel.history"}, {"overlay spread", "view.overlay_spread"},
                          {"show prefs", "file.preferences"}, {"preset-give snow layer 2", "preset.give_layer"}, {"undo 3", "edit.undo"},
                          {"undo-all", "edit.undo"}, {"run view.frame_all", "view.frame_all"}, {"camera-from main", "view.camera"}};
    for (const Line& l : lines) {
        Result<std::vector<ScriptCommand>> p = parseScript(l.text, "t.txt");
        ASSERT_TRUE(p && p->size() == 1) << l.text;
        Result<CommandCall> call = actionFor(p->front());
        ASSERT_TRUE(call) << l.text << ": " << call.error();
        EXPECT_EQ(call->command, l.command) << l.text;
        EXPECT_TRUE(r.find(call->command)) << l.text;
    }
    EXPECT_FALSE(actionFor(parseScript("expect-dirty yes", "t.txt")->front()));
}

TEST(Commands, AKeymapOverrideFromThePreferencesTakesEffect) {
    const std::string dir = scratch("keys");
    const std::string file = dir + "/editor.json";
    std::ofstream(file) << R"({"keys": {"file.save_as": "Ctrl+Alt+S", "edit.redo": "Ctrl+Shift+Z, F5", "view.frame_all": "", "nav.orbit": "Alt+MMB"}})";
    Result<Prefs> p = loadPrefs(file);
    ASSERT_TRUE(p) << p.error();
    Keymap k = Keymap::defaults(registry(), p->navigation);
    EXPECT_TRUE(k.applyOverrides(p->keys, registry(), file).empty());
    auto runs = [&](const char* chord, KeyContext where = KeyContext::Global) {
        std::vector<const Binding*> b = k.lookup(*parseChord(chord), where);
        return b.empty() ? std::string() : b.front()->command;
    };
    EXPECT_EQ(runs("Ctrl+Alt+S"), "file.save_as");
    EXPECT_EQ(runs("Ctrl+Shift+S"), "");  // its default is gone
    EXPECT_EQ(runs("F5"), "edit.redo");
    EXPECT_EQ(runs("Ctrl+Y"), "");
    EXPECT_EQ(k.textFor("edit.redo"), "Ctrl+Shift+Z, F5");
    EXPECT_EQ(k.textFor("view.frame_all"), "");  // unbound
    EXPECT_EQ(runs("Home"), "");
    EXPECT_EQ(runs("Home", KeyContext::Timeline), "timeline.view_all");  // the timeline's own Home stays
    EXPECT_EQ(runs("Ctrl+S"), "file.save");  // the rest stay
    // The navigation slot: Alt + middle now orbits, Alt + left no longer does.
    EXPECT_EQ(k.textFor("nav.orbit"), "Alt+MMB");
    ViewCamera cam = ViewCamera::fromCamera(Camera{"c", {10.f, 8.f, 20.f}, {0.f, 1.f, 0.f}, 50.f});
    NavInput in;
    in.middle = in.alt = in.dragging = in.hovered = true;
    in.mouseDelta = {40.f, 0.f};
    ViewCamera o = cam;
    EXPECT_TRUE(navigate(o, k.nav(), in));
    EXPECT_LT(glm::length(o.pivot - cam.pivot), 1e-5f);  // orbited about the pivot, not panned
    NavInput left = in;
    left.middle = false, left.left = true;
    ViewCamera l = cam;
    EXPECT_FALSE(navigate(l, k.nav(), left));
    // A session takes them with its preferences, and saves them back.
    Session s;
    s.commands = &registry();
    s.applyPreferences(*p);
    EXPECT_EQ(s.keymap.textFor("file.save_as"), "Ctrl+Alt+S");
    ASSERT_TRUE(savePrefs(s.prefs, dir + "/again.json"));
    Result<Prefs> again = loadPrefs(dir + "/again.json");
    ASSERT_TRUE(again);
    EXPECT_EQ(again->keys, p->keys);
}

TEST(Commands, AConflictOrAnUnknownIdIsOneLineNamingTheFileTheKeyAndBothCommandsAndTheDefaultsStay) {
    std::map<std::string, std::string> keys = {{"view.frame_all", "Ctrl+S"}, {"file.sav", "F5"}, {"edit.undo", "Ctrl+Shfit+Z"}, {"nav.look", "Q+RMB"}};
    Keymap k = Keymap::defaults(registry(), Navigation::Unreal);
    const std::vector<std::string> problems = k.applyOverrides(keys, registry(), "/home/me/.config/scree/editor.json");
    ASSERT_EQ(problems.size(), 4u);
    for (const std::string& p : problems) {
        EXPECT_EQ(p.rfind("/home/me/.config/scree/editor.json: keys: ", 0), 0u) << p;
        EXPECT_EQ(p.find('\n'), std::string::npos) << p;
    }
    auto has = [&](const char* a, const char* b, const char* c) {
        for (const std::string& p : problems)
            if (p.find(a) != std::string::npos && p.find(b) != std::string::npos && p.find(c) != std::string::npos) return true;
        return false;
    };
    EXPECT_TRUE(has("Ctrl+S", "file.save", "view.frame_all"));
    EXPECT_TRUE(has("file.sav", "not a command", "\""));
    EXPECT_TRUE(has("edit.undo", "Shfit", "not"));
    // The defaults stay in force.
    EXPECT_EQ(k.textFor("view.frame_all"), "Home");
    EXPECT_EQ(k.textFor("file.save"), "Ctrl+S");
    EXPECT_EQ(k.textFor("edit.undo"), "Ctrl+Z");
    EXPECT_EQ(k.textFor("nav.look"), "RMB");
    // Through a session, the problems are error messages.
    Session s;
    s.scripted = true;
    s.commands = &registry();
    Prefs p;
    p.keys = keys;
    s.applyPreferences(p);
    size_t errors = 0;
    for (const Message& m : s.messages()) errors += m.error;
    EXPECT_EQ(errors, 4u);
}

TEST(Commands, ThePaletteFindsCommandsByTheirLettersInOrder) {
    const CommandRegistry& r = registry();
    auto first = [&](const char* q) {
        const std::vector<PaletteHit> h = searchCommands(r, q);
        return h.empty() ? std::string() : h.front().command->id;
    };
    EXPECT_EQ(first("save as"), "file.save_as");
    EXPECT_EQ(first("undo"), "edit.undo");
    EXPECT_EQ(first("frame sel"), "view.frame_selection");
    EXPECT_EQ(first("dupl lay"), "layer.duplicate");
    EXPECT_EQ(first("timeline.curves"), "timeline.curves");
    EXPECT_TRUE(searchCommands(r, "qqqzz").empty());
    EXPECT_EQ(searchCommands(r, "").size(), r.all().size());
    EXPECT_EQ(fuzzyScore("Save As...", "xyz"), -1);
    EXPECT_GT(fuzzyScore("Save As...", "sa"), fuzzyScore("Screenshot at a resolution...", "sa"));
}

TEST(Commands, CommandsSayWhyTheyCannotRunAndChangeTheDocumentOnlyThroughEdits) {
    Fixture f(scratch("why"));
    Session& s = f.s;
    const CommandRegistry& r = registry();
    EXPECT_EQ(r.whyNot("edit.duplicate", s), "select one or more rocks first");
    EXPECT_EQ(r.whyNot("edit.undo", s), "nothing to undo");
    EXPECT_EQ(r.whyNot("timeline.delete_keys", s), "select keys in the timeline first");
    EXPECT_EQ(r.whyNot("no.such", s), "no command \"no.such\"");
    Status refused = f.run("edit.delete");
    ASSERT_FALSE(refused);
    EXPECT_EQ(refused.error(), "edit.delete: select one or more rocks first");
    // A rock selected: duplicate runs, as one undoable step.
    s.selection.set({rocksOfLayer(s.world(), 1).front()});
    EXPECT_EQ(r.whyNot("edit.duplicate", s), "");
    ASSERT_TRUE(f.run("edit.duplicate"));
    EXPECT_EQ(s.document().history().undoSteps().size(), 1u);
    EXPECT_EQ(s.scene().instances.size(), 1u);
    EXPECT_EQ(s.selection.items().front().kind, ObjectKind::Instance);  // the copy is selected
    EXPECT_EQ(r.label(*r.find("edit.undo"), s), "Undo " + s.document().history().undoSteps().back().forward.label);
    // Every command that says it edits the document leaves a step or says why not; those that do
    // not say so leave the document alone.
    const std::string before = serializeScene(s.scene());
    for (const char* id : {"view.frame_all", "gizmo.rotate", "tool.paint", "tool.select", "panel.history", "timeline.curves", "brush.larger", "gizmo.space"}) {
        ASSERT_TRUE(f.run(id)) << id;
        EXPECT_FALSE(r.find(id)->editsDocument) << id;
    }
    EXPECT_EQ(serializeScene(s.scene()), before);
    EXPECT_EQ(s.view.gizmo, GizmoMode::Rotate);
    EXPECT_TRUE(s.view.local);
    // Undo while a drag is going on waits.
    s.view.interacting = true;
    EXPECT_EQ(r.whyNot("edit.undo", s), "finish the drag first");
    s.view.interacting = false;
    ASSERT_TRUE(f.run("edit.undo"));
    EXPECT_TRUE(s.scene().instances.empty());
    // Arguments: a layer by id; refused with the reason when it is not there.
    ASSERT_TRUE(f.run("layer.rename", {"2", "gravel"}));
    EXPECT_EQ(s.scene().layers[1].name, "gravel");
    EXPECT_FALSE(f.run("layer.rename", {"9", "x"}));
    ASSERT_TRUE(f.run("edit.set", {"sun/intensity", "2.5"}));
    EXPECT_EQ(s.scene().sun.intensity, 2.5f);
    EXPECT_FALSE(f.run("edit.set", {"sun/intensity", "lots"}));
}

TEST(Commands, TheSessionsTimelineEditsAreKeyByKeyAndTheKeyButtonKeysTheCurvesValue) {
    Fixture f(scratch("keys_session"), true);
    Session& s = f.s;
    s.setPlayhead(3.f);  // between the stones' keys (1.5 s and 4.5 s)
    const std::string target = "layers/3/deposit/coverage";
    const Track before = *findTrack(s.scene().timeline, target);
    // The inspector's key button at 3 s: the curve's value there (a spread track's own value),
    // not the document's; the curve keeps its shape.
    Result<Curve> c = Curve::compile(before.keys, *depositProperties().find("coverage"));
    ASSERT_TRUE(c);
    const float there = c->sampleScalar(3.f);
    ASSERT_TRUE(f.run("timeline.key", {target}));
    const Track& after = *findTrack(s.scene().timeline, target);
    ASSERT_EQ(after.keys.size(), before.keys.size() + 1);
    Result<Curve> c2 = Curve::compile(after.keys, *depositProperties().find("coverage"));
    ASSERT_TRUE(c2);
    for (float t : {0.f, 0.7f, 1.5f, 2.3f, 3.f, 4.f, 5.f}) EXPECT_NEAR(c2->sampleScalar(t), c->sampleScalar(t), 1e-4f) << t;  // the shape kept
    EXPECT_FLOAT_EQ(std::get<float>(after.keys[1].value), there);
    // The step is a per-key edit, not the whole timeline.
    const Edit& step = s.document().history().undoSteps().back().forward;
    EXPECT_TRUE(std::holds_alternative<InsertKey>(step.op)) << step.label;
    // In a Bezier segment too: the key takes the curve's slope, its neighbours keep their tangents.
    for (const auto& [t, v] : std::vector<std::pair<float, float>>{{0.f, 2.f}, {4.f, 5.f}, {6.f, 3.f}}) {
        s.setPlayhead(t);
        ASSERT_TRUE(f.run("timeline.key", {"sun/intensity", std::to_string(v)}));
    }
    Result<Curve> sun = Curve::compile(findTrack(s.scene().timeline, "sun/intensity")->keys, *sunProperties().find("intensity"));
    ASSERT_TRUE(sun);
    s.setPlayhead(2.25f);
    ASSERT_TRUE(f.run("timeline.key", {"sun/intensity"}));
    ASSERT_EQ(findTrack(s.scene().timeline, "sun/intensity")->keys.size(), 4u);
    Result<Curve> sun2 = Curve::compile(findTrack(s.scene().timeline, "sun/intensity")->keys, *sunProperties().find("intensity"));
    ASSERT_TRUE(sun2);
    for (float t = 0.f; t <= 6.f; t += 0.125f) EXPECT_NEAR(sun2->sampleScalar(t), sun->sampleScalar(t), 2e-4f) << t;
    s.setPlayhead(3.f);
    // Deleting the key at the playhead, by its command: back to the two keys.
    ASSERT_TRUE(f.run("timeline.delete_key_at", {target}));
    EXPECT_EQ(findTrack(s.scene().timeline, target)->keys.size(), before.keys.size());
    // Selected keys by id survive an undo that puts them back.
    s.timeline.keys = {{target, before.keys[0].id}};
    ASSERT_TRUE(f.run("timeline.interp_constant"));
    EXPECT_EQ(findTrack(s.scene().timeline, target)->keys[0].interp, KeyInterp::Constant);
    s.undo();
    EXPECT_EQ(s.timeline.keys.size(), 1u);
    EXPECT_EQ(findTrack(s.scene().timeline, target)->keys[0].interp, before.keys[0].interp);
}

TEST(Gizmo, HandlesAreWhereTheyAreDrawnAndDragsMoveRotateAndScaleByTheirRules) {
    Fixture f(scratch("gizmo"));
    Session& s = f.s;
    const World& w = s.world();
    const Address rock = rocksOfLayer(w, 1).front();
    s.selection.set({rock});
    s.frameSelection();
    const GizmoView v = GizmoView::of(s.camera, glm::vec2(800, 500), 1.f);
    const GizmoFrame frame = gizmoFrame(w, s.selection.rocks(), false, v);
    ASSERT_TRUE(frame.valid);
    const Pose start = *poseOf(w, rock);
    EXPECT_LT(glm::length(frame.pivot - start.position), 1e-5f);
    // Each handle is hit where a script grabs it, in its mode.
    const std::pair<GizmoMode, std::vector<Handle>> modes[] = {
        {GizmoMode::Translate, {Handle::X, Handle::Y, Handle::Z, Handle::Ground}},
        {GizmoMode::Rotate, {Handle::RX, Handle::RY, Handle::RZ}},
        {GizmoMode::Scale, {Handle::SX, Handle::SY, Handle::SZ, Handle::SUniform}}};
    for (const auto& [mode, handles] : modes)
        for (Handle h : handles) EXPECT_EQ(hitGizmo(mode, frame, v, handlePoint(h, frame, v)), h) << int(h);
    EXPECT_EQ(hitGizmo(GizmoMode::Translate, frame, v, glm::vec2(3, 3)), Handle::None);
    // A click on a handle without a move: no edit.
    const glm::vec2 atX = handlePoint(Handle::X, frame, v);
    GizmoDrag click(Handle::X, atX, w, s.selection.rocks(), frame, v);
    EXPECT_TRUE(std::get<EditBatch>(click.update(atX, false, w, v).op).edits.empty());
    // Along X: only x changes; Ctrl snaps the travel to half metres.
    const glm::vec2 screenX = handlePoint(Handle::X, frame, v) - v.project(frame.pivot);
    for (bool snap : {false, true}) {
        GizmoDrag d(Handle::X, atX, w, s.selection.rocks(), frame, v);
        Edit e = d.update(atX + glm::normalize(screenX) * 57.f, snap, w, v);
        ASSERT_FALSE(std::get<EditBatch>(e.op).edits.empty());
        EXPECT_EQ(e.label, "Move rock");
        ASSERT_TRUE(s.tryEdit(e));
        const Pose p = *poseOf(s.world(), rock);
        EXPECT_GT(p.position.x - start.position.x, 0.05f);
        EXPECT_NEAR(p.position.y, start.position.y, 1e-3f);
        EXPECT_NEAR(p.position.z, start.position.z, 1e-3f);
        if (snap) {
            EXPECT_NEAR(std::fmod(p.position.x - start.position.x + 1e-4f, 0.5f), 0.f, 2e-3f);
        }
        s.undo();
    }
    // About Y: the rotation turns about +Y by the angle the mouse travels, 15 degree steps with Ctrl.
    GizmoDrag r(Handle::RY, handlePoint(Handle::RY, frame, v), w, s.selection.rocks(), frame, v);
    Edit re = r.update(handlePoint(Handle::RY, frame, v) + glm::vec2(60.f, 10.f), true, w, v);
    ASSERT_TRUE(s.tryEdit(re));
    const Pose pr = *poseOf(s.world(), rock);
    const glm::quat turn = pr.rotation * glm::inverse(start.rotation);
    const float deg = glm::degrees(2.f * std::acos(std::min(1.f, std::fabs(turn.w))));
    EXPECT_NEAR(std::fmod(deg + 0.01f, 15.f), 0.f, 0.05f) << deg;
    EXPECT_GT(std::fabs(glm::normalize(glm::vec3(turn.x, turn.y, turn.z)).y), 0.999f);
    s.undo();
    // Uniform scale: up-right doubles in 100 points; the position stays for one rock.
    GizmoDrag sc(Handle::SUniform, v.project(frame.pivot), w, s.selection.rocks(), frame, v);
    ASSERT_TRUE(s.tryEdit(sc.update(v.project(frame.pivot) + glm::vec2(70.7107f, -70.7107f), false, w, v)));
    const Pose ps = *poseOf(s.world(), rock);
    EXPECT_NEAR(ps.scale.x / start.scale.x, 2.f, 1e-3f);
    EXPECT_LT(glm::length(ps.position - start.position), 1e-3f);
}

TEST(Commands, AMeshIsImportedBakedAssignedAndRemovedAsUndoableSteps) {
    const std::string dir = scratch("import");
    Fixture f(dir);
    Session& s = f.s;
    // A user's rock: a glTF with no maps of its own (the bundled cage smoothed once, written out).
    const std::string mesh = dir + "/my_rock.obj";
    {
        std::ofstream o(mesh);
        o << "# a chipped box\n";
        const char* v[] = {"-1 -0.6 1", "1 -0.6 1", "1 0.6 1", "-1 0.6 1", "-1 -0.6 -1", "1 -0.6 -1", "0.7 0.6 -1", "-1 0.6 -1"};
        for (const char* p : v) o << "v " << p << "\n";
        o << "f 1 2 3 4\nf 6 5 8 7\nf 5 1 4 8\nf 2 6 7 3\nf 4 3 7 8\nf 5 6 2 1\n";
    }
    const size_t assets = s.scene().assets.size();
    EXPECT_NE(registry().whyNot("asset.remove", s, {"nothing"}), "");
    EXPECT_FALSE(f.run("asset.import", {dir + "/missing.obj"}));
    EXPECT_FALSE(f.run("asset.import", {dir + "/level.json"}));  // not a mesh
    const size_t steps = s.document().history().undoSteps().size();
    ASSERT_TRUE(f.run("asset.import", {mesh, "mine"}));  // scripted: waits for the bake
    ASSERT_EQ(s.scene().assets.size(), assets + 1);
    const AssetDesc& a = s.scene().assets.back();
    EXPECT_EQ(a.name, "mine");
    // The maps were baked beside the level, from the mesh's own geometry.
    EXPECT_TRUE(fs::exists(dir + "/baked/mine_normal.png"));
    EXPECT_TRUE(fs::exists(dir + "/baked/mine_cavity.png"));
    EXPECT_EQ(s.scene().resolve(a.textures.cavity), fs::path(dir + "/baked/mine_cavity.png").lexically_normal().string());
    EXPECT_EQ(s.document().history().undoSteps().size(), steps + 1) << "the import is one step";
    EXPECT_EQ(s.world().assetCount(), assets + 1);
    // Given to a layer: its rocks draw it; nothing else changed.
    const uint32_t layer = s.scene().layers.front().id;
    ASSERT_TRUE(f.run("asset.assign", {"mine", std::to_string(layer)}));
    EXPECT_EQ(s.scene().layers.front().asset, "mine");
    const size_t row = s.world().table().layerBegin[0];
    EXPECT_EQ(s.world().table().asset[row], assets);
    // A used asset cannot go, and says why.
    EXPECT_NE(registry().whyNot("asset.remove", s, {"mine"}).find("draws it"), std::string::npos);
    // Scattered rocks take their layer's asset.
    s.selection.set({s.world().addressOf(row)});
    EXPECT_FALSE(f.run("asset.assign", {"mine"}));
    // Undo, undo: the layer's asset back, then the import gone (the files stay: the cache).
    s.undo();
    EXPECT_EQ(s.scene().layers.front().asset, "boulder");
    s.undo();
    EXPECT_EQ(s.scene().assets.size(), assets);
    s.redo();
    ASSERT_EQ(s.scene().assets.size(), assets + 1);
    // Unused, it can be removed; the second import of the same file bakes nothing.
    ASSERT_TRUE(f.run("asset.remove", {"mine"}));
    EXPECT_EQ(s.scene().assets.size(), assets);
    const auto stamp = fs::last_write_time(dir + "/baked/mine_normal.png");
    ASSERT_TRUE(f.run("asset.import", {mesh, "mine"}));
    EXPECT_EQ(fs::last_write_time(dir + "/baked/mine_normal.png"), stamp);
    bool cached = false;
    for (const Message& m : s.messages()) cached |= m.text.find("maps from the cache") != std::string::npos;
    EXPECT_TRUE(cached);
    // A running import can be cancelled: nothing is added.
    s.scripted = false;
    ASSERT_TRUE(f.run("asset.import", {mesh, "again"}));
    EXPECT_NE(registry().whyNot("asset.import", s, {mesh}), "") << "one import at a time";
    ASSERT_TRUE(f.run("asset.cancel_import"));
    s.pollImport();
    EXPECT_EQ(s.scene().findAsset("again"), nullptr);
    fs::remove_all(dir);
}

TEST(Commands, FileExportWritesTheLevelAsItIsAtThePlayhead) {
    const std::string dir = scratch("export");
    Fixture f(dir, true);
    Session& s = f.s;
    // No path: the file browser, starting at <level>.glb beside the level.
    ASSERT_TRUE(f.run("file.export"));
    EXPECT_EQ(s.ui.dialog, Dialog::Export);
    EXPECT_EQ(s.ui.dialogPath, dir + "/level.glb");
    s.ui.dialog = Dialog::None;
    const size_t steps = s.document().history().undoSteps().size();
    ASSERT_TRUE(f.run("file.export", {dir + "/level.glb"}));
    EXPECT_EQ(s.document().history().undoSteps().size(), steps);  // not an edit
    std::ifstream in(dir + "/level.glb", std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    Result<std::vector<ExportedInstance>> back = readExportedInstances(bytes, "level.glb");
    ASSERT_TRUE(back) << back.error();
    const InstanceTable& t = s.world().table();
    EXPECT_EQ(back->size(), t.hasTerrain ? t.size() - 1 : t.size());
    // The table at the playhead: the coverage of the first exported rock is the world's now.
    ASSERT_TRUE(f.run("file.export", {dir + "/rocks.csv"}));
    std::ifstream csv(dir + "/rocks.csv");
    std::string header, first;
    std::getline(csv, header);
    std::getline(csv, first);
    EXPECT_EQ(header.rfind("id,layer,asset,", 0), 0u);
    EXPECT_EQ(first.rfind(s.world().addressOf(0).str() + ",", 0), 0u) << first;
    Status bad = f.run("file.export", {dir + "/level.fbx"});
    ASSERT_FALSE(bad);
    EXPECT_EQ(bad.error(), dir + "/level.fbx: export to .glb, .gltf, .csv or .json");
    EXPECT_FALSE(fs::exists(dir + "/level.fbx"));
}
