#include "Menus.h"

namespace scree::editor {

namespace {
MenuItem c(const char* id) {
    MenuItem m;
    m.command = id;
    return m;
}
MenuItem sep() {
    MenuItem m;
    m.separator = true;
    return m;
}
MenuItem list(const char* what) {
    MenuItem m;
    m.list = what;
    return m;
}
MenuItem sub(const char* title) {
    MenuItem m;
    m.submenu = title;
    return m;
}
MenuItem endSub() {
    MenuItem m;
    m.endSubmenu = true;
    return m;
}
}  // namespace

const std::vector<Menu>& menuBar() {
    static const std::vector<Menu> menus = {
        {"File",
         {c("file.new"), c("file.open"), sub("Open Recent"), list("recent"), endSub(), sep(), c("file.save"), c("file.save_as"), c("file.autosave_now"), sep(), c("asset.import"), c("file.export"), sep(),
          c("file.screenshot"), c("file.screenshot_at"), sep(), c("file.preferences"), sep(), c("file.quit")}},
        {"Edit",
         {c("edit.undo"), c("edit.redo"), sep(), c("edit.duplicate"), c("edit.delete"), c("edit.snap_to_ground"), c("edit.add_rock"), c("edit.release"), sep(),
          c("select.none"), c("select.layer_rocks"), sep(), c("palette.open")}},
        {"View",
         {c("view.frame_selection"), c("view.frame_all"), sep(), c("view.bookmark"), list("cameras"), sep(), c("view.overlay_spread"), c("view.overlay_repetition"),
          sep(), sub("Panels"), c("panel.outliner"), c("panel.presets"), c("panel.assets"), c("panel.timeline"), c("panel.history"), c("panel.messages"), c("panel.keys"), endSub(),
          c("view.reset_layout")}},
        {"Gizmo", {c("gizmo.move"), c("gizmo.rotate"), c("gizmo.scale"), sep(), c("gizmo.space")}},
        {"Tools", {c("tool.select"), c("tool.paint"), c("tool.erase"), c("tool.deposit"), sep(), c("brush.smaller"), c("brush.larger")}},
        {"Timeline",
         {c("timeline.play"), c("timeline.start"), c("timeline.prev_frame"), c("timeline.next_frame"), c("timeline.end"), c("timeline.loop"), sep(),
          c("timeline.key_selection"), c("timeline.delete_keys"), sep(), c("timeline.interp_constant"), c("timeline.interp_linear"),
          c("timeline.interp_bezier"), c("timeline.auto_tangents"), sep(), c("timeline.curves"), c("timeline.all_tracks"), c("timeline.view_all")}},
        {"Layer", {c("layer.add"), c("layer.duplicate"), c("layer.rename"), c("layer.delete"), sep(), c("layer.toggle_visible"), c("layer.toggle_lock"), sep(),
                   c("repetition.decorrelate")}},
    };
    return menus;
}

const std::vector<std::string>& toolbarCommands() {
    static const std::vector<std::string> t = {"gizmo.move", "gizmo.rotate", "gizmo.scale", "",  "tool.paint", "tool.erase", "tool.deposit", "",
                                               "gizmo.space", "",           "view.frame_selection", "edit.snap_to_ground"};
    return t;
}

const std::vector<std::string>& layerMenuCommands() {
    static const std::vector<std::string> t = {"select.layer_rocks", "layer.rename", "layer.duplicate", "layer.add", "", "layer.delete"};
    return t;
}

const std::vector<std::string>& cameraMenuCommands() {
    static const std::vector<std::string> t = {"view.camera", "camera.set_from_view", "camera.delete"};
    return t;
}

const std::vector<std::string>& keyMenuCommands() {
    static const std::vector<std::string> t = {"timeline.interp_constant", "timeline.interp_linear", "timeline.interp_bezier", "timeline.auto_tangents", "",
                                               "timeline.delete_keys"};
    return t;
}

const std::vector<std::string>& transportCommands() {
    static const std::vector<std::string> t = {"timeline.start", "timeline.prev_frame", "timeline.play", "timeline.next_frame", "timeline.end"};
    return t;
}

}  // namespace scree::editor
