// Deposit presets: a named material for the deposit (snow, moss, sand, dust, or a user's own),
// stored as a versioned JSON file with its textures and every deposit parameter:
//
//   {"format": "scree-preset", "version": 1, "name": "moss", "mapping": "uv",
//    "textures": {"diffuse": "../textures/moss_diffuse.png", "normal": "...", "specular": "...",
//                 "packed": "../textures/moss_packed.png"},   // packed: optional
//    "params": {"coverage": 0.45, ...},
//    "terrain": {"coverage": 0.3}}                              // optional: the terrain's changes
//
// A library holds the built-in presets (content/presets) and the user's (a "presets" folder next
// to the scene); a user preset with a built-in's name replaces it. Presets are validated on load
// (unknown keys, ranges, missing texture files, a name that is not the file's), with one-line
// errors that name the file. The editor duplicates a preset and saves it under a new name:
//
//   PresetLibrary lib;
//   lib.addFolder(builtinPresetDirectory(), PresetOrigin::Builtin);
//   Result<const DepositPreset*> mine = lib.duplicate("snow", "wet_snow");
//   lib.savePreset("wet_snow", userPresetDirectory(scene.path));     // atomic
#pragma once
#include <string>
#include <vector>

#include "core/Result.h"
#include "deposit/DepositParams.h"

namespace scree {

constexpr const char* kPresetFormat = "scree-preset";
constexpr int kPresetVersion = 1;
constexpr size_t kMaxPresetFileBytes = 1u << 20;
constexpr size_t kMaxPresets = 256;  // the renderer's texture arrays hold one layer per preset

enum class DepositMapping : int {
    Uv = 0,         // the mesh's UVs (the article)
    Triplanar = 1,  // world space: no UV seams, the same texel size on every instance and the terrain
};
enum class PresetOrigin { Builtin, User, Scene };

struct PresetTextures {
    std::string diffuse, normal, specular;  // absolute or relative to the preset file
    std::string packed;                     // optional: NormalDeposit.rgb + grey DiffuseDeposit in alpha
    bool operator==(const PresetTextures&) const = default;
};

struct DepositPreset {
    std::string name;
    std::string description;
    DepositMapping mapping = DepositMapping::Uv;
    DepositParams params;
    DepositOverride terrain;  // what changes on the terrain (the ground wants less coverage than a rock)
    PresetTextures textures;
    std::string path;  // the file it came from (textures resolve against it); empty when unsaved
    PresetOrigin origin = PresetOrigin::Builtin;

    std::string resolve(const std::string& relative) const;
    bool operator==(const DepositPreset&) const = default;
};

// A preset's own properties (addresses presets/<name>/description, presets/<name>/mapping), its
// texture slots (presets/<name>/textures/<slot>); its parameters are depositProperties().
const PropertyTable& presetProperties();
const PropertyTable& presetTextureProperties();

Result<DepositPreset> parsePreset(const std::string& text, const std::string& path);
// Reads and validates a preset file; its "name" must match the file name (snow.json -> "snow").
// Texture files must exist (they are loaded later, by SceneAssets).
Result<DepositPreset> loadPreset(const std::string& path);
std::string serializePreset(const DepositPreset& preset);
// Writes atomically; texture paths are rebased to stay valid from the new folder.
Status savePreset(const DepositPreset& preset, const std::string& path);

class PresetLibrary {
public:
    // Loads every *.json in `folder` (sorted by name). A missing folder is not an error for user
    // folders; for built-in ones it is. The first bad file fails the whole call.
    Status addFolder(const std::string& folder, PresetOrigin origin);
    // Adds or replaces (by name).
    void add(DepositPreset preset);
    // Inserts at `index` (clamped), and removes by name (false when absent): the editor's
    // undoable preset edits.
    void insert(DepositPreset preset, size_t index);
    bool remove(const std::string& name);
    const DepositPreset* find(const std::string& name) const;
    int indexOf(const std::string& name) const;  // -1 when absent
    const std::vector<DepositPreset>& presets() const { return mPresets; }
    DepositPreset* findMutable(const std::string& name);
    size_t size() const { return mPresets.size(); }
    std::string names() const;  // "dust, moss, sand, snow" for error messages

    // A copy of `from` under `newName` (a user preset, not yet saved).
    Result<const DepositPreset*> duplicate(const std::string& from, const std::string& newName);
    // Saves preset `name` as <folder>/<name>.json (atomically) and remembers the new path.
    Status savePreset(const std::string& name, const std::string& folder);

private:
    std::vector<DepositPreset> mPresets;
};

// $SCREE_PRESET_DIR, else the content/presets folder compiled in.
std::string builtinPresetDirectory();
// The "presets" folder next to a scene file.
std::string userPresetDirectory(const std::string& scenePath);

}  // namespace scree
