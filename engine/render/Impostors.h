// Internal to render/: octahedral impostors (shaders/impostor.glsl has the layout and the trace);
// Impostors.cpp also holds the renderer's impostor programs and lazy bake (RendererState.h).
// Per asset an atlas of kImpostorGrid² frames of kImpostorFrame² texels, baked on the GPU from
// the asset's second-finest LOD the first time a frame draws one of its rocks as an impostor:
// mesh-space position, normal, tangent and UV per texel, 20 bytes (5.2 MB an asset). Nothing of
// the shading is baked, so the deposit shader shades impostor pixels with each instance's own
// coverage, direction, preset and timeline.
#pragma once
#include <vector>

#include <glm/vec4.hpp>

#include "core/Result.h"
#include "render/GlObjects.h"
#include "render/GpuResources.h"
#include "render/ShaderLibrary.h"

namespace scree::gpu {

constexpr int kImpostorGrid = 16;   // frames per side (256 directions, about 13 degrees apart)
constexpr int kImpostorFrame = 64;  // texels per frame side

struct Impostor {
    gl::Texture pos, frame, uv;  // units 13, 14, 15
    gl::Texture bounds;          // unit 16: per frame, the rectangle its rock covers (impostorFrameBounds)
    bool baked = false;
    float radius = 1.f;          // the asset's bounding radius (mesh units)
};

// Renders the frames from `mesh`'s index range (baseVertex, firstIndex, count). Leaves the
// framebuffer, viewport and program changed.
Status bakeImpostor(ShaderLibrary& shaders, const Mesh& mesh, GLint baseVertex, size_t firstIndex, GLsizei count, float radius,
                    Impostor& out);
// Per frame of an atlas whose position texels' alpha is `alpha` (size² floats, 0: empty), the
// rectangle of its non-empty texels grown by one texel, in the frame's coordinates (the mesh
// position / radius along the frame's right and up: -1..1): xmin, ymin, xmax, ymax, kImpostorGrid²
// of them row by row (an empty frame: xmin > xmax). impostor.vert fits the billboard to it.
std::vector<glm::vec4> impostorFrameBounds(const std::vector<float>& alpha, int grid, int frame);
// Binds the atlas (units 13-16) and sets the program's impostor uniforms (pixelsPerRadian: the
// view's, 0 for the depth maps: the trace's finest steps).
void bindImpostor(const Impostor& imp, GLuint program, const glm::vec4& raySource, float pixelsPerRadian);

}  // namespace scree::gpu
