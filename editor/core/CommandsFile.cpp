// The commands of files (new, open, save, autosave, recovery, screenshots, preferences, quit),
// edits (undo, redo, duplicate, delete, snap, add, release, set) and the selection.
#include <cmath>
#include <filesystem>

#include "CommandHelpers.h"
#include "Inspect.h"

namespace scree::editor {

using namespace cmd;
namespace fs = std::filesystem;

namespace {
std::string noRedo(const Session& s, const CommandArgs&) {
    if (s.view.interacting) return "finish the drag first";
    return s.document().history().canRedo() ? "" : "nothing to redo";
}
std::string noUndo(const Session& s, const CommandArgs&) {
    if (s.view.interacting) return "finish the drag first";
    return s.document().history().canUndo() ? "" : "nothing to undo";
}
bool releasable(const Session& s) {
    for (const Address& a : s.selection.items()) {
        if (a.kind != ObjectKind::LayerInstance) continue;
        const int li = s.scene().layerIndex(a.id);
        if (li >= 0 && s.scene().layers[size_t(li)].findOverride(a.candidate)) return true;
    }
    return false;
}
}  // namespace

void registerFileCommands(CommandRegistry& r) {
    // [SECTION] Files
    add(r, "file.new", "New", "A new level: the default terrain, sun and rock, one empty layer", {"Ctrl+N"},
        [](Session& s, const CommandArgs&) { return s.requestClose(CloseAction::New), okStatus(); });
    add(r, "file.open", "Open...", "Open a level (asks first when there are unsaved changes)", {"Ctrl+O"},
        [](Session& s, const CommandArgs& a) {
            if (a.empty()) {
                s.ui.dialog = Dialog::Open;
                s.ui.dialogPath = s.document().path();
                return okStatus();
            }
            if (s.document().dirty()) return s.requestClose(CloseAction::Open, a[0]), okStatus();
            return s.openDocument(a[0], true, !s.scripted);
        }, ok, "[PATH]");
    add(r, "file.open_recent", "Open Recent", "Open a level opened before", {},
        [](Session& s, const CommandArgs& a) { return s.requestClose(CloseAction::Open, a[0]), okStatus(); },
        [](const Session&, const CommandArgs& a) { return needsArgs(a, 1, "a path"); }, "PATH");
    add(r, "file.save", "Save", "Save the level (atomically; the previous version is kept as .bak)", {"Ctrl+S"},
        [](Session& s, const CommandArgs&) { return s.save() || s.ui.dialog == Dialog::SaveAs ? okStatus() : makeError("save failed"); });
    add(r, "file.save_as", "Save As...", "Save the level under another name (its relative paths follow)", {"Ctrl+Shift+S"},
        [](Session& s, const CommandArgs& a) {
            if (a.empty()) {
                s.ui.dialog = Dialog::SaveAs;
                s.ui.dialogPath = s.document().path();
                return okStatus();
            }
            return s.saveAs(a[0]) ? okStatus() : makeError("save as " + a[0] + " failed");
        }, ok, "[PATH]");
    add(r, "file.export", "Export...", "The level as it is now (at the playhead) for engines and viewers: glTF (.glb, .gltf) with instancing, or the instance table (.csv, .json)", {"Ctrl+E"},
        [](Session& s, const CommandArgs& a) -> Status {
            if (a.empty()) {
                s.ui.dialog = Dialog::Export;
                const fs::path level = s.document().path().empty() ? fs::current_path() / "untitled.json" : fs::path(s.document().path());
                s.ui.dialogPath = (level.parent_path() / (level.stem().string() + ".glb")).string();
                return okStatus();
            }
            Result<std::string> r = s.exportLevel(a[0]);
            if (!r) return r.takeError();
            s.status(*r);
            return okStatus();
        }, ok, "[PATH]");
    add(r, "file.autosave_now", "Autosave now", "Write the recovery file beside the level now (it has unsaved changes)", {},
        [](Session& s, const CommandArgs&) { return s.autosaveNow(); },
        [](const Session& s, const CommandArgs&) { return s.document().dirty() ? "" : "nothing changed since the last save"; });
    add(r, "file.recover", "Recover the autosave", "Bring back the autosaved changes of a session that did not close cleanly", {},
        [](Session& s, const CommandArgs&) { return s.recoverNow(), okStatus(); },
        [](const Session& s, const CommandArgs&) { return s.ui.recoveryOffered ? "" : "no autosave was offered"; });
    add(r, "file.discard_recovery", "Discard the autosave", "Throw away the autosave of a session that did not close cleanly", {},
        [](Session& s, const CommandArgs&) { return s.discardRecovery(), okStatus(); },
        [](const Session& s, const CommandArgs&) { return s.ui.recoveryOffered ? "" : "no autosave was offered"; });
    add(r, "file.answer", "Answer the unsaved-changes question", "save, discard or cancel", {},
        [](Session& s, const CommandArgs& a) {
            const Answer x = a[0] == "save" ? Answer::Save : a[0] == "discard" ? Answer::Discard : Answer::Cancel;
            s.answerUnsaved(x);
            return okStatus();
        },
        [](const Session& s, const CommandArgs& a) {
            if (!a.empty() && a[0] != "save" && a[0] != "discard" && a[0] != "cancel") return std::string("expects save, discard or cancel");
            if (s.ui.pending == CloseAction::None && !s.ui.askUnsaved) return std::string("nothing is waiting for an answer");
            return needsArgs(a, 1, "save, discard or cancel");
        }, "save|discard|cancel");
    add(r, "file.screenshot", "Screenshot", "Render the view at the viewport's size into screenshots/ beside the level", {"F12"},
        [](Session& s, const CommandArgs& a) -> Status {
            if (!s.host) return makeError("no renderer");
            std::string path = a.empty() ? "" : a[0];
            if (path.empty()) {
                const fs::path dir = s.document().path().empty() ? fs::current_path() : fs::path(s.document().path()).parent_path();
                char stamp[32];
                std::time_t t = std::time(nullptr);
                std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&t));
                const std::string stem = s.document().path().empty() ? std::string("untitled") : fs::path(s.document().path()).stem().string();
                path = (dir / "screenshots" / (stem + "-" + stamp + ".png")).string();
            }
            int w = std::max(int(s.view.size.x), 16), h = std::max(int(s.view.size.y), 16), samples = s.view.samples;
            if (a.size() >= 3) {
                Result<uint32_t> x = id(a, 1), y = id(a, 2);
                if (!x) return x.takeError();
                if (!y) return y.takeError();
                w = int(std::clamp<uint32_t>(*x, 16, kMaxRenderDimension)), h = int(std::clamp<uint32_t>(*y, 16, kMaxRenderDimension));
            }
            if (a.size() >= 4) {
                Result<uint32_t> n = id(a, 3);
                if (!n) return n.takeError();
                samples = int(std::clamp<uint32_t>(*n, 1, 16));
            }
            return s.host->screenshot(path, w, h, samples);
        }, ok, "[PATH [W H [SAMPLES]]]");
    add(r, "file.screenshot_at", "Screenshot at a resolution...", "Pick a size (up to 8192), samples and file", {},
        [](Session& s, const CommandArgs&) { return s.ui.dialog = Dialog::Screenshot, okStatus(); });
    add(r, "file.preferences", "Preferences...", "Navigation, keys, autosave, UI scale, viewport quality", {},
        [](Session& s, const CommandArgs&) { return s.ui.dialog = Dialog::Preferences, okStatus(); });
    add(r, "file.quit", "Quit", "Close the editor (asks first when there are unsaved changes)", {"Ctrl+Q"},
        [](Session& s, const CommandArgs&) { return s.requestClose(CloseAction::Quit), okStatus(); });
    add(r, "prefs.set", "Set a preference", "navigation unreal|blender, autosave SECONDS, samples N, interactive SHARE", {},
        [](Session& s, const CommandArgs& a) -> Status {
            Prefs p = s.prefs;
            const std::string& k = a[0];
            if (k == "navigation") {
                if (a[1] != "unreal" && a[1] != "blender") return makeError("navigation: \"" + a[1] + "\" is not unreal or blender");
                p.navigation = a[1] == "blender" ? Navigation::Blender : Navigation::Unreal;
            } else {
                Result<float> v = number(a, 1);
                if (!v) return v.takeError();
                if (k == "autosave") p.autosaveSeconds = *v;
                else if (k == "samples") p.viewportSamples = int(*v);
                else if (k == "interactive") p.interactiveScale = std::clamp(*v, 0.1f, 1.f);
                else return makeError("unknown preference \"" + k + "\" (navigation, autosave, samples, interactive)");
            }
            s.applyPreferences(p);
            return okStatus();
        },
        [](const Session&, const CommandArgs& a) { return needsArgs(a, 2, "a preference and a value"); }, "NAME VALUE");

    // [SECTION] Edits
    Command undo;
    undo.id = "edit.undo", undo.label = "Undo", undo.help = "Undo the last step", undo.keys = {"Ctrl+Z"}, undo.editsDocument = true;
    undo.run = [](Session& s, const CommandArgs&) { return s.undo(), okStatus(); };
    undo.disabled = noUndo;
    undo.liveLabel = [](const Session& s) {
        const History& h = s.document().history();
        return h.canUndo() ? "Undo " + h.undoSteps().back().forward.label : std::string("Undo");
    };
    r.add(undo);
    Command redo;
    redo.id = "edit.redo", redo.label = "Redo", redo.help = "Redo the step undone last", redo.keys = {"Ctrl+Shift+Z", "Ctrl+Y"}, redo.editsDocument = true;
    redo.run = [](Session& s, const CommandArgs&) { return s.redo(), okStatus(); };
    redo.disabled = noRedo;
    redo.liveLabel = [](const Session& s) {
        const History& h = s.document().history();
        return h.canRedo() ? "Redo " + h.redoSteps().back().forward.label : std::string("Redo");
    };
    r.add(redo);
    add(r, "edit.history_jump", "Go to a step of the history", "Undo or redo until N steps are done", {},
        [](Session& s, const CommandArgs& a) -> Status {
            Result<uint32_t> n = id(a, 0);
            if (!n) return n.takeError();
            return s.jumpTo(*n);
        },
        [](const Session& s, const CommandArgs& a) { return s.view.interacting ? std::string("finish the drag first") : needsArgs(a, 1, "a step count"); }, "N", true);
    add(r, "edit.duplicate", "Duplicate", "Copies of the selected rocks, hand-placed, 1.5 m along +X (selected)", {"Ctrl+D"},
        [](Session& s, const CommandArgs&) {
            std::vector<Address> created;
            Status st = s.tryEdit(duplicateRocks(s.world(), s.selection.rocks(), glm::vec3(1.5f, 0.f, 0.f), &created));
            if (st) s.selection.set(created);
            return st;
        }, needsRocks, "", true);
    add(r, "edit.delete", "Delete", "Delete the selected rocks (a scattered one is kept deleted by id)", {"Delete"},
        [](Session& s, const CommandArgs&) {
            Status st = s.tryEdit(deleteRocks(s.world(), s.selection.rocks()));
            if (st) s.selection.clear();
            return st;
        }, needsRocks, "", true);
    add(r, "edit.snap_to_ground", "Snap to ground", "Lower or raise the selected rocks until their lowest point touches the terrain", {"End"},
        [](Session& s, const CommandArgs&) { return s.tryEdit(snapToGround(s.world(), s.selection.rocks())); }, needsRocks, "", true);
    add(r, "edit.add_rock", "Add rock", "A hand-placed rock where the view's centre meets the ground", {"Shift+A"},
        [](Session& s, const CommandArgs&) { return s.addRock(); }, ok, "", true);
    add(r, "edit.release", "Release: back to the layer's rules", "The selected scattered rocks lose their overrides", {},
        [](Session& s, const CommandArgs&) {
            std::vector<Edit> edits;
            for (const Address& a : s.selection.items()) {
                const int li = s.scene().layerIndex(a.id);
                if (a.kind == ObjectKind::LayerInstance && li >= 0 && s.scene().layers[size_t(li)].findOverride(a.candidate))
                    edits.push_back(Edit{EraseOverride{a.id, a.candidate}, "Release"});
            }
            const size_t n = edits.size();
            return s.tryEdit(batch(std::move(edits), "Release " + std::to_string(n) + " rocks"));
        },
        [](const Session& s, const CommandArgs&) { return releasable(s) ? "" : "no selected scattered rock has overrides"; }, "", true);
    add(r, "edit.restore_rock", "Restore a deleted rock", "A scattered rock erased by id comes back", {},
        [](Session& s, const CommandArgs& a) -> Status {
            Result<Address> at = s.world().resolve(a[0]);
            if (!at) return at.takeError();
            return s.tryEdit(setProperty(at->object().with("deleted"), false, "Restore rock"));
        },
        [](const Session&, const CommandArgs& a) { return needsArgs(a, 1, "a rock's address"); }, "ADDRESS", true);
    add(r, "edit.set", "Set a property", "ADDRESS VALUE...: as the inspector sets it", {},
        [](Session& s, const CommandArgs& a) -> Status {
            Result<Address> at = s.world().resolve(a[0]);
            if (!at) return at.takeError();
            Result<const Property*> p = propertyOf(*at);
            if (!p) return p.takeError();
            Result<PropValue> v = parseValue(*p, a, 1);
            if (!v) return v.takeError();
            return s.tryEdit(setProperty(*at, *v));
        },
        [](const Session&, const CommandArgs& a) { return needsArgs(a, 2, "an address and a value"); }, "ADDRESS VALUE...", true);
    add(r, "edit.set_selected", "Set a property of the selection", "BLOCK PROPERTY VALUE...: every selected object at once, one step ('-' for no block)", {},
        [](Session& s, const CommandArgs& a) -> Status {
            const std::string block = a[0] == "-" ? std::string() : a[0];
            for (const Section& sec : sectionsFor(s.world(), s.selection.items())) {
                if (blockName(sec.block) != block) continue;
                if (a[1] == "preset") return s.tryEdit(setPresetField(sec, a.size() > 2 ? a[2] : std::string()));
                if (const Property* p = sec.table->find(a[1])) {
                    Result<PropValue> v = parseValue(p, a, 2);
                    if (!v) return v.takeError();
                    return s.tryEdit(setField(sec, *p, *v));
                }
            }
            return makeError("the selection has no " + a[0] + "/" + a[1]);
        },
        [](const Session& s, const CommandArgs& a) { return s.selection.empty() ? std::string("nothing is selected") : needsArgs(a, 3, "a block, a property and a value"); },
        "BLOCK PROPERTY VALUE...", true);

    // [SECTION] Selection
    add(r, "select.none", "Deselect", "Clear the selection", {},
        [](Session& s, const CommandArgs&) { return s.selection.clear(), okStatus(); }, needsSelection);
    add(r, "select.escape", "Cancel", "Back to the select tool; then clear the selection", {"Escape"},
        [](Session& s, const CommandArgs&) {
            if (s.view.tool != Tool::Select) s.setTool(Tool::Select);
            else s.selection.clear();
            return okStatus();
        });
    add(r, "select.set", "Select", "ADDRESS...: select these objects", {},
        [](Session& s, const CommandArgs& a) -> Status {
            std::vector<Address> items;
            for (const std::string& t : a) {
                Result<Address> at = s.world().resolve(t);
                if (!at) return at.takeError();
                items.push_back(*at);
            }
            s.selection.set(items);
            return okStatus();
        },
        [](const Session&, const CommandArgs& a) { return needsArgs(a, 1, "an address"); }, "ADDRESS...");
    add(r, "select.layer_rocks", "Select its rocks", "Every drawn rock of the layer (the current one without an argument)", {},
        [](Session& s, const CommandArgs& a) -> Status {
            Result<uint32_t> l = layerArg(s, a, 0);
            if (!l) return l.takeError();
            s.selection.set(rocksOfLayer(s.world(), *l));
            return okStatus();
        },
        [](const Session& s, const CommandArgs& a) { return a.empty() && s.scene().layers.empty() ? "the level has no layer" : ""; }, "[LAYER]");
    add(r, "select.preset", "Edit a preset", "Select a preset: the inspector shows it over its live preview", {},
        [](Session& s, const CommandArgs& a) -> Status {
            if (!s.world().presets().find(a[0])) return makeError("no preset " + a[0]);
            // What was selected before (rocks, layers, the terrain): "Give to N selected".
            if (!(s.selection.size() == 1 && s.selection.items().front().kind == ObjectKind::Preset)) {
                s.ui.presetTargets.clear();
                for (const Address& x : s.selection.items())
                    if (x.desc().ownDeposit) s.ui.presetTargets.push_back(x);
            }
            Address p = Address::of(ObjectKind::Preset);
            p.name = a[0];
            s.selection.set({p});
            return okStatus();
        },
        [](const Session&, const CommandArgs& a) { return needsArgs(a, 1, "a preset's name"); }, "NAME");
}

}  // namespace scree::editor
