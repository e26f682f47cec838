// --probe (Probe.h): what the frame just shown holds, for tests that drive the window with real
// X input. The panels add their own widgets as they draw (Ui::probe); this adds the window's
// state after the frame is on screen.
#include <imgui_internal.h>

#include "App.h"

namespace scree::editor {

void App::probeFrame() {
    Session& s = mSession;
    Probe& p = mProbe;
    const ImGuiIO& io = ImGui::GetIO();
    p.set("title", mTitle);
    p.set("window", {double(io.DisplaySize.x), double(io.DisplaySize.y)});
    p.set("frame_ms", frameMs);
    p.set("ui_scale", double(mScale));
    if (s.hasDocument()) {
        const Document& d = s.document();
        p.set("document.path", d.path());
        p.set("document.dirty", d.dirty());
        p.set("document.busy", d.busy());
        std::vector<std::string> undo, redo;
        for (const History::Step& st : d.history().undoSteps()) undo.push_back(st.forward.label);
        for (const History::Step& st : d.history().redoSteps()) redo.push_back(st.forward.label);
        p.set("history.undo", undo);
        p.set("history.redo", redo);
        p.set("time", double(s.world().time()));
    }
    if (s.hasDocument()) {
        size_t overrides = 0;
        for (const ScatterLayer& L : s.scene().layers) overrides += L.overrides.size();
        p.set("document.overrides", double(overrides));
        p.set("document.instances", double(s.scene().instances.size()));
        p.set("document.time", double(s.world().time()));
        p.set("rows", double(s.world().table().size()));
    }
    const glm::vec3 eye = s.camera.eye();
    p.set("camera.eye", {double(eye.x), double(eye.y), double(eye.z)});
    p.set("camera.pivot", {double(s.camera.pivot.x), double(s.camera.pivot.y), double(s.camera.pivot.z)});
    p.set("timeline.playing", s.timeline.play.playing);
    p.set("timeline.curves", s.timeline.curves);
    p.set("tab.left", std::string(mLeftTab == LeftTab::Outliner ? "outliner" : mLeftTab == LeftTab::Presets ? "presets" : "assets"));
    if (s.hasDocument()) {
        std::vector<std::string> assets;
        for (const AssetDesc& a : s.scene().assets) assets.push_back(a.name);
        p.set("document.assets", assets);
        p.set("import.running", s.importJob() != nullptr);
        p.set("import.progress", double(s.importJob() ? s.importJob()->progress() : 0.f));
    }
    p.set("tab.bottom", std::string(mBottomTab == BottomTab::Timeline ? "timeline" : mBottomTab == BottomTab::History ? "history" : mBottomTab == BottomTab::Messages ? "messages" : "keys"));
    p.set("input.pending", double(mInput.empty() ? 0 : 1));
    std::vector<std::string> sel;
    for (const Address& a : s.selection.items()) sel.push_back(a.str());
    p.set("selection", sel);
    p.set("status.text", s.statusShown() ? s.statusText() : std::string());
    for (const Message& m : s.messages()) {
        std::string esc;
        for (char c : m.text) {
            if (c == '"' || c == '\\') esc += '\\';
            if (static_cast<unsigned char>(c) >= 0x20) esc += c;
        }
        p.append("messages", "{\"text\":\"" + esc + "\",\"count\":" + std::to_string(m.count) + ",\"error\":" + (m.error ? "true" : "false") + "}");
    }
    p.set("layout.left", double(s.prefs.leftWidth));
    p.set("layout.right", double(s.prefs.rightWidth));
    p.set("layout.bottom", double(s.prefs.bottomHeight));
    for (const auto& [name, r] : panels) p.set("panels." + name, {double(r.x), double(r.y), double(r.z), double(r.w)});
    // The viewport: where it is, the picture it shows, what was drawn over it.
    const ViewportPanel& v = *mViewport;
    p.set("viewport.rect", {double(v.position().x), double(v.position().y), double(v.size().x), double(v.size().y)});
    if (const RenderTarget* shown = v.shown()) p.set("viewport.picture", {double(shown->width()), double(shown->height())});
    p.set("viewport.quick", v.quickShown());
    p.set("viewport.refined", v.refined());
    p.set("viewport.renders", double(v.renders()));
    p.set("viewport.render_ms", v.renderMs());
    p.set("viewport.busy_shown", mStatus->busyShown());
    p.set("tool", std::string(toolName(s.view.tool)));
    // Keyboard focus and tooltips (Dear ImGui's own state).
    const ImGuiContext& g = *GImGui;
    p.set("focus.nav_id", double(g.NavId));
    p.set("focus.active_id", double(g.ActiveId));
    p.set("focus.want_text", io.WantTextInput);
    p.set("focus.nav_visible", g.NavDisableHighlight == false && g.NavId != 0);
    const ImGuiWindow* tip = ImGui::FindWindowByName("##Tooltip_00");
    p.set("focus.tooltip", tip != nullptr && tip->Active);
    p.set("cursor", double(ImGui::GetMouseCursor()));
    p.set("dialog.open", ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId));
    p.write(mFrames);
}

}  // namespace scree::editor
