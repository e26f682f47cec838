#include "Theme.h"

#include <sys/stat.h>

namespace scree::editor {

void applyTheme(float scale) {
    ImGui::StyleColorsDark();
    ImGuiStyle& s = ImGui::GetStyle();
    s.WindowRounding = 0.f;
    s.FrameRounding = 3.f;
    s.GrabRounding = 3.f;
    s.TabRounding = 3.f;
    s.ScrollbarRounding = 3.f;
    s.WindowBorderSize = 1.f;
    s.FrameBorderSize = 0.f;
    s.WindowPadding = ImVec2(8, 8);
    s.FramePadding = ImVec2(6, 3);
    s.ItemSpacing = ImVec2(7, 5);
    s.IndentSpacing = 14.f;
    s.WindowTitleAlign = ImVec2(0.02f, 0.5f);
    ImVec4* c = s.Colors;
    const ImVec4 bg(0.13f, 0.135f, 0.145f, 1.f), panel(0.16f, 0.165f, 0.177f, 1.f), frame(0.21f, 0.215f, 0.23f, 1.f);
    const ImVec4 accent(1.f, 0.63f, 0.16f, 1.f), accentDim(0.78f, 0.47f, 0.12f, 1.f);
    c[ImGuiCol_WindowBg] = panel;
    c[ImGuiCol_ChildBg] = bg;
    c[ImGuiCol_PopupBg] = ImVec4(0.12f, 0.125f, 0.135f, 0.98f);
    c[ImGuiCol_MenuBarBg] = bg;
    c[ImGuiCol_TitleBg] = bg;
    c[ImGuiCol_TitleBgActive] = bg;
    c[ImGuiCol_Border] = ImVec4(0.05f, 0.05f, 0.06f, 1.f);
    c[ImGuiCol_FrameBg] = frame;
    c[ImGuiCol_FrameBgHovered] = ImVec4(0.27f, 0.275f, 0.29f, 1.f);
    c[ImGuiCol_FrameBgActive] = ImVec4(0.30f, 0.30f, 0.32f, 1.f);
    c[ImGuiCol_Header] = ImVec4(0.35f, 0.25f, 0.12f, 1.f);
    c[ImGuiCol_HeaderHovered] = ImVec4(0.45f, 0.31f, 0.13f, 1.f);
    c[ImGuiCol_HeaderActive] = accentDim;
    c[ImGuiCol_Button] = frame;
    c[ImGuiCol_ButtonHovered] = ImVec4(0.30f, 0.30f, 0.32f, 1.f);
    c[ImGuiCol_ButtonActive] = accentDim;
    c[ImGuiCol_SliderGrab] = accentDim;
    c[ImGuiCol_SliderGrabActive] = accent;
    c[ImGuiCol_CheckMark] = accent;
    c[ImGuiCol_Tab] = bg;
    c[ImGuiCol_TabHovered] = ImVec4(0.45f, 0.31f, 0.13f, 1.f);
    c[ImGuiCol_TabActive] = ImVec4(0.35f, 0.25f, 0.12f, 1.f);
    c[ImGuiCol_TextSelectedBg] = ImVec4(1.f, 0.63f, 0.16f, 0.35f);
    c[ImGuiCol_Separator] = ImVec4(0.08f, 0.08f, 0.09f, 1.f);
    c[ImGuiCol_PlotHistogram] = accent;
    c[ImGuiCol_DragDropTarget] = accent;
    c[ImGuiCol_NavHighlight] = accent;
    s.ScaleAllSizes(scale);
}

ImFont* loadFonts(float scale, ImFont** big) {
    ImGuiIO& io = ImGui::GetIO();
    const char* paths[] = {SCREE_UI_FONT, "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"};
    for (const char* p : paths) {
        struct stat st{};
        if (::stat(p, &st) != 0) continue;
        ImFontConfig cfg;
        cfg.OversampleH = 2;
        static const ImWchar ranges[] = {0x0020, 0x00FF, 0x2013, 0x2022, 0x2190, 0x21BA, 0x25A0, 0x25FF, 0};
        ImFont* f = io.Fonts->AddFontFromFileTTF(p, 15.f * scale, &cfg, ranges);
        if (!f) continue;
        if (big) *big = io.Fonts->AddFontFromFileTTF(p, 19.f * scale, &cfg, ranges);
        io.FontDefault = f;
        return f;
    }
    io.FontGlobalScale = scale;
    return nullptr;
}

}  // namespace scree::editor
