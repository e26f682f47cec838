// The application (App.h): start, the frame loop, the layout of the panels, the menu bar from
// editor/core/Menus.cpp, keys to commands through the keymap, the Host services.
//
// [SECTION] index: Start · Frame · Input · Keys · Layout · Menus · Host
#include "App.h"

#include <algorithm>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui_internal.h>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <thread>

#include "../core/Menus.h"
#include "ScriptRunner.h"
#include "Theme.h"
#include "asset/Image.h"
#include "render/Output.h"

namespace scree::editor {

namespace fs = std::filesystem;

// [SECTION] Start
App::App(AppOptions o) : mOpt(std::move(o)), mProbe(mOpt.probe) {
    // SCREE_TEST_SLOW_FRAMES_MS: every frame takes at least this long, as on a loaded machine
    // (tests/xinput: nothing typed or clicked may be lost however slow a frame is).
    if (const char* slow = std::getenv("SCREE_TEST_SLOW_FRAMES_MS")) mSlowFramesMs = std::clamp(std::atoi(slow), 0, 5000);
    mSession.scripted = !mOpt.script.empty();
    mSession.host = this;
    mSession.commands = &mCommands;
    registerCommands(mCommands);
}

App::~App() {
    mSession.host = nullptr;
    mDialogs.reset(), mStatus.reset(), mKeys.reset(), mMessages.reset(), mHistory.reset(), mOutliner.reset();
    mInspector.reset(), mPresets.reset(), mAssets.reset(), mTimeline.reset(), mViewport.reset(), mUi.reset();
    mRenderer.reset();
    if (ImGui::GetCurrentContext()) {
        ImGui_ImplOpenGL3_Shutdown();
        ImGui_ImplGlfw_Shutdown();
        ImGui::DestroyContext();
    }
}

Status App::init() {
    Session& s = mSession;
    Prefs prefs;
    if (mOpt.loadPrefs && !s.scripted) {
        Result<Prefs> p = loadPrefs(prefsPath());
        if (p) prefs = *p;
        else s.message(p.error() + " (using the defaults)", true);
    }
    s.applyPreferences(prefs);  // and the keymap from the commands and the navigation preset
    Result<std::unique_ptr<GlContext>> ctx =
        GlContext::createWindow({.width = mOpt.width, .height = mOpt.height, .title = "Scree Editor", .visible = true, .vsync = !s.scripted});
    if (!ctx) return ctx.takeError();
    mCtx = std::move(*ctx);
    Result<std::unique_ptr<Renderer>> r = Renderer::create();
    if (!r) return r.takeError();
    mRenderer = std::move(*r);

    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // the layout is ours (splitters in the preferences), not imgui.ini
    mScale = s.prefs.uiScale > 0.f ? s.prefs.uiScale : (s.scripted ? 1.f : std::clamp(mCtx->contentScale(), 1.f, 3.f));
    applyTheme(mScale);
    mFont = loadFonts(mScale, &mFontBig);
    if (!mFont) s.message("the bundled font (DejaVu Sans, fonts-dejavu-core) is missing: using Dear ImGui's own", true);
    // The window's events go to our queue (InputQueue.h), which feeds ImGui a frame at a time:
    // the backend installs no callbacks of its own.
    mCtx->setInputListener([this](const WindowEvent& e) {
        if (std::getenv("SCREE_TRACE_INPUT")) std::fprintf(stderr, "ev t=%.3f type=%d code=%d action=%d mods=%d cp=%u frame=%ld\n", e.time, int(e.type), e.code, e.action, e.mods, e.codepoint, long(mFrames));
        mInput.push(e);
    });
    if (!s.scripted) mInput.doubleClickTime = systemDoubleClickTime();
    io.MouseDoubleClickTime = float(mInput.doubleClickTime);
    ImGui_ImplGlfw_InitForOpenGL(static_cast<GLFWwindow*>(mCtx->nativeWindow()), false);
    ImGui_ImplOpenGL3_Init("#version 450");

    mUi = std::make_unique<Ui>(Ui{s, mCommands, *mRenderer, mScale, mFontBig, &mProbe});
    mViewport = std::make_unique<ViewportPanel>(*mUi, mRepetition);
    mTimeline = std::make_unique<TimelinePanel>(*mUi);
    mPresets = std::make_unique<PresetPanel>(*mUi);
    mAssets = std::make_unique<AssetPanel>(*mUi);
    mDialogs = std::make_unique<Dialogs>(*mUi);
    mInspector = std::make_unique<InspectorPanel>(*mUi, *mDialogs, *mPresets, mRepetition, *mViewport);
    mOutliner = std::make_unique<OutlinerPanel>(*mUi);
    mHistory = std::make_unique<HistoryPanel>(*mUi);
    mMessages = std::make_unique<MessagesPanel>(*mUi);
    mKeys = std::make_unique<KeysPanel>(*mUi);
    mStatus = std::make_unique<StatusBar>(*mUi, *mViewport);
    s.view.samples = viewportSamples();
    const std::string path = mOpt.scene.empty() ? std::string(SCREE_DEFAULT_SCENE) : mOpt.scene;
    return s.openDocument(path);
}

int App::viewportSamples() const {
    if (mSession.prefs.viewportSamples > 0) return mSession.prefs.viewportSamples;
    return mCtx && mCtx->renderer().find("llvmpipe") != std::string::npos ? 1 : 4;
}

int App::run() {
    if (Status s = init(); !s) {
        std::fprintf(stderr, "error: %s\n", s.error().c_str());
        return 2;
    }
    if (mSession.scripted) {
        ScriptRunner runner(*this);
        return runner.run(mOpt.script);
    }
    while (!mSession.quit) frame();
    mSession.document().cancelBackground();
    mSession.savePreferences();
    return 0;
}

// [SECTION] Frame
void App::frame() {
    Session& s = mSession;
    const auto t0 = std::chrono::steady_clock::now();
    if (!s.scripted) mCtx->waitEvents(mViewport->refined() && !s.document().busy() && !mViewport->busy() && mInput.empty() ? 0.05 : 0.0);
    else mCtx->pollEvents();
    s.applyDeferred();  // what the last frame showed as waiting (its busy sign is on screen)
    if (mCtx->shouldClose()) {
        mCtx->setShouldClose(false);
        s.requestClose(CloseAction::Quit);
    }
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGuiIO& io = ImGui::GetIO();
    if (!s.scripted) feedInput(io);
    else {
        io.DeltaTime = float(dt);
        io.MousePos = input.mouse;
        for (int b = 0; b < 3; ++b) io.MouseDown[b] = input.buttons[b];
        io.KeyCtrl = input.ctrl;
        io.KeyShift = input.shift;
        io.KeyAlt = input.alt;
        for (bool& k : io.KeysDown) k = false;
        for (int k : input.keys) io.KeysDown[k] = true;
        io.MouseWheel = input.wheel;
        input.wheel = 0.f;
        for (char c : input.text) io.AddInputCharacter(static_cast<unsigned char>(c));
        input.text.clear();
    }
    if (!s.scripted || realTime) {
        const auto now = std::chrono::steady_clock::now();
        dt = std::clamp(std::chrono::duration<double>(now - mLastFrame).count(), 1e-4, 0.25);
        mLastFrame = now;
        if (s.scripted) io.DeltaTime = float(dt);
    }
    // Keyboard navigation only in dialogs and menus: elsewhere the keys are the keymap's (Home
    // frames the level; it must not also move the focus to the toolbar's first button).
    if (ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId)) io.ConfigFlags |= ImGuiConfigFlags_NavEnableKeyboard;
    else io.ConfigFlags &= ~ImGuiConfigFlags_NavEnableKeyboard;
    s.clock += dt;
    ++s.frames;
    s.view.samples = viewportSamples();
    s.playbackTick(dt);
    ImGui::NewFrame();
    if (mFont) ImGui::PushFont(mFont);
    // Keys before the panels, so the frame that takes a key shows what it did (an undo's values
    // in the inspector, not the next frame's).
    shortcuts();
    layout();
    if (mFont) ImGui::PopFont();
    s.pollImport();
    if (Result<bool> done = s.document().pollBackground(); !done) s.message(done.error(), true);
    else if (*done) s.message("Terrain rebuilt");
    s.autosaveTick(dt);
    s.view.interacting = mViewport->busy() || mTimeline->busy();
    updateTitle();
    ImGui::Render();
    const glm::ivec2 fb = mCtx->framebufferSize();
    Renderer::clearWindow(fb.x, fb.y, 0.08f, 0.085f, 0.095f);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    if (!windowShot.empty()) saveWindowShot();
    if (mSlowFramesMs > 0) std::this_thread::sleep_for(std::chrono::milliseconds(mSlowFramesMs));  // a loaded machine, for tests
    mCtx->swapBuffers();
    ++mFrames;
    if (mProbe.active()) probeFrame();
    frameMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

void App::saveWindowShot() {
    const glm::ivec2 fb = mCtx->framebufferSize();
    Result<Image> img = Renderer::readWindow(fb.x, fb.y);
    if (img && shotCrop.z > 0) {
        const float k = float(fb.x) / std::max(ImGui::GetIO().DisplaySize.x, 1.f);
        const int x0 = int(shotCrop.x * k), y0 = int(shotCrop.y * k);
        const int cw = std::min(int(shotCrop.z * k), img->width - x0), ch = std::min(int(shotCrop.w * k), img->height - y0);
        Image crop(cw, ch, 4);
        for (int y = 0; y < ch; ++y)
            for (int x = 0; x < cw; ++x)
                for (int c = 0; c < 4; ++c) crop.at(x, y)[c] = img->at(x0 + x, y0 + y)[c];
        *img = std::move(crop);
    }
    std::error_code ec;
    fs::create_directories(fs::path(windowShot).parent_path(), ec);
    Status ok = img ? saveImage(windowShot, *img) : Status(img.takeError());
    if (!ok) mSession.message(ok.error(), true);
    windowShot.clear();
}

void App::updateTitle() {
    const Document& d = mSession.document();
    std::string t = "Scree Editor - " + d.displayName() + (d.dirty() ? " *" : "");
    if (!d.path().empty()) t += "  (" + fs::path(d.path()).parent_path().string() + ")";
    if (t != mTitle) {
        mCtx->setTitle(t);
        mTitle = t;
    }
}

// [SECTION] Input: the window's events, a frame's worth at a time (InputQueue.h), over what the
// backend sampled.
void App::feedInput(ImGuiIO& io) {
    const FrameInput in = mInput.frame();
    for (size_t k = 0; k < in.keys.size() && k < IM_ARRAYSIZE(io.KeysDown); ++k) io.KeysDown[k] = in.keys[k];
    io.KeyCtrl = in.ctrl, io.KeyShift = in.shift, io.KeyAlt = in.alt, io.KeySuper = in.super;
    for (int b = 0; b < 5; ++b) {
        io.MouseDown[b] = in.buttons[size_t(b)];
        // Dear ImGui tells a double click by its own frame times; the events' times decide here.
        if (in.pressed[size_t(b)]) io.MouseClickedTime[b] = in.doubleClick[size_t(b)] ? ImGui::GetTime() + double(io.DeltaTime) : -1e9;
    }
    io.MousePos = in.mouse.x < -1e20f ? ImVec2(-FLT_MAX, -FLT_MAX) : ImVec2(in.mouse.x, in.mouse.y);
    io.MouseWheel = in.wheelY;
    io.MouseWheelH = in.wheelX;
    for (unsigned c : in.chars) io.AddInputCharacter(c);
    for (const FrameInput::Press& p : in.presses) mKeyPresses.push_back({p.key, p.mods});
    if (std::getenv("SCREE_TRACE_INPUT")) {
        std::fprintf(stderr, "frame %ld: ctrl=%d A=%d chars=", long(mFrames), int(in.ctrl), int(in.keys[65]));
        for (unsigned c : in.chars) std::fputc(int(c), stderr);
        std::fprintf(stderr, " presses=%zu active=%u\n", in.presses.size(), ImGui::GetActiveID());
    }
}

// [SECTION] Keys: a press is a chord; the keymap names its commands (the timeline's own first
// while the mouse is over it), and the first that can run does.
void App::shortcuts() {
    Session& s = mSession;
    ImGuiIO& io = ImGui::GetIO();
    std::vector<KeyPress> presses;
    presses.swap(mKeyPresses);
    // Whether a text field has the keys now (it was active when the last frame ended):
    // io.WantTextInput is older, still true in the frame after an Enter closed the field, so the
    // Space typed right after it would be lost.
    const ImGuiContext& g = *ImGui::GetCurrentContext();
    const bool typing = g.ActiveId != 0 && g.ActiveId == g.InputTextState.ID;
    if (typing || ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId)) return;
    // The presses of this frame: the window's (with the modifiers held at the time), and those
    // ImGui saw (a script's injected keys) that the window did not report.
    const int held = (io.KeyShift ? mods::Shift : 0) | (io.KeyCtrl ? mods::Ctrl : 0) | (io.KeyAlt ? mods::Alt : 0);
    for (int k = 32; k < 349; ++k)
        if (ImGui::IsKeyPressed(k, false) && std::none_of(presses.begin(), presses.end(), [&](const KeyPress& p) { return p.key == k; }))
            presses.push_back({k, held});
    const KeyContext where = s.timeline.hovered ? KeyContext::Timeline : KeyContext::Global;
    for (const KeyPress& p : presses) {
        const KeyChord chord{p.key, p.mods & (mods::Shift | mods::Ctrl | mods::Alt)};
        // Flying (the look chord held): plain keys move the camera; Ctrl chords and F-keys still run.
        const bool fkey = p.key >= key::F1 && p.key <= key::F12;
        if (s.view.flying && !(chord.mods & mods::Ctrl) && !fkey) continue;
        std::string why;
        for (const Binding* b : s.keymap.lookup(chord, where)) {
            const std::string no = mCommands.whyNot(b->command, s);
            if (no.empty()) {
                if (Status st = mCommands.run(b->command, s); !st) s.message(st.error(), true);
                why.clear();
                break;
            }
            if (why.empty()) why = chordText(chord) + ": " + b->command + ": " + no;
        }
        if (!why.empty()) s.status(why);  // said in the status bar, not run
    }
}

