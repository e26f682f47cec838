// Rasterises a mesh into its UV layout: for every texel covered by a triangle, the interpolated
// surface position, normal and tangent frame. Texture bakers (cavity, procedural maps) evaluate
// the surface through it. Uncovered texels are then filled from their neighbours (dilation) so
// filtering across chart borders does not pick up background.
//
//   UvRaster r = rasterizeUv(rock, 512, 512);
//   if (r.covered[i]) { glm::vec3 p = r.position[i]; ... }
#pragma once
#include <cstdint>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <vector>

#include "asset/Image.h"
#include "asset/Mesh.h"

namespace scree {

struct UvRaster {
    int width = 0, height = 0;
    std::vector<uint8_t> covered;  // 1 where a triangle covers the texel centre
    std::vector<glm::vec3> position, normal;
    std::vector<glm::vec4> tangent;
    size_t index(int x, int y) const { return size_t(y) * size_t(width) + size_t(x); }
};

// Image row 0 is the top: texel (x, y) has uv = ((x+0.5)/w, 1 - (y+0.5)/h) (OpenGL's v up).
UvRaster rasterizeUv(const TriMesh& mesh, int width, int height);

// Fills texels not marked in `covered` with the average of covered neighbours, `passes` times.
void dilate(Image& img, const std::vector<uint8_t>& covered, int passes);

}  // namespace scree
