// The verbs of `scree-editor --script` by family (README, "Scripting the editor"): actions run
// commands (editor/core/Commands.h) by id, as a menu or a key would; input is injected into the
// window's input as a user's would be; checks compare the outcome; session verbs wait, measure
// and take pictures. An action verb's words become its command's arguments here, so a script and
// the interface run the same code.
//
//   Result<CommandCall> c = actionFor(parseScript("gizmo rotate", "s.txt")->front());   // gizmo.rotate
#pragma once
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "Commands.h"
#include "Script.h"

namespace scree::editor {

enum class VerbFamily { Action, Input, Check, Session };

struct ScriptVerb {
    const char* verb;
    VerbFamily family;
    std::vector<std::string> commands;  // actions: the commands it may run (by its arguments)
};
std::span<const ScriptVerb> scriptVerbs();
const ScriptVerb* findVerb(std::string_view verb);

struct CommandCall {
    std::string command;
    CommandArgs args;
    int repeat = 1;  // undo 3: three times; -1: while it can run (undo-all)
};
// An action verb's command and its arguments (an error for a verb that is not an action, or
// arguments it does not take).
Result<CommandCall> actionFor(const ScriptCommand& c);

}  // namespace scree::editor