// [SECTION] Layout
void App::layout() {
    Session& s = mSession;
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    const float W = vp->Size.x, H = vp->Size.y;
    const float menuH = ImGui::GetFrameHeight();
    const float statusH = ImGui::GetFrameHeight() + 4 * mScale;
    menuBar();
    if (s.ui.resetLayout) {
        const Prefs d;
        s.prefs.leftWidth = d.leftWidth, s.prefs.rightWidth = d.rightWidth, s.prefs.bottomHeight = d.bottomHeight;
        s.ui.resetLayout = false;
        s.view.dirty = true;
    }
    const float split = 5.f * mScale;
    // The preferences keep the sizes the user gave; a window too small for them shows less of
    // each (never written back), so they come back when it grows again.
    const PanelSizes ps = panelSizes(W, H);
    const float L = ps.left, R = ps.right, B = ps.bottom;
    const float top = menuH, bottom = H - statusH;
    const ImGuiWindowFlags fixed = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoBringToFrontOnFocus;
    panels.clear();
    panels.emplace_back("menu", ImVec4(0, 0, W, menuH));
    auto place = [&](const char* name, float x, float y, float w, float h) {
        ImGui::SetNextWindowPos(ImVec2(vp->Pos.x + x, vp->Pos.y + y));
        ImGui::SetNextWindowSize(ImVec2(std::max(w, 10.f), std::max(h, 10.f)));
        panels.emplace_back(name, ImVec4(x, y, w, h));
    };
    place("outliner", 0, top, L, bottom - top);
    if (ImGui::Begin("Outliner", nullptr, fixed | ImGuiWindowFlags_NoTitleBar)) leftPanel();
    ImGui::End();
    place("inspector", W - R, top, R, bottom - top);
    if (ImGui::Begin("Inspector", nullptr, fixed)) mInspector->draw();
    ImGui::End();
    place("history", L + split, bottom - B, W - L - R - 2 * split, B);
    panels.push_back({"timeline", panels.back().second});
    if (ImGui::Begin("History", nullptr, fixed | ImGuiWindowFlags_NoTitleBar)) bottomPanel();
    ImGui::End();
    place("viewport", L + split, top, W - L - R - 2 * split, bottom - B - top - split);
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
    if (ImGui::Begin("Viewport", nullptr, fixed | ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse | ImGuiWindowFlags_NoTitleBar)) mViewport->draw();
    ImGui::End();
    ImGui::PopStyleVar();
    place("status", 0, bottom, W, statusH);
    if (ImGui::Begin("##status", nullptr, fixed | ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar)) mStatus->draw(frameMs);
    ImGui::End();
    splitters();
    mDialogs->draw();
}

