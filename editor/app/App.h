// scree-editor's application: a GLFW window with Dear ImGui, the frame loop, and the session
// (editor/core/Session.h) drawn as panels laid out around the viewport (outliner and presets on
// the left, the inspector on the right, the timeline and friends below; resizable splitters).
// App keeps the session (the document and the selection), the command registry and the keymap
// dispatch, and the frame loop; each panel is its own class with its own state
// (editor/app/*Panel.h, Dialogs.h). Keys reach commands through the keymap; menus, the toolbar,
// context menus, the palette and `--script` (ScriptRunner.h) run the same commands by id.
//
// The viewport renders only when something changed; while the view moves it renders a quick
// picture (ViewportPanel.h).
#pragma once
#include <imgui.h>
#include <memory>
#include <string>
#include <vector>

#include "../core/Commands.h"
#include "../core/InputQueue.h"
#include "../core/Session.h"
#include "BottomPanels.h"
#include "Dialogs.h"
#include "InspectorPanel.h"
#include "OutlinerPanel.h"
#include "AssetPanel.h"
#include "PresetPanel.h"
#include "Probe.h"
#include "TimelinePanel.h"
#include "Ui.h"
#include "ViewportPanel.h"
#include "render/GlContext.h"
#include "render/Renderer.h"

namespace scree::editor {

struct AppOptions {
    std::string scene;       // opened at start (empty: the default scene)
    std::string script;      // --script: replay, then exit
    int width = 1280, height = 800;
    bool loadPrefs = true;   // scripts run with the defaults (no ini, no preferences file)
    std::string probe;       // --probe: the state of every frame shown, for tests with real input (Probe.h)
};

class ScriptRunner;

class App : public Host {
public:
    explicit App(AppOptions o);
    ~App() override;
    int run();  // the exit status

    // [Host]
    Status screenshot(const std::string& path, int width, int height, int samples) override;
    void documentAdopted() override;

    // What the script runner reaches (editor/app/ScriptRunner.cpp).
    Session& session() { return mSession; }
    const CommandRegistry& commands() const { return mCommands; }
    ViewportPanel& viewport() { return *mViewport; }
    TimelinePanel& timeline() { return *mTimeline; }
    Dialogs& dialogs() { return *mDialogs; }
    Renderer& renderer() { return *mRenderer; }
    GlContext& context() { return *mCtx; }
    float uiScale() const { return mScale; }
    void frame();
    // Scripts: input written over ImGui's IO each frame instead of the window's.
    struct Injected {
        bool active = false;
        ImVec2 mouse{-1, -1};
        bool buttons[3] = {false, false, false};
        bool ctrl = false, shift = false, alt = false;
        std::set<int> keys;
        float wheel = 0.f;
        std::string text;  // characters typed this frame
    } input;
    bool realTime = false;         // `measure`: the script's clock follows the wall clock
    double dt = 1.0 / 60.0;        // the last frame's seconds (the script's fixed step)
    double frameMs = 0.0;          // the last frame's wall time
    std::string windowShot;        // read the window back after this frame's UI
    ImVec4 shotCrop{0, 0, 0, 0};   // x, y, w, h of a panel (0: the whole window)
    std::vector<std::pair<std::string, ImVec4>> panels;  // name, rect (this frame's layout)

private:
    Status init();
    void layout();
    void splitters();
    struct PanelSizes {
        float left, right, bottom;  // pixels
    };
    PanelSizes panelSizes(float W, float H) const;  // the preferences' sizes as this window shows them
    void menuBar();
    void leftPanel();
    void bottomPanel();
    void shortcuts();
    void feedInput(ImGuiIO& io);
    void updateTitle();
    void saveWindowShot();
    void probeFrame();  // AppProbe.cpp
    int viewportSamples() const;  // the preference, or 4 on a GPU and 1 on llvmpipe

    AppOptions mOpt;
    Session mSession;
    CommandRegistry mCommands;
    std::unique_ptr<GlContext> mCtx;
    std::unique_ptr<Renderer> mRenderer;
    std::unique_ptr<Ui> mUi;
    RepetitionCache mRepetition;
    std::unique_ptr<ViewportPanel> mViewport;
    std::unique_ptr<TimelinePanel> mTimeline;
    std::unique_ptr<PresetPanel> mPresets;
    std::unique_ptr<AssetPanel> mAssets;
    std::unique_ptr<InspectorPanel> mInspector;
    std::unique_ptr<OutlinerPanel> mOutliner;
    std::unique_ptr<HistoryPanel> mHistory;
    std::unique_ptr<MessagesPanel> mMessages;
    std::unique_ptr<KeysPanel> mKeys;
    std::unique_ptr<StatusBar> mStatus;
    std::unique_ptr<Dialogs> mDialogs;
    Probe mProbe{""};
    long mFrames = 0;
    int mSlowFramesMs = 0;
    float mScale = 1.f;  // UI scale
    ImFont* mFont = nullptr;
    ImFont* mFontBig = nullptr;
    LeftTab mLeftTab = LeftTab::Outliner;
    BottomTab mBottomTab = BottomTab::Timeline;
    std::string mTitle;
    // The window's events (InputQueue.h) and this frame's key presses with their modifiers.
    InputQueue mInput;
    struct KeyPress {
        int key, mods;
    };
    std::vector<KeyPress> mKeyPresses;
    std::chrono::steady_clock::time_point mLastFrame = std::chrono::steady_clock::now();
};

}  // namespace scree::editor
