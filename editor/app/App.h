// scree-editor's application: a GLFW window, Dear ImGui panels laid out around the viewport
// (outliner left, inspector right, history below; resizable splitters), the engine rendering the
// scene into the viewport's texture, and the editor library (editor/core) for everything that is
// not drawing: the document and its history, the selection, the tools, the camera, preferences.
//
// The viewport renders only when something changed. While the view moves (or a gizmo drags) it
// renders 0.35 of the pixels per side with one sample, coarser LODs and no rock under two pixels
// (llvmpipe is bound by vertices as much as by pixels); 0.1 s after it stops it renders the full
// picture with the preference's samples (Prefs::viewportSamples: 1 on llvmpipe, 4 on a GPU).
#pragma once
#include <glm/mat4x4.hpp>
#include <imgui.h>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "../core/Brush.h"
#include "../core/CameraNav.h"
#include "../core/Document.h"
#include "../core/PresetOps.h"
#include "../core/Prefs.h"
#include "../core/Repetition.h"
#include "../core/Script.h"
#include "../core/Selection.h"
#include "../core/TimelineEdit.h"
#include "../core/Tools.h"
#include "FileBrowser.h"
#include "render/GlContext.h"
#include "render/Renderer.h"
#include "render/UiImage.h"

namespace scree::editor {

struct AppOptions {
    std::string scene;       // opened at start (empty: the default scene)
    std::string script;      // --script: replay, then exit
    int width = 1280, height = 800;
    bool loadPrefs = true;   // scripts run with the defaults (no ini, no preferences file)
};

enum class GizmoMode { Translate, Rotate, Scale };
enum class Tool { Select, Paint, Erase, Deposit };  // the viewport's left button: select and the gizmo, or a brush
enum class Handle { None, X, Y, Z, XY, XZ, YZ, Ground, RX, RY, RZ, SX, SY, SZ, SUniform };

class App {
public:
    explicit App(AppOptions o);
    ~App();
    int run();  // the exit status

private:
    // [App.cpp] the loop, files, modals, shortcuts
    Status init();
    void frame();
    void layout();
    void updateTitle();
    void shortcuts();
    void message(const std::string& text, bool error = false);
    Status openDocument(const std::string& path, bool offerRecovery = true, bool report = true);
    void adoptDocument(std::unique_ptr<Document> d);  // the new current document: a fresh selection and view state
    void newDocument();
    bool saveDocument();  // false: cancelled or failed
    void saveDocumentAs(const std::string& path);
    void requestClose(int action, const std::string& path = "");  // asks when there are unsaved changes
    void doPending();
    void autosaveTick(double dt);
    void undo();
    void redo();
    // Applies and says why not in the messages when refused. tryEdit gives the refusal too (the
    // scripts fail with it); applyEdit is true when the document changed.
    Status tryEdit(const Edit& e, bool merge = false);
    bool applyEdit(const Edit& e, bool merge = false) { return bool(tryEdit(e, merge)); }
    void takeScreenshot(const std::string& path, int w, int h, int samples);
    std::string defaultScreenshotPath() const;
    void modals();
    void preferencesWindow();
    int viewportSamples() const;  // the preference, or 4 on a GPU and 1 on llvmpipe
    void recoverNow();
    void discardRecovery();
    void unsavedAnswer(int answer);  // 0 save, 1 don't save, 2 cancel

    // [Panels.cpp]
    void menuBar();
    void outliner();
    void inspector();
    void historyPanel();
    void statusBar();
    bool propertyWidget(const struct Section& s, const Property& p);
    void splitters();

    // [Viewport.cpp]
    void viewportPanel();
    void renderViewport();
    void viewportInput();
    void frameSelection();
    void frameAll();
    void bookmarkView();
    glm::mat4 viewProj() const;
    glm::vec2 project(glm::vec3 p, bool* inFront = nullptr) const;  // viewport pixels
    void ray(glm::vec2 pixel, glm::vec3& origin, glm::vec3& dir) const;
    void drawHighlights(ImDrawList* dl);
    std::vector<ImVec2> rockOutline(const glm::mat4& model) const;  // a rock's silhouette hull, window pixels
    void updateHiddenRows();
    // The gizmo
    glm::vec3 gizmoPivot() const;
    glm::mat3 gizmoAxes() const;
    float gizmoScale() const;  // world length of a handle
    Handle hitGizmo(glm::vec2 mouse) const;
    void drawGizmo(ImDrawList* dl);
    void beginGizmoDrag(Handle h, glm::vec2 mouse);
    void updateGizmoDrag(glm::vec2 mouse, bool snap);
    void endGizmoDrag();
    glm::vec2 handlePoint(Handle h) const;  // where a script grabs a handle

