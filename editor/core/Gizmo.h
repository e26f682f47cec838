// The transform gizmo's geometry and drags, without a window (the viewport draws it with ImGui's
// draw lists, editor/app/ViewportPanel.cpp): where its handles are in the view, which handle the
// mouse is over, and the poses a drag gives the rocks — along an axis or in a plane, along the
// ground (the rocks follow the terrain under the mouse and keep their height above it), about an
// axis, or a scale per axis or uniform; Ctrl snaps (half metres, 15 degrees, tenths).
//
//   const GizmoView v = GizmoView::of(camera, viewportSize, uiScale);
//   const GizmoFrame f = gizmoFrame(world, rocks, local, v);
//   if (Handle h = hitGizmo(GizmoMode::Translate, f, v, mouse); h != Handle::None) {
//       GizmoDrag drag(h, mouse, world, rocks, f, v);
//       Edit e = drag.update(mouse + glm::vec2(40, 0), false, world, v);   // "Move rock"
//   }
#pragma once
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <string_view>
#include <utility>
#include <vector>

#include "CameraNav.h"
#include "Session.h"
#include "Tools.h"

namespace scree::editor {

enum class Handle { None, X, Y, Z, XY, XZ, YZ, Ground, RX, RY, RZ, SX, SY, SZ, SUniform };
// A handle by its script name (x y z xy xz yz ground rx ry rz sx sy sz s); None when unknown.
Handle handleNamed(std::string_view name);
int axisOf(Handle h);  // 0, 1, 2 for the axis (or the plane's normal); -1 for the others

// How the viewport shows the world: what the gizmo's hit tests and drags project with.
struct GizmoView {
    glm::mat4 viewProj{1.f};
    glm::vec2 size{1.f};
    glm::vec3 eye{0.f};
    float fov = 45.f;      // vertical degrees
    float uiScale = 1.f;   // handles keep their size in points
    static GizmoView of(const ViewCamera& cam, glm::vec2 size, float uiScale);
    glm::vec2 project(glm::vec3 p, bool* inFront = nullptr) const { return projectToView(viewProj, size, p, inFront); }
    void ray(glm::vec2 pixel, glm::vec3& origin, glm::vec3& dir) const { viewRay(viewProj, size, pixel, origin, dir); }
};

// Where the gizmo is: the rocks' mean position, the world's axes or the first rock's, and the
// world length of a handle (95 points on screen).
struct GizmoFrame {
    glm::vec3 pivot{0.f};
    glm::mat3 axes{1.f};
    float length = 1.f;
    bool valid = false;  // there are rocks
};
GizmoFrame gizmoFrame(const World& w, const std::vector<Address>& rocks, bool local, const GizmoView& v);
Handle hitGizmo(GizmoMode mode, const GizmoFrame& f, const GizmoView& v, glm::vec2 mouse);
glm::vec2 handlePoint(Handle h, const GizmoFrame& f, const GizmoView& v);  // where a script grabs it

class GizmoDrag {
public:
    GizmoDrag(Handle h, glm::vec2 mouse, const World& w, const std::vector<Address>& rocks, const GizmoFrame& f, const GizmoView& v);
    // The edit that gives the rocks their poses for the mouse at `mouse` (from where the drag
    // began: every frame's edit sets the same fields, so a drag merges into one undo step). An
    // empty batch while the poses are still the ones the drag began with (a click without a move).
    Edit update(glm::vec2 mouse, bool snap, const World& w, const GizmoView& v);
    Handle handle() const { return mHandle; }
    const GizmoFrame& frame() const { return mFrame; }  // the pivot and axes as the drag began
    // The last update gave the poses the drag began with (let go where it was grabbed: no step).
    bool atStart() const { return mAtStart; }
    bool applied() const { return mApplied; }  // some frame's edit moved the rocks

private:
    Handle mHandle;
    GizmoFrame mFrame;
    std::vector<std::pair<Address, Pose>> mStart;
    glm::vec3 mAxis{0.f}, mHit0{0.f};
    glm::vec2 mMouse0{0.f};
    float mT0 = 0.f;
    bool mApplied = false;  // an edit has moved the rocks
    bool mAtStart = true;
};

}  // namespace scree::editor
