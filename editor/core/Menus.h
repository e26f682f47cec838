// The editor's menus, toolbar and context menus as data: lists of command ids (editor/core/
// Commands.h), so each item is the command a key or a script runs, with the binding the keymap
// gives it. The application draws them (editor/app/MenuBar.cpp, ViewportPanel.cpp, ...); a test
// checks every id is a registered command.
//
//   for (const Menu& m : menuBar()) for (const MenuItem& i : m.items) ...   // i.command, i.separator
#pragma once
#include <string>
#include <vector>

namespace scree::editor {

struct MenuItem {
    std::string command;       // a command id; empty for a separator or a list
    bool separator = false;
    std::string list;          // filled when drawn: "recent" (file.open_recent per file), "cameras" (view.camera per camera)
    std::string submenu;       // a submenu's title (its items follow until an item with `endSubmenu`)
    bool endSubmenu = false;
};
struct Menu {
    std::string title;
    std::vector<MenuItem> items;
};

const std::vector<Menu>& menuBar();
// The viewport's toolbar, left to right ("" between groups).
const std::vector<std::string>& toolbarCommands();
// Context menus: a layer's in the outliner (the layer's id is the argument), a camera's (its
// name), the timeline's keys.
const std::vector<std::string>& layerMenuCommands();
const std::vector<std::string>& cameraMenuCommands();
const std::vector<std::string>& keyMenuCommands();
// The timeline's transport bar.
const std::vector<std::string>& transportCommands();

}  // namespace scree::editor
