#include "ScriptVerbs.h"

#include <cmath>

namespace scree::editor {

namespace {
using F = VerbFamily;
const std::vector<ScriptVerb>& table() {
    static const std::vector<ScriptVerb> t = {
        // Actions: files, edits, selection, view, tools, timeline, presets.
        {"open", F::Action, {"file.open"}},
        {"new", F::Action, {"file.new"}},
        {"save", F::Action, {"file.save", "file.save_as"}},
        {"quit", F::Action, {"file.quit"}},
        {"answer", F::Action, {"file.answer"}},
        {"recover", F::Action, {"file.recover"}},
        {"discard-recovery", F::Action, {"file.discard_recovery"}},
        {"autosave", F::Action, {"file.autosave_now"}},
        {"prefs", F::Action, {"prefs.set"}},
        {"show", F::Action, {"file.preferences", "file.open", "file.save_as", "file.screenshot_at", "palette.open"}},
        {"screenshot", F::Action, {"file.screenshot"}},
        {"set", F::Action, {"edit.set"}},
        {"set-selected", F::Action, {"edit.set_selected"}},
        {"rename-layer", F::Action, {"layer.rename"}},
        {"move-layer", F::Action, {"layer.move"}},
        {"undo", F::Action, {"edit.undo"}},
        {"redo", F::Action, {"edit.redo"}},
        {"undo-all", F::Action, {"edit.undo"}},
        {"redo-all", F::Action, {"edit.redo"}},
        {"delete", F::Action, {"edit.delete"}},
        {"duplicate", F::Action, {"edit.duplicate"}},
        {"select", F::Action, {"select.set"}},
        {"select-layer-rocks", F::Action, {"select.layer_rocks"}},
        {"deselect", F::Action, {"select.none"}},
        {"select-preset", F::Action, {"select.preset"}},
        {"gizmo", F::Action, {"gizmo.move", "gizmo.rotate", "gizmo.scale"}},
        {"space", F::Action, {"gizmo.space"}},
        {"camera", F::Action, {"view.set_camera"}},
        {"camera-from", F::Action, {"view.camera"}},
        {"frame-selection", F::Action, {"view.frame_selection"}},
        {"frame-all", F::Action, {"view.frame_all"}},
        {"bookmark", F::Action, {"view.bookmark"}},
        {"overlay", F::Action, {"view.overlay_spread", "view.overlay_repetition"}},
        {"tab", F::Action, {"panel.outliner", "panel.presets", "panel.timeline", "panel.history", "panel.messages", "panel.keys"}},
        {"tool", F::Action, {"tool.select", "tool.paint", "tool.erase", "tool.deposit"}},
        {"brush", F::Action, {"brush.set"}},
        {"playhead", F::Action, {"timeline.playhead"}},
        {"play", F::Action, {"timeline.play"}},
        {"pause", F::Action, {"timeline.pause"}},
        {"loop", F::Action, {"timeline.loop"}},
        {"speed", F::Action, {"timeline.speed"}},
        {"step-frames", F::Action, {"timeline.step"}},
        {"keyframe", F::Action, {"timeline.key"}},
        {"spread", F::Action, {"timeline.spread"}},
        {"delete-keys", F::Action, {"timeline.delete_track"}},
        {"curves", F::Action, {"timeline.curves"}},
        {"timeline-view", F::Action, {"timeline.view"}},
        {"preset-duplicate", F::Action, {"preset.duplicate"}},
        {"preset-rename", F::Action, {"preset.rename"}},
        {"preset-delete", F::Action, {"preset.delete"}},
        {"preset-save", F::Action, {"preset.save"}},
        {"preset-give", F::Action, {"preset.give_layer", "preset.give_selection"}},
        {"decorrelate", F::Action, {"repetition.decorrelate"}},
        {"run", F::Action, {}},  // run COMMAND [ARGS...]: any command by id
        // Input, as a user's hands give it.
        {"mouse", F::Input, {}},  {"vmouse", F::Input, {}},   {"press", F::Input, {}},      {"release", F::Input, {}},     {"click", F::Input, {}},
        {"vclick", F::Input, {}}, {"vdrag", F::Input, {}},    {"key", F::Input, {}},        {"hold", F::Input, {}},        {"scroll", F::Input, {}},
        {"type", F::Input, {}},   {"palette", F::Input, {}},  {"vclick-layer-rock", F::Input, {}}, {"vclick-rock", F::Input, {}},
        {"gizmo-drag", F::Input, {}}, {"ground-stroke", F::Input, {}}, {"drag-key", F::Input, {}},
        // The session: time, measurements, pictures, what to compare later.
        {"wait", F::Session, {}},   {"settle", F::Session, {}},  {"print", F::Session, {}},          {"hang", F::Session, {}},
        {"exit", F::Session, {}},   {"measure", F::Session, {}}, {"remember", F::Session, {}},       {"remember-pose", F::Session, {}},
        {"remember-camera", F::Session, {}}, {"remember-count", F::Session, {}}, {"window-shot", F::Session, {}}, {"panel-shot", F::Session, {}},
        {"close-dialogs", F::Session, {}}, {"repetition", F::Session, {}},
        // Checks.
        {"expect", F::Check, {}},           {"expect-pose", F::Check, {}},          {"expect-moved", F::Check, {}},       {"expect-on-ground", F::Check, {}},
        {"expect-selected", F::Check, {}},  {"expect-selected-kind", F::Check, {}}, {"expect-selected-address", F::Check, {}},
        {"expect-dirty", F::Check, {}},     {"expect-history", F::Check, {}},       {"expect-history-label", F::Check, {}},
        {"expect-same", F::Check, {}},      {"expect-differs", F::Check, {}},       {"expect-table-rebuilt", F::Check, {}},
        {"expect-file", F::Check, {}},      {"expect-no-file", F::Check, {}},       {"expect-count", F::Check, {}},       {"expect-gizmo", F::Check, {}},
        {"expect-camera-moved", F::Check, {}}, {"expect-recovery", F::Check, {}},   {"expect-time", F::Check, {}},        {"expect-playing", F::Check, {}},
        {"expect-keys", F::Check, {}},      {"expect-key-time", F::Check, {}},      {"expect-added", F::Check, {}},       {"expect-none-in", F::Check, {}},
        {"expect-rules", F::Check, {}},     {"expect-preset-refused", F::Check, {}}, {"expect-repetition-below", F::Check, {}},
        {"expect-message", F::Check, {}},   {"expect-status", F::Check, {}},
    };
    return t;
}
}  // namespace

std::span<const ScriptVerb> scriptVerbs() { return table(); }

const ScriptVerb* findVerb(std::string_view verb) {
    for (const ScriptVerb& v : table())
        if (verb == v.verb) return &v;
    return nullptr;
}

Result<CommandCall> actionFor(const ScriptCommand& c) {
    const ScriptVerb* v = findVerb(c.verb);
    if (!v || v->family != VerbFamily::Action) return makeError("\"" + c.verb + "\" is not an action");
    const std::vector<std::string>& a = c.args;
    auto first = [&](const char* what) -> Result<std::string> {
        if (a.empty()) return makeError(std::string("needs ") + what);
        return a[0];
    };
    CommandCall call;
    call.args = a;
    const std::string& verb = c.verb;
    if (verb == "run") {
        if (a.empty()) return makeError("run: needs a command id");
        call.command = a[0];
        call.args.assign(a.begin() + 1, a.end());
        return call;
    }
    if (verb == "save") {
        call.command = a.empty() ? "file.save" : "file.save_as";
        return call;
    }
    if (verb == "undo-all" || verb == "redo-all") {
        call.command = verb == "undo-all" ? "edit.undo" : "edit.redo";
        call.args.clear();
        call.repeat = -1;  // until there is nothing left
        return call;
    }
    if (verb == "undo" || verb == "redo") {
        call.command = verb == "undo" ? "edit.undo" : "edit.redo";
        call.args.clear();
        if (!a.empty()) {
            char* end = nullptr;
            const long n = std::strtol(a[0].c_str(), &end, 10);
            if (!end || *end || n < 0) return makeError("\"" + a[0] + "\" is not a number");
            call.repeat = int(n);
        }
        return call;
    }
    if (verb == "show") {
        Result<std::string> w = first("prefs, open, save-as, screenshot or palette");
        if (!w) return w.takeError();
        call.args.clear();
        if (*w == "prefs") call.command = "file.preferences";
        else if (*w == "open") call.command = "file.open";
        else if (*w == "save-as") call.command = "file.save_as";
        else if (*w == "screenshot") call.command = "file.screenshot_at";
        else if (*w == "palette") call.command = "palette.open";
        else return makeError("show: \"" + *w + "\" is not prefs, open, save-as, screenshot or palette");
        return call;
    }
    if (verb == "gizmo" || verb == "tool") {
        Result<std::string> w = first(verb == "gizmo" ? "move, rotate or scale" : "select, paint, erase or deposit");
        if (!w) return w.takeError();
        call.args.clear();
        if (verb == "gizmo") {
            if (*w != "move" && *w != "rotate" && *w != "scale") return makeError("gizmo: \"" + *w + "\" is not move, rotate or scale");
            call.command = "gizmo." + *w;
        } else {
            if (*w != "select" && *w != "paint" && *w != "erase" && *w != "deposit")
                return makeError("tool: \"" + *w + "\" is not select, paint, erase or deposit");
            call.command = "tool." + *w;
        }
        return call;
    }
    if (verb == "overlay") {
        Result<std::string> w = first("none, spread or repetition");
        if (!w) return w.takeError();
        if (*w == "none") call.command = "view.overlay_spread", call.args = {"off"};
        else if (*w == "spread") call.command = "view.overlay_spread", call.args = {"on"};
        else if (*w == "repetition") call.command = "view.overlay_repetition", call.args = {"on"};
        else return makeError("overlay: \"" + *w + "\" is not none, spread or repetition");
        return call;
    }
    if (verb == "tab") {
        if (a.size() < 2) return makeError("tab: needs left|bottom and a panel");
        const std::string& w = a[1];
        call.args.clear();
        if (a[0] == "left") call.command = w == "presets" ? "panel.presets" : "panel.outliner";
        else call.command = w == "timeline" ? "panel.timeline" : w == "history" ? "panel.history" : w == "messages" ? "panel.messages" : "panel.keys";
        return call;
    }
    if (verb == "preset-give") {
        if (a.size() < 2) return makeError("preset-give: needs NAME layer ID | selection");
        if (a[1] == "layer") {
            if (a.size() < 3) return makeError("preset-give: needs the layer's id");
            call.command = "preset.give_layer", call.args = {a[0], a[2]};
        } else {
            call.command = "preset.give_selection", call.args = {a[0]};
        }
        return call;
    }
    if (verb == "play") {
        call.command = "timeline.play", call.args = {"on"};  // the seconds to play are the runner's
        return call;
    }
    call.command = v->commands.front();
    return call;
}

}  // namespace scree::editor
