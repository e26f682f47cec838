// What the editor's first hour with a real mouse and keyboard found, pinned below the window:
// the input queue hands the UI every event of a slow frame in order (a tap is down for a frame,
// a character after an Enter waits for the next frame, a double click is told by the events'
// own times); undo cannot be fooled — drags of two properties are two steps, each restoring its
// own value; a stroke that reaches a rock twice undoes to the value before the stroke; a step
// that changes nothing is no step — for every edit that merges or groups, by value. The same
// findings driven through the window: tests/xinput/first_hour.py.
#include <gtest/gtest.h>

#include <filesystem>

#include "CommandRegistry.h"
#include "RandomEdits.h"
#include "core/Commands.h"
#include "core/InputQueue.h"
#include "core/Session.h"

using namespace scree;
using namespace scree::editor;
namespace fs = std::filesystem;

namespace {
WindowEvent keyEvent(int code, bool down, double t = 0) { return {.type = WindowEvent::Type::Key, .code = code, .action = down ? 1 : 0, .time = t}; }
WindowEvent chr(unsigned c, double t = 0) { return {.type = WindowEvent::Type::Char, .codepoint = c, .time = t}; }
WindowEvent button(int b, bool down, double t) { return {.type = WindowEvent::Type::Button, .code = b, .action = down ? 1 : 0, .time = t}; }
WindowEvent move(double x, double y, double t = 0) { return {.type = WindowEvent::Type::Move, .x = x, .y = y, .time = t}; }
constexpr int kEnter = 257, kCtrl = 341, kA = 65;
}  // namespace

TEST(InputQueue, ATapIsDownForAFrameAndACharacterAfterEnterWaitsForTheNextFrame) {
    InputQueue q;
    // "0.9", Enter, Space: all of it within one slow frame.
    for (char c : std::string("0.9")) q.push(chr(static_cast<unsigned char>(c)));
    q.push(keyEvent(kEnter, true));
    q.push(keyEvent(kEnter, false));
    q.push(keyEvent(32, true));
    q.push(chr(' '));
    q.push(keyEvent(32, false));
    FrameInput f1 = q.frame();
    EXPECT_EQ(std::string(f1.chars.begin(), f1.chars.end()), "0.9");
    EXPECT_TRUE(f1.keys[kEnter]);  // the tap is down in this frame
    ASSERT_EQ(f1.presses.size(), 1u);
    EXPECT_EQ(f1.presses[0].key, kEnter);
    FrameInput f2 = q.frame();
    EXPECT_FALSE(f2.keys[kEnter]);  // and up in the next, with what came after it
    EXPECT_EQ(std::string(f2.chars.begin(), f2.chars.end()), " ");
    ASSERT_EQ(f2.presses.size(), 1u);
    EXPECT_EQ(f2.presses[0].key, 32);
    EXPECT_TRUE(q.frame().chars.empty());
    EXPECT_TRUE(q.empty());
}

TEST(InputQueue, CtrlAIsSeenWithCtrlHeldAndTypingIsNotSlowedDown) {
    InputQueue q;
    q.push(keyEvent(kCtrl, true));
    q.push({.type = WindowEvent::Type::Key, .code = kA, .action = 1, .mods = 2});
    q.push({.type = WindowEvent::Type::Key, .code = kA, .action = 0, .mods = 2});
    q.push(keyEvent(kCtrl, false));
    const FrameInput f1 = q.frame();
    EXPECT_TRUE(f1.ctrl);
    EXPECT_TRUE(f1.keys[kA]);
    ASSERT_EQ(f1.presses.size(), 1u);
    EXPECT_EQ(f1.presses[0].mods, 2);
    const FrameInput f2 = q.frame();
    EXPECT_FALSE(f2.ctrl);
    EXPECT_FALSE(f2.keys[kA]);
    // As X reports a quick chord: the Ctrl let go before the A. The frame still sees Ctrl+A
    // held, the next one both released, and the A is no stuck key.
    q.push(keyEvent(kCtrl, true));
    q.push({.type = WindowEvent::Type::Key, .code = kA, .action = 1, .mods = 2});
    q.push({.type = WindowEvent::Type::Key, .code = kCtrl, .action = 0, .mods = 2});
    q.push({.type = WindowEvent::Type::Key, .code = kA, .action = 0, .mods = 0});
    const FrameInput g1 = q.frame();
    EXPECT_TRUE(g1.ctrl && g1.keys[kA]);
    const FrameInput g2 = q.frame();
    EXPECT_FALSE(g2.ctrl || g2.keys[kA]);
    // Plain typing: letters' presses and releases share a frame; every character arrives, and
    // no letter is left down.
    for (char c : std::string("stones")) {
        q.push(keyEvent(c - 'a' + 'A', true));
        q.push(chr(static_cast<unsigned char>(c)));
        q.push(keyEvent(c - 'a' + 'A', false));
    }
    std::string typed;
    for (int i = 0; i < 12 && !q.empty(); ++i)
        for (unsigned c : q.frame().chars) typed += char(c);
    EXPECT_EQ(typed, "stones");
    const FrameInput after = q.frame();
    for (char c : std::string("STONE")) EXPECT_FALSE(after.keys[size_t(c)]) << c;
}

