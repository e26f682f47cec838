// The inspector (InspectorPanel.h).
//
// [SECTION] index: Heading · Sections · Property widgets · Key button · Repetition
#include "InspectorPanel.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <glm/trigonometric.hpp>
#include <imgui_internal.h>  // PushItemFlag(ImGuiItemFlags_MixedValue): a checkbox over mixed values
#include <imgui_stdlib.h>

#include "Dialogs.h"
#include "PresetPanel.h"
#include "Theme.h"
#include "ViewportPanel.h"

namespace scree::editor {

namespace {
const char* kMixed = "\xE2\x80\x94";  // an em dash: the objects disagree
void diamond(ImDrawList* dl, ImVec2 c, float r, ImU32 fill, ImU32 edge) {
    const ImVec2 p[4] = {ImVec2(c.x, c.y - r), ImVec2(c.x + r, c.y), ImVec2(c.x, c.y + r), ImVec2(c.x - r, c.y)};
    if (fill) dl->AddConvexPolyFilled(p, 4, fill);
    dl->AddPolyline(p, 4, edge, ImDrawFlags_Closed, 1.2f);
}
}  // namespace

// [SECTION] Heading
void InspectorPanel::heading() {
    Session& s = mUi.s;
    const World& w = s.world();
    const std::vector<Address>& sel = s.selection.items();
    const std::string title = sel.size() > 1 ? std::to_string(sel.size()) + " objects" : sel.front().desc().title(sel.front(), w.scene());
    if (mUi.bigFont) ImGui::PushFont(mUi.bigFont);
    ImGui::TextUnformatted(title.c_str());
    if (mUi.bigFont) ImGui::PopFont();
    ImGui::TextDisabled("%s", sel.size() == 1 ? sel.front().str().c_str() : "mixed values show as \xE2\x80\x94");
    const Scene& scene = w.scene();
    if (sel.size() == 1 && sel.front().kind == ObjectKind::Layer) {
        const uint32_t id = sel.front().id;
        mUi.button("select.layer_rocks", {std::to_string(id)});
        const int li = scene.layerIndex(id);
        if (li >= 0 && size_t(li) < w.scatter().stats.size()) {
            const ScatterLayerStats& st = w.scatter().stats[size_t(li)];
            ImGui::SameLine();
            ImGui::TextDisabled("%zu placed of %zu candidates%s", st.placed, st.candidates, st.saturated ? " (saturated)" : "");
        }
        repetitionSection(id);
    }
    if (sel.front().kind == ObjectKind::LayerInstance && mUi.commands.whyNot("edit.release", s).empty()) mUi.button("edit.release");
    if (sel.size() == 1 && sel.front().kind == ObjectKind::Preset)
        if (const DepositPreset* pr = w.presets().find(sel.front().name)) {
            ImGui::TextDisabled("%s%s", pr->origin == PresetOrigin::Builtin ? "built-in" : "user",
                                pr->origin != PresetOrigin::Builtin && mPresets.unsaved(pr->name) ? ", unsaved" : "");
            mPresets.preview(pr->name);
        }
    ImGui::Spacing();
}

void InspectorPanel::draw() {
    Session& s = mUi.s;
    if (s.view.tool != Tool::Select) mViewport.brushOptions();
    Document& doc = s.document();
    if (doc.busy()) {
        ImGui::TextUnformatted(doc.busyLabel().c_str());
        char pct[32];
        std::snprintf(pct, sizeof pct, "%.0f %%", doc.progress() * 100.f);
        ImGui::ProgressBar(doc.progress(), ImVec2(-60 * mUi.scale, 0), pct);
        ImGui::SameLine();
        if (ImGui::Button("Cancel")) {
            doc.cancelBackground();
            s.message("Terrain rebuild cancelled");
        }
        ImGui::Separator();
    }
    if (s.selection.empty()) {
        ImGui::TextDisabled("Nothing selected.");
        ImGui::TextWrapped("Click a rock in the viewport (Shift adds, Ctrl toggles, drag a box), or pick the terrain, a layer, the sun or the sky in the outliner.");
        return;
    }
    heading();
    // The heading (and a preset's live preview) stays; the sections scroll under it.
    ImGui::BeginChild("##sections");
    for (const Section& sec : sectionsFor(s.world(), s.selection.items())) section(sec);
    if (mUi.probe) mUi.probe->set("inspector.scroll", double(ImGui::GetScrollY()));
    ImGui::EndChild();
}

// [SECTION] Sections
void InspectorPanel::section(const Section& sec) {
    Session& s = mUi.s;
    const World& w = s.world();
    if (!ImGui::CollapsingHeader(sec.title.c_str(), ImGuiTreeNodeFlags_DefaultOpen)) return;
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
                if (trackTarget(pa.str(), w.scene())) keyButton(pa);
            }
            ImGui::AlignTextToFramePadding();
            if (cur.empty()) ImGui::TextDisabled("Preset");
            else ImGui::TextColored(ImVec4(1.f, 0.72f, 0.35f, 1.f), "Preset");
            ImGui::TableSetColumnIndex(1);
            ImGui::SetNextItemWidth(-1);
            const std::string shown = f.mixed ? kMixed : cur.empty() ? "(inherited)" : cur;
            if (ImGui::BeginCombo("##preset", shown.c_str())) {
                if (ImGui::Selectable("(inherited)", cur.empty())) (void)s.tryEdit(setPresetField(sec, ""));
                for (const DepositPreset& pr : w.presets().presets())
                    if (ImGui::Selectable(pr.name.c_str(), pr.name == cur && !f.mixed)) (void)s.tryEdit(setPresetField(sec, pr.name));
                ImGui::EndCombo();
            }
        }
        for (const Property& p : sec.table->properties)
            if (shownInInspector(sec, p)) property(sec, p);
        ImGui::EndTable();
    }
    ImGui::PopID();
}

