// Wavefront OBJ import into a PolyMesh cage: faces of any size (up to kMaxObjFaceVertices), UVs
// and normals optional and per face, objects and groups (all merged, or one picked by name).
// Materials, vertex colours, smoothing groups, lines and points carry nothing a rock uses: they
// are ignored with a note. Only what is truly broken is refused, with its line number.
//
// The parser is our own, on top of a validating tokeniser: tinyobjloader (used before) caps a face
// at 255 corners (it stores the count in a byte), cannot say which group a face is in, and converts
// numbers with code that has undefined behaviour on huge values. Every numeric token is checked
// with strtod/strtol before it is used.
//
// parseObj gives the file as it is (faceUvIndices -1 at the corners of faces without UVs);
// importMesh() (asset/MeshImport.h) then prepares it for the subdivision (triangulates concave
// polygons, generates missing UVs, drops unused vertices).
//
//   Result<PolyMesh> raw = parseObj(text, "rock.obj", {.object = "Rock_LOD0"}, &report);
#pragma once
#include <string>

#include "asset/ImportOptions.h"
#include "asset/Mesh.h"
#include "core/Result.h"

namespace scree {

constexpr size_t kMaxObjFileBytes = 256u << 20;  // 256 MiB
constexpr size_t kMaxObjLineBytes = 64u << 10;   // 64 KiB: no real OBJ line is longer
constexpr int kMaxObjFaceVertices = 4096;        // a face with more is almost surely corrupt

// `name` is used in messages only.
Result<PolyMesh> parseObj(const std::string& text, const std::string& name, const MeshImportOptions& options = {},
                          ImportReport* report = nullptr);
// Reads and parses (no preparation): the file as it is.
Result<PolyMesh> readObj(const std::string& path, const MeshImportOptions& options = {}, ImportReport* report = nullptr);

}  // namespace scree
