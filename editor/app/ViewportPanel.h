// The viewport: the engine's picture of the world from the session's camera (progressive: a
// quick picture while the view moves, the refined one 0.1 s after it stops), navigation by the
// keymap's bindings, picking and box selection, the selection's outlines, the gizmo (its maths in
// editor/core/Gizmo.h), the brushes, the toolbar, and the colours over the rocks (a spread, the
// repetition view). It owns its render targets and its interaction state.
#pragma once
#include <imgui.h>
#include <memory>
#include <optional>
#include <vector>

#include "../core/Brush.h"
#include "../core/Gizmo.h"
#include "../core/Repetition.h"
#include "Ui.h"
#include "render/RenderTarget.h"

namespace scree::editor {

// A layer's repetition figure, measured again only when the document changes (the inspector's
// section and the viewport's colours share it).
class RepetitionCache {
public:
    const RepetitionReport& get(const Session& s, uint32_t layer);
    void invalidate() { mRevision = 0; }

private:
    RepetitionReport mReport;
    uint32_t mLayer = 0;
    uint64_t mRevision = 0;
};

class ViewportPanel {
public:
    explicit ViewportPanel(Ui& ui, RepetitionCache& repetition) : mUi(ui), mRepetition(repetition) {}
    void draw();           // inside the viewport's window
    void reset();          // a new document: no stroke, no drag, the picture drawn again

    // For the status bar, measurements and scripts.
    glm::vec2 position() const { return mPos; }
    glm::vec2 size() const { return mSize; }
    bool hovered() const { return mHovered; }
    bool refined() const { return mRefined; }
    bool busy() const { return mDrag.has_value() || mStroke != nullptr; }
    const FrameStats& frameStats() const { return mStats; }
    const RenderTarget* shown() const { return mShown; }
    bool quickShown() const { return mLowShown; }
    double renderMs() const { return mRenderMs; }
    long renders() const { return mRenders; }
    bool dabApplied() const { return mDabApplied; }
    void clearDabApplied() { mDabApplied = false; }
    struct StrokeStats {
        int frames = 0, dabs = 0;
        size_t added = 0;
        double seconds = 0.0, worstMs = 0.0, start = 0.0;
    };
    const StrokeStats& strokeStats() const { return mStrokeStats; }
    GizmoView gizmoView() const;
    glm::vec2 project(glm::vec3 p, bool* inFront = nullptr) const;  // viewport pixels
    // The inspector's brush options (while a brush is on).
    void brushOptions();

private:
    void render();
    void input();
    void selectAt(glm::vec2 mouse);
    void drawHighlights(ImDrawList* dl);
    void drawGizmo(ImDrawList* dl);
    void drawToolbar();
    void drawInfo(ImDrawList* dl);
    void probe();
    std::vector<ImVec2> rockOutline(const glm::mat4& model, size_t row) const;  // a rock's silhouette hull, window pixels
    // [Brushes]
    bool groundUnder(glm::vec2 mouse, glm::vec3& at) const;
    void brushInput(glm::vec2 mouse);
    void endStroke();
    void drawBrushCursor(ImDrawList* dl);
    // [Overlay]
    void drawRockOverlay(ImDrawList* dl);
    const std::vector<Address>& visibleRocks();

    Ui& mUi;
    RepetitionCache& mRepetition;
    std::unique_ptr<RenderTarget> mFull, mLow;
    RenderTarget* mShown = nullptr;
    glm::vec2 mPos{0.f}, mSize{0.f}, mMouse{0.f}, mPressAt{0.f}, mLastSize{0.f};
    bool mHovered = false, mRefined = false, mLowShown = false;
    bool mPressing = false, mBoxing = false, mNavigating = false;
    uint64_t mSeenRevision = 0, mHiddenRevision = ~0ull;
    ViewCamera mLastCamera;
    double mRenderMs = 0.0;
    long mRenders = 0;
    FrameStats mStats;
    int mOutlinesDrawn = 0;
    int mRendered = 0;  // this frame: 0 no picture drawn, 1 the quick one, 2 the full one
    bool mGizmoDrawn = false;
    // The gizmo
    Handle mHover = Handle::None;
    std::optional<GizmoDrag> mDrag;
    // Brushes
    std::unique_ptr<BrushStroke> mStroke;
    glm::vec3 mBrushAt{0.f};
    bool mBrushOnGround = false;
    glm::vec2 mLastDab{0.f};
    StrokeStats mStrokeStats;
    bool mDabApplied = false;
    // The rocks with a pixel in the view (an id pass, cached while the view and document stay)
    std::vector<Address> mVisible;
    uint64_t mVisibleRevision = 0;
    ViewCamera mVisibleCamera;
};

}  // namespace scree::editor
