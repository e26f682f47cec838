// The panels around the viewport: the menu bar, the outliner, the inspector (generated from the
// property tables through editor/core/Inspect.h), the history, the status bar and the splitters.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <glm/trigonometric.hpp>
#include <imgui.h>
#include <imgui_internal.h>  // PushItemFlag(ImGuiItemFlags_MixedValue): a checkbox over mixed values
#include <imgui_stdlib.h>
#include <map>

#include "../core/Inspect.h"
#include "App.h"
#include "Keys.h"
#include "Theme.h"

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
const char* kMixed = "\xE2\x80\x94";  // an em dash: the objects disagree
}  // namespace

void App::menuBar() {
    if (!ImGui::BeginMainMenuBar()) return;
    if (ImGui::BeginMenu("File")) {
        if (ImGui::MenuItem("New", "Ctrl+N")) requestClose(3);
        if (ImGui::MenuItem("Open...", "Ctrl+O")) {
            mBrowser.open("Open", mDoc->path(), {".json"}, false);
            mBrowserPurpose = 1;
        }
        if (ImGui::BeginMenu("Open Recent", !mPrefs.recent.empty())) {
            for (const std::string& r : mPrefs.recent)
                if (ImGui::MenuItem(r.c_str())) requestClose(2, r);
            ImGui::EndMenu();
        }
        ImGui::Separator();
        if (ImGui::MenuItem("Save", "Ctrl+S")) saveDocument();
        if (ImGui::MenuItem("Save As...", "Ctrl+Shift+S")) {
            mBrowser.open("Save As", mDoc->path(), {".json"}, true);
            mBrowserPurpose = 2;
        }
        ImGui::Separator();
        if (ImGui::MenuItem("Screenshot", "F12")) takeScreenshot(defaultScreenshotPath(), int(mViewSize.x), int(mViewSize.y), viewportSamples());
        if (ImGui::MenuItem("Screenshot at a resolution...")) mShowShot = true;
        ImGui::Separator();
        if (ImGui::MenuItem("Preferences...")) mShowPrefs = true;
        ImGui::Separator();
        if (ImGui::MenuItem("Quit", "Ctrl+Q")) requestClose(1);
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("Edit")) {
        const History& h = mDoc->history();
        std::string u = h.canUndo() ? "Undo " + h.undoSteps().back().forward.label : std::string("Undo");
        std::string r = h.canRedo() ? "Redo " + h.redoSteps().back().forward.label : std::string("Redo");
        if (ImGui::MenuItem(u.c_str(), "Ctrl+Z", false, h.canUndo())) undo();
        if (ImGui::MenuItem(r.c_str(), "Ctrl+Shift+Z", false, h.canRedo())) redo();
        ImGui::Separator();
        const bool rocks = !mSel.rocks().empty();
        if (ImGui::MenuItem("Duplicate", "Ctrl+D", false, rocks)) {
            std::vector<Address> created;
            if (applyEdit(duplicateRocks(mDoc->world(), mSel.rocks(), glm::vec3(1.5f, 0.f, 0.f), &created))) mSel.set(created);
        }
        if (ImGui::MenuItem("Delete", "Delete", false, rocks) && applyEdit(deleteRocks(mDoc->world(), mSel.rocks()))) mSel.clear();
        if (ImGui::MenuItem("Snap to ground", "End", false, rocks)) applyEdit(snapToGround(mDoc->world(), mSel.rocks()));
        if (ImGui::MenuItem("Add rock", "Shift+A")) addRock();
        ImGui::Separator();
        if (ImGui::MenuItem("Deselect", "Esc", false, !mSel.empty())) mSel.clear();
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("View")) {
        if (ImGui::MenuItem("Frame selection", "F", false, !mSel.empty())) frameSelection();
        if (ImGui::MenuItem("Frame all", "Home")) frameAll();
        ImGui::Separator();
        if (ImGui::MenuItem("Bookmark this view")) bookmarkView();
        for (const Camera& c : mDoc->scene().cameras)
            if (ImGui::MenuItem(("Go to " + c.name).c_str())) {
                mCam = ViewCamera::fromCamera(c);
                mLastMove = mTime;
            }
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("Gizmo")) {
        if (ImGui::MenuItem("Move", "W", mGizmo == GizmoMode::Translate)) mGizmo = GizmoMode::Translate;
        if (ImGui::MenuItem("Rotate", "E", mGizmo == GizmoMode::Rotate)) mGizmo = GizmoMode::Rotate;
        if (ImGui::MenuItem("Scale", "R", mGizmo == GizmoMode::Scale)) mGizmo = GizmoMode::Scale;
        ImGui::Separator();
        if (ImGui::MenuItem("Local axes", "Q", mLocal)) mLocal = !mLocal;
        ImGui::EndMenu();
    }
    ImGui::EndMainMenuBar();
}

