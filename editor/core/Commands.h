// The command layer (docs/ARCHITECTURE.md, "The command layer"): every user action of the editor
// is one Command, registered once (editor/core/Commands*.cpp) — an id, a label, its default keys,
// why it cannot run now (or "" when it can), and what it does to the session. Menus, the
// toolbar, the keymap, context menus, the command palette and `--script` all run commands by id,
// so an action is written once; a command that changes the document does it through edits, so
// it is undoable like any other. Modelled on Blender's operators (idname, poll, exec) and VS
// Code's commands with keybindings as data.
//
//   CommandRegistry r;
//   registerCommands(r);
//   if (std::string why = r.whyNot("edit.duplicate", session); !why.empty()) showTooltip(why);
//   Status s = r.run("edit.duplicate", session);
//   Status t = r.run("view.camera", session, {"main"});     // arguments, as a script writes them
#pragma once
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "Keymap.h"
#include "core/Result.h"

namespace scree::editor {

class Session;
using CommandArgs = std::vector<std::string>;

struct Command {
    std::string id;     // "family.action": file.save_as, edit.undo, timeline.play
    std::string label;  // "Save As..." (menus, the palette)
    std::string help;   // one line (tooltips, the palette)
    std::vector<std::string> keys;  // the default chords ("Ctrl+Shift+S"); the keymap may change them
    KeyContext where = KeyContext::Global;
    std::string args;   // what it takes, for the palette and scripts ("[PATH]", "LAYER"); "" none
    bool editsDocument = false;  // it changes the document (through edits: undoable)
    // Why it cannot run now, or "" when it can.
    std::function<std::string(const Session&, const CommandArgs&)> disabled;
    std::function<Status(Session&, const CommandArgs&)> run;
    std::function<bool(const Session&)> checked;           // a toggle's state (menus show a check)
    std::function<std::string(const Session&)> liveLabel;  // a label that names its subject ("Undo Move rock")
};

class CommandRegistry {
public:
    void add(Command c);
    const Command* find(std::string_view id) const;
    const std::vector<Command>& all() const { return mCommands; }
    // "" when the command can run; otherwise why not ("no command \"x\"" for an unknown id).
    std::string whyNot(std::string_view id, const Session& s, const CommandArgs& args = {}) const;
    // Runs it, or refuses with the reason.
    Status run(std::string_view id, Session& s, const CommandArgs& args = {}) const;
    std::string label(const Command& c, const Session& s) const;

private:
    std::vector<Command> mCommands;
};

// Every command of the editor, by family (Commands.cpp: files, edit, selection; CommandsView.cpp:
// view, gizmo, tools, brushes, panels, layers, cameras, presets, repetition; CommandsTimeline.cpp).
void registerCommands(CommandRegistry& r);
void registerFileCommands(CommandRegistry& r);
void registerViewCommands(CommandRegistry& r);
void registerTimelineCommands(CommandRegistry& r);

// The command palette's search (Ctrl+P, F3): commands whose label or id contain the typed
// letters in order (a fuzzy subsequence), best first — a match at the start of a word, of
// consecutive letters, in the label rather than the id. `query` empty: every command, by id.
struct PaletteHit {
    const Command* command;
    int score;
};
std::vector<PaletteHit> searchCommands(const CommandRegistry& r, std::string_view query);
// The score of one text (-1: no match).
int fuzzyScore(std::string_view text, std::string_view query);

}  // namespace scree::editor
