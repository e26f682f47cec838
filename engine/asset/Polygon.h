// Polygons of a cage: their plane (Newell's method), whether OpenSubdiv can take them as they are
// (convex seen along their normal), and ear-clipping triangulation for the others (concave polygons,
// very large n-gons).
//
//   std::vector<glm::vec3> pts = ...;          // one face's corners, counter-clockwise
//   if (!keepAsNgon(pts)) tris = triangulatePolygon(pts);   // index triples into pts
#pragma once
#include <array>
#include <glm/vec3.hpp>
#include <vector>

namespace scree {

// Faces with more corners are triangulated even when convex: a Catmull-Clark n-gon becomes n quads
// around one extraordinary vertex of valence n, and past a few dozen its limit patches degrade.
constexpr int kMaxKeptNgonVertices = 16;

// The polygon's area-weighted normal (Newell); its length is twice the area for a planar polygon.
glm::vec3 newellNormal(const std::vector<glm::vec3>& pts);

// True when the polygon, seen along its Newell normal, is strictly convex, so OpenSubdiv's quads
// around its centroid stay inside it. A warped (non-planar) polygon that is convex seen so is
// fine for Catmull-Clark and counts as convex.
bool isConvexPolygon(const std::vector<glm::vec3>& pts);

// True for a triangle, or a convex polygon of at most kMaxKeptNgonVertices corners.
bool keepAsNgon(const std::vector<glm::vec3>& pts);

// Ear clipping in the polygon's plane: n-2 triangles (indices into pts), each counter-clockwise
// about the polygon's normal. A simple polygon is covered exactly (no gap, no overlap); a
// self-intersecting one still gives n-2 triangles (the ears found, then a fan of what is left) and
// `selfIntersecting` is set.
std::vector<std::array<int, 3>> triangulatePolygon(const std::vector<glm::vec3>& pts, bool* selfIntersecting = nullptr);

}  // namespace scree
