#include "BottomPanels.h"

#include <algorithm>
#include <map>

#include "Theme.h"
#include "ViewportPanel.h"

namespace scree::editor {

void HistoryPanel::draw() {
    Session& s = mUi.s;
    const History& h = s.document().history();
    const size_t done = h.undoSteps().size();
    ImGui::BeginChild("##steps");
    if (ImGui::Selectable("Opened", done == 0)) mUi.run("edit.history_jump", {"0"});
    for (size_t i = 0; i < done; ++i) {
        ImGui::PushID(int(i));
        if (ImGui::Selectable(h.undoSteps()[i].forward.label.c_str(), i + 1 == done)) mUi.run("edit.history_jump", {std::to_string(i + 1)});
        ImGui::PopID();
    }
    const auto& redo = h.redoSteps();
    for (size_t k = 0; k < redo.size(); ++k) {
        const size_t i = redo.size() - 1 - k;  // the next redo is the last
        ImGui::PushID(int(done + k + 1000000));
        ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
        if (ImGui::Selectable(redo[i].forward.label.c_str(), false)) mUi.run("edit.history_jump", {std::to_string(done + k + 1)});
        ImGui::PopStyleColor();
        ImGui::PopID();
    }
    if (ImGui::GetScrollY() >= ImGui::GetScrollMaxY() - 1) ImGui::SetScrollHereY(1.f);
    ImGui::EndChild();
}

void MessagesPanel::draw() {
    ImGui::BeginChild("##messages");
    size_t n = 0;
    for (const Message& m : mUi.s.messages()) {
        if (m.error) ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.f, 0.45f, 0.4f, 1.f));
        // Long lines wrap; a message that came again and again shows its count.
        if (m.count > 1) ImGui::TextWrapped("%s  (x%d)", m.text.c_str(), m.count);
        else ImGui::TextWrapped("%s", m.text.c_str());
        if (m.error) ImGui::PopStyleColor();
        if (mUi.probe) mUi.probe->item("messages." + std::to_string(n), m.text);
        ++n;
    }
    if (mUi.probe) mUi.probe->widget("messages.panel", ImGui::GetWindowPos(), ImVec2(ImGui::GetWindowPos().x + ImGui::GetWindowWidth(), ImGui::GetWindowPos().y + ImGui::GetWindowHeight()));
    if (ImGui::GetScrollY() >= ImGui::GetScrollMaxY() - 1 || mSeen != mUi.s.messages().size()) ImGui::SetScrollHereY(1.f);
    mSeen = mUi.s.messages().size();
    ImGui::EndChild();
}

void KeysPanel::draw() {
    Session& s = mUi.s;
    ImGui::BeginChild("##keys");
    const NavBindings& n = s.keymap.nav();
    ImGui::TextWrapped("Camera (%s): look %s (fly %s %s %s %s, %s %s down/up), orbit %s, pan %s%s%s, wheel: %s.", navigationName(s.prefs.navigation).c_str(),
                       n.look.valid() ? chordText(n.look).c_str() : "-", chordText(n.fly[0]).c_str(), chordText(n.fly[2]).c_str(), chordText(n.fly[1]).c_str(),
                       chordText(n.fly[3]).c_str(), chordText(n.fly[4]).c_str(), chordText(n.fly[5]).c_str(), chordText(n.orbit).c_str(), chordText(n.pan).c_str(),
                       n.zoom.valid() ? ", zoom " : "", n.zoom.valid() ? chordText(n.zoom).c_str() : "", n.wheelSetsFlySpeed ? "dolly (fly speed while looking)" : "zoom");
    ImGui::TextDisabled("Click a rock to select it (Shift adds, Ctrl toggles), drag a box on the ground. The gizmo's centre disc drags along the ground.");
    ImGui::TextDisabled("Your keys: \"keys\" in %s (\"file.save_as\": \"Ctrl+Shift+S\"). The palette (%s) finds every command.", prefsPath().c_str(),
                        bindingOf(s, "palette.open").c_str());
    // The bound commands, by family.
    if (ImGui::BeginTable("keys", 3, ImGuiTableFlags_SizingStretchProp | ImGuiTableFlags_RowBg)) {
        for (const Command& c : mUi.commands.all()) {
            const std::string keys = s.keymap.textFor(c.id);
            if (keys.empty()) continue;
            ImGui::TableNextRow();
            ImGui::TableSetColumnIndex(0);
            ImGui::TextUnformatted(keys.c_str());
            ImGui::TableSetColumnIndex(1);
            ImGui::TextUnformatted(c.label.c_str());
            ImGui::TableSetColumnIndex(2);
            ImGui::TextDisabled("%s%s", c.id.c_str(), c.where == KeyContext::Timeline ? " (over the timeline)" : "");
        }
        ImGui::EndTable();
    }
    ImGui::EndChild();
}

