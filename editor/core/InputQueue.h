// The window's input events, in order, handed to the UI a frame at a time so that nothing a hand
// does is lost when a frame is slow. Dear ImGui 1.86 reads keys and buttons as states sampled
// once a frame: a key pressed and released within one frame was never down for it (an Enter
// that did not leave a text field, a Ctrl+A that selected nothing), a character typed after an
// Enter in the same frame went into the field the Enter should have closed, two clicks within
// one frame were one. Here each frame takes events until one would undo what the frame already
// took (the release of a key or button pressed in it, a character after a key, a move after a
// button) and leaves the rest for the next frame, so every press is down for at least one frame
// and events keep their order. Double clicks are told from the events' own times and positions
// against the system's double-click time, not from frame times.
//
//   InputQueue q;
//   q.push(WindowEvent{.type = WindowEvent::Type::Key, .code = 257, .action = 1, .time = t});
//   FrameInput in = q.frame();   // this frame's state: keys down, buttons, characters, presses
#pragma once
#include <array>
#include <deque>
#include <glm/vec2.hpp>
#include <string>
#include <vector>

#include "core/WindowEvent.h"

namespace scree::editor {

struct FrameInput {
    std::array<bool, 512> keys{};       // down this frame, by key code
    std::array<bool, 5> buttons{};      // mouse buttons down this frame
    bool ctrl = false, shift = false, alt = false, super = false;
    glm::vec2 mouse{-1e30f, -1e30f};    // window pixels; far away when the pointer is outside
    float wheelX = 0.f, wheelY = 0.f;
    std::vector<unsigned> chars;        // typed this frame, in order
    struct Press {
        int key, mods;                  // mods: 1 Shift, 2 Ctrl, 4 Alt
    };
    std::vector<Press> presses;         // key presses this frame (and repeats), in order, with the modifiers then
    std::array<bool, 5> pressed{};      // a button went down this frame
    std::array<bool, 5> doubleClick{};  // ... and it was the second click of a double click
    bool focusLost = false;
    size_t pending = 0;                 // events left for the next frame
};

class InputQueue {
public:
    void push(const WindowEvent& e) { mEvents.push_back(e); }
    // This frame's input: the events it can take without losing one, applied to the held state.
    FrameInput frame();
    bool empty() const { return mEvents.empty(); }
    // The longest gap between the clicks of a double click (seconds), and how far apart (pixels).
    double doubleClickTime = 0.4;
    float doubleClickDistance = 6.f;

private:
    std::deque<WindowEvent> mEvents;
    std::array<bool, 512> mKeys{};
    std::array<bool, 512> mChordPress{};  // the key went down as a control key or a chord (Ctrl+A)
    std::array<bool, 5> mButtons{};
    glm::vec2 mMouse{-1e30f, -1e30f};
    // The last press of each button (for double clicks): when and where; a double click's second
    // press starts no third.
    std::array<double, 5> mLastPress{-1e9, -1e9, -1e9, -1e9, -1e9};
    std::array<glm::vec2, 5> mLastPressAt{};
};

// The system's double-click time in seconds: GNOME's setting when gsettings answers, else GTK's
// default (0.4 s; X11 itself has none).
double systemDoubleClickTime();

}  // namespace scree::editor