void App::outliner() {
    World& w = mDoc->world();
    const Scene& s = w.scene();
    ImGui::SetNextItemWidth(-1);
    ImGui::InputTextWithHint("##filter", "Search", &mFilter);
    ImGui::Separator();
    ImGui::BeginChild("##tree");
    auto item = [&](const char* label, const Address& a) {
        if (!contains(label, mFilter)) return;
        if (ImGui::Selectable(label, mSel.contains(a))) {
            mSel.set({a});
        }
    };
    ImGui::SetNextItemOpen(true, ImGuiCond_Once);
    if (ImGui::TreeNode("Scene")) {
        item("Terrain", Address::of(ObjectKind::Terrain));
        item("Scene deposit", Address::of(ObjectKind::SceneDeposit));
        item("Sun", Address::of(ObjectKind::Sun));
        item("Sky", Address::of(ObjectKind::Sky));
        item("Render settings", Address::of(ObjectKind::Render));
        ImGui::TreePop();
    }
    if (ImGui::TreeNode("cameras", "Cameras (%zu)", s.cameras.size())) {
        for (const Camera& c : s.cameras) {
            if (!contains(c.name, mFilter)) continue;
            Address a = Address::of(ObjectKind::Camera);
            a.name = c.name;
            if (ImGui::Selectable(c.name.c_str(), mSel.contains(a), ImGuiSelectableFlags_AllowDoubleClick)) {
                mSel.set({a});
                if (ImGui::IsMouseDoubleClicked(0)) {
                    mCam = ViewCamera::fromCamera(c);
                    mLastMove = mTime;
                }
            }
            if (ImGui::IsItemHovered()) ImGui::SetTooltip("Double-click: look through it");
            if (ImGui::BeginPopupContextItem()) {
                if (ImGui::MenuItem("Look through it")) mCam = ViewCamera::fromCamera(c), mLastMove = mTime;
                if (ImGui::MenuItem("Set it from the view")) {
                    const Camera v = mCam.toCamera(c.name);
                    applyEdit(batch({setProperty(a.with("position"), v.position), setProperty(a.with("target"), v.target),
                                     setProperty(a.with("fov"), v.fov)},
                                    "Set " + c.name + " from the view"));
                }
                if (ImGui::MenuItem("Delete", nullptr, false, s.cameras.size() > 1)) applyEdit(Edit{EraseCamera{c.name}, "Delete camera " + c.name});
                ImGui::EndPopup();
            }
        }
        if (ImGui::SmallButton("+ Bookmark this view")) bookmarkView();
        ImGui::TreePop();
    }
    ImGui::SetNextItemOpen(true, ImGuiCond_Once);
    if (ImGui::TreeNode("layers", "Layers (%zu)", s.layers.size())) {
        int moveFrom = -1, moveTo = -1;
        for (size_t i = 0; i < s.layers.size(); ++i) {
            const ScatterLayer& L = s.layers[i];
            if (!contains(L.name, mFilter)) continue;
            ImGui::PushID(int(L.id));
            const bool hidden = mHiddenLayers.count(L.id) > 0, locked = mLockedLayers.count(L.id) > 0;
            ImGui::PushStyleColor(ImGuiCol_Button, ImVec4(0, 0, 0, 0));
            if (ImGui::SmallButton(hidden ? "\xE2\x97\x8B" : "\xE2\x97\x89")) {  // ○ hidden, ◉ shown
                if (hidden) mHiddenLayers.erase(L.id);
                else mHiddenLayers.insert(L.id);
                updateHiddenRows();
            }
            if (ImGui::IsItemHovered()) ImGui::SetTooltip(hidden ? "Hidden in the viewport: show" : "Hide in the viewport (the file keeps it)");
            ImGui::SameLine(0, 2);
            if (ImGui::SmallButton(locked ? "\xE2\x96\xA0" : "\xE2\x96\xA1")) {  // ■ locked, □ free
                if (locked) mLockedLayers.erase(L.id);
                else mLockedLayers.insert(L.id);
                updateHiddenRows();
            }
            if (ImGui::IsItemHovered()) ImGui::SetTooltip(locked ? "Locked: its rocks cannot be picked; unlock" : "Lock: its rocks cannot be picked in the viewport");
            ImGui::PopStyleColor();
            ImGui::SameLine();
            const Address a = Address::layer(L.id);
            const size_t count = i < w.scatter().stats.size() ? w.scatter().stats[i].placed : 0;
            if (mRenaming == L.id) {
                if (mRenameFocus) ImGui::SetKeyboardFocusHere(), mRenameFocus = false;
                ImGui::SetNextItemWidth(-1);
                const bool enter = ImGui::InputText("##rename", &mRenameText, ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_AutoSelectAll);
                if (enter || ImGui::IsItemDeactivated()) {
                    if (!ImGui::IsKeyPressed(key::Escape) && mRenameText != L.name)
                        applyEdit(setProperty(a.with("name"), mRenameText, "Rename " + L.name + " to " + mRenameText));
                    mRenaming = 0;
                }
            } else {
                char label[160];
                std::snprintf(label, sizeof label, "%s%s  (%zu)", L.name.c_str(), hidden ? "  [hidden]" : "", count);
                if (hidden) ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
                if (ImGui::Selectable(label, mSel.contains(a), ImGuiSelectableFlags_AllowDoubleClick)) {
                    mSel.set({a});
                    if (ImGui::IsMouseDoubleClicked(0)) mRenaming = L.id, mRenameText = L.name, mRenameFocus = true;
                }
                if (hidden) ImGui::PopStyleColor();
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
                if (ImGui::MenuItem("Select its rocks")) mSel.set(rocksOfLayer(w, L.id));
                if (ImGui::MenuItem("Rename")) mRenaming = L.id, mRenameText = L.name, mRenameFocus = true;
                if (ImGui::MenuItem("Duplicate")) {
                    ScatterLayer copy = L;
                    copy.id = 0;
                    copy.seed = L.seed + 1;
                    copy.overrides.clear();
                    Edit e = addLayer(s, copy);
                    e.label = "Duplicate layer " + L.name;
                    applyEdit(e);
                }
                if (ImGui::MenuItem("Add layer")) applyEdit(addLayer(s, ScatterLayer{}));
                ImGui::Separator();
                if (ImGui::MenuItem("Delete")) {
                    if (applyEdit(Edit{EraseLayer{L.id}, "Delete layer " + L.name})) mSel.prune(w);
                }
                ImGui::EndPopup();
            }
            ImGui::PopID();
        }
        if (moveFrom >= 0 && moveTo >= 0 && moveFrom != moveTo) {
            const ScatterLayer& L = s.layers[size_t(moveFrom)];
            applyEdit(Edit{MoveLayer{L.id, size_t(moveTo)}, "Move layer " + L.name});
        }
        if (ImGui::SmallButton("+ Add layer")) {
            ScatterLayer L;
            L.name = "layer";
            L.density = 0.5f;
            L.spacing = 2.f;
            applyEdit(addLayer(s, L));
        }
        ImGui::TreePop();
    }
    ImGui::SetNextItemOpen(true, ImGuiCond_Once);
    if (ImGui::TreeNode("placed", "Hand-placed rocks (%zu)", s.instances.size())) {
        ImGuiListClipper clip;
        clip.Begin(int(s.instances.size()));
        while (clip.Step())
            for (int i = clip.DisplayStart; i < clip.DisplayEnd; ++i) {
                const Instance& inst = s.instances[size_t(i)];
                char label[64];
                std::snprintf(label, sizeof label, "rock %u", inst.id);
                if (!contains(label, mFilter)) continue;
                const Address a = Address::instance(inst.id);
                if (ImGui::Selectable(label, mSel.contains(a), ImGuiSelectableFlags_AllowDoubleClick)) {
                    mSel.apply({a}, modeFromKeys());
                    if (ImGui::IsMouseDoubleClicked(0)) frameSelection();
                }
            }
        ImGui::TreePop();
    }
    // Scattered rocks the designer changed (override records), per layer.
    size_t edited = 0;
    for (const ScatterLayer& L : s.layers) edited += L.overrides.size();
    if (ImGui::TreeNode("edited", "Edited scattered rocks (%zu)", edited)) {
        for (const ScatterLayer& L : s.layers)
            for (const InstanceOverride& o : L.overrides) {
                char label[160];
                std::snprintf(label, sizeof label, "%s #%u%s", L.name.c_str(), o.id, o.deleted ? " (deleted)" : "");
                if (!contains(label, mFilter)) continue;
                const Address a = Address::scattered(L.id, o.id);
                if (ImGui::Selectable(label, mSel.contains(a))) {
                    if (o.deleted) applyEdit(setProperty(a.with("deleted"), false, "Restore rock"));
                    else mSel.apply({a}, modeFromKeys());
                }
                if (o.deleted && ImGui::IsItemHovered()) ImGui::SetTooltip("Click to restore it");
            }
        ImGui::TreePop();
    }
    ImGui::EndChild();
}

