// Internal to render/: the per-frame uniform block, mirroring shaders/common.glsl. The instance
// rows are render/InstanceLayout.h's (one declaration, the GLSL generated from it).
#pragma once
#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include "render/InstanceLayout.h"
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

}  // namespace scree::gpu
