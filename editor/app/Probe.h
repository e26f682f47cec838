// The window's state for tests that drive the editor with real input (tests/xinput/): with
// `--probe FILE` the editor writes, after every frame it shows, what a user sees in that frame —
// the title, the history, the selection, the status line and the messages, the viewport's
// picture (its size, whether it is the quick or the refined one, whether the selection's outline
// and the gizmo were drawn), the gizmo's handles on screen, the panels' rectangles, named
// widgets (their rectangles and the text they show), keyboard focus, tooltips — as one JSON
// object, written atomically (a temporary file, then a rename), stamped with the frame's time on
// the steady clock (CLOCK_MONOTONIC: the test's clock). The test sends X events (xdotool) and
// reads the answer here, so every input goes through the window, GLFW and Dear ImGui as a
// hand's would; nothing of the probe feeds back into the editor.
//
//   Probe probe("/tmp/state.json");
//   probe.widget("dialog.open.path", ImGui::GetItemRectMin(), ImGui::GetItemRectMax(), text);
//   probe.set("gizmo.handles.x", {x, y});   // any value
//   probe.write(frameNumber);               // after the frame is on screen
#pragma once
#include <imgui.h>
#include <memory>
#include <string>
#include <vector>

namespace scree::editor {

class Probe {
public:
    explicit Probe(std::string path);
    ~Probe();
    bool active() const { return !mPath.empty(); }
    // A widget shown this frame: its rectangle (window pixels) and the text it shows.
    void widget(const std::string& name, ImVec2 min, ImVec2 max, const std::string& text = {});
    // The last ImGui item, by name.
    void item(const std::string& name, const std::string& text = {});
    // Any value this frame (a path of keys separated by '.'; numbers, text, booleans, lists).
    void set(const std::string& key, double v);
    void set(const std::string& key, const std::string& v);
    void set(const std::string& key, bool v);
    void set(const std::string& key, std::initializer_list<double> v);
    void set(const std::string& key, const std::vector<std::string>& v);
    void append(const std::string& key, const std::string& jsonObject);  // one object into a list
    void write(long frame);  // and start the next frame's state

private:
    struct State;
    std::string mPath;
    std::unique_ptr<State> mState;
};

}  // namespace scree::editor