bool App::propertyWidget(const Section& s, const Property& p) {
    World& w = mDoc->world();
    static std::map<std::string, PropValue> pending;  // a background section's value while it is dragged
    const std::string key = s.title + "/" + p.name;
    FieldState f = readField(w, s, p);
    if (auto it = pending.find(key); it != pending.end()) f.value = it->second, f.mixed = false;
    // Animatable on one object: a key button, and an animated property shows (and keys) its
    // value at the playhead.
    std::optional<Address> animAddr;
    int animTrack = -1;
    if (s.objects.size() == 1 && p.interp != Interp::None) {
        const Address a = fieldAddress(s.objects.front(), s, p.name);
        if (trackTarget(a.str(), w.scene())) {
            animAddr = a;
            animTrack = trackIndex(w.scene().timeline, a.str());
            if (animTrack >= 0)
                if (Result<PropValue> v = readAddress(a, w.evaluated(), &w.presets()); v && !std::holds_alternative<std::monostate>(*v)) f.value = *v;
        }
    }
    ImGui::PushID(p.name);
    ImGui::TableNextRow();
    ImGui::TableSetColumnIndex(0);
    if (animAddr) keyButton(*animAddr, f.value);
    ImGui::AlignTextToFramePadding();
    const bool inherited = s.deposit && !f.anySet;
    if (inherited) ImGui::TextDisabled("%s", p.name);
    else if (s.deposit) ImGui::TextColored(ImVec4(1.f, 0.72f, 0.35f, 1.f), "%s", p.name);
    else ImGui::TextUnformatted(p.name);
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("%s%s%s%s", p.help, *p.unit ? "\nunit: " : "", p.unit,
                          inherited ? "\n(inherited: set it to override)" : s.deposit ? "\n(set here)" : "");
    ImGui::TableSetColumnIndex(1);
    const bool canReset = (s.deposit && f.anySet) || (p.type == PropType::OptVec3 && f.anySet);
    const float side = (canReset ? ImGui::GetFrameHeight() + 4 : 0.f) + (p.type == PropType::Path ? ImGui::CalcTextSize("...").x + 16 : 0.f);
    ImGui::SetNextItemWidth(side > 0.f ? -side : -1);
    PropValue v = f.value;
    bool changed = false;
    char fmt[48];
    const char* unit = p.unit;
    auto numberFormat = [&](const char* base) {
        if (f.mixed) return kMixed;
        std::snprintf(fmt, sizeof fmt, "%s%s%s", base, *unit ? " " : "", unit);
        return (const char*)fmt;
    };
    const bool bounded = std::isfinite(p.hi - p.lo) && p.hi - p.lo > 0.f && p.hi - p.lo <= 1000.f;
    switch (p.type) {
        case PropType::Bool: {
            bool b = std::holds_alternative<bool>(v) && std::get<bool>(v);
            if (f.mixed) ImGui::PushItemFlag(ImGuiItemFlags_MixedValue, true);
            changed = ImGui::Checkbox("##v", &b);
            if (f.mixed) ImGui::PopItemFlag();
            v = b;
            break;
        }
        case PropType::Int: {
            int x = std::holds_alternative<int>(v) ? std::get<int>(v) : 0;
            if (bounded) changed = ImGui::SliderInt("##v", &x, int(p.lo), int(p.hi), f.mixed ? kMixed : "%d");
            else changed = ImGui::DragInt("##v", &x, 1.f, int(p.lo), int(p.hi), f.mixed ? kMixed : "%d");
            v = x;
            break;
        }
        case PropType::UInt: {
            uint32_t x = std::holds_alternative<uint32_t>(v) ? std::get<uint32_t>(v) : 0u;
            changed = ImGui::DragScalar("##v", ImGuiDataType_U32, &x, 1.f, nullptr, nullptr, f.mixed ? kMixed : "%u");
            v = x;
            break;
        }
        case PropType::Float: {
            float x = std::holds_alternative<float>(v) ? std::get<float>(v) : 0.f;
            if (bounded) changed = ImGui::SliderFloat("##v", &x, p.lo, p.hi, numberFormat("%.3g"));
            else changed = ImGui::DragFloat("##v", &x, std::max(std::fabs(x) * 0.01f, 0.01f), p.lo, p.hi, numberFormat("%.4g"));
            v = x;
            break;
        }
        case PropType::Vec2: {
            glm::vec2 x = std::holds_alternative<glm::vec2>(v) ? std::get<glm::vec2>(v) : glm::vec2(0.f);
            changed = ImGui::DragFloat2("##v", &x.x, 0.01f, p.lo, p.hi, f.mixed ? kMixed : "%.3g");
            v = x;
            break;
        }
        case PropType::Range: {
            glm::vec2 x = std::holds_alternative<glm::vec2>(v) ? std::get<glm::vec2>(v) : glm::vec2(0.f);
            const float speed = bounded ? (p.hi - p.lo) / 500.f : std::max(std::fabs(x.y - x.x) * 0.01f, 0.01f);
            char lo[48], hi[48];
            std::snprintf(lo, sizeof lo, "%s", numberFormat("min %.3g"));
            std::snprintf(hi, sizeof hi, "%s", numberFormat("max %.3g"));
            changed = ImGui::DragFloatRange2("##v", &x.x, &x.y, speed, p.lo, p.hi, lo, hi, ImGuiSliderFlags_AlwaysClamp);
            v = x;
            break;
        }
        case PropType::Color: {
            glm::vec3 x = std::holds_alternative<glm::vec3>(v) ? std::get<glm::vec3>(v) : glm::vec3(0.f);
            changed = ImGui::ColorEdit3("##v", &x.x, ImGuiColorEditFlags_Float | ImGuiColorEditFlags_HDR | ImGuiColorEditFlags_NoOptions);
            x = glm::clamp(x, glm::vec3(p.lo), glm::vec3(p.hi > p.lo ? p.hi : 1e6f));
            v = x;
            break;
        }
        case PropType::Direction: {
            // Azimuth (degrees from +X toward +Z) and elevation above the horizon: a designer's
            // handle on a direction; the vector itself under it.
            glm::vec3 x = std::holds_alternative<glm::vec3>(v) ? std::get<glm::vec3>(v) : glm::vec3(0, 1, 0);
            const float len = std::max(glm::length(x), 1e-6f);
            const glm::vec3 n = x / len;
            float ae[2] = {glm::degrees(std::atan2(n.z, n.x)), glm::degrees(std::asin(std::clamp(n.y, -1.f, 1.f)))};
            if (ImGui::DragFloat2("##ae", ae, 0.5f, -180.f, 180.f, f.mixed ? kMixed : "%.1f deg")) {
                ae[1] = std::clamp(ae[1], -90.f, 90.f);
                const float a = glm::radians(ae[0]), e = glm::radians(ae[1]);
                v = glm::vec3(std::cos(e) * std::cos(a), std::sin(e), std::cos(e) * std::sin(a));
                changed = true;
            }
            if (ImGui::IsItemHovered()) ImGui::SetTooltip("azimuth, elevation\n(%.3f, %.3f, %.3f)", n.x, n.y, n.z);
            break;
        }
        case PropType::Vec3:
        case PropType::ScalarOrVec3:
        case PropType::OptVec3: {
            glm::vec3 x = std::holds_alternative<glm::vec3>(v) ? std::get<glm::vec3>(v) : glm::vec3(0.f);
            const float speed = std::max(glm::length(x) * 0.005f, 0.01f);
            changed = ImGui::DragFloat3("##v", &x.x, speed, p.lo, p.hi, f.mixed ? kMixed : "%.2f");  // the unit is in the tooltip: three fields are narrow
            v = x;
            break;
        }
        case PropType::Enum: {
            const int cur = std::holds_alternative<int>(v) ? std::get<int>(v) : 0;
            const char* name = f.mixed ? kMixed : enumName(p, cur);
            if (ImGui::BeginCombo("##v", name ? name : "?")) {
                for (const EnumName& e : p.enums)
                    if (ImGui::Selectable(e.name, e.value == cur && !f.mixed)) v = e.value, changed = true;
                ImGui::EndCombo();
            }
            break;
        }
        case PropType::String:
        case PropType::Path: {
            static std::map<std::string, std::string> text;
            std::string& t = text[key];
            if (!ImGui::IsItemActive() && !ImGui::IsWindowFocused()) t.clear();
            std::string cur = std::holds_alternative<std::string>(v) ? std::get<std::string>(v) : std::string();
            std::string edit = cur;
            if (ImGui::InputText("##v", &edit, ImGuiInputTextFlags_EnterReturnsTrue)) {
                if (edit != cur) v = edit, changed = true;
            }
            if (p.type == PropType::Path && ImGui::IsItemHovered()) ImGui::SetTooltip("relative to the scene file; Enter to apply");
            if (p.type == PropType::Path) {
                ImGui::SameLine(0, 4);
                if (ImGui::Button("...")) {
                    const std::string start = cur.empty() ? mDoc->path() : mDoc->scene().resolve(cur);
                    mBrowser.open(std::string("Choose ") + p.name, start, {".png", ".exr", ".tif", ".tiff", ".jpg", ".obj"}, false);
                    mBrowserPurpose = 4;
                    mPathEdit = setField(s, p, std::string());
                }
            }
            break;
        }
    }
    bool applied = false;
    if (changed && animTrack >= 0) {
        // An animated property: the change keys it at the playhead (one undo step per drag).
        const Timeline& tl = w.scene().timeline;
        applied = bool(applyTimeline(withKey(tl, w.scene(), animAddr->str(), snapToFrame(tl, w.time()), v), "Key " + std::string(p.name), ImGui::IsItemActive()));
        changed = false;
        if (!ImGui::IsItemActive()) mDoc->seal();
    }
    if (changed) {
        if (s.background) {
            pending[key] = v;
        } else {
            applied = bool(applyEdit(setField(s, p, v), ImGui::IsItemActive()));
        }
    }
    if (ImGui::IsItemDeactivatedAfterEdit() || (changed && !ImGui::IsItemActive())) {
        if (s.background) {
            if (auto it = pending.find(key); it != pending.end()) {
                applyEdit(setField(s, p, it->second));
                pending.erase(it);
            }
        } else {
            mDoc->seal();
        }
    }
    if (p.type == PropType::Path && s.block == Block::Textures && s.objects.size() == 1 && s.objects.front().kind == ObjectKind::Preset) {
        const std::string cur = std::holds_alternative<std::string>(f.value) ? std::get<std::string>(f.value) : std::string();
        if (const DepositPreset* pr = w.presets().find(s.objects.front().name); pr && !cur.empty()) textureThumbnail(pr->resolve(cur));
    }
    if (canReset) {
        ImGui::SameLine(0, 4);
        if (ImGui::Button("x", ImVec2(ImGui::GetFrameHeight(), 0))) applyEdit(resetField(s, p));
        if (ImGui::IsItemHovered()) ImGui::SetTooltip(s.deposit ? "Reset: inherit the value again" : "Reset: back to the layer's placement");
    }
    ImGui::PopID();
    return applied;
}