void App::leftPanel() {
    Session& s = mSession;
    if (!ImGui::BeginTabBar("left")) return;
    const std::optional<LeftTab> want = std::exchange(s.ui.leftTab, std::nullopt);
    const std::pair<const char*, LeftTab> tabs[] = {{"Outliner", LeftTab::Outliner}, {"Presets", LeftTab::Presets}, {"Assets", LeftTab::Assets}};
    for (const auto& [name, tab] : tabs) {
        const bool open = ImGui::BeginTabItem(name, nullptr, want == tab ? ImGuiTabItemFlags_SetSelected : 0);
        mProbe.item(std::string("tab.") + name, name);
        if (open) {
            mLeftTab = tab;
            if (tab == LeftTab::Outliner) mOutliner->draw();
            else if (tab == LeftTab::Presets) mPresets->draw();
            else mAssets->draw();
            ImGui::EndTabItem();
        }
    }
    ImGui::EndTabBar();
}

void App::bottomPanel() {
    Session& s = mSession;
    if (!ImGui::BeginTabBar("bottom")) return;
    const std::optional<BottomTab> want = std::exchange(s.ui.bottomTab, std::nullopt);
    const std::pair<const char*, BottomTab> tabs[] = {{"Timeline", BottomTab::Timeline}, {"History", BottomTab::History}, {"Messages", BottomTab::Messages}, {"Keys", BottomTab::Keys}};
    bool timeline = false;
    for (const auto& [name, tab] : tabs) {
        const bool open = ImGui::BeginTabItem(name, nullptr, want == tab ? ImGuiTabItemFlags_SetSelected : 0);
        mProbe.item(std::string("tab.") + name, name);
        if (!open) continue;
        mBottomTab = tab;
        switch (tab) {
            case BottomTab::Timeline: mTimeline->draw(), timeline = true; break;
            case BottomTab::History: mHistory->draw(); break;
            case BottomTab::Messages: mMessages->draw(); break;
            case BottomTab::Keys: mKeys->draw(); break;
        }
        ImGui::EndTabItem();
    }
    if (!timeline) s.timeline.hovered = false;
    ImGui::EndTabBar();
}