// [SECTION] Property widgets
namespace {
// A value as a test reads it back (Probe.h): numbers with 6 significant digits.
std::string probeText(const PropValue& v) {
    char b[96] = "";
    if (const float* f = std::get_if<float>(&v)) std::snprintf(b, sizeof b, "%.6g", double(*f));
    else if (const int* i = std::get_if<int>(&v)) std::snprintf(b, sizeof b, "%d", *i);
    else if (const uint32_t* u = std::get_if<uint32_t>(&v)) std::snprintf(b, sizeof b, "%u", *u);
    else if (const bool* x = std::get_if<bool>(&v)) std::snprintf(b, sizeof b, "%s", *x ? "true" : "false");
    else if (const glm::vec2* a = std::get_if<glm::vec2>(&v)) std::snprintf(b, sizeof b, "%.6g %.6g", double(a->x), double(a->y));
    else if (const glm::vec3* c = std::get_if<glm::vec3>(&v)) std::snprintf(b, sizeof b, "%.6g %.6g %.6g", double(c->x), double(c->y), double(c->z));
    else if (const std::string* t = std::get_if<std::string>(&v)) return *t;
    else return "-";
    return b;
}
bool isOff(const Property& p, const PropValue& v) {
    if (const int* i = std::get_if<int>(&v)) return float(*i) == p.offValue;
    if (const float* f = std::get_if<float>(&v)) return *f <= p.offValue;
    return false;
}
}  // namespace

// The value a sentinel turns on at: one that changes nothing drawn where there is one (a layer's
// count: the rocks it has now; a deposit line: the terrain's lowest point).
PropValue InspectorPanel::onValue(const Section& s, const Property& p) const {
    const World& w = mUi.s.world();
    if (p.type == PropType::Int && !s.objects.empty() && s.objects.front().kind == ObjectKind::Layer) {
        const int li = w.scene().layerIndex(s.objects.front().id);
        if (li >= 0 && size_t(li) + 1 < w.table().layerBegin.size())
            return int(w.table().layerBegin[size_t(li) + 1] - w.table().layerBegin[size_t(li)]);
        return int(std::max(p.lo, 0.f));
    }
    if (p.type == PropType::Float && std::string_view(p.unit) == "m" && w.terrain()) return std::floor(w.terrain()->minHeight());
    return p.type == PropType::Int ? PropValue(int(std::max(p.lo, p.offValue + 1.f))) : PropValue(std::max(p.lo, 0.f));
}