void App::inspector() {
    World& w = mDoc->world();
    if (mTool != Tool::Select) brushOptions();
    if (mDoc->busy()) {
        ImGui::TextUnformatted(mDoc->busyLabel().c_str());
        char pct[32];
        std::snprintf(pct, sizeof pct, "%.0f %%", mDoc->progress() * 100.f);
        ImGui::ProgressBar(mDoc->progress(), ImVec2(-60 * mScale, 0), pct);
        ImGui::SameLine();
        if (ImGui::Button("Cancel")) {
            mDoc->cancelBackground();
            message("Terrain rebuild cancelled");
        }
        ImGui::Separator();
    }
    const std::vector<Address>& sel = mSel.items();
    if (sel.empty()) {
        ImGui::TextDisabled("Nothing selected.");
        ImGui::TextWrapped("Click a rock in the viewport (Shift adds, Ctrl toggles, drag a box), or pick the terrain, a layer, the sun or the sky in the outliner.");
        return;
    }
    // A heading that says what is selected.
    std::string title;
    const Scene& s = w.scene();
    if (sel.size() > 1) title = std::to_string(sel.size()) + " objects";
    else {
        const Address& a = sel.front();
        title = a.desc().title(a, s);
    }
    if (mFontBig) ImGui::PushFont(mFontBig);
    ImGui::TextUnformatted(title.c_str());
    if (mFontBig) ImGui::PopFont();
    ImGui::TextDisabled("%s", sel.size() == 1 ? sel.front().str().c_str() : "mixed values show as \xE2\x80\x94");
    if (sel.size() == 1 && sel.front().kind == ObjectKind::Layer) {
        const uint32_t id = sel.front().id;
        if (ImGui::Button("Select its rocks")) mSel.set(rocksOfLayer(w, id));
        const int li = s.layerIndex(id);
        if (li >= 0 && size_t(li) < w.scatter().stats.size()) {
            const ScatterLayerStats& st = w.scatter().stats[size_t(li)];
            ImGui::SameLine();
            ImGui::TextDisabled("%zu placed of %zu candidates%s", st.placed, st.candidates, st.saturated ? " (saturated)" : "");
        }
        repetitionSection(id);
    }
    if (sel.size() >= 1 && sel.front().kind == ObjectKind::LayerInstance) {
        bool anyRecord = false;
        for (const Address& a : sel) {
            const int li = s.layerIndex(a.id);
            if (li >= 0 && s.layers[size_t(li)].findOverride(a.candidate)) anyRecord = true;
        }
        if (anyRecord && ImGui::Button("Release: back to the layer's rules")) {
            std::vector<Edit> edits;
            for (const Address& a : sel) {
                const int li = s.layerIndex(a.id);
                if (li >= 0 && s.layers[size_t(li)].findOverride(a.candidate)) edits.push_back(Edit{EraseOverride{a.id, a.candidate}, "Release"});
            }
            applyEdit(batch(std::move(edits), "Release " + std::to_string(edits.size()) + " rocks"));
        }
    }
    if (sel.size() == 1 && sel.front().kind == ObjectKind::Preset) {
        const DepositPreset* pr = w.presets().find(sel.front().name);
        if (pr) {
            ImGui::TextDisabled("%s%s", pr->origin == PresetOrigin::Builtin ? "built-in" : "user", pr->origin != PresetOrigin::Builtin && presetUnsaved(pr->name) ? ", unsaved" : "");
            presetPreview(pr->name);
        }
    }
    ImGui::Spacing();
    const std::vector<Section> sections = sectionsFor(w, sel);
    for (const Section& sec : sections) {
        if (!ImGui::CollapsingHeader(sec.title.c_str(), ImGuiTreeNodeFlags_DefaultOpen)) continue;
        if (sec.background) ImGui::TextDisabled("Rebuilds in the background when you let go.");
        ImGui::PushID(sec.title.c_str());
        if (ImGui::BeginTable("props", 2, ImGuiTableFlags_SizingStretchProp)) {
            ImGui::TableSetupColumn("name", ImGuiTableColumnFlags_WidthStretch, 0.42f);
            ImGui::TableSetupColumn("value", ImGuiTableColumnFlags_WidthStretch, 0.58f);
            if (sec.deposit) {
                // The preset first: it decides every parameter that is not set here.
                const FieldState f = readPreset(w, sec);
                const std::string cur = std::get<std::string>(f.value);
                ImGui::TableNextRow();
                ImGui::TableSetColumnIndex(0);
                if (sec.objects.size() == 1 && !cur.empty()) {
                    const Address pa = fieldAddress(sec.objects.front(), sec, "preset");
                    if (trackTarget(pa.str(), s)) keyButton(pa, PropValue(cur));
                }
                ImGui::AlignTextToFramePadding();
                if (cur.empty()) ImGui::TextDisabled("preset");
                else ImGui::TextColored(ImVec4(1.f, 0.72f, 0.35f, 1.f), "preset");
                ImGui::TableSetColumnIndex(1);
                ImGui::SetNextItemWidth(-1);
                const std::string shown = f.mixed ? kMixed : cur.empty() ? "(inherited)" : cur;
                if (ImGui::BeginCombo("##preset", shown.c_str())) {
                    if (ImGui::Selectable("(inherited)", cur.empty())) applyEdit(setPresetField(sec, ""));
                    for (const DepositPreset& pr : w.presets().presets())
                        if (ImGui::Selectable(pr.name.c_str(), pr.name == cur && !f.mixed)) applyEdit(setPresetField(sec, pr.name));
                    ImGui::EndCombo();
                }
            }
            for (const Property& p : sec.table->properties)
                if (shownInInspector(sec, p)) propertyWidget(sec, p);
            ImGui::EndTable();
        }
        ImGui::PopID();
    }
}

