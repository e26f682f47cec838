// A rock's LOD chain below its subdivision levels, and the geometric error of every level.
//
// The subdivision levels (L, L-1 and the cage's limit surface) keep the rock's shape to the pixel
// up close; far away a rock is a few pixels and its cage's hundreds of triangles are all cost (a
// CPU rasterizer shades vertices on one thread). simplifiedLods() collapses the finest level with
// meshoptimizer (quadric edge collapse that keeps UV seams) into levels of half the triangles each,
// down to `minTriangles`; each keeps the original vertices it uses (limit positions, normals,
// tangents, UVs), so a simplified level shades as the surface it came from.
//
// lodErrors() gives each level's error in the mesh's units: the largest distance from a sample of
// the finest level's vertices to the level's triangles (0 for the finest). The renderer picks per
// instance the coarsest level whose error, scaled and projected, stays under a pixel budget.
//
//   std::vector<TriMesh> more = simplifiedLods(lods.front(), lods.back().triangleCount(), 16);
//   std::vector<float> err = lodErrors(lods);   // err[0] == 0, non-decreasing
#pragma once
#include <cstddef>
#include <vector>

#include "asset/Mesh.h"

namespace scree {

// Levels of about half of `fromTriangles`, a quarter, ... simplified from `finest`, while a level
// has at least `minTriangles` and the simplifier still removes a fifth of the triangles; compact
// vertex buffers in vertex-cache order.
std::vector<TriMesh> simplifiedLods(const TriMesh& finest, size_t fromTriangles, size_t minTriangles);

// Per level: the one-sided distance from up to `samples` vertices of levels[0] (evenly spread
// over its vertex list) to the level's surface, made non-decreasing along the chain.
std::vector<float> lodErrors(const std::vector<TriMesh>& levels, size_t samples = 1024);

}  // namespace scree
