// Shared by the command files (editor/core/Commands*.cpp) and the script's checks: small pieces —
// the reasons a command cannot run, and reading its arguments.
#pragma once
#include <string>

#include "Commands.h"
#include "Session.h"
#include "core/Property.h"

namespace scree::editor::cmd {

// Why not: "" when it can run.
std::string needsRocks(const Session& s, const CommandArgs& = {});
std::string needsSelection(const Session& s, const CommandArgs& = {});
std::string needsArgs(const CommandArgs& a, size_t n, const char* what);  // "needs a layer id"
inline std::string ok(const Session&, const CommandArgs&) { return ""; }

// Arguments: a number, an id, one of some words; the error names the argument.
Result<float> number(const CommandArgs& a, size_t i);
Result<uint32_t> id(const CommandArgs& a, size_t i);
// A layer: the argument's id, else the session's current layer; an error when there is none.
Result<uint32_t> layerArg(const Session& s, const CommandArgs& a, size_t i);
// A property's value from words (a script's, the palette's), by the property's type; p null: a
// preset name. "unset" is monostate (an override inherits again).
Result<PropValue> parseValue(const Property* p, const CommandArgs& a, size_t from);

// Registers one command (a shorthand for the tables of the family files).
void add(CommandRegistry& r, std::string id, std::string label, std::string help, std::vector<std::string> keys,
         std::function<Status(Session&, const CommandArgs&)> run, std::function<std::string(const Session&, const CommandArgs&)> disabled = ok,
         std::string args = "", bool editsDocument = false);

}  // namespace scree::editor::cmd
