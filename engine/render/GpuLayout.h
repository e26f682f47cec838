// Internal to render/: what the GPU buffers hold, mirroring shaders/common.glsl.
#pragma once
#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include "render/Renderer.h"

namespace scree::gpu {

struct Frame {
    glm::mat4 view, proj, viewProj;
    glm::vec4 cameraPos, sunDirection, sunColor, skyColor, groundColor;
    glm::ivec4 options;  // x debug view, y sun shadows on, z instance capacity (rows), w unused
    glm::mat4 shadowViewProj;
    glm::vec4 shadowParams;
    glm::mat4 shelterViewProj[kMaxShelterMaps];
    glm::vec4 shelterParams[kMaxShelterMaps];
};
static_assert(sizeof(Frame) == 4 * 64 + 7 * 16 + kMaxShelterMaps * (64 + 16));

// The instance columns (shaders/common.glsl): the model matrix (4 vec4 a row), the normal matrix
// (3 vec4 a row), then one vec4 a row per group.
enum Group : int {
    kCoverage, kDirection, kShadowColor, kRimLight, kRimLightDeposit, kGloss, kDepositXform, kDepositOffset, kDepositColor,
    kPackedColor, kShelter, kGroupCount
};
constexpr int kModelVec4 = 4, kNormalVec4 = 3;
constexpr int kVec4PerRow = kModelVec4 + kNormalVec4 + kGroupCount;  // 18: 288 bytes a row
// Where a column starts, in vec4 units, for a buffer of `capacity` rows.
inline size_t modelBase() { return 0; }
inline size_t normalBase(size_t capacity) { return size_t(kModelVec4) * capacity; }
inline size_t groupBase(int g, size_t capacity) { return size_t(kModelVec4 + kNormalVec4 + g) * capacity; }

}  // namespace scree::gpu
