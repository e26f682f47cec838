// The commands of the view (framing, cameras, overlays, the palette, panels), the gizmo, the tools
// and brushes, layers, presets and repetition.
//
// [SECTION] index: View · Gizmo and tools · Layers and cameras · Presets and repetition
#include <algorithm>

#include "CommandHelpers.h"
#include "PresetOps.h"
#include "Repetition.h"

namespace scree::editor {

using namespace cmd;

namespace {
Command toggle(std::string id, std::string label, std::string help, std::vector<std::string> keys, std::function<bool(const Session&)> checked,
               std::function<Status(Session&, const CommandArgs&)> run) {
    Command c;
    c.id = std::move(id), c.label = std::move(label), c.help = std::move(help), c.keys = std::move(keys);
    c.checked = std::move(checked);
    c.run = std::move(run);
    return c;
}
std::string needsLayerArg(const Session& s, const CommandArgs& a) {
    if (!a.empty()) return "";
    return s.scene().layers.empty() ? "the level has no layer" : "";
}
std::string selectedPreset(const Session& s) {
    if (s.selection.size() == 1 && s.selection.items().front().kind == ObjectKind::Preset) return s.selection.items().front().name;
    return "";
}
// The preset an argument names, else the selected one.
std::string presetArg(const Session& s, const CommandArgs& a, size_t i) { return i < a.size() ? a[i] : selectedPreset(s); }
std::string needsPreset(const Session& s, const CommandArgs& a) {
    const std::string n = presetArg(s, a, 0);
    if (n.empty()) return "select a preset first";
    return s.world().presets().find(n) ? "" : "no preset " + n;
}
Status applyOp(Session& s, Result<Edit> e) {
    if (!e) return e.takeError();
    Status st = s.tryEdit(*e);
    if (st) s.message(e->label);
    return st;
}
}  // namespace

void registerViewCommands(CommandRegistry& r) {
    // [SECTION] View
    add(r, "view.frame_selection", "Frame selection", "The view fills with the selection (everything when nothing is selected)", {"F"},
        [](Session& s, const CommandArgs&) { return s.frameSelection(), okStatus(); });
    add(r, "view.frame_all", "Frame all", "The view fills with the terrain and every rock", {"Home"},
        [](Session& s, const CommandArgs&) { return s.frameAll(), okStatus(); });
    add(r, "view.bookmark", "Bookmark this view", "Save the view into the level as a camera (view 1, view 2, ...)", {},
        [](Session& s, const CommandArgs&) { return s.bookmarkView(), okStatus(); }, ok, "", true);
    add(r, "view.camera", "Go to camera", "Look through one of the level's cameras", {},
        [](Session& s, const CommandArgs& a) { return s.lookThrough(a[0]); },
        [](const Session& s, const CommandArgs& a) { return a.empty() ? "needs a camera's name" : s.scene().findCamera(a[0]) ? "" : "no camera named " + a[0]; }, "NAME");
    add(r, "view.set_camera", "Place the view", "EX EY EZ TX TY TZ: the eye and the point it looks at", {},
        [](Session& s, const CommandArgs& a) -> Status {
            float v[6];
            for (size_t i = 0; i < 6; ++i) {
                Result<float> x = number(a, i);
                if (!x) return x.takeError();
                v[i] = *x;
            }
            Camera c = s.camera.toCamera();
            c.position = glm::vec3(v[0], v[1], v[2]);
            c.target = glm::vec3(v[3], v[4], v[5]);
            s.camera = ViewCamera::fromCamera(c);
            s.moved();
            return okStatus();
        },
        [](const Session&, const CommandArgs& a) { return needsArgs(a, 6, "an eye and a target"); }, "EX EY EZ TX TY TZ");
    auto overlay = [&](const char* id, const char* label, const char* help, Overlay o) {
        r.add(toggle(id, label, help, {}, [o](const Session& s) { return s.view.overlay == o; }, [o](Session& s, const CommandArgs& a) {
            const bool off = !a.empty() ? a[0] == "off" : s.view.overlay == o;
            s.view.overlay = off ? Overlay::None : o;
            s.view.dirty = true;
            return okStatus();
        }));
    };
    overlay("view.overlay_spread", "Show the spread", "Colour the layer's rocks by when they start its spread track", Overlay::Spread);
    overlay("view.overlay_repetition", "Show repetition", "Colour the layer's rocks: green unlike their neighbours, red copies", Overlay::Repetition);
    add(r, "view.reset_layout", "Reset layout", "The panels back to their first sizes", {},
        [](Session& s, const CommandArgs&) { return s.ui.resetLayout = true, okStatus(); });
    add(r, "palette.open", "Command palette", "Search every command by name and run it", {"Ctrl+P", "F3"},
        [](Session& s, const CommandArgs&) { return s.ui.dialog = Dialog::Palette, okStatus(); });
    // Panels: the tabs beside and under the viewport.
    auto panel = [&](const char* id, const char* label, auto set) {
        add(r, id, label, std::string("Show the ") + label + " panel", {}, [set](Session& s, const CommandArgs&) { return set(s), okStatus(); });
    };
    panel("panel.outliner", "Outliner", [](Session& s) { s.ui.leftTab = LeftTab::Outliner; });
    panel("panel.presets", "Presets", [](Session& s) { s.ui.leftTab = LeftTab::Presets; });
    panel("panel.assets", "Assets", [](Session& s) { s.ui.leftTab = LeftTab::Assets; });
    panel("panel.timeline", "Timeline", [](Session& s) { s.ui.bottomTab = BottomTab::Timeline; });
    panel("panel.history", "History", [](Session& s) { s.ui.bottomTab = BottomTab::History; });
    panel("panel.messages", "Messages", [](Session& s) { s.ui.bottomTab = BottomTab::Messages; });
    panel("panel.keys", "Keys", [](Session& s) { s.ui.bottomTab = BottomTab::Keys; });

    // [SECTION] Gizmo and tools
    auto gizmo = [&](const char* id, const char* label, const char* help, const char* k, GizmoMode m) {
        r.add(toggle(id, label, help, {k}, [m](const Session& s) { return s.view.tool == Tool::Select && s.view.gizmo == m; },
                     [m](Session& s, const CommandArgs&) { return s.setGizmo(m), okStatus(); }));
    };
    gizmo("gizmo.move", "Move", "W: move along an axis, a plane, or the centre disc along the ground", "W", GizmoMode::Translate);
    gizmo("gizmo.rotate", "Rotate", "E: rotate about an axis (Ctrl: 15 degree steps)", "E", GizmoMode::Rotate);
    gizmo("gizmo.scale", "Scale", "R: scale along an axis, or the centre square uniformly", "R", GizmoMode::Scale);
    r.add(toggle("gizmo.space", "Local axes", "Q: the gizmo's axes: the first rock's (local) or the world's", {"Q"},
                 [](const Session& s) { return s.view.local; },
                 [](Session& s, const CommandArgs& a) {
                     s.view.local = a.empty() ? !s.view.local : a[0] == "local";
                     return okStatus();
                 }));
    auto tool = [&](const char* id, const char* label, const char* help, std::vector<std::string> k, Tool t) {
        r.add(toggle(id, label, help, std::move(k), [t](const Session& s) { return s.view.tool == t; },
                     [t](Session& s, const CommandArgs&) { return s.setTool(t), okStatus(); }));
    };
    tool("tool.select", "Select tool", "Pick and box-select rocks, and the gizmo", {}, Tool::Select);
    tool("tool.paint", "Paint rocks", "B: paint rocks of the current layer ([ ] radius; Ctrl erases)", {"B"}, Tool::Paint);
    tool("tool.erase", "Erase rocks", "X: erase rocks of the current layer (kept erased by id)", {"X"}, Tool::Erase);
    tool("tool.deposit", "Paint deposit", "G: paint a coverage offset or a preset onto the rocks under the brush", {"G"}, Tool::Deposit);
    add(r, "brush.smaller", "Brush smaller", "The brush's radius down a quarter", {"["},
        [](Session& s, const CommandArgs&) { return s.brush.settings.radius = std::max(0.25f, s.brush.settings.radius / 1.25f), okStatus(); });
    add(r, "brush.larger", "Brush larger", "The brush's radius up a quarter", {"]"},
        [](Session& s, const CommandArgs&) { return s.brush.settings.radius = std::min(50.f, s.brush.settings.radius * 1.25f), okStatus(); });
    add(r, "brush.set", "Brush settings", "NAME VALUE ...: radius strength share falloff ignore-rules coverage preset mode layer", {},
        [](Session& s, const CommandArgs& a) -> Status {
            if (a.size() % 2) return makeError("brush: settings come in NAME VALUE pairs");
            BrushSettings& b = s.brush.settings;
            for (size_t i = 0; i + 1 < a.size(); i += 2) {
                const std::string& k = a[i];
                auto num = [&]() -> Result<float> { return number(a, i + 1); };
                Result<float> v = (k == "ignore-rules" || k == "preset" || k == "mode") ? Result<float>(0.f) : num();
                if (!v) return v.takeError();
                if (k == "radius") b.radius = *v;
                else if (k == "strength") b.strength = *v;
                else if (k == "share") b.eraseShare = *v;
                else if (k == "falloff") b.falloff = *v;
                else if (k == "ignore-rules") b.ignoreRules = a[i + 1] == "on" || a[i + 1] == "true";
                else if (k == "coverage") b.coverage = *v;
                else if (k == "preset") b.preset = a[i + 1];
                else if (k == "mode") b.depositMode = a[i + 1] == "preset" ? DepositBrushMode::Preset : DepositBrushMode::Coverage;
                else if (k == "layer") s.brush.layerChoice = uint32_t(*v), s.selection.clear();
                else return makeError("brush: unknown setting \"" + k + "\"");
            }
            return okStatus();
        },
        [](const Session&, const CommandArgs& a) { return needsArgs(a, 2, "a setting and its value"); }, "NAME VALUE...");

    // [SECTION] Layers and cameras
    add(r, "layer.add", "Add layer", "A new scatter layer", {},
        [](Session& s, const CommandArgs&) {
            ScatterLayer L;
            L.name = "layer";
            L.density = 0.5f;
            L.spacing = 2.f;
            return s.tryEdit(addLayer(s.scene(), L));
        }, ok, "", true);
    add(r, "layer.duplicate", "Duplicate layer", "A copy of the layer with another seed", {},
        [](Session& s, const CommandArgs& a) -> Status {
            Result<uint32_t> l = layerArg(s, a, 0);
            if (!l) return l.takeError();
            ScatterLayer copy = s.scene().layers[size_t(s.scene().layerIndex(*l))];
            const std::string name = copy.name;
            copy.id = 0;
            copy.seed += 1;
            copy.overrides.clear();
            Edit e = addLayer(s.scene(), copy);
            e.label = "Duplicate layer " + name;
            return s.tryEdit(e);
        }, needsLayerArg, "[LAYER]", true);
    add(r, "layer.delete", "Delete layer", "The layer and its rocks (undo brings them back)", {},
        [](Session& s, const CommandArgs& a) -> Status {
            Result<uint32_t> l = layerArg(s, a, 0);
            if (!l) return l.takeError();
            Status st = s.tryEdit(Edit{EraseLayer{*l}, "Delete layer " + s.scene().layers[size_t(s.scene().layerIndex(*l))].name});
            if (st) s.selection.prune(s.world());
            return st;
        }, needsLayerArg, "[LAYER]", true);
    add(r, "layer.rename", "Rename layer", "LAYER NAME (without a name: rename it in the outliner)", {},
        [](Session& s, const CommandArgs& a) -> Status {
            Result<uint32_t> l = layerArg(s, a, 0);
            if (!l) return l.takeError();
            if (a.size() < 2) return s.ui.renameLayer = *l, okStatus();
            const std::string old = s.scene().layers[size_t(s.scene().layerIndex(*l))].name;
            return s.tryEdit(setProperty(Address::layer(*l).with("name"), a[1], "Rename " + old + " to " + a[1]));
        }, needsLayerArg, "[LAYER [NAME]]", true);
    add(r, "layer.move", "Move layer", "LAYER INDEX: reorder (a later layer avoids an earlier one's rocks)", {},
        [](Session& s, const CommandArgs& a) -> Status {
            Result<uint32_t> l = layerArg(s, a, 0);
            Result<uint32_t> i = id(a, 1);
            if (!l) return l.takeError();
            if (!i) return i.takeError();
            return s.tryEdit(Edit{MoveLayer{*l, *i}, "Move layer " + s.scene().layers[size_t(s.scene().layerIndex(*l))].name});
        },
        [](const Session&, const CommandArgs& a) { return needsArgs(a, 2, "a layer and an index"); }, "LAYER INDEX", true);
    add(r, "layer.toggle_visible", "Show or hide layer", "Hidden in the viewport (the file keeps it; it still casts shadows)", {},
        [](Session& s, const CommandArgs& a) -> Status {
            Result<uint32_t> l = layerArg(s, a, 0);
            if (!l) return l.takeError();
            s.setHidden(*l, !s.view.hiddenLayers.count(*l));
            return okStatus();
        }, needsLayerArg, "[LAYER]");
    add(r, "layer.toggle_lock", "Lock or unlock layer", "A locked layer's rocks cannot be picked in the viewport", {},
        [](Session& s, const CommandArgs& a) -> Status {
            Result<uint32_t> l = layerArg(s, a, 0);
            if (!l) return l.takeError();
            s.setLocked(*l, !s.view.lockedLayers.count(*l));
            return okStatus();
        }, needsLayerArg, "[LAYER]");
    add(r, "camera.set_from_view", "Set camera from the view", "The camera takes the view's position, target and field of view", {},
        [](Session& s, const CommandArgs& a) -> Status {
            Address c = Address::of(ObjectKind::Camera);
            c.name = a[0];
            const Camera v = s.camera.toCamera(a[0]);
            return s.tryEdit(batch({setProperty(c.with("position"), v.position), setProperty(c.with("target"), v.target), setProperty(c.with("fov"), v.fov)},
                                   "Set " + a[0] + " from the view"));
        },
        [](const Session& s, const CommandArgs& a) { return a.empty() ? "needs a camera's name" : s.scene().findCamera(a[0]) ? "" : "no camera named " + a[0]; }, "NAME", true);
    add(r, "camera.delete", "Delete camera", "Remove one of the level's cameras (not the last)", {},
        [](Session& s, const CommandArgs& a) { return s.tryEdit(Edit{EraseCamera{a[0]}, "Delete camera " + a[0]}); },
        [](const Session& s, const CommandArgs& a) {
            if (a.empty()) return std::string("needs a camera's name");
            if (s.scene().cameras.size() <= 1) return std::string("a level keeps one camera");
            return std::string(s.scene().findCamera(a[0]) ? "" : "no camera named " + a[0]);
        }, "NAME", true);

    // [SECTION] Assets
    add(r, "asset.import", "Import mesh...", "Add an OBJ, glTF or GLB mesh to the level as an asset: its normal and cavity maps are baked from its geometry", {},
        [](Session& s, const CommandArgs& a) -> Status {
            if (a.empty()) {
                s.ui.dialog = Dialog::ImportAsset;
                s.ui.leftTab = LeftTab::Assets;
                return okStatus();
            }
            AssetImportSettings settings;
            if (a.size() > 1) settings.name = a[1];
            return s.startImport(a[0], settings);
        },
        [](const Session& s, const CommandArgs&) { return s.importJob() ? "an import is running" : ""; }, "[PATH [NAME]]", true);
    add(r, "asset.cancel_import", "Cancel import", "Stop the running import (its bake writes nothing)", {},
        [](Session& s, const CommandArgs&) { return s.cancelImport(), okStatus(); },
        [](const Session& s, const CommandArgs&) { return s.importJob() ? "" : "no import is running"; });
    add(r, "asset.assign", "Give asset to selection", "The selected layers and hand-placed rocks draw this asset (or the layers named by id)", {},
        [](Session& s, const CommandArgs& a) -> Status {
            std::vector<Address> targets;
            for (size_t i = 1; i < a.size(); ++i) {
                Result<uint32_t> layer = id(a, i);
                if (!layer) return layer.takeError();
                targets.push_back(Address::layer(*layer));
            }
            if (a.size() == 1) targets = s.selection.items();
            return s.assignAsset(a[0], targets);
        },
        [](const Session& s, const CommandArgs& a) -> std::string {
            if (a.empty()) return "needs an asset's name";
            if (!s.scene().findAsset(a[0])) return "no asset named " + a[0];
            return a.size() > 1 || !s.selection.empty() ? "" : "select layers or hand-placed rocks first";
        },
        "NAME [LAYER...]", true);
    add(r, "asset.remove", "Remove asset", "Remove an asset nothing draws any more", {},
        [](Session& s, const CommandArgs& a) { return s.tryEdit(Edit{EraseAsset{a[0]}, "Remove asset " + a[0]}); },
        [](const Session& s, const CommandArgs& a) -> std::string {
            if (a.empty()) return "needs an asset's name";
            if (!s.scene().findAsset(a[0])) return "no asset named " + a[0];
            if (s.scene().assets.size() == 1) return "the level's only asset stays";
            const std::vector<std::string> users = s.scene().assetUsers(a[0]);
            return users.empty() ? "" : users.front() + (users.size() > 1 ? " and " + std::to_string(users.size() - 1) + " more draw it" : " draws it");
        },
        "NAME", true);

    // [SECTION] Presets and repetition
    add(r, "preset.duplicate", "Duplicate preset", "FROM [TO]: a user preset, copied (a free name when none is given)", {},
        [](Session& s, const CommandArgs& a) -> Status {
            const std::string from = presetArg(s, a, 0);
            const std::string to = a.size() > 1 ? a[1] : freePresetName(s.world().presets(), from);
            Status st = applyOp(s, duplicatePresetEdit(s.world(), from, to));
            if (st && s.world().presets().find(to)) {
                Address p = Address::of(ObjectKind::Preset);
                p.name = to;
                s.selection.set({p});
            }
            return st;
        }, needsPreset, "[FROM [TO]]", true);
    add(r, "preset.rename", "Rename preset", "FROM TO: every deposit block and key that names it follows", {},
        [](Session& s, const CommandArgs& a) -> Status {
            Status st = applyOp(s, renamePresetEdit(s.world(), a[0], a[1]));
            if (st) {
                Address p = Address::of(ObjectKind::Preset);
                p.name = a[1];
                s.selection.set({p});
            }
            return st;
        },
        [](const Session& s, const CommandArgs& a) {
            if (a.size() < 2) return std::string("needs the preset's name and the new one");
            const DepositPreset* p = s.world().presets().find(a[0]);
            if (!p) return "no preset " + a[0];
            return std::string(p->origin == PresetOrigin::Builtin ? "a built-in preset cannot be renamed (duplicate it)" : "");
        }, "FROM TO", true);
    add(r, "preset.delete", "Delete preset", "Refused while something uses it; its file is kept as NAME.json.deleted on save", {},
        [](Session& s, const CommandArgs& a) -> Status {
            const std::string name = presetArg(s, a, 0);
            Status st = applyOp(s, deletePresetEdit(s.world(), name));
            if (st) s.selection.prune(s.world());
            return st;
        },
        [](const Session& s, const CommandArgs& a) {
            std::string why = needsPreset(s, a);
            if (!why.empty()) return why;
            const DepositPreset* p = s.world().presets().find(presetArg(s, a, 0));
            return std::string(p->origin == PresetOrigin::Builtin ? "a built-in preset cannot be deleted" : "");
        }, "[NAME]", true);
    add(r, "preset.save", "Save preset", "Write it into the level's presets/ folder (atomically)", {},
        [](Session& s, const CommandArgs& a) -> Status {
            const std::string name = presetArg(s, a, 0);
            Status st = s.document().savePreset(name);
            if (!st) s.message(st.error(), true);
            else s.message("Saved preset " + name + " in " + userPresetDirectory(s.document().path()));
            return st;
        },
        [](const Session& s, const CommandArgs& a) {
            std::string why = needsPreset(s, a);
            if (!why.empty()) return why;
            return std::string(s.document().path().empty() ? "save the level first (presets go beside it)" : "");
        }, "[NAME]");
    add(r, "preset.give_layer", "Give preset to layer", "NAME [LAYER]: the layer's deposit takes the preset", {},
        [](Session& s, const CommandArgs& a) -> Status {
            Result<uint32_t> l = layerArg(s, a, 1);
            if (!l) return l.takeError();
            return s.tryEdit(assignPresetEdit({Address::layer(*l)}, presetArg(s, a, 0)));
        },
        [](const Session& s, const CommandArgs& a) {
            std::string why = needsPreset(s, a);
            return why.empty() ? needsLayerArg(s, a.size() > 1 ? CommandArgs{a[1]} : CommandArgs{}) : why;
        }, "[NAME [LAYER]]", true);
    add(r, "preset.give_selection", "Give preset to the selection", "NAME: the rocks, layers or terrain selected before the preset was picked", {},
        [](Session& s, const CommandArgs& a) {
            const std::vector<Address> targets = selectedPreset(s).empty() ? s.selection.items() : s.ui.presetTargets;
            return s.tryEdit(assignPresetEdit(targets, presetArg(s, a, 0)));
        },
        [](const Session& s, const CommandArgs& a) {
            std::string why = needsPreset(s, a);
            if (!why.empty()) return why;
            const bool none = selectedPreset(s).empty() ? s.selection.empty() : s.ui.presetTargets.empty();
            return std::string(none ? "select rocks, layers or the terrain, then pick the preset" : "");
        }, "[NAME]", true);
    add(r, "repetition.decorrelate", "Decorrelate", "LAYER [SHARE]: turn the rocks most like their neighbours and shift their deposit texture", {},
        [](Session& s, const CommandArgs& a) -> Status {
            Result<uint32_t> l = layerArg(s, a, 0);
            if (!l) return l.takeError();
            float share = 0.25f;
            if (a.size() > 1) {
                Result<float> v = number(a, 1);
                if (!v) return v.takeError();
                share = *v;
            }
            const float before = measureRepetition(s.world(), *l).figure;
            size_t n = 0;
            Edit e = decorrelate(s.world(), *l, share, 0.5f, &n);
            if (n == 0) return s.message("Decorrelate: no rock needed a change"), okStatus();
            Status st = s.tryEdit(e);
            if (st) {
                char line[160];
                std::snprintf(line, sizeof line, "Decorrelated %zu rocks: repetition %.3f -> %.3f", n, double(before), double(measureRepetition(s.world(), *l).figure));
                s.message(line);
            }
            return st;
        }, needsLayerArg, "[LAYER [SHARE]]", true);
}

}  // namespace scree::editor
