// What every panel of scree-editor gets (editor/app/*Panel.h): the session (editor/core/
// Session.h), the commands, the renderer, the UI scale and fonts; and the widgets that show a
// command — a menu item with its binding from the keymap, a button — greyed with the reason in
// a tooltip when it cannot run. Panels own their own state; what commands need lives in the
// session.
#pragma once
#include <imgui.h>
#include <string>

#include "../core/Commands.h"
#include "../core/Session.h"
#include "Probe.h"
#include "render/Renderer.h"

namespace scree::editor {

struct Ui {
    Session& s;
    const CommandRegistry& commands;
    Renderer& renderer;
    float scale = 1.f;
    ImFont* bigFont = nullptr;
    Probe* probe = nullptr;  // --probe: what each frame shows, for tests with real input

    // Runs a command; a refusal goes to the messages.
    bool run(const std::string& id, const CommandArgs& args = {});
    // A menu item for a command: its label, its binding, its check; greyed (the reason in a
    // tooltip) when it cannot run. True when it ran. `label` replaces the command's own.
    bool menuItem(const std::string& id, const CommandArgs& args = {}, const char* label = nullptr);
    // A button for a command (toolbar, panels): highlighted when its toggle is on.
    bool button(const std::string& id, const CommandArgs& args = {}, const char* label = nullptr, bool small = false);
    // The command's help, binding and (when it cannot run) why not, as a tooltip of the last item.
    void tooltip(const Command& c, const CommandArgs& args = {});
};

// "Ctrl+S" for a command (the keymap's first chord), "" when unbound.
std::string bindingOf(const Session& s, const std::string& id);
// A label for a property: "specular_deposit_strength" -> "Specular deposit strength".
std::string displayName(const char* name);

}  // namespace scree::editor