void StatusBar::draw(double frameMs) {
    Session& s = mUi.s;
    ImGui::AlignTextToFramePadding();
    const FrameStats& st = mViewport.frameStats();
    char right[320];
    const RenderTarget* t = mViewport.shown();
    std::snprintf(right, sizeof right, "%s  %dx%d %dx  |  frame %.1f ms  render %.1f ms  |  %zu drawn  %zu culled  |  %d draw calls  %.2f M triangles  |  %zu selected  |  %s",
                  mViewport.quickShown() ? "moving" : "still", t ? t->width() : 0, t ? t->height() : 0, t ? t->samples() : 0, frameMs, mViewport.renderMs(),
                  st.instances, st.culled, st.drawCalls, double(st.triangles) / 1e6, s.selection.size(),
                  s.prefs.navigation == Navigation::Unreal ? "Unreal keys" : "Blender keys");
    const float w = ImGui::CalcTextSize(right).x;
    const float rightAt = std::max(ImGui::GetWindowWidth() - w - 12 * mUi.scale, 300.f);
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    const float clipEnd = ImGui::GetWindowPos().x + rightAt - 12 * mUi.scale;
    // A rebuild on a worker thread (the terrain) or a long one on this one: a spinner and what runs.
    mBusyShown = false;
    std::string busy;
    if (s.document().busy()) busy = "Rebuilding the terrain...";
    else if (!s.busyText().empty()) busy = s.busyText();
    if (!busy.empty()) {
        const float r = ImGui::GetTextLineHeight() * 0.35f;
        const ImVec2 c(ImGui::GetCursorScreenPos().x + r + 2, ImGui::GetCursorScreenPos().y + ImGui::GetFrameHeight() * 0.5f);
        const float a0 = float(ImGui::GetTime()) * 8.f;
        ImGui::GetWindowDrawList()->PathArcTo(c, r, a0, a0 + 4.5f, 12);
        ImGui::GetWindowDrawList()->PathStroke(kAccent, 0, 2.f * mUi.scale);
        ImGui::Dummy(ImVec2(2 * r + 6, ImGui::GetFrameHeight()));
        ImGui::SameLine();
        mBusyShown = true;
    }
    // The left text is cut where the figures begin (its whole line is in the messages).
    std::string left;
    if (!busy.empty()) left = busy + (s.statusShown() ? "  " + s.statusText() : std::string());
    else if (s.statusShown()) left = s.statusText();
    else if (s.document().dirty()) left = "unsaved changes";
    else if (s.saves() > 0) left = "saved";
    else left = "no unsaved changes";
    ImGui::PushClipRect(ImGui::GetCursorScreenPos(), ImVec2(clipEnd, ImGui::GetWindowPos().y + ImGui::GetWindowHeight()), true);
    if (s.statusShown() || !busy.empty()) ImGui::TextUnformatted(left.c_str());
    else ImGui::TextDisabled("%s", left.c_str());
    ImGui::PopClipRect();
    if (ImGui::IsItemHovered() && ImGui::CalcTextSize(left.c_str()).x > clipEnd - origin.x) ImGui::SetTooltip("%s", left.c_str());  // the whole of a cut line
    if (mUi.probe) {
        mUi.probe->widget("status.left", origin, ImVec2(std::min(ImGui::GetItemRectMax().x, clipEnd), ImGui::GetItemRectMax().y), left);
        mUi.probe->set("status.left_clip", double(clipEnd));
    }
    ImGui::SameLine(rightAt);
    ImGui::TextDisabled("%s", right);
    if (mUi.probe) mUi.probe->item("status.right", right);
}

}  // namespace scree::editor
