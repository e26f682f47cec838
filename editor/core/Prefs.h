// The editor's preferences and the user's recent files: in the user's configuration folder
// ($XDG_CONFIG_HOME/scree/editor.json, else ~/.config/scree/editor.json), never in a scene.
// A missing file gives the defaults; a bad one is an error that names the file and the key.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "core/Result.h"

namespace scree::editor {

enum class Navigation : int { Unreal, Blender };

struct Prefs {
    Navigation navigation = Navigation::Unreal;
    float autosaveSeconds = 120.f;  // 0: off
    float uiScale = 0.f;            // 0: the monitor's content scale
    int viewportSamples = 0;        // MSAA of the refined (still) viewport picture; 0: 4 on a GPU, 1 on llvmpipe
    float interactiveScale = 0.35f; // fraction of the viewport's pixels per side while the view moves
    float leftWidth = 290.f, rightWidth = 380.f, bottomHeight = 170.f;  // panel splitters, in points
    std::vector<std::string> recent;  // most recent first, at most 10
    // The user's keys: command ids (and nav.* slots) to chords, over the defaults (editor/core/Keymap.h).
    std::map<std::string, std::string> keys;

    void addRecent(const std::string& path);
    bool operator==(const Prefs&) const = default;
};

std::string configDir();   // $XDG_CONFIG_HOME/scree or ~/.config/scree
std::string prefsPath();   // configDir()/editor.json
std::string stateDir();    // $XDG_STATE_HOME/scree or ~/.local/state/scree (untitled recovery files)

Result<Prefs> loadPrefs(const std::string& path);
Status savePrefs(const Prefs& prefs, const std::string& path);  // atomic; makes the folder
std::string navigationName(Navigation n);

}  // namespace scree::editor