void App::historyPanel() {
    if (ImGui::BeginTabBar("bottom")) {
        if (ImGui::BeginTabItem("Timeline", nullptr, mBottomTabRequest == 0 ? ImGuiTabItemFlags_SetSelected : 0)) {
            mBottomTab = 0;
            timelinePanel();
            ImGui::EndTabItem();
        } else {
            mTimelineHovered = false;
        }
        if (ImGui::BeginTabItem("History", nullptr, mBottomTabRequest == 1 ? ImGuiTabItemFlags_SetSelected : 0)) {
            mBottomTab = 1;
            const History& h = mDoc->history();
            const size_t done = h.undoSteps().size();
            ImGui::BeginChild("##steps");
            if (ImGui::Selectable("Opened", done == 0)) (void)mDoc->jumpTo(0), mSel.prune(mDoc->world());
            for (size_t i = 0; i < done; ++i) {
                ImGui::PushID(int(i));
                if (ImGui::Selectable(h.undoSteps()[i].forward.label.c_str(), i + 1 == done)) {
                    if (Status s = mDoc->jumpTo(i + 1); !s) message(s.error(), true);
                    mSel.prune(mDoc->world());
                }
                ImGui::PopID();
            }
            const auto& redo = h.redoSteps();
            for (size_t k = 0; k < redo.size(); ++k) {
                const size_t i = redo.size() - 1 - k;  // the next redo is the last
                ImGui::PushID(int(done + k + 1000000));
                ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
                if (ImGui::Selectable(redo[i].forward.label.c_str(), false)) {
                    if (Status s = mDoc->jumpTo(done + k + 1); !s) message(s.error(), true);
                    mSel.prune(mDoc->world());
                }
                ImGui::PopStyleColor();
                ImGui::PopID();
            }
            if (ImGui::GetScrollY() >= ImGui::GetScrollMaxY() - 1) ImGui::SetScrollHereY(1.f);
            ImGui::EndChild();
            ImGui::EndTabItem();
        }
        if (ImGui::BeginTabItem("Messages", nullptr, mBottomTabRequest == 2 ? ImGuiTabItemFlags_SetSelected : 0)) {
            mBottomTab = 2;
            ImGui::BeginChild("##messages");
            for (const auto& [text, error] : mMessages) {
                if (error) ImGui::TextColored(ImVec4(1.f, 0.45f, 0.4f, 1.f), "%s", text.c_str());
                else ImGui::TextUnformatted(text.c_str());
            }
            if (ImGui::GetScrollY() >= ImGui::GetScrollMaxY() - 1) ImGui::SetScrollHereY(1.f);
            ImGui::EndChild();
            ImGui::EndTabItem();
        }
        if (ImGui::BeginTabItem("Keys", nullptr, mBottomTabRequest == 3 ? ImGuiTabItemFlags_SetSelected : 0)) {
            mBottomTab = 3;
            ImGui::BeginChild("##keys");
            const bool u = mPrefs.navigation == Navigation::Unreal;
            ImGui::TextWrapped("%s", u ? "Camera (Unreal): right mouse drag looks, with W A S D to fly and Q E down/up (wheel: speed); Alt + left drag orbits; middle drag pans; wheel dollies."
                                       : "Camera (Blender): middle drag orbits, Shift + middle pans, Ctrl + middle or the wheel zooms.");
            ImGui::TextWrapped("Select: click, Shift+click adds, Ctrl+click toggles, drag a box. F frames the selection, Home frames everything. W move, E rotate, R scale, Q local/world axes. "
                               "The gizmo's centre disc drags along the ground. End snaps to the ground, Ctrl+D duplicates, Delete deletes. Ctrl+Z / Ctrl+Shift+Z / Ctrl+Y undo and redo. F12: screenshot.");
            ImGui::EndChild();
            ImGui::EndTabItem();
        }
        mBottomTabRequest = -1;
        ImGui::EndTabBar();
    }
}

