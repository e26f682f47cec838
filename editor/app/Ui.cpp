#include "Ui.h"

#include <cctype>

#include "Theme.h"

namespace scree::editor {

std::string bindingOf(const Session& s, const std::string& id) { return s.keymap.firstTextFor(id); }

std::string displayName(const char* name) {
    std::string out;
    for (const char* c = name; *c; ++c) out += *c == '_' ? ' ' : *c;
    if (!out.empty()) out[0] = char(std::toupper(static_cast<unsigned char>(out[0])));
    return out;
}

bool Ui::run(const std::string& id, const CommandArgs& args) {
    Status st = commands.run(id, s, args);
    if (!st) s.message(st.error(), true);
    return bool(st);
}

void Ui::tooltip(const Command& c, const CommandArgs& args) {
    if (!ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) return;
    const std::string why = commands.whyNot(c.id, s, args);
    const std::string keys = s.keymap.textFor(c.id);
    ImGui::BeginTooltip();
    ImGui::TextUnformatted(c.help.empty() ? commands.label(c, s).c_str() : c.help.c_str());
    if (!keys.empty()) ImGui::TextDisabled("%s", keys.c_str());
    if (!why.empty()) ImGui::TextColored(ImVec4(1.f, 0.66f, 0.35f, 1.f), "Not now: %s", why.c_str());
    ImGui::TextDisabled("%s", c.id.c_str());
    ImGui::EndTooltip();
}

bool Ui::menuItem(const std::string& id, const CommandArgs& args, const char* label) {
    const Command* c = commands.find(id);
    if (!c) {
        ImGui::TextDisabled("(%s?)", id.c_str());
        return false;
    }
    const bool can = commands.whyNot(id, s, args).empty();
    const std::string text = label ? std::string(label) : commands.label(*c, s);
    const std::string keys = bindingOf(s, id);
    const bool checked = c->checked && c->checked(s);
    const bool clicked = ImGui::MenuItem(text.c_str(), keys.empty() ? nullptr : keys.c_str(), checked, can);
    if (probe) probe->item("menu." + id + (args.empty() ? "" : "." + args.front()), text + (keys.empty() ? "" : "\t" + keys));
    tooltip(*c, args);
    return clicked && run(id, args);
}

bool Ui::button(const std::string& id, const CommandArgs& args, const char* label, bool small) {
    const Command* c = commands.find(id);
    if (!c) return false;
    const bool can = commands.whyNot(id, s, args).empty();
    const bool on = c->checked && c->checked(s);
    const std::string text = label ? std::string(label) : commands.label(*c, s);
    ImGui::PushStyleColor(ImGuiCol_Button, on ? ImVec4(0.78f, 0.47f, 0.12f, 0.95f) : ImGui::GetStyleColorVec4(ImGuiCol_Button));
    ImGui::BeginDisabled(!can);
    const bool clicked = small ? ImGui::SmallButton(text.c_str()) : ImGui::Button(text.c_str());
    if (probe) probe->item("button." + id + (args.empty() ? "" : "." + args.front()), text);
    ImGui::EndDisabled();
    ImGui::PopStyleColor();
    tooltip(*c, args);
    return clicked && run(id, args);
}

}  // namespace scree::editor
