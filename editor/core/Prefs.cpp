#include "Prefs.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/FileIO.h"

namespace scree::editor {

namespace {
std::string xdg(const char* var, const char* fallback) {
    const char* v = std::getenv(var);
    if (v && *v == '/') return std::string(v) + "/scree";
    const char* home = std::getenv("HOME");
    return std::string(home && *home ? home : "/tmp") + "/" + fallback + "/scree";
}
}  // namespace

std::string configDir() { return xdg("XDG_CONFIG_HOME", ".config"); }
std::string prefsPath() { return configDir() + "/editor.json"; }
std::string stateDir() { return xdg("XDG_STATE_HOME", ".local/state"); }

std::string navigationName(Navigation n) { return n == Navigation::Blender ? "blender" : "unreal"; }

void Prefs::addRecent(const std::string& path) {
    std::string p = path;
    std::error_code ec;
    std::filesystem::path abs = std::filesystem::absolute(path, ec);
    if (!ec) p = abs.lexically_normal().string();
    recent.erase(std::remove(recent.begin(), recent.end(), p), recent.end());
    recent.insert(recent.begin(), p);
    if (recent.size() > 10) recent.resize(10);
}

Result<Prefs> loadPrefs(const std::string& path) {
    Prefs p;
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) return p;
    Result<std::string> text = readTextFile(path, 1 << 20);
    if (!text) return text.takeError();
    nlohmann::json j = nlohmann::json::parse(*text, nullptr, false);
    if (j.is_discarded() || !j.is_object()) return makeError(path + ": not a JSON object");
    auto number = [&](const char* key, float lo, float hi, float& out) -> Status {
        if (!j.contains(key)) return okStatus();
        if (!j[key].is_number()) return makeError(path + ": " + key + ": expected a number");
        float v = j[key].get<float>();
        if (!(v >= lo && v <= hi)) return makeError(path + ": " + key + ": " + std::to_string(v) + " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
        out = v;
        return okStatus();
    };
    for (const auto& [key, value] : j.items()) {
        static const char* known[] = {"navigation", "autosave_seconds", "ui_scale", "viewport_samples", "interactive_scale", "left_width", "right_width", "bottom_height", "recent", "keys"};
        if (std::find_if(std::begin(known), std::end(known), [&](const char* k) { return key == k; }) == std::end(known))
            return makeError(path + ": unknown key \"" + key + "\"");
    }
    if (j.contains("navigation")) {
        if (!j["navigation"].is_string()) return makeError(path + ": navigation: expected \"unreal\" or \"blender\"");
        const std::string n = j["navigation"];
        if (n == "unreal") p.navigation = Navigation::Unreal;
        else if (n == "blender") p.navigation = Navigation::Blender;
        else return makeError(path + ": navigation: \"" + n + "\" is not \"unreal\" or \"blender\"");
    }
    float samples = float(p.viewportSamples);
    for (Status s : {number("autosave_seconds", 0.f, 86400.f, p.autosaveSeconds), number("ui_scale", 0.f, 4.f, p.uiScale),
                     number("viewport_samples", 0.f, 16.f, samples), number("interactive_scale", 0.1f, 1.f, p.interactiveScale),
                     number("left_width", 120.f, 2000.f, p.leftWidth), number("right_width", 120.f, 2000.f, p.rightWidth),
                     number("bottom_height", 60.f, 2000.f, p.bottomHeight)})
        if (!s) return s.takeError();
    p.viewportSamples = int(samples);
    if (j.contains("recent")) {
        if (!j["recent"].is_array()) return makeError(path + ": recent: expected a list of paths");
        for (const auto& r : j["recent"]) {
            if (!r.is_string()) return makeError(path + ": recent: expected a list of paths");
            if (p.recent.size() < 10) p.recent.push_back(r.get<std::string>());
        }
    }
    if (j.contains("keys")) {
        // Only the shape here; the keymap checks the ids and chords (and says which it refused).
        if (!j["keys"].is_object()) return makeError(path + ": keys: expected an object of command ids and keys (\"file.save_as\": \"Ctrl+Shift+S\")");
        for (const auto& [id, chord] : j["keys"].items()) {
            if (!chord.is_string()) return makeError(path + ": keys: " + id + ": expected a key as text (\"Ctrl+Shift+S\"), or \"\" for none");
            p.keys[id] = chord.get<std::string>();
        }
    }
    return p;
}

Status savePrefs(const Prefs& p, const std::string& path) {
    nlohmann::json j;
    j["navigation"] = navigationName(p.navigation);
    j["autosave_seconds"] = p.autosaveSeconds;
    j["ui_scale"] = p.uiScale;
    j["viewport_samples"] = p.viewportSamples;
    j["interactive_scale"] = p.interactiveScale;
    j["left_width"] = p.leftWidth;
    j["right_width"] = p.rightWidth;
    j["bottom_height"] = p.bottomHeight;
    j["recent"] = p.recent;
    if (!p.keys.empty()) j["keys"] = p.keys;
    std::error_code ec;
    std::filesystem::create_directories(std::filesystem::path(path).parent_path(), ec);
    if (ec) return makeError(path + ": cannot make its folder: " + ec.message());
    return writeFileAtomic(path, j.dump(2) + "\n");
}

}  // namespace scree::editor
