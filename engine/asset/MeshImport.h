// A mesh file in, a cage ready for the subdivision out: the reader by extension (.obj, .gltf,
// .glb), then prepareCage(): unused vertices dropped, polygons OpenSubdiv cannot take as they are
// (concave, or more than kMaxKeptNgonVertices corners) ear-clipped into triangles, and texture
// coordinates generated for the faces that have none. Each step leaves a note in the report.
//
//   ImportReport report;
//   Result<PolyMesh> cage = importMesh("my_rock.glb", {}, &report);
//   for (const std::string& n : report.notes) std::puts(n.c_str());
#pragma once
#include <string>

#include "asset/ImportOptions.h"
#include "asset/Mesh.h"
#include "core/Result.h"

namespace scree {

// The formats importMesh reads, for messages and file dialogs.
constexpr const char* kMeshExtensions = ".obj, .gltf or .glb";
bool isMeshPath(const std::string& path);

// The file as it is (no preparation), by its extension.
Result<PolyMesh> readMesh(const std::string& path, const MeshImportOptions& options = {}, ImportReport* report = nullptr);

// See above; `name` names the mesh in messages.
Status prepareCage(PolyMesh& mesh, const MeshImportOptions& options, ImportReport& report, const std::string& name);

Result<PolyMesh> importMesh(const std::string& path, const MeshImportOptions& options = {}, ImportReport* report = nullptr);

}  // namespace scree