bool InspectorPanel::property(const Section& s, const Property& p) {
    Session& ses = mUi.s;
    World& w = ses.world();
    const std::string key = s.title + "/" + p.name;
    FieldState f = readField(w, s, p);
    if (auto it = mPending.find(key); it != mPending.end()) f.value = it->second, f.mixed = false;
    // Animatable on one object: a key button, and an animated property shows (and keys) its
    // value at the playhead.
    std::optional<Address> animAddr;
    bool animated = false;
    if (s.objects.size() == 1 && p.interp != Interp::None) {
        const Address a = fieldAddress(s.objects.front(), s, p.name);
        if (trackTarget(a.str(), w.scene())) {
            animAddr = a;
            animated = trackIndex(w.scene().timeline, a.str()) >= 0;
            if (animated)
                if (PropValue v = valueAtPlayhead(w, a); !std::holds_alternative<std::monostate>(v)) f.value = v;
        }
    }
    ImGui::PushID(p.name);
    ImGui::TableNextRow();
    ImGui::TableSetColumnIndex(0);
    if (animAddr) keyButton(*animAddr);
    ImGui::AlignTextToFramePadding();
    const bool inherited = s.deposit && !f.anySet;
    // The designer's name, wrapped in its column (never cut); the key and the help in the tooltip.
    const std::string label = propertyLabel(p);
    ImGui::PushTextWrapPos(0.f);
    if (inherited) ImGui::TextDisabled("%s", label.c_str());
    else if (s.deposit) ImGui::TextColored(ImVec4(1.f, 0.72f, 0.35f, 1.f), "%s", label.c_str());
    else ImGui::TextUnformatted(label.c_str());
    ImGui::PopTextWrapPos();
    if (mUi.probe) mUi.probe->item("inspector.label." + std::string(p.name), label);
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("%s (%s)\n%s%s%s%s", label.c_str(), p.name, p.help, *p.unit ? "\nunit: " : "", p.unit,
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
    // A sentinel ("off", "from density"): a check box turns it on (at a value that changes
    // nothing drawn, where there is one) or off; while off, its word instead of a number.
    bool off = false;
    if (p.offWord && !f.mixed) {
        off = isOff(p, v);
        bool on = !off;
        if (ImGui::Checkbox("##on", &on)) {
            v = on ? onValue(s, p) : (p.type == PropType::Int ? PropValue(int(p.offValue)) : PropValue(p.offValue));
            changed = true;
        }
        if (ImGui::IsItemHovered()) ImGui::SetTooltip(off ? "Turn it on" : "Turn it off (%s)", p.offWord);
        ImGui::SameLine(0, 4);
        ImGui::SetNextItemWidth(side > 0.f ? -side : -1);
        if (off) {
            ImGui::AlignTextToFramePadding();
            ImGui::TextDisabled("%s", p.offWord);
        }
    }
    if (!off && !changed) switch (p.type) {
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
            const glm::vec3 n = x / std::max(glm::length(x), 1e-6f);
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
            const std::string cur = std::holds_alternative<std::string>(v) ? std::get<std::string>(v) : std::string();
            std::string edit = cur;
            if (ImGui::InputText("##v", &edit, ImGuiInputTextFlags_EnterReturnsTrue) && edit != cur) v = edit, changed = true;
            if (p.type == PropType::Path && ImGui::IsItemHovered()) ImGui::SetTooltip("relative to the scene file; Enter to apply");
            if (p.type == PropType::Path) {
                ImGui::SameLine(0, 4);
                if (ImGui::Button("...")) {
                    const std::string start = cur.empty() ? ses.document().path() : ses.scene().resolve(cur);
                    mDialogs.choosePath(std::string("Choose ") + p.name, start, setField(s, p, std::string()));
                }
            }
            break;
        }
    }
    if (mUi.probe && mUi.probe->active()) mUi.probe->item("inspector." + s.title + "." + p.name, off ? std::string(p.offWord) : probeText(f.mixed ? PropValue{} : v));
    // The widget's state, before anything else is drawn after it. One gesture, one step: the
    // frame in which a field closes (Enter after the last keys, in one slow frame) still belongs
    // to the typing or the drag before it.
    const bool active = ImGui::IsItemActive(), closedAfterEdit = ImGui::IsItemDeactivatedAfterEdit();
    const bool gesture = active || ImGui::IsItemDeactivated();
    const bool fieldHovered = ImGui::IsItemHovered();
    if (animated) {
        // A spread track: the value is the track's at the playhead; each rock plays it later or earlier.
        if (const Track* tr = findTrack(w.scene().timeline, animAddr->str()); tr && tr->spread.field != SpreadField::None) {
            if (fieldHovered) ImGui::SetTooltip("The track's value at the playhead; its rocks play it with their offsets (a spread over %.3g s)", double(tr->spread.duration));
            ImGui::PushTextWrapPos(0.f);  // within its column, never cut at the panel's edge
            ImGui::TextDisabled("spread: rocks play it with offsets");
            ImGui::PopTextWrapPos();
            if (mUi.probe) mUi.probe->item("inspector." + s.title + "." + p.name + ".spread", "spread");
        }
    }
    bool applied = false;
    if (changed && animAddr && animated) {
        // An animated property: the change keys it at the playhead (one undo step per drag).
        const Timeline& tl = w.scene().timeline;
        applied = bool(ses.applyTimeline(withKey(tl, w.scene(), animAddr->str(), snapToFrame(tl, w.time()), v), "Key " + std::string(p.name), gesture));
        changed = false;
        if (!active) ses.document().seal();
    }
    // A layer's rule re-scatters it (and the layers after it): the edit waits for the next frame,
    // so this one shows the new value and the busy sign first.
    const BlockDesc* bd = s.objects.empty() ? nullptr : s.objects.front().desc().block(s.block, p.name);
    const bool rescatters = bd && bd->scope == Scope::LayerPlacement;
    if (changed) {
        if (s.background) mPending[key] = v;
        else if (rescatters) ses.deferEdit(setField(s, p, v), gesture, "Placing the rocks again...");
        else applied = bool(ses.tryEdit(setField(s, p, v), gesture));
    }
    if (closedAfterEdit || (changed && !active)) {
        if (s.background) {
            if (auto it = mPending.find(key); it != mPending.end()) {
                (void)ses.tryEdit(setField(s, p, it->second));
                mPending.erase(it);
            }
        } else {
            ses.applyDeferred();
            ses.document().seal();
        }
    }
    if (p.type == PropType::Path && s.block == Block::Textures && s.objects.size() == 1 && s.objects.front().kind == ObjectKind::Preset) {
        const std::string cur = std::holds_alternative<std::string>(f.value) ? std::get<std::string>(f.value) : std::string();
        if (const DepositPreset* pr = w.presets().find(s.objects.front().name); pr && !cur.empty()) mPresets.textureThumbnail(pr->resolve(cur));
    }
    if (canReset) {
        ImGui::SameLine(0, 4);
        if (ImGui::Button("x", ImVec2(ImGui::GetFrameHeight(), 0))) (void)ses.tryEdit(resetField(s, p));
        if (ImGui::IsItemHovered()) ImGui::SetTooltip(s.deposit ? "Reset: inherit the value again" : "Reset: back to the layer's placement");
    }
    ImGui::PopID();
    return applied;
}