TEST(InputQueue, DoubleClicksAreToldByTheEventsTimesNotTheFrames) {
    InputQueue q;
    q.doubleClickTime = 0.4;
    q.push(move(100, 100, 0.0));
    EXPECT_FLOAT_EQ(q.frame().mouse.x, 100.f);  // a press after a move waits for the frame after it
    q.push(button(0, true, 0.00));
    q.push(button(0, false, 0.01));
    q.push(button(0, true, 0.08));  // 80 ms later: one slow frame holds both clicks
    q.push(button(0, false, 0.09));
    const FrameInput f1 = q.frame(), f2 = q.frame(), f3 = q.frame(), f4 = q.frame();
    EXPECT_TRUE(f1.pressed[0] && f1.buttons[0] && !f1.doubleClick[0]);
    EXPECT_FALSE(f2.buttons[0]);
    EXPECT_TRUE(f3.pressed[0] && f3.doubleClick[0]);
    EXPECT_FALSE(f4.buttons[0]);
    // Two clicks 0.6 s apart are two clicks, however quickly the frames come.
    q.push(button(0, true, 1.0));
    q.push(button(0, false, 1.01));
    q.push(button(0, true, 1.6));
    (void)q.frame();
    (void)q.frame();
    EXPECT_FALSE(q.frame().doubleClick[0]);
    // A press is seen where the pointer came to, and where it happened: the move after it
    // waits for the next frame; a quick drag's last position is seen with the button down.
    InputQueue m;
    m.push(move(10, 10));
    m.push(button(0, true, 2.0));
    m.push(move(30, 30));
    m.push(move(50, 50));
    m.push(button(0, false, 2.05));
    const FrameInput p1 = m.frame(), p2 = m.frame(), p3 = m.frame(), p4 = m.frame();
    EXPECT_FLOAT_EQ(p1.mouse.x, 10.f);
    EXPECT_FALSE(p1.buttons[0]);
    EXPECT_TRUE(p2.pressed[0] && p2.buttons[0]);
    EXPECT_FLOAT_EQ(p2.mouse.x, 10.f);
    EXPECT_TRUE(p3.buttons[0]);
    EXPECT_FLOAT_EQ(p3.mouse.x, 50.f);
    EXPECT_FALSE(p4.buttons[0]);
    EXPECT_FLOAT_EQ(p4.mouse.x, 50.f);
}

namespace {
const std::string kDefault = std::string(SCREE_CONTENT_DIR) + "/scenes/default.json";

using scree::editor::cmdtest::registry;

struct Level {
    Session s;
    std::string dir;
    Level() {
        dir = (fs::temp_directory_path() / ("scree_first_hour_" + std::to_string(::getpid()))).string();
        fs::remove_all(dir);
        fs::create_directories(dir);
        s.scripted = true;
        s.commands = &registry();
        s.applyPreferences(Prefs{});
        Result<Scene> sc = loadScene(kDefault);
        EXPECT_TRUE(sc) << sc.error();
        Scene q = test::stillLevel(*sc);
        rebaseScenePaths(q, "");
        EXPECT_TRUE(saveScene(q, dir + "/level.json"));
        EXPECT_TRUE(s.openDocument(dir + "/level.json"));
    }
    ~Level() { fs::remove_all(dir); }
    float get(const std::string& a) const {
        Result<PropValue> v = readAddress(*parseAddress(a), s.scene(), &s.world().presets());
        EXPECT_TRUE(v) << a;
        return v && std::holds_alternative<float>(*v) ? std::get<float>(*v) : -1e30f;
    }
    void set(const std::string& a, float v, bool merge) { ASSERT_TRUE(s.tryEdit(setProperty(*parseAddress(a), v), merge)); }
    size_t steps() const { return s.document().history().undoSteps().size(); }
};
}  // namespace

