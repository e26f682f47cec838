// The viewport's camera and its navigation, driven by the keymap's NavBindings (editor/core/
// Keymap.h); the two presets (chosen in the preferences) are:
//   Unreal:  right mouse drag looks around, with W A S D (Q E down/up) to fly, the wheel changes the
//            fly speed while the right button is held (else it dollies); Alt + left drag orbits;
//            middle drag pans.
//   Blender: middle drag orbits, Shift + middle drag pans, the wheel zooms toward the pivot,
//            Ctrl + middle drag zooms.
// The camera orbits a pivot (yaw, pitch, distance); flying moves the pivot with the eye.
#pragma once
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <glm/mat4x4.hpp>

#include "Keymap.h"
#include "Prefs.h"
#include "scene/Scene.h"

namespace scree::editor {

struct ViewCamera {
    glm::vec3 pivot{0.f};
    float yaw = 0.f;      // degrees about +Y; 0 looks along -Z
    float pitch = -20.f;  // degrees; negative looks down
    float distance = 20.f;
    float fov = 45.f, nearPlane = 0.1f, farPlane = 500.f;
    float flySpeed = 8.f;  // m/s

    glm::vec3 forward() const;  // unit, from the eye toward the pivot
    glm::vec3 right() const;
    glm::vec3 up() const;
    glm::vec3 eye() const { return pivot - forward() * distance; }
    Camera toCamera(const std::string& name = "view") const;
    static ViewCamera fromCamera(const Camera& c);

    void orbit(float dxPixels, float dyPixels);     // about the pivot
    void look(float dxPixels, float dyPixels);      // about the eye (the pivot moves)
    void pan(float dxPixels, float dyPixels, float viewportHeight);
    void dolly(float steps);                        // toward the pivot; positive: closer
    void fly(glm::vec3 localMove, float seconds);   // x right, y up, z forward, in units of flySpeed
    void frame(glm::vec3 center, float radius);     // the sphere fills the view
    bool operator==(const ViewCamera& o) const {
        return pivot == o.pivot && yaw == o.yaw && pitch == o.pitch && distance == o.distance && fov == o.fov && nearPlane == o.nearPlane &&
               farPlane == o.farPlane && flySpeed == o.flySpeed;
    }

    // The camera it was made from, returned exactly by toCamera() until the view moves (yaw and
    // pitch do not give its position back to the last bit: a screenshot from a scene camera is
    // that camera's picture).
    struct Source {
        Camera camera;
        glm::vec3 pivot{0.f};
        float yaw = 0.f, pitch = 0.f, distance = 0.f, fov = 0.f;
        bool valid = false;
    } source;
};

// One frame's input over the viewport (from ImGui's IO, or a script's).
struct NavInput {
    glm::vec2 mouseDelta{0.f};
    float wheel = 0.f;
    bool left = false, middle = false, right = false;
    bool shift = false, ctrl = false, alt = false;
    bool forward = false, back = false, leftKey = false, rightKey = false, down = false, up = false;  // W S A D Q E
    bool hovered = false;      // the mouse is over the viewport (wheel, button presses)
    bool dragging = false;     // a drag began over the viewport and is going on
    float dt = 1.f / 60.f;
    float viewportHeight = 540.f;
};

// Moves the camera as the bindings say; true when it moved. Sets *captured when the input is the
// camera's (the viewport must not also treat it as a click or a box select). A held chord wins
// over one that needs fewer modifiers (Shift+MMB pans before MMB orbits).
bool navigate(ViewCamera& cam, const NavBindings& nav, const NavInput& in, bool* captured = nullptr);
bool navigate(ViewCamera& cam, Navigation preset, const NavInput& in, bool* captured = nullptr);  // the preset's bindings
// Whether a press of mouse button `button` (0 left, 1 right, 2 middle) with modifiers `mods`
// starts one of the bindings' drags.
bool startsNavigation(const NavBindings& nav, int button, int mods);

// The view's projection for a viewport of `size` pixels (y down), and back.
glm::mat4 viewProjection(const ViewCamera& cam, glm::vec2 size);
glm::vec2 projectToView(const glm::mat4& viewProj, glm::vec2 size, glm::vec3 p, bool* inFront = nullptr);
void viewRay(const glm::mat4& viewProj, glm::vec2 size, glm::vec2 pixel, glm::vec3& origin, glm::vec3& direction);

}  // namespace scree::editor
