#include "Keymap.h"

#include <algorithm>
#include <cctype>

#include "Commands.h"

namespace scree::editor {

namespace {
struct Named {
    const char* name;
    int code;
};
// Names that are not a single character.
const Named kNames[] = {
    {"Space", key::Space},       {"Escape", key::Escape},     {"Esc", key::Escape},      {"Enter", key::Enter},     {"Return", key::Enter},
    {"Tab", key::Tab},           {"Backspace", key::Backspace}, {"Insert", key::Insert}, {"Delete", key::Delete},   {"Del", key::Delete},
    {"Right", key::Right},       {"Left", key::Left},         {"Down", key::Down},       {"Up", key::Up},           {"PageUp", key::PageUp},
    {"PageDown", key::PageDown}, {"Home", key::Home},         {"End", key::End},         {"LMB", key::MouseLeft},   {"RMB", key::MouseRight},
    {"MMB", key::MouseMiddle},   {"KeypadEnter", key::KeypadEnter},
};

std::string trim(std::string_view s) {
    size_t a = 0, b = s.size();
    while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
    while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
    return std::string(s.substr(a, b - a));
}

bool sameContext(KeyContext a, KeyContext b) { return a == b; }

// "Ctrl+Y, Ctrl+Shift+Z" -> chords; the first that does not parse is the error.
Result<std::vector<KeyChord>> parseChords(std::string_view text) {
    std::vector<KeyChord> out;
    size_t start = 0;
    const std::string t = trim(text);
    if (t.empty()) return out;
    while (start <= t.size()) {
        size_t comma = t.find(',', start);
        // A lone "," is the comma key: "Ctrl+," splits on the comma that follows a name.
        if (comma != std::string::npos && (comma == start || t[comma - 1] == '+')) comma = t.find(',', comma + 1);
        const std::string one = trim(std::string_view(t).substr(start, comma == std::string::npos ? std::string::npos : comma - start));
        Result<KeyChord> c = parseChord(one);
        if (!c) return c.takeError();
        out.push_back(*c);
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    return out;
}
}  // namespace

int key::fromName(std::string_view n) {
    if (n.size() == 1) {
        const char c = n[0];
        if (c >= 'A' && c <= 'Z') return c;
        if (c >= 'a' && c <= 'z') return c - 'a' + 'A';
        if (c >= '0' && c <= '9') return c;
        switch (c) {
            case '[': return LeftBracket;
            case ']': return RightBracket;
            case ',': return Comma;
            case '.': return Period;
            case '/': return Slash;
            case ';': return Semicolon;
            case '=': return Equal;
            case '-': return Minus;
            case '\'': return Apostrophe;
            case '\\': return Backslash;
            case '`': return GraveAccent;
            default: return -1;
        }
    }
    if (n.size() >= 2 && (n[0] == 'F' || n[0] == 'f')) {
        int f = 0;
        for (size_t i = 1; i < n.size(); ++i) {
            if (!std::isdigit(static_cast<unsigned char>(n[i]))) {
                f = -1;
                break;
            }
            f = f * 10 + (n[i] - '0');
        }
        if (f >= 1 && f <= 12) return F1 + f - 1;
    }
    for (const Named& k : kNames)
        if (n == k.name) return k.code;
    return -1;
}

std::string key::name(int code) {
    if ((code >= 'A' && code <= 'Z') || (code >= '0' && code <= '9')) return std::string(1, char(code));
    if (code >= F1 && code <= F1 + 11) return "F" + std::to_string(code - F1 + 1);
    switch (code) {
        case LeftBracket: return "[";
        case RightBracket: return "]";
        case Comma: return ",";
        case Period: return ".";
        case Slash: return "/";
        case Semicolon: return ";";
        case Equal: return "=";
        case Minus: return "-";
        case Apostrophe: return "'";
        case Backslash: return "\\";
        case GraveAccent: return "`";
        default: break;
    }
    for (const Named& k : kNames)
        if (k.code == code) return k.name;
    return "?";
}

Result<KeyChord> parseChord(std::string_view text) {
    const std::string t = trim(text);
    if (t.empty()) return makeError("an empty key");
    KeyChord c;
    size_t start = 0;
    while (true) {
        // The last part is the key ("Ctrl++" is not a chord; "Ctrl+=" is).
        const size_t plus = t.find('+', start);
        if (plus == std::string::npos || plus == t.size() - 1) {
            const std::string k = t.substr(start);
            c.key = key::fromName(k);
            if (c.key < 0) return makeError("\"" + t + "\" is not a key (" + (k.empty() ? std::string("no key after the modifiers") : "\"" + k + "\" is unknown") + ")");
            return c;
        }
        const std::string m = t.substr(start, plus - start);
        if (m == "Ctrl" || m == "Control") c.mods |= mods::Ctrl;
        else if (m == "Shift") c.mods |= mods::Shift;
        else if (m == "Alt") c.mods |= mods::Alt;
        else return makeError("\"" + t + "\" is not a key (\"" + m + "\" is not Ctrl, Shift or Alt)");
        start = plus + 1;
    }
}

std::string chordText(KeyChord c) {
    if (!c.valid()) return "";
    std::string s;
    if (c.mods & mods::Ctrl) s += "Ctrl+";
    if (c.mods & mods::Shift) s += "Shift+";
    if (c.mods & mods::Alt) s += "Alt+";
    return s + key::name(c.key);
}

std::vector<std::string> navSlots() {
    return {"nav.look", "nav.orbit", "nav.pan", "nav.zoom", "nav.forward", "nav.back", "nav.left", "nav.right", "nav.down", "nav.up"};
}

namespace {
KeyChord* navSlot(NavBindings& n, const std::string& slot) {
    if (slot == "nav.look") return &n.look;
    if (slot == "nav.orbit") return &n.orbit;
    if (slot == "nav.pan") return &n.pan;
    if (slot == "nav.zoom") return &n.zoom;
    const char* fly[] = {"nav.forward", "nav.back", "nav.left", "nav.right", "nav.down", "nav.up"};
    for (int i = 0; i < 6; ++i)
        if (slot == fly[i]) return &n.fly[i];
    return nullptr;
}
}  // namespace

NavBindings Keymap::navPreset(Navigation preset) {
    NavBindings n;
    const int fly[6] = {key::W, key::S, key::A, key::D, key::Q, key::E};
    for (int i = 0; i < 6; ++i) n.fly[i] = {fly[i], 0};
    if (preset == Navigation::Unreal) {
        n.look = {key::MouseRight, 0};
        n.orbit = {key::MouseLeft, mods::Alt};
        n.pan = {key::MouseMiddle, 0};
        n.wheelSetsFlySpeed = true;
    } else {
        n.orbit = {key::MouseMiddle, 0};
        n.pan = {key::MouseMiddle, mods::Shift};
        n.zoom = {key::MouseMiddle, mods::Ctrl};
        for (KeyChord& k : n.fly) k = {};  // no flying in Blender's preset
        n.wheelSetsFlySpeed = false;
    }
    return n;
}

Keymap Keymap::defaults(const CommandRegistry& commands, Navigation preset) {
    Keymap k;
    for (const Command& c : commands.all())
        for (const std::string& text : c.keys)
            if (Result<KeyChord> chord = parseChord(text)) k.mBindings.push_back({*chord, c.id, c.where});
    k.mNav = navPreset(preset);
    return k;
}

std::vector<const Binding*> Keymap::lookup(KeyChord chord, KeyContext where) const {
    std::vector<const Binding*> out;
    for (const Binding& b : mBindings)
        if (b.chord == chord && b.where == where && where != KeyContext::Global) out.push_back(&b);
    for (const Binding& b : mBindings)
        if (b.chord == chord && b.where == KeyContext::Global) out.push_back(&b);
    return out;
}

std::string Keymap::textFor(const std::string& command) const {
    if (KeyChord* slot = navSlot(const_cast<NavBindings&>(mNav), command)) return chordText(*slot);
    std::string s;
    for (const Binding& b : mBindings)
        if (b.command == command) s += (s.empty() ? "" : ", ") + chordText(b.chord);
    return s;
}

std::string Keymap::firstTextFor(const std::string& command) const {
    for (const Binding& b : mBindings)
        if (b.command == command) return chordText(b.chord);
    return "";
}

std::vector<std::string> Keymap::applyOverrides(const std::map<std::string, std::string>& keys, const CommandRegistry& commands,
                                                const std::string& file) {
    std::vector<std::string> problems;
    for (const auto& [id, text] : keys) {
        const std::string where = file + ": keys: " + id + ": ";
        Result<std::vector<KeyChord>> chords = parseChords(text);
        if (!chords) {
            problems.push_back(where + chords.error());
            continue;
        }
        if (KeyChord* slot = navSlot(mNav, id)) {
            if (chords->size() > 1) {
                problems.push_back(where + "a navigation slot takes one chord, not \"" + text + "\"");
                continue;
            }
            *slot = chords->empty() ? KeyChord{} : chords->front();
            continue;
        }
        const Command* c = commands.find(id);
        if (!c) {
            problems.push_back(file + ": keys: \"" + id + "\" is not a command (File > Command palette lists them)");
            continue;
        }
        // Another command with one of these chords in the same context: refused, defaults kept.
        std::string clash;
        for (const KeyChord& k : *chords) {
            if (k.mouse()) {
                clash = chordText(k) + ": a mouse button binds only navigation";
                break;
            }
            for (const Binding& b : mBindings)
                if (b.chord == k && b.command != id && sameContext(b.where, c->where) && keys.count(b.command) == 0) {
                    clash = chordText(k) + ": both " + b.command + " and " + id + " (" + b.command + " kept, " + id + " keeps its defaults)";
                    break;
                }
            if (!clash.empty()) break;
        }
        if (!clash.empty()) {
            problems.push_back(file + ": keys: " + clash);
            continue;
        }
        mBindings.erase(std::remove_if(mBindings.begin(), mBindings.end(), [&](const Binding& b) { return b.command == id; }), mBindings.end());
        for (const KeyChord& k : *chords) mBindings.push_back({k, id, c->where});
    }
    // Two overrides that took the same chord in one context: the later one is refused.
    for (size_t i = 0; i < mBindings.size(); ++i)
        for (size_t j = i + 1; j < mBindings.size(); ++j)
            if (mBindings[i].chord == mBindings[j].chord && mBindings[i].where == mBindings[j].where && mBindings[i].command != mBindings[j].command) {
                problems.push_back(file + ": keys: " + chordText(mBindings[j].chord) + ": both " + mBindings[i].command + " and " + mBindings[j].command + " (" +
                                   mBindings[i].command + " kept)");
                mBindings.erase(mBindings.begin() + std::ptrdiff_t(j));
                --j;
            }
    return problems;
}

}  // namespace scree::editor