// [SECTION] Key button: keys the property at the playhead (timeline.key), right click deletes that key.
void InspectorPanel::keyButton(const Address& a) {
    Session& s = mUi.s;
    const Timeline& tl = s.scene().timeline;
    const std::string target = a.str();
    const int ti = trackIndex(tl, target);
    const float t = snapToFrame(tl, s.world().time());
    const bool onKey = ti >= 0 && keyNear(tl, size_t(ti), t) >= 0;
    const float h = ImGui::GetFrameHeight();
    ImGui::PushID(target.c_str());
    const ImVec2 p = ImGui::GetCursorScreenPos();
    const bool clicked = ImGui::InvisibleButton("##key", ImVec2(h * 0.8f, h));
    const bool hov = ImGui::IsItemHovered();
    if (mUi.probe) mUi.probe->item("inspector.key." + target, onKey ? "on key" : ti >= 0 ? "animated" : "");
    const ImVec2 c(p.x + h * 0.4f, p.y + h * 0.5f);
    const ImU32 edge = ti >= 0 ? kAccent : hov ? IM_COL32(230, 230, 230, 255) : IM_COL32(130, 130, 135, 255);
    diamond(ImGui::GetWindowDrawList(), c, h * 0.26f, onKey ? kAccent : 0, edge);
    if (hov)
        ImGui::SetTooltip("%s", onKey ? "Keyed here: click to update the key (right click: delete it)"
                                : ti >= 0 ? "Animated: click to add a key at the playhead"
                                          : "Key this property at the playhead (it becomes animated)");
    if (clicked) mUi.run("timeline.key", {target});
    if (onKey && ImGui::IsItemClicked(1)) mUi.run("timeline.delete_key_at", {target});
    ImGui::PopID();
    ImGui::SameLine(0, 2);
}

// [SECTION] Repetition: the layer's figure, the view and decorrelate.
void InspectorPanel::repetitionSection(uint32_t layer) {
    if (!ImGui::CollapsingHeader("Repetition", ImGuiTreeNodeFlags_DefaultOpen)) return;
    const RepetitionReport& r = mRepetition.get(mUi.s, layer);
    ImGui::Text("Looks repeated: %.3f", double(r.figure));
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("The mean, over the layer's %zu rocks, of each rock's likeness to the nearest of its %d neighbours that looks most like it:\n"
                          "orientation, scale, deposit coverage, direction, colour, preset and texture offset. 0: none alike, 1: copies side by side.",
                          r.rocks, kRepetitionNeighbours);
    ImGui::SameLine();
    ImGui::TextDisabled("(%.0f%% of rocks over 0.5)", double(r.worstShare * 100.f));
    ImGui::ProgressBar(r.figure, ImVec2(-1, 6 * mUi.scale), "");
    bool view = mUi.s.view.overlay == Overlay::Repetition;
    if (ImGui::Checkbox("Repetition view", &view)) mUi.run("view.overlay_repetition", {view ? "on" : "off"});
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Colour the layer's rocks: green unlike their neighbours, red copies");
    ImGui::SameLine();
    if (mUi.button("repetition.decorrelate", {std::to_string(layer)}, "Decorrelate")) mRepetition.invalidate();
}

}  // namespace scree::editor
