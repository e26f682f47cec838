#include "InputQueue.h"

#include <cstdio>
#include <cstdlib>
#include <glm/geometric.hpp>

namespace scree::editor {

namespace {
// GLFW's modifier keys: left and right Shift, Control, Alt, Super.
constexpr int kLeftShift = 340, kLeftCtrl = 341, kLeftAlt = 342, kLeftSuper = 343, kRightShift = 344, kRightCtrl = 345, kRightAlt = 346,
              kRightSuper = 347;
bool isModifier(int k) { return k >= kLeftShift && k <= kRightSuper; }
// A key that types a character (no Ctrl or Alt held): text fields read its character, not the
// key, so its press and release may share a frame.
bool typesText(int key, int mods) { return key >= 32 && key < 256 && (mods & (2 | 4)) == 0; }
}  // namespace

FrameInput InputQueue::frame() {
    FrameInput out;
    std::array<bool, 512> keyTouched{};
    std::array<bool, 5> buttonTouched{};
    bool controlKey = false;  // a press that is not text (Enter, Esc, Tab, arrows, Ctrl+key) came this frame
    bool buttonMoved = false; // a button went down or up this frame
    bool moved = false;       // the pointer moved this frame
    while (!mEvents.empty()) {
        const WindowEvent& e = mEvents.front();
        bool stop = false;
        switch (e.type) {
            case WindowEvent::Type::Key: {
                if (e.code < 0 || e.code >= int(mKeys.size()) || e.action == 2) break;  // repeats: ImGui repeats held keys itself
                const bool down = e.action == 1;
                // A release is what its press was: Ctrl+A's A released after the Ctrl (as X
                // reports a quick chord) is still the chord's key.
                const bool text = down ? typesText(e.code, e.mods) : !mChordPress[size_t(e.code)];
                if (!text && keyTouched[size_t(e.code)] && mKeys[size_t(e.code)] != down) {
                    stop = true;
                    break;
                }
                // A modifier let go in the frame of a chord waits: that frame sees the chord held.
                if (isModifier(e.code) && !down && controlKey) {
                    stop = true;
                    break;
                }
                if (down) mChordPress[size_t(e.code)] = !text;
                mKeys[size_t(e.code)] = down;  // a letter tapped within the frame ends up, its press in `presses`
                keyTouched[size_t(e.code)] = true;
                if (down) {
                    int m = 0;
                    if (e.mods & 1) m |= 1;
                    if (e.mods & 2) m |= 2;
                    if (e.mods & 4) m |= 4;
                    if (!isModifier(e.code)) out.presses.push_back({e.code, m});
                    if (!text && !isModifier(e.code)) controlKey = true;
                }
                break;
            }
            case WindowEvent::Type::Char:
                if (controlKey) {
                    stop = true;  // after an Enter or an Esc, the character belongs to what comes next
                    break;
                }
                out.chars.push_back(e.codepoint);
                break;
            case WindowEvent::Type::Button: {
                if (e.code < 0 || e.code >= int(mButtons.size())) break;
                const size_t b = size_t(e.code);
                const bool down = e.action == 1;
                // A press or a release after the pointer moved waits for the frame after the move:
                // a quick drag's last position is seen with the button still down, and a press
                // where the pointer came to.
                if ((buttonTouched[b] && mButtons[b] != down) || moved) {
                    stop = true;
                    break;
                }
                if (down && !mButtons[b]) {
                    out.pressed[b] = true;
                    const bool again = e.time - mLastPress[b] <= doubleClickTime && glm::length(mMouse - mLastPressAt[b]) <= doubleClickDistance;
                    out.doubleClick[b] = again;
                    mLastPress[b] = again ? -1e9 : e.time;  // a third click starts anew
                    mLastPressAt[b] = mMouse;
                }
                mButtons[b] = down;
                buttonTouched[b] = true;
                buttonMoved = true;
                break;
            }
            case WindowEvent::Type::Move:
                if (buttonMoved) {
                    stop = true;  // the press is seen where it happened; the move in the next frame
                    break;
                }
                mMouse = glm::vec2(float(e.x), float(e.y));
                moved = true;
                break;
            case WindowEvent::Type::Scroll:
                out.wheelX += float(e.x);
                out.wheelY += float(e.y);
                break;
            case WindowEvent::Type::Enter: break;
            case WindowEvent::Type::Leave:
                if (buttonMoved) {
                    stop = true;
                    break;
                }
                mMouse = glm::vec2(-1e30f);
                break;
            case WindowEvent::Type::Focus: break;
            case WindowEvent::Type::Blur:
                // Keys released elsewhere never come back: none is held any more.
                mKeys.fill(false);
                mButtons.fill(false);
                out.focusLost = true;
                break;
        }
        if (stop) break;
        mEvents.pop_front();
    }
    out.keys = mKeys;
    out.buttons = mButtons;
    out.mouse = mMouse;
    out.shift = mKeys[kLeftShift] || mKeys[kRightShift];
    out.ctrl = mKeys[kLeftCtrl] || mKeys[kRightCtrl];
    out.alt = mKeys[kLeftAlt] || mKeys[kRightAlt];
    out.super = mKeys[kLeftSuper] || mKeys[kRightSuper];
    out.pending = mEvents.size();
    return out;
}

double systemDoubleClickTime() {
    // GNOME keeps it in milliseconds ("uint32 400"); without GNOME, GTK's default.
    if (std::FILE* p = popen("gsettings get org.gnome.desktop.peripherals.mouse double-click 2>/dev/null", "r")) {
        char buf[64] = {0};
        const size_t n = std::fread(buf, 1, sizeof buf - 1, p);
        pclose(p);
        buf[n] = 0;
        const char* digits = buf;
        while (*digits && (*digits < '0' || *digits > '9')) ++digits;
        const long ms = std::strtol(digits, nullptr, 10);
        if (ms >= 100 && ms <= 2000) return double(ms) / 1000.0;
    }
    return 0.4;
}

}  // namespace scree::editor
