// glTF 2.0 import (.gltf with embedded or external buffers, .glb) into a PolyMesh cage, through
// tinygltf (Debian's libtinygltf-dev): triangle primitives (strips and fans unrolled) with their
// positions and first texture coordinates, every node's transform applied (a mirrored one flips
// the winding back), several meshes merged or one picked by mesh or node name. Vertices that
// glTF splits at UV seams are welded back by position so the subdivision sees one surface;
// the UVs stay per corner. glTF's v runs down the image, Scree's up: v is flipped on the way in.
//
// Checked before tinygltf or our code reads anything: the file size; every buffer and image URI
// (data: URIs, or relative paths that stay inside the file's folder — no absolute paths, no "..",
// no scheme such as http:, refused with the URI named); and then every accessor, buffer view and
// index against the bytes it points into. Images are never decoded.
//
//   ImportReport report;
//   Result<PolyMesh> rock = readGltf("boulder.glb", {.object = "Boulder"}, &report);
#pragma once
#include <cstdint>
#include <string>

#include "asset/ImportOptions.h"
#include "asset/Mesh.h"
#include "core/Result.h"

namespace scree {

constexpr size_t kMaxGltfFileBytes = 256u << 20;  // the .gltf/.glb and each external buffer
constexpr size_t kMaxGltfTriangles = 4u << 20;

Result<PolyMesh> readGltf(const std::string& path, const MeshImportOptions& options = {}, ImportReport* report = nullptr);
// From memory: `name` for messages, `folder` for external buffers ("" refuses every external URI).
Result<PolyMesh> parseGltf(const std::string& bytes, const std::string& name, const std::string& folder,
                           const MeshImportOptions& options = {}, ImportReport* report = nullptr);

}  // namespace scree