TEST(Undo, DragsOfTwoPropertiesAreTwoStepsEachRestoringItsOwnValue) {
    Level l;
    const float t0 = l.get("layers/2/deposit/thickness"), r0 = l.get("layers/2/deposit/transition");
    for (float v : {0.3f, 0.4f, 0.5f}) l.set("layers/2/deposit/thickness", v, true);
    l.s.document().seal();
    for (float v : {2.f, 3.f, 4.f}) l.set("layers/2/deposit/transition", v, true);
    l.s.document().seal();
    ASSERT_EQ(l.steps(), 2u);
    l.s.undo();
    EXPECT_EQ(l.get("layers/2/deposit/transition"), r0);
    EXPECT_EQ(l.get("layers/2/deposit/thickness"), 0.5f);
    l.s.undo();
    EXPECT_EQ(l.get("layers/2/deposit/thickness"), t0);
    // Without a seal between them (a second drag started before the first was let go): still
    // two steps, each with its own value.
    l.set("sun/intensity", 2.f, true);
    l.set("sky/intensity", 0.5f, true);
    l.set("sun/intensity", 3.f, true);
    ASSERT_EQ(l.steps(), 3u);
    l.s.undo();
    EXPECT_EQ(l.get("sun/intensity"), 2.f);
    EXPECT_EQ(l.get("sky/intensity"), 0.5f);
}

TEST(Undo, AStrokeThatReachesARockTwiceUndoesToTheValueBeforeTheStroke) {
    Level l;
    const std::string a = "layers/3/instances/" + std::to_string(l.s.world().table().ids[l.s.world().table().layerBegin[2]].id) + "/deposit/coverage";
    Result<DepositParams> before = l.s.world().depositOf(parseAddress(a)->object());
    ASSERT_TRUE(before);
    ASSERT_TRUE(l.s.document().applyGrouped(setProperty(*parseAddress(a), 0.7f), "Paint deposit"));
    ASSERT_TRUE(l.s.document().applyGrouped(setProperty(*parseAddress(a), 0.9f), "Paint deposit"));
    ASSERT_TRUE(l.s.document().applyGrouped(setProperty(*parseAddress("layers/3/deposit/coverage"), 0.2f), "Paint deposit"));
    l.s.document().seal();
    ASSERT_EQ(l.steps(), 1u);
    EXPECT_EQ(l.get(a), 0.9f);
    l.s.undo();
    EXPECT_EQ(l.s.world().depositOf(parseAddress(a)->object())->coverage, before->coverage);
    EXPECT_EQ(l.s.scene().layers[2].overrides.size(), 0u);  // the record the stroke made is gone too
    l.s.redo();
    EXPECT_EQ(l.get(a), 0.9f);
    EXPECT_EQ(l.get("layers/3/deposit/coverage"), 0.2f);
}

TEST(Undo, AStepThatChangesNothingIsNoStep) {
    Level l;
    const float i0 = l.get("sun/intensity");
    // The value it has, set again.
    l.set("sun/intensity", i0, false);
    EXPECT_EQ(l.steps(), 0u);
    EXPECT_FALSE(l.s.document().dirty());
    // A drag that ends where it began.
    for (float v : {i0 + 1.f, i0 + 2.f, i0}) l.set("sun/intensity", v, true);
    EXPECT_EQ(l.steps(), 1u);  // while it goes on, a step
    l.s.document().seal();
    EXPECT_EQ(l.steps(), 0u);
    EXPECT_FALSE(l.s.document().dirty());
    EXPECT_FALSE(l.s.document().history().canRedo());
    // A gizmo drag of two rocks that comes back: the batch too.
    const InstanceTable& t = l.s.world().table();
    const Address r1 = l.s.world().addressOf(t.layerBegin[0]), r2 = l.s.world().addressOf(t.layerBegin[0] + 1);
    const glm::vec3 p1 = glm::vec3(t.model[t.layerBegin[0]][3]), p2 = glm::vec3(t.model[t.layerBegin[0] + 1][3]);
    auto moveBoth = [&](glm::vec3 d) {
        EditBatch b;
        b.edits.push_back(setProperty(r1.with("position"), p1 + d));
        b.edits.push_back(setProperty(r2.with("position"), p2 + d));
        return Edit{b, "Move 2 rocks"};
    };
    ASSERT_TRUE(l.s.tryEdit(moveBoth({1, 0, 0}), true));
    ASSERT_TRUE(l.s.tryEdit(moveBoth({2, 0, 0}), true));
    ASSERT_EQ(l.steps(), 1u);
    l.s.document().discardOpen();  // let go where it was grabbed
    EXPECT_EQ(l.steps(), 0u);
    EXPECT_FALSE(l.s.document().dirty());
    EXPECT_EQ(l.s.scene().layers[0].overrides.size(), 0u);
    // A real change stays one step, and undoes to the value before it.
    for (float v : {i0 + 1.f, i0 + 2.f}) l.set("sun/intensity", v, true);
    l.s.document().seal();
    ASSERT_EQ(l.steps(), 1u);
    l.s.undo();
    EXPECT_EQ(l.get("sun/intensity"), i0);
}