    // [Brushes.cpp] the rock and deposit brushes
    uint32_t currentLayer() const;  // the selection's layer, else the one chosen in the brush options, else the first
    void setTool(Tool t);
    void brushInput(glm::vec2 mouse);
    void endStroke();
    void drawBrushCursor(ImDrawList* dl);
    void brushOptions();  // the inspector's section while a brush is on
    bool groundUnder(glm::vec2 mouse, glm::vec3& at) const;

    // [TimelinePanel.cpp] the timeline: transport, tracks and keys, the curve view, spreads
    void timelinePanel();
    void togglePlay();
    void stepFrames(int frames);
    void setPlayhead(float t);          // the world at t (the document does not change)
    void playbackTick();                // every frame: the playhead while playing
    void keySelection();                // K: key the selection's animated properties (or its coverage) at the playhead
    Status tryTimeline(Timeline t, const std::string& label, bool merge = false);
    bool applyTimeline(Timeline t, const std::string& label, bool merge = false) { return bool(tryTimeline(std::move(t), label, merge)); }
    // The inspector's key button for one object's property: keys its value at the playhead.
    void keyButton(const Address& a, const PropValue& value);
    void drawRockOverlay(ImDrawList* dl);  // the spread or repetition colours over the rocks
    const std::vector<Address>& visibleRocks();  // the rocks with a pixel in the viewport (id pass, cached)

    // [PresetPanel.cpp] the preset library: thumbnails, the live preview, library operations
    void presetPanel();
    void presetPreview(const std::string& name);  // the inspector's large preview of a selected preset
    Status ensurePreview();
    void refreshThumbnails();                      // renders stale thumbnails (a few per frame)
    Status renderPresetInto(const std::string& preset, float coverage, float yaw, float pitch, RenderTarget& target);
    void textureThumbnail(const std::string& path);
    void applyPresetOp(Result<Edit> e);
    bool presetUnsaved(const std::string& name);  // the document's answer, cached per revision (it reads the file)

    // [Overlay.cpp] the repetition view and decorrelate
    void repetitionSection(uint32_t layer);        // in the layer's inspector
    void refreshRepetition();

    // [Script.cpp]
    int runScript();
    Status execute(const ScriptCommand& c);
    void step(int frames = 1);

    AppOptions mOpt;
    std::unique_ptr<GlContext> mCtx;
    std::unique_ptr<Renderer> mRenderer;
    std::unique_ptr<RenderTarget> mFull, mLow;
    RenderTarget* mShown = nullptr;
    std::unique_ptr<Document> mDoc;
    Selection mSel;
    ViewCamera mCam;
    Prefs mPrefs;
    bool mScript = false;
    bool mQuit = false;
    int mExit = 0;
    float mScale = 1.f;  // UI scale
    ImFont* mFont = nullptr;
    ImFont* mFontBig = nullptr;

