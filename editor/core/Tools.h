// The editing commands over rocks, as edits (so each is one undo step): poses (move, rotate,
// scale), delete, duplicate, snap to the ground; the terrain ray cast the gizmo's "along the
// ground" drag uses; the bounds that F and Home frame. A scattered rock that is changed gets an
// override record by id (its layer's regeneration keeps it); deleting one marks it deleted.
#pragma once
#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/Result.h"
#include "scene/Edit.h"
#include "world/World.h"

namespace scree::editor {

struct Pose {
    glm::vec3 position{0.f};  // world
    glm::quat rotation{1.f, 0.f, 0.f, 0.f};
    glm::vec3 scale{1.f};
    bool operator==(const Pose&) const = default;
};

// A rock's pose as drawn (hand-placed: its fields, the terrain anchor resolved; scattered: the
// layer's placement with its override). Fails for addresses that are not drawn rocks.
Result<Pose> poseOf(const World& w, const Address& rock);
// The edits that give each rock its pose: for a hand-placed rock its position (kept above the
// ground for a terrain anchor), rotation and scale; for a scattered rock its override's. The
// fields that change are set, and those in `always` whether they change or not (a gizmo drag
// sets the same fields every frame, so the frames merge into one undo step).
namespace posefield {
constexpr unsigned kPosition = 1, kRotation = 2, kScale = 4;
}
Edit setPoses(const World& w, const std::vector<std::pair<Address, Pose>>& poses, const std::string& label, unsigned always = 0);

Edit deleteRocks(const World& w, const std::vector<Address>& rocks);
// Copies of the rocks as new hand-placed rocks (a scattered rock's copy keeps its pose and
// deposit), offset by `offset`; `created` receives their addresses.
Edit duplicateRocks(const World& w, const std::vector<Address>& rocks, glm::vec3 offset, std::vector<Address>* created);
// Each rock lowered or raised until its lowest point touches the terrain.
Edit snapToGround(const World& w, const std::vector<Address>& rocks);
// The height of a rock's origin above its lowest point, for a rotation and scale, with the mesh of
// scene asset `asset`.
float restHeight(const World& w, const glm::quat& rotation, const glm::vec3& scale, size_t asset = 0);
// The scene asset a rock (a placed or scattered instance's address) draws; 0 when it has none.
size_t assetOfRock(const World& w, const Address& rock);

// Degrees about X, then Y, then Z (the scene's convention: R = Rz * Ry * Rx).
glm::vec3 eulerDegrees(const glm::quat& q);
glm::quat fromEulerDegrees(const glm::vec3& degrees);

// The first hit of a ray with the terrain (ray marching with a bisection); nullopt when it misses.
std::optional<glm::vec3> raycastTerrain(const Heightfield& terrain, glm::vec3 origin, glm::vec3 direction, float maxDistance = 2000.f);

struct Bounds {
    glm::vec3 center{0.f};
    float radius = 0.f;
    bool valid = false;
};
Bounds boundsOf(const World& w, const std::vector<Address>& objects);  // rocks (their spheres), a layer, the terrain
// A camera that frames `b` from a direction (yaw about +Y from +Z, pitch above the horizon, in
// radians) with a little room: the preset and asset thumbnails.
Camera framingCamera(Bounds b, float yaw, float pitch, float room = 1.08f, float fov = 30.f);
Bounds worldBounds(const World& w);                                   // the terrain and every rock

}  // namespace scree::editor
