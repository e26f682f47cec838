// `scree-editor --script FILE`: a list of actions and inputs that the editor replays frame by
// frame with a fixed time step, then exits with a status (0: every expectation held; 1: one
// failed, with its line; 2: the script or the scene is bad). One command per line, '#' comments,
// words split on blanks, "quoted words" kept whole. The commands (editor/app/Script.cpp runs
// them) are listed in the README, "Scripting the editor".
#pragma once
#include <string>
#include <vector>

#include "core/Result.h"

namespace scree::editor {

struct ScriptCommand {
    int line = 0;
    std::string verb;
    std::vector<std::string> args;
};

Result<std::vector<ScriptCommand>> parseScript(const std::string& text, const std::string& path);
Result<std::vector<ScriptCommand>> loadScript(const std::string& path);

}  // namespace scree::editor