    // Time: real, or the script's fixed step.
    double mTime = 0.0, mDt = 1.0 / 60.0, mLastMove = -1.0, mAutosaveClock = 0.0;
    // The viewport
    ImVec2 mViewPos{0, 0}, mViewSize{0, 0};
    bool mViewHovered = false;
    bool mRefined = false, mDirtyView = true;
    uint64_t mSeenRevision = 0;
    std::vector<uint8_t> mHidden;
    std::set<uint32_t> mHiddenLayers, mLockedLayers;
    double mRenderMs = 0.0, mUiMs = 0.0;
    long mRenders = 0;
    bool mDabApplied = false;  // a brush dab changed the world this frame (measure)  // viewport pictures rendered (measure: updates per second)
    FrameStats mFrameStats;
    bool mLowShown = false;
    // Mouse interaction in the viewport
    bool mPressing = false, mBoxing = false, mNavigating = false;
    glm::vec2 mPressAt{0.f}, mMouse{0.f};
    int mPressButton = -1;
    // The gizmo
    GizmoMode mGizmo = GizmoMode::Translate;
    bool mLocal = false;
    Handle mHover = Handle::None, mDrag = Handle::None;
    std::vector<std::pair<Address, Pose>> mDragStart;
    glm::vec3 mDragPivot{0.f}, mDragAxis{0.f}, mDragHit0{0.f};
    glm::vec2 mDragMouse0{0.f};
    float mDragT0 = 0.f;
    glm::mat3 mDragAxes{1.f};
    // Brushes
    Tool mTool = Tool::Select;
    BrushSettings mBrush;
    uint32_t mLayerChoice = 0;
    std::unique_ptr<BrushStroke> mStroke;
    glm::vec3 mBrushAt{0.f};
    bool mBrushOnGround = false;
    glm::vec2 mLastDab{0.f};
    struct StrokeStats {
        int frames = 0, dabs = 0;
        size_t added = 0;
        double seconds = 0.0, worstMs = 0.0, start = 0.0;
    } mStrokeStats;
    // The timeline
    Playback mPlay;
    double mPlayExact = 0.0;            // the unquantised playhead while playing
    std::set<KeyRef> mKeySel;
    bool mCurveView = false, mTracksAll = false, mTimelineHovered = false;
    int mTlDrag = 0;                    // 1 keys, 2 box, 3 scrub, 4 a key's value, 5 a tangent (in), 6 (out)
    ImVec2 mTlPress{0, 0};
    Timeline mTlStart;                  // the timeline when the drag began
    std::vector<KeyRef> mTlDragKeys;
    KeyRef mTlCurveKey;
    int mCurveTrack = -1;               // the track the curve view shows
    int mTlScroll = 0;                  // the first track row shown
    TimeView mTlView;                   // the ruler's visible range (empty: the whole duration)
    ImVec4 mTimelineKeyArea{0, 0, 0, 0};  // x, y (the first row's top), width of the key area (scripts)
    int mPlayFrames = 0;                // frames shown while playing (the status bar's fps)
    double mPlayClock = 0.0;
    // Overlays over the rocks: 0 none, 1 the spread of the curve's track, 2 repetition
    int mOverlay = 0;
    std::vector<Address> mVisible;
    uint64_t mVisibleRevision = 0;
    ViewCamera mVisibleCam;
    std::map<std::string, size_t> mRemembered;  // scripts: remember-count
    float mRememberedFigure = 0.f;               // scripts: repetition
    // Presets
    std::unique_ptr<World> mPreviewWorld;
    std::unique_ptr<Renderer> mPreviewRenderer;
    bool mPreviewFailed = false;
    struct Thumb {
        std::string key;
        std::unique_ptr<RenderTarget> target;
    };
    std::map<std::string, Thumb> mThumbs;
    std::unique_ptr<RenderTarget> mPreviewTarget;
    std::string mPreviewKey;
    float mPreviewYaw = 0.7f, mPreviewPitch = 0.32f, mPreviewCoverage = -1.f;  // -1: the preset's own
    bool mSweep = false;
    double mSweepStart = 0.0;
    std::string mPresetNameEdit;
    std::vector<Address> mPresetTargets;
    std::map<std::string, std::pair<uint64_t, bool>> mUnsaved;  // name -> (revision, unsaved)  // what was selected before a preset was picked
    int mPresetRenaming = 0;
    bool mPresetNameFocus = false;  // 1 rename, 2 duplicate (the name field is open)
    std::map<std::string, std::unique_ptr<UiImage>> mTexThumbs;  // by path ("" value: failed)
    int mLeftTab = 0, mLeftTabRequest = -1, mBottomTabRequest = -1;
    // Repetition
    RepetitionReport mRepetition;
    uint32_t mRepetitionLayer = 0;
    uint64_t mRepetitionRevision = 0;
    // Panels and modals
    std::string mFilter;
    uint32_t mRenaming = 0;
    std::string mRenameText;
    bool mRenameFocus = false;
    FileBrowser mBrowser;
    int mBrowserPurpose = 0;  // 1 open, 2 save as, 3 screenshot, 4 a path property
    Edit mPathEdit;           // purpose 4: the edit to make with the chosen file (its value replaced)
    void addRock();           // a hand-placed rock where the view's centre meets the ground
    int mPendingAction = 0;   // 1 quit, 2 open mPendingPath, 3 new
    std::string mPendingPath;
    bool mAskUnsaved = false, mOfferRecovery = false, mShowPrefs = false, mShowShot = false;
    int mShotW = 1920, mShotH = 1080, mShotSamples = 4;
    std::string mShotPath;
    std::vector<std::pair<std::string, bool>> mMessages;  // text, error
    std::string mStatus;
    double mStatusUntil = 0.0;
    int mBottomTab = 0;
    // Scripted input, written over ImGui's IO each frame
    struct Injected {
        bool active = false;
        ImVec2 mouse{-1, -1};
        bool buttons[3] = {false, false, false};
        bool ctrl = false, shift = false, alt = false;
        std::set<int> keys;
        float wheel = 0.f;
    } mIn;
    std::vector<std::pair<std::string, std::string>> mSnapshots;  // name, serialized document
    bool mRecoveryOffered = false;   // the last open found a recovery file
    bool mRealTimeScript = false;    // `measure`: the script's clock follows the wall clock
    std::string mWindowShot;         // read the window back after this frame's UI
    ImVec4 mShotCrop{0, 0, 0, 0};    // x, y, w, h of a panel (0: the whole window)
    std::vector<std::pair<std::string, ImVec4>> mPanels;  // name, rect (this frame's layout)
    // Key presses since the last frame, with their modifiers, from the window's key listener:
    // Dear ImGui 1.86 misses a press released within the same frame (a quick tap, xdotool).
    struct KeyPress {
        int key, mods;
    };
    std::vector<KeyPress> mKeyPresses;
};

}  // namespace scree::editor