void App::statusBar() {
    ImGui::AlignTextToFramePadding();
    if (mTime < mStatusUntil) ImGui::TextUnformatted(mStatus.c_str());
    else ImGui::TextDisabled("%s", mDoc->dirty() ? "unsaved changes" : "saved");
    const FrameStats& st = mFrameStats;
    char right[320];
    const RenderTarget* t = mShown;
    std::snprintf(right, sizeof right, "%s  %dx%d %dx  |  frame %.1f ms  render %.1f ms  |  %zu drawn  %zu culled  |  %d draw calls  %.2f M triangles  |  %zu selected  |  %s",
                  mLowShown ? "moving" : "still", t ? t->width() : 0, t ? t->height() : 0, t ? t->samples() : 0, mUiMs, mRenderMs, st.instances, st.culled,
                  st.drawCalls, double(st.triangles) / 1e6, mSel.size(), mPrefs.navigation == Navigation::Unreal ? "Unreal keys" : "Blender keys");
    const float w = ImGui::CalcTextSize(right).x;
    ImGui::SameLine(std::max(ImGui::GetWindowWidth() - w - 12 * mScale, 300.f));
    ImGui::TextDisabled("%s", right);
}

void App::splitters() {
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    const float W = vp->Size.x, H = vp->Size.y;
    const float top = ImGui::GetFrameHeight(), statusH = ImGui::GetFrameHeight() + 4 * mScale, bottom = H - statusH;
    const float split = 5.f * mScale;
    const float L = mPrefs.leftWidth * mScale, R = mPrefs.rightWidth * mScale, B = mPrefs.bottomHeight * mScale;
    auto bar = [&](const char* id, ImVec2 pos, ImVec2 size, bool vertical, float& value, float sign) {
        ImGui::SetNextWindowPos(ImVec2(vp->Pos.x + pos.x, vp->Pos.y + pos.y));
        ImGui::SetNextWindowSize(size);
        ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
        ImGui::PushStyleVar(ImGuiStyleVar_WindowMinSize, ImVec2(1, 1));
        ImGui::Begin(id, nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBackground);
        ImGui::InvisibleButton("##bar", size);
        const bool active = ImGui::IsItemActive(), hovered = ImGui::IsItemHovered();
        if (active || hovered) ImGui::SetMouseCursor(vertical ? ImGuiMouseCursor_ResizeEW : ImGuiMouseCursor_ResizeNS);
        if (active) value += sign * (vertical ? ImGui::GetIO().MouseDelta.x : ImGui::GetIO().MouseDelta.y) / mScale;
        ImGui::GetWindowDrawList()->AddRectFilled(ImGui::GetItemRectMin(), ImGui::GetItemRectMax(),
                                                  active ? kAccent : hovered ? IM_COL32(90, 90, 96, 255) : IM_COL32(22, 22, 25, 255));
        ImGui::End();
        ImGui::PopStyleVar(2);
    };
    bar("##split left", ImVec2(L, top), ImVec2(split, bottom - top), true, mPrefs.leftWidth, 1.f);
    bar("##split right", ImVec2(W - R - split, top), ImVec2(split, bottom - top), true, mPrefs.rightWidth, -1.f);
    bar("##split bottom", ImVec2(L + split, bottom - B - split), ImVec2(W - L - R - 2 * split, split), false, mPrefs.bottomHeight, -1.f);
}

}  // namespace scree::editor
