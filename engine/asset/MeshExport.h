// Writing a smoothed mesh for other tools: Wavefront OBJ (v/vt/vn per corner) or glTF 2.0 (.gltf
// with its buffer embedded, or .glb) through tinygltf, with positions, normals, tangents and
// texture coordinates (v flipped back to glTF's top-left origin). Atomic, as every write.
//
//   Status s = writeMesh(smoothed, "rock_smooth.glb", "rock");
#pragma once
#include <string>

#include "asset/Mesh.h"
#include "core/Result.h"

namespace scree {

Status writeMesh(const TriMesh& mesh, const std::string& path, const std::string& name);

}  // namespace scree
