// The timeline panel: the transport (commands timeline.*), the tracks of the selection (or of the
// whole scene) with their keys over a ruler that zooms and pans, a curve view of one track with
// its tangents, and a layer track's spread. Keys are dragged (snapped to frames; Shift: free),
// box-selected, deleted, given an interpolation (right click): every change is per-key edits
// (editor/core/TimelineEdit.h's timelineEdit), and a drag merges into one undo step. The selected
// keys are the session's (by track and key id: they survive edits and undo).
#pragma once
#include <imgui.h>
#include <vector>

#include "Ui.h"

namespace scree::editor {

class TimelinePanel {
public:
    explicit TimelinePanel(Ui& ui) : mUi(ui) {}
    void draw();
    void reset();  // a new document
    bool busy() const { return mDrag != Drag::None; }
    // Where the key rows are (scripts drag keys there): the key area's left, the first row's top,
    // its width; the rows' first shown index.
    ImVec4 keyArea() const { return mKeyArea; }
    int scroll() const { return mScroll; }
    void scrollTo(int row) { mScroll = row; }

private:
    enum class Drag { None, Keys, Box, Scrub, KeyValue, TangentIn, TangentOut };
    struct Geometry {
        ImVec2 origin, avail, mouse;
        float x0, x1, y0, y1, rulerH, rowH, rowsTop, keyR;
        float v0, v1, vspan, pxPerSec;
        bool zoomed, hovered;
        float X(float t) const { return x0 + ((t - v0) / vspan) * (x1 - x0); }
        float Xc(float t) const { return std::clamp(X(t), x0, x1); }
        bool inView(float t) const { const float x = X(t); return x >= x0 - 1.f && x <= x1 + 1.f; }
        float T(float x) const { return v0 + (x - x0) / std::max(x1 - x0, 1.f) * vspan; }
    };
    struct KeyHit {
        KeyRef ref;  // into the timeline as drawn
        ImVec2 at;
    };
    void transport();
    void spreadBar();
    void ruler(const Geometry& g, ImDrawList* dl);
    void wheel(const Geometry& g, const std::vector<size_t>& shown);
    void rows(const Geometry& g, ImDrawList* dl, const std::vector<size_t>& shown);
    void curves(const Geometry& g, ImDrawList* dl);  // TimelineCurves.cpp
    void interaction(const Geometry& g, ImDrawList* dl, const std::vector<size_t>& shown);
    void keyMenu();
    KeyId idOf(KeyRef r) const;
    int curveTrackIndex() const;

    Ui& mUi;
    Drag mDrag = Drag::None;
    ImVec2 mPress{0, 0};
    Timeline mStart;                  // the timeline when the drag began
    std::vector<KeyRef> mDragKeys;    // into mStart
    KeyRef mCurveKey;                 // into mStart: the curve view's dragged key
    int mScroll = 0;                  // the first track row shown
    ImVec4 mKeyArea{0, 0, 0, 0};
    std::vector<KeyHit> mHits;        // this frame's keys on screen
};

}  // namespace scree::editor
