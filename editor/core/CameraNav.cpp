#include "CameraNav.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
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

bool navigate(ViewCamera& cam, Navigation preset, const NavInput& in, bool* captured) {
    const ViewCamera before = cam;
    bool capture = false;
    const glm::vec2 d = in.mouseDelta;
    if (preset == Navigation::Unreal) {
        if (in.right && in.dragging) {
            capture = true;
            cam.look(d.x, d.y);
            glm::vec3 m(float(in.rightKey) - float(in.leftKey), float(in.up) - float(in.down), float(in.forward) - float(in.back));
            if (glm::length(m) > 0.f) cam.fly(m * (in.shift ? 3.f : 1.f), in.dt);
            if (in.wheel != 0.f) cam.flySpeed = std::clamp(cam.flySpeed * std::pow(1.25f, in.wheel), 0.5f, 400.f);
        } else if (in.alt && in.left && in.dragging) {
            capture = true;
            cam.orbit(d.x, d.y);
        } else if (in.middle && in.dragging) {
            capture = true;
            cam.pan(d.x, d.y, in.viewportHeight);
        } else if (in.hovered && in.wheel != 0.f) {
            cam.dolly(in.wheel);
        }
    } else {
        if (in.middle && in.dragging) {
            capture = true;
            if (in.shift) cam.pan(d.x, d.y, in.viewportHeight);
            else if (in.ctrl) cam.dolly(-d.y * 0.05f);
            else cam.orbit(d.x, d.y);
        } else if (in.hovered && in.wheel != 0.f) {
            cam.dolly(in.wheel);
        }
    }
    if (captured) *captured = capture;
    return !(cam == before);
}

}  // namespace scree::editor
