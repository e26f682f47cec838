// Keys as data (docs/ARCHITECTURE.md, "The command layer"): which chord runs which command, and
// the mouse and keys that navigate the view. The defaults come from the commands' registrations
// (their default keys) and from a navigation preset (Unreal or Blender: two tables of
// NavBindings); the user's overrides live in the preferences, as command ids and chords:
//
//   "keys": {"file.save_as": "Ctrl+Shift+S", "edit.redo": "Ctrl+Y, Ctrl+Shift+Z", "nav.orbit": "Alt+LMB",
//            "view.frame_all": ""}                       // "" unbinds
//
// A chord is modifiers and one key: "Ctrl+Shift+S", "F12", "Shift+Left", "[", "Delete"; a
// navigation chord may name a mouse button instead: "LMB", "MMB", "RMB" ("Alt+LMB").
//
//   Keymap k = Keymap::defaults(registry, Navigation::Unreal);
//   std::vector<std::string> problems = k.applyOverrides(prefs.keys, registry, "editor.json");
//   for (const Binding* b : k.lookup(*parseChord("Ctrl+S"), KeyContext::Global)) ...   // file.save
#pragma once
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "Prefs.h"
#include "core/Result.h"

namespace scree::editor {

class CommandRegistry;

// Key codes: GLFW's (ImGui's io.KeysDown indices with its GLFW backend), without GLFW's header
// (GLFW stays inside engine/render: the layering test).
namespace key {
constexpr int Space = 32, Apostrophe = 39, Comma = 44, Minus = 45, Period = 46, Slash = 47, Semicolon = 59, Equal = 61;
constexpr int A = 65, B = 66, D = 68, E = 69, F = 70, G = 71, I = 73, K = 75, L = 76, N = 78, O = 79, P = 80, Q = 81, R = 82, S = 83, W = 87,
              X = 88, Y = 89, Z = 90;
constexpr int LeftBracket = 91, Backslash = 92, RightBracket = 93, GraveAccent = 96;
constexpr int Escape = 256, Enter = 257, Tab = 258, Backspace = 259, Insert = 260, Delete = 261, Right = 262, Left = 263, Down = 264,
              Up = 265, PageUp = 266, PageDown = 267, Home = 268, End = 269, F1 = 290, F2 = 291, F3 = 292, F12 = 301;
constexpr int KeypadEnter = 335;
// The mouse buttons of navigation chords (not GLFW key codes).
constexpr int MouseLeft = 1000, MouseRight = 1001, MouseMiddle = 1002;
// A key's name in chords and scripts ("W", "Delete", "F12", "[", "LMB") to its code; -1 when unknown.
int fromName(std::string_view name);
std::string name(int code);
}  // namespace key

namespace mods {
constexpr int Shift = 1, Ctrl = 2, Alt = 4;
}

struct KeyChord {
    int key = -1;
    int mods = 0;  // mods::Shift | mods::Ctrl | mods::Alt
    bool valid() const { return key >= 0; }
    bool mouse() const { return key >= key::MouseLeft && key <= key::MouseMiddle; }
    int button() const { return key - key::MouseLeft; }  // 0 left, 1 right, 2 middle
    bool operator==(const KeyChord&) const = default;
};
Result<KeyChord> parseChord(std::string_view text);
std::string chordText(KeyChord c);

// Where a binding applies: everywhere, or only while the mouse is over the timeline (where it
// wins over a global binding of the same chord: Delete deletes keys there, rocks elsewhere).
enum class KeyContext : uint8_t { Global, Timeline };

struct Binding {
    KeyChord chord;
    std::string command;
    KeyContext where = KeyContext::Global;
};

// The view's navigation (editor/core/CameraNav.h): mouse chords held and dragged, the fly keys
// held while looking, and what the wheel does while looking.
struct NavBindings {
    KeyChord look;    // turn about the eye, fly keys active (Unreal: RMB)
    KeyChord orbit;   // about the pivot (Unreal: Alt+LMB; Blender: MMB)
    KeyChord pan;     // (Unreal: MMB; Blender: Shift+MMB)
    KeyChord zoom;    // drag to zoom (Blender: Ctrl+MMB)
    KeyChord fly[6];  // forward, back, left, right, down, up while looking (W S A D Q E)
    bool wheelSetsFlySpeed = true;  // while looking, the wheel changes the fly speed
};
// The slots of NavBindings by name ("nav.look", "nav.orbit", "nav.pan", "nav.zoom",
// "nav.forward", "nav.back", "nav.left", "nav.right", "nav.down", "nav.up").
std::vector<std::string> navSlots();

class Keymap {
public:
    // The commands' default keys and the navigation preset's mouse and fly keys.
    static Keymap defaults(const CommandRegistry& commands, Navigation preset);
    static NavBindings navPreset(Navigation preset);

    const std::vector<Binding>& bindings() const { return mBindings; }
    const NavBindings& nav() const { return mNav; }
    // The bindings of `chord`: those of `where` first, then the global ones.
    std::vector<const Binding*> lookup(KeyChord chord, KeyContext where) const;
    // The chords of a command or a navigation slot as text ("Ctrl+Shift+Z, Ctrl+Y"); "" when unbound.
    std::string textFor(const std::string& command) const;
    std::string firstTextFor(const std::string& command) const;  // the first chord only (menus)
    // The preferences' overrides, each replacing every chord of its command or slot. An entry that
    // names no command, no key, or a chord another command has in the same context is refused
    // (that command keeps its defaults), one line for each: "editor.json: keys: Ctrl+S: both
    // file.save and view.frame_all (file.save kept)".
    std::vector<std::string> applyOverrides(const std::map<std::string, std::string>& keys, const CommandRegistry& commands,
                                            const std::string& file);

private:
    std::vector<Binding> mBindings;
    NavBindings mNav;
};

}  // namespace scree::editor
