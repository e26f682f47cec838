#include "CameraNav.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/trigonometric.hpp>

namespace scree::editor {

namespace {
constexpr float kDegreesPerPixel = 0.3f;
}

glm::vec3 ViewCamera::forward() const {
    const float y = glm::radians(yaw), p = glm::radians(pitch);
    return glm::vec3(-std::sin(y) * std::cos(p), std::sin(p), -std::cos(y) * std::cos(p));
}
glm::vec3 ViewCamera::right() const {
    const float y = glm::radians(yaw);
    return glm::vec3(std::cos(y), 0.f, -std::sin(y));
}
glm::vec3 ViewCamera::up() const { return glm::cross(right(), forward()); }

Camera ViewCamera::toCamera(const std::string& name) const {
    if (source.valid && source.pivot == pivot && source.yaw == yaw && source.pitch == pitch && source.distance == distance && source.fov == fov) {
        Camera c = source.camera;
        c.name = name;
        return c;
    }
    Camera c;
    c.name = name;
    c.position = eye();
    c.target = pivot;
    c.fov = fov;
    c.nearPlane = nearPlane;
    c.farPlane = farPlane;
    return c;
}

ViewCamera ViewCamera::fromCamera(const Camera& c) {
    ViewCamera v;
    glm::vec3 d = c.target - c.position;
    float len = glm::length(d);
    if (!(len > 1e-4f)) d = glm::vec3(0, 0, -1), len = 10.f;
    d /= len;
    v.pivot = c.target;
    v.distance = len;
    v.pitch = glm::degrees(std::asin(std::clamp(d.y, -1.f, 1.f)));
    v.yaw = glm::degrees(std::atan2(-d.x, -d.z));
    v.fov = c.fov;
    v.nearPlane = c.nearPlane;
    v.farPlane = c.farPlane;
    v.source = {c, v.pivot, v.yaw, v.pitch, v.distance, v.fov, true};
    return v;
}

void ViewCamera::orbit(float dx, float dy) {
    yaw -= dx * kDegreesPerPixel;
    pitch = std::clamp(pitch - dy * kDegreesPerPixel, -89.f, 89.f);
    yaw = std::fmod(yaw, 360.f);
}

void ViewCamera::look(float dx, float dy) {
    const glm::vec3 e = eye();
    orbit(dx, dy);
    pivot = e + forward() * distance;
}

void ViewCamera::pan(float dx, float dy, float viewportHeight) {
    // One pixel moves the pivot by the size of a pixel at the pivot's distance.
    const float metresPerPixel = 2.f * distance * std::tan(glm::radians(fov) * 0.5f) / std::max(viewportHeight, 1.f);
    pivot += (-dx * right() + dy * up()) * metresPerPixel;
}

void ViewCamera::dolly(float steps) {
    distance = std::clamp(distance * std::pow(0.85f, steps), 0.2f, farPlane * 0.9f);
}

void ViewCamera::fly(glm::vec3 m, float seconds) {
    const glm::vec3 move = (m.x * right() + m.y * glm::vec3(0, 1, 0) + m.z * forward()) * flySpeed * seconds;
    pivot += move;
}

void ViewCamera::frame(glm::vec3 center, float radius) {
    radius = std::max(radius, 0.25f);
    pivot = center;
    distance = std::min(radius / std::sin(glm::radians(fov) * 0.5f) * 1.1f, farPlane * 0.8f);
}

namespace {
bool held(const KeyChord& c, const NavInput& in) {
    if (!c.mouse()) return false;
    const bool button = c.button() == 0 ? in.left : c.button() == 1 ? in.right : in.middle;
    const int mods = (in.shift ? mods::Shift : 0) | (in.ctrl ? mods::Ctrl : 0) | (in.alt ? mods::Alt : 0);
    return button && (c.mods & mods) == c.mods;
}
int modCount(const KeyChord& c) { return __builtin_popcount(unsigned(c.mods)); }
bool keyDown(const KeyChord& c, const NavInput& in, int i) {
    if (!c.valid()) return false;
    const bool down[6] = {in.forward, in.back, in.leftKey, in.rightKey, in.down, in.up};
    return down[i];
}
}  // namespace

bool navigate(ViewCamera& cam, const NavBindings& nav, const NavInput& in, bool* captured) {
    const ViewCamera before = cam;
    bool capture = false;
    const glm::vec2 d = in.mouseDelta;
    // The held chord that asks for the most modifiers wins; then look, zoom, pan, orbit.
    enum Act { None, Look, Zoom, Pan, Orbit } act = None;
    int best = -1;
    const std::pair<Act, const KeyChord*> chords[] = {{Look, &nav.look}, {Zoom, &nav.zoom}, {Pan, &nav.pan}, {Orbit, &nav.orbit}};
    if (in.dragging)
        for (const auto& [a, c] : chords)
            if (held(*c, in) && modCount(*c) > best) act = a, best = modCount(*c);
    switch (act) {
        case Look: {
            capture = true;
            cam.look(d.x, d.y);
            // The fly keys (NavInput's W S A D Q E slots, as the keymap binds them).
            glm::vec3 m(float(keyDown(nav.fly[3], in, 3)) - float(keyDown(nav.fly[2], in, 2)), float(keyDown(nav.fly[5], in, 5)) - float(keyDown(nav.fly[4], in, 4)),
                        float(keyDown(nav.fly[0], in, 0)) - float(keyDown(nav.fly[1], in, 1)));
            if (glm::length(m) > 0.f) cam.fly(m * (in.shift ? 3.f : 1.f), in.dt);
            if (in.wheel != 0.f) {
                if (nav.wheelSetsFlySpeed) cam.flySpeed = std::clamp(cam.flySpeed * std::pow(1.25f, in.wheel), 0.5f, 400.f);
                else cam.dolly(in.wheel);
            }
            break;
        }
        case Zoom:
            capture = true;
            cam.dolly(-d.y * 0.05f);
            break;
        case Pan:
            capture = true;
            cam.pan(d.x, d.y, in.viewportHeight);
            break;
        case Orbit:
            capture = true;
            cam.orbit(d.x, d.y);
            break;
        case None:
            if (in.hovered && in.wheel != 0.f) cam.dolly(in.wheel);
            break;
    }
    if (captured) *captured = capture;
    return !(cam == before);
}

bool navigate(ViewCamera& cam, Navigation preset, const NavInput& in, bool* captured) {
    return navigate(cam, Keymap::navPreset(preset), in, captured);
}

bool startsNavigation(const NavBindings& nav, int button, int mods) {
    for (const KeyChord* c : {&nav.look, &nav.orbit, &nav.pan, &nav.zoom})
        if (c->mouse() && c->button() == button && (c->mods & mods) == c->mods) return true;
    return false;
}

glm::mat4 viewProjection(const ViewCamera& cam, glm::vec2 size) {
    const Camera c = cam.toCamera();
    const glm::mat4 view = glm::lookAt(c.position, c.target, glm::vec3(0, 1, 0));
    const float aspect = std::max(size.x, 1.f) / std::max(size.y, 1.f);
    return glm::perspective(glm::radians(c.fov), aspect, c.nearPlane, c.farPlane) * view;
}

glm::vec2 projectToView(const glm::mat4& viewProj, glm::vec2 size, glm::vec3 p, bool* inFront) {
    const glm::vec4 c = viewProj * glm::vec4(p, 1.f);
    if (inFront) *inFront = c.w > 1e-4f;
    const float w = std::max(c.w, 1e-4f);
    return glm::vec2((c.x / w * 0.5f + 0.5f) * size.x, (0.5f - c.y / w * 0.5f) * size.y);
}

void viewRay(const glm::mat4& viewProj, glm::vec2 size, glm::vec2 px, glm::vec3& origin, glm::vec3& dir) {
    const glm::mat4 inv = glm::inverse(viewProj);
    const float x = px.x / std::max(size.x, 1.f) * 2.f - 1.f, y = 1.f - px.y / std::max(size.y, 1.f) * 2.f;
    glm::vec4 a = inv * glm::vec4(x, y, -1.f, 1.f), b = inv * glm::vec4(x, y, 1.f, 1.f);
    origin = glm::vec3(a) / a.w;
    dir = glm::normalize(glm::vec3(b) / b.w - origin);
}

}  // namespace scree::editor
