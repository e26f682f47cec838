// Wavefront OBJ import into a PolyMesh cage (triangles, quads and n-gons; UVs and normals
// optional). Parsing is done by tinyobjloader, behind a validating pre-pass of our own: the
// library converts numbers with atoi/custom code that has undefined behaviour on huge values, so
// every numeric token is checked first and a bad file is refused with its line number.
//
//   Result<PolyMesh> cage = importObj("content/meshes/rock.obj");
#pragma once
#include <string>

#include "asset/Mesh.h"
#include "core/Result.h"

namespace scree {

constexpr size_t kMaxObjFileBytes = 256u << 20;  // 256 MiB
constexpr size_t kMaxObjLineBytes = 64u << 10;   // 64 KiB: no real OBJ line is longer
constexpr int kMaxObjFaceVertices = 64;          // an n-gon with more is almost surely corrupt

Result<PolyMesh> importObj(const std::string& path);
// `name` is used in messages only.
Result<PolyMesh> parseObj(const std::string& text, const std::string& name);

}  // namespace scree