App::PanelSizes App::panelSizes(float W, float H) const {
    const Prefs& p = mSession.prefs;
    const float top = ImGui::GetFrameHeight(), status = ImGui::GetFrameHeight() + 4 * mScale;
    const float inner = std::max(H - top - status, 0.f);
    PanelSizes s;
    // Each side panel between its minimum and a share of the width (the viewport keeps at least a
    // fifth); in a window narrower than the minimums, shares of it.
    s.left = std::clamp(p.leftWidth * mScale, std::min(150.f * mScale, W * 0.2f), std::max(W * 0.4f, 1.f));
    s.right = std::clamp(p.rightWidth * mScale, std::min(200.f * mScale, W * 0.25f), std::max(W * 0.45f, 1.f));
    if (s.left + s.right > W * 0.8f) {
        const float k = W * 0.8f / (s.left + s.right);
        s.left *= k, s.right *= k;
    }
    s.bottom = std::clamp(p.bottomHeight * mScale, std::min(80.f * mScale, inner * 0.25f), std::max(inner * 0.5f, 1.f));
    return s;
}

void App::splitters() {
    Session& s = mSession;
    const ImGuiViewport* vp = ImGui::GetMainViewport();
    const float W = vp->Size.x, H = vp->Size.y;
    const float top = ImGui::GetFrameHeight(), statusH = ImGui::GetFrameHeight() + 4 * mScale, bottom = H - statusH;
    const float split = 5.f * mScale, reach = 3.f * mScale;  // the bar, and how far beyond it a press still grabs it
    const PanelSizes ps = panelSizes(W, H);
    const float L = ps.left, R = ps.right, B = ps.bottom;
    auto bar = [&](const char* id, ImVec2 pos, ImVec2 size, bool vertical, float shown, float& value, float sign) {
        const ImVec2 grab = vertical ? ImVec2(pos.x - reach, pos.y) : ImVec2(pos.x, pos.y - reach);
        const ImVec2 grabSize = vertical ? ImVec2(size.x + 2 * reach, size.y) : ImVec2(size.x, size.y + 2 * reach);
        ImGui::SetNextWindowPos(ImVec2(vp->Pos.x + grab.x, vp->Pos.y + grab.y));
        ImGui::SetNextWindowSize(grabSize);
        ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
        ImGui::PushStyleVar(ImGuiStyleVar_WindowMinSize, ImVec2(1, 1));
        ImGui::Begin(id, nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBackground);
        ImGui::InvisibleButton("##bar", grabSize);
        const bool active = ImGui::IsItemActive(), hovered = ImGui::IsItemHovered();
        if (active || hovered) ImGui::SetMouseCursor(vertical ? ImGuiMouseCursor_ResizeEW : ImGuiMouseCursor_ResizeNS);
        const ImGuiIO& io = ImGui::GetIO();
        const float delta = vertical ? io.MouseDelta.x : io.MouseDelta.y;
        if (active && delta != 0.f) {
            value = (shown + sign * delta) / mScale;  // from what is shown, whatever the preference held
            s.moved();                                // the viewport follows with quick pictures
            s.view.dirty = true;
        }
        // The bar itself, with a grip in its middle: visible, brighter under the pointer.
        ImDrawList* dl = ImGui::GetWindowDrawList();
        const ImVec2 a(vp->Pos.x + pos.x, vp->Pos.y + pos.y), b(a.x + size.x, a.y + size.y);
        dl->AddRectFilled(a, b, active ? kAccent : hovered ? IM_COL32(110, 110, 118, 255) : IM_COL32(48, 48, 54, 255));
        const ImVec2 c((a.x + b.x) * 0.5f, (a.y + b.y) * 0.5f);
        for (int k = -2; k <= 2; ++k) {
            const ImVec2 d = vertical ? ImVec2(c.x, c.y + float(k) * 5.f * mScale) : ImVec2(c.x + float(k) * 5.f * mScale, c.y);
            dl->AddCircleFilled(d, 1.3f * mScale, active ? IM_COL32(30, 20, 0, 255) : IM_COL32(170, 170, 178, 255));
        }
        if (mUi->probe) mUi->probe->item(id, "");
        ImGui::End();
        ImGui::PopStyleVar(2);
    };
    bar("split.left", ImVec2(L, top), ImVec2(split, bottom - top), true, L, s.prefs.leftWidth, 1.f);
    bar("split.right", ImVec2(W - R - split, top), ImVec2(split, bottom - top), true, R, s.prefs.rightWidth, -1.f);
    bar("split.bottom", ImVec2(L + split, bottom - B - split), ImVec2(W - L - R - 2 * split, split), false, B, s.prefs.bottomHeight, -1.f);
}

