#include "OutlinerPanel.h"

#include <algorithm>
#include <cctype>
#include <imgui_stdlib.h>

#include "../core/Menus.h"

namespace scree::editor {

namespace {
bool contains(const std::string& hay, const std::string& needle) {
    if (needle.empty()) return true;
    auto it = std::search(hay.begin(), hay.end(), needle.begin(), needle.end(),
                          [](char a, char b) { return std::tolower((unsigned char)a) == std::tolower((unsigned char)b); });
    return it != hay.end();
}
SelectMode modeFromKeys() {
    const ImGuiIO& io = ImGui::GetIO();
    return io.KeyCtrl ? SelectMode::Toggle : io.KeyShift ? SelectMode::Add : SelectMode::Replace;
}
}  // namespace

void OutlinerPanel::sceneObjects() {
    Session& s = mUi.s;
    ImGui::SetNextItemOpen(true, ImGuiCond_Once);
    if (!ImGui::TreeNode("Scene")) return;
    for (const KindDesc& k : objectKinds()) {
        if (!k.sceneLabel || !contains(k.sceneLabel, mFilter)) continue;
        const Address a = Address::of(k.kind);
        if (ImGui::Selectable(k.sceneLabel, s.selection.contains(a))) s.selection.set({a});
        if (mUi.probe) mUi.probe->item("outliner." + a.str(), k.sceneLabel);
    }
    ImGui::TreePop();
}

void OutlinerPanel::cameras() {
    Session& s = mUi.s;
    const Scene& scene = s.scene();
    if (!ImGui::TreeNode("cameras", "Cameras (%zu)", scene.cameras.size())) return;
    for (const Camera& c : scene.cameras) {
        if (!contains(c.name, mFilter)) continue;
        Address a = Address::of(ObjectKind::Camera);
        a.name = c.name;
        if (ImGui::Selectable(c.name.c_str(), s.selection.contains(a), ImGuiSelectableFlags_AllowDoubleClick)) {
            s.selection.set({a});
            if (ImGui::IsMouseDoubleClicked(0)) mUi.run("view.camera", {c.name});
        }
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("Double-click: look through it");
        if (ImGui::BeginPopupContextItem()) {
            const std::string name = c.name;  // the menu may delete it
            for (const std::string& id : cameraMenuCommands()) mUi.menuItem(id, {name}, id == "view.camera" ? "Look through it" : nullptr);
            ImGui::EndPopup();
        }
    }
    mUi.button("view.bookmark", {}, "+ Bookmark this view", true);
    ImGui::TreePop();
}

void OutlinerPanel::layerRow(size_t i, int& moveFrom, int& moveTo) {
    Session& s = mUi.s;
    const World& w = s.world();
    const ScatterLayer& L = w.scene().layers[i];
    const std::string id = std::to_string(L.id);
    ImGui::PushID(int(L.id));
    const bool hidden = s.view.hiddenLayers.count(L.id) > 0, locked = s.view.lockedLayers.count(L.id) > 0;
    ImGui::PushStyleColor(ImGuiCol_Button, ImVec4(0, 0, 0, 0));
    if (ImGui::SmallButton(hidden ? "\xE2\x97\x8B" : "\xE2\x97\x89")) mUi.run("layer.toggle_visible", {id});  // ○ hidden, ◉ shown
    if (ImGui::IsItemHovered()) ImGui::SetTooltip(hidden ? "Hidden in the viewport: show" : "Hide in the viewport (the file keeps it)");
    ImGui::SameLine(0, 2);
    if (ImGui::SmallButton(locked ? "\xE2\x96\xA0" : "\xE2\x96\xA1")) mUi.run("layer.toggle_lock", {id});  // ■ locked, □ free
    if (ImGui::IsItemHovered()) ImGui::SetTooltip(locked ? "Locked: its rocks cannot be picked; unlock" : "Lock: its rocks cannot be picked in the viewport");
    ImGui::PopStyleColor();
    ImGui::SameLine();
    const Address a = Address::layer(L.id);
    const size_t count = i < w.scatter().stats.size() ? w.scatter().stats[i].placed : 0;
    if (s.ui.renameLayer == L.id) {
        mRenaming = L.id, mRenameText = L.name, mRenameFocus = true;
        s.ui.renameLayer = 0;
    }
    if (mRenaming == L.id) {
        if (mRenameFocus) ImGui::SetKeyboardFocusHere(), mRenameFocus = false;
        ImGui::SetNextItemWidth(-1);
        const bool enter = ImGui::InputText("##rename", &mRenameText, ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_AutoSelectAll);
        if (mUi.probe) mUi.probe->item("outliner.rename." + a.str(), mRenameText);
        if (enter || ImGui::IsItemDeactivated()) {
            if (!ImGui::IsKeyPressed(key::Escape) && mRenameText != L.name) mUi.run("layer.rename", {id, mRenameText});
            mRenaming = 0;
        }
    } else {
        char label[160];
        std::snprintf(label, sizeof label, "%s%s  (%zu)", L.name.c_str(), hidden ? "  [hidden]" : "", count);
        if (hidden) ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
        if (ImGui::Selectable(label, s.selection.contains(a), ImGuiSelectableFlags_AllowDoubleClick)) {
            s.selection.set({a});
            if (ImGui::IsMouseDoubleClicked(0)) mRenaming = L.id, mRenameText = L.name, mRenameFocus = true;
        }
        if (hidden) ImGui::PopStyleColor();
        if (mUi.probe) mUi.probe->item("outliner." + a.str(), L.name);
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("layers/%u: %zu rocks. Double-click to rename, drag to reorder.", L.id, count);
        if (ImGui::BeginDragDropSource()) {
            int from = int(i);
            ImGui::SetDragDropPayload("SCREE_LAYER", &from, sizeof from);
            ImGui::Text("Move %s", L.name.c_str());
            ImGui::EndDragDropSource();
        }
        if (ImGui::BeginDragDropTarget()) {
            if (const ImGuiPayload* p = ImGui::AcceptDragDropPayload("SCREE_LAYER")) moveFrom = *static_cast<const int*>(p->Data), moveTo = int(i);
            ImGui::EndDragDropTarget();
        }
    }
    if (ImGui::BeginPopupContextItem("layer menu")) {
        for (const std::string& cmd : layerMenuCommands()) {
            if (cmd.empty()) ImGui::Separator();
            else mUi.menuItem(cmd, cmd == "layer.add" ? CommandArgs{} : CommandArgs{id});
        }
        ImGui::EndPopup();
    }
    ImGui::PopID();
}

void OutlinerPanel::layers() {
    Session& s = mUi.s;
    const Scene& scene = s.scene();
    ImGui::SetNextItemOpen(true, ImGuiCond_Once);
    if (!ImGui::TreeNode("layers", "Layers (%zu)", scene.layers.size())) return;
    int moveFrom = -1, moveTo = -1;
    for (size_t i = 0; i < s.scene().layers.size(); ++i)
        if (contains(s.scene().layers[i].name, mFilter)) layerRow(i, moveFrom, moveTo);
    if (moveFrom >= 0 && moveTo >= 0 && moveFrom != moveTo && size_t(moveFrom) < s.scene().layers.size())
        mUi.run("layer.move", {std::to_string(s.scene().layers[size_t(moveFrom)].id), std::to_string(moveTo)});
    mUi.button("layer.add", {}, "+ Add layer", true);
    ImGui::TreePop();
}

void OutlinerPanel::rocks() {
    Session& s = mUi.s;
    const Scene& scene = s.scene();
    ImGui::SetNextItemOpen(true, ImGuiCond_Once);
    if (ImGui::TreeNode("placed", "Hand-placed rocks (%zu)", scene.instances.size())) {
        ImGuiListClipper clip;
        clip.Begin(int(scene.instances.size()));
        while (clip.Step())
            for (int i = clip.DisplayStart; i < clip.DisplayEnd; ++i) {
                const Instance& inst = scene.instances[size_t(i)];
                char label[64];
                std::snprintf(label, sizeof label, "rock %u", inst.id);
                if (!contains(label, mFilter)) continue;
                const Address a = Address::instance(inst.id);
                if (ImGui::Selectable(label, s.selection.contains(a), ImGuiSelectableFlags_AllowDoubleClick)) {
                    s.selection.apply({a}, modeFromKeys());
                    if (ImGui::IsMouseDoubleClicked(0)) mUi.run("view.frame_selection");
                }
            }
        ImGui::TreePop();
    }
    // Scattered rocks the designer changed (override records), per layer.
    size_t edited = 0;
    for (const ScatterLayer& L : scene.layers) edited += L.overrides.size();
    if (!ImGui::TreeNode("edited", "Edited scattered rocks (%zu)", edited)) return;
    std::string restore;
    for (const ScatterLayer& L : scene.layers)
        for (const InstanceOverride& o : L.overrides) {
            char label[160];
            std::snprintf(label, sizeof label, "%s #%u%s", L.name.c_str(), o.id, o.deleted ? " (deleted)" : "");
            if (!contains(label, mFilter)) continue;
            const Address a = Address::scattered(L.id, o.id);
            if (ImGui::Selectable(label, s.selection.contains(a))) {
                if (o.deleted) restore = a.str();
                else s.selection.apply({a}, modeFromKeys());
            }
            if (o.deleted && ImGui::IsItemHovered()) ImGui::SetTooltip("Click to restore it");
        }
    if (!restore.empty()) mUi.run("edit.restore_rock", {restore});  // after the loop: it changes the lists
    ImGui::TreePop();
}

void OutlinerPanel::draw() {
    ImGui::SetNextItemWidth(-1);
    ImGui::InputTextWithHint("##filter", "Search", &mFilter);
    ImGui::Separator();
    ImGui::BeginChild("##tree");
    sceneObjects();
    cameras();
    layers();
    rocks();
    ImGui::EndChild();
}

}  // namespace scree::editor
