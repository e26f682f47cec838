// A window's input event as the platform reported it, with the time it came: what the window
// context (render/GlfwContext.cpp) hands to the editor, whose input queue (editor/core/
// InputQueue.h) gives it to the UI frame by frame. Plain data, here so that the editor's logic
// reads it without the render layer. Codes are GLFW's (keys, buttons, modifiers).
#pragma once

namespace scree {

struct WindowEvent {
    enum class Type : unsigned char { Key, Char, Button, Move, Scroll, Enter, Leave, Focus, Blur };
    Type type = Type::Key;
    int code = 0;           // Key: the key; Button: the button (0 left, 1 right, 2 middle)
    int action = 0;         // Key, Button: 1 press, 0 release, 2 repeat (keys)
    int mods = 0;           // 1 Shift, 2 Ctrl, 4 Alt, 8 Super
    unsigned codepoint = 0; // Char
    double x = 0, y = 0;    // Move: window pixels; Scroll: the offsets
    double time = 0;        // seconds on the steady clock
};

}  // namespace scree