// [SECTION] Menus: editor/core/Menus.cpp's lists of commands.
void App::menuBar() {
    Session& s = mSession;
    if (!ImGui::BeginMainMenuBar()) return;
    for (const Menu& m : editor::menuBar()) {
        const bool open = ImGui::BeginMenu(m.title.c_str());
        mProbe.item("menubar." + m.title, m.title);
        if (!open) continue;
        bool inSub = false, subOpen = false;
        for (const MenuItem& i : m.items) {
            if (i.endSubmenu) {
                if (subOpen) ImGui::EndMenu();
                inSub = subOpen = false;
                continue;
            }
            if (!i.submenu.empty()) {
                inSub = true;
                const bool any = i.submenu != "Open Recent" || !s.prefs.recent.empty();
                subOpen = ImGui::BeginMenu(i.submenu.c_str(), any);
                continue;
            }
            if (inSub && !subOpen) continue;
            if (i.separator) ImGui::Separator();
            else if (i.list == "recent") {
                for (const std::string& r : std::vector<std::string>(s.prefs.recent)) mUi->menuItem("file.open_recent", {r}, r.c_str());
            } else if (i.list == "cameras") {
                for (const Camera& c : std::vector<Camera>(s.scene().cameras)) mUi->menuItem("view.camera", {c.name}, ("Go to " + c.name).c_str());
            } else {
                mUi->menuItem(i.command);
            }
        }
        ImGui::EndMenu();
    }
    ImGui::EndMainMenuBar();
}

// [SECTION] Host
Status App::screenshot(const std::string& path, int w, int h, int samples) {
    Session& s = mSession;
    std::error_code ec;
    fs::create_directories(fs::path(path).parent_path(), ec);
    Result<Image> img = mRenderer->renderImage(s.world(), s.camera.toCamera(), {.width = w, .height = h, .samples = samples});
    if (!img) return s.message(img.error(), true), img.takeError();
    const RenderSettings& rs = s.world().evaluated().render;
    if (Status st = saveRender(path, *img, rs.exposure, rs.tonemap); !st) return s.message(st.error(), true), st;
    s.view.dirty = true;  // the renderer's frame state moved to the screenshot's size
    s.message("Screenshot " + path + " (" + std::to_string(w) + "x" + std::to_string(h) + ")");
    return okStatus();
}

void App::documentAdopted() {
    if (mViewport) mViewport->reset();
    if (mTimeline) mTimeline->reset();
    if (mPresets) mPresets->reset();
    if (mAssets) mAssets->reset();
    if (mInspector) mInspector->reset();
    if (mOutliner) mOutliner->reset();
    if (mDialogs) mDialogs->reset();
    mRepetition.invalidate();
}

}  // namespace scree::editor
