// The preset library panel's operations as edits (each one undo step): duplicate a preset
// under a free name, rename one (every deposit block and timeline key that names it follows),
// delete one (refused while something uses it), give a preset to objects.
#pragma once
#include <string>
#include <vector>

#include "scene/Edit.h"
#include "world/World.h"

namespace scree::editor {

// "moss" -> "moss_copy", "moss_copy2", ...: a valid name no preset has.
std::string freePresetName(const PresetLibrary& lib, const std::string& base);
// The deposit blocks that name preset `name` (their "preset" addresses).
std::vector<Address> presetUsers(const Scene& scene, const std::string& name);

Result<Edit> duplicatePresetEdit(const World& w, const std::string& from, const std::string& to);
Result<Edit> renamePresetEdit(const World& w, const std::string& from, const std::string& to);
Result<Edit> deletePresetEdit(const World& w, const std::string& name);
// The preset set on each object's deposit block (rocks, layers, the terrain, the scene).
Edit assignPresetEdit(const std::vector<Address>& objects, const std::string& name);

}  // namespace scree::editor
