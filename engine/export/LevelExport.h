// The level out of Scree (docs/ARCHITECTURE.md, "Export"): glTF 2.0 for engines and viewers,
// a plain instance table for engines' own importers, and the check of what we write.
//
// The glTF holds the terrain as chunk meshes; each asset's mesh once per LOD; every rock through
// EXT_mesh_gpu_instancing, one node per (layer, asset, scatter cell) so that clients can cull;
// per instance the deposit state as custom attributes (_COVERAGE always; the preset, _PRESET, and
// every other deposit parameter, `_NAME`, when it differs within the node, else once in the
// node's extras.scree.deposit); PBR metallic-roughness materials from the maps, so that a client without
// the deposit shader shows the bare rock in place; the cameras as glTF cameras, the sun as a
// KHR_lights_punctual light, the presets, the sky and the render settings in the scene's extras.
// What the web page reads: docs/ARCHITECTURE.md, "Export".
//
//   Result<std::string> glb = exportLevel(world, {.binary = true});
//   Status s = writeFileAtomic("level.glb", *glb);
//   Result<InstancingReport> r = checkLevelGltf(*glb, "level.glb");   // our own extension check
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "core/Result.h"
#include "world/World.h"

namespace scree {

struct LevelExportOptions {
    bool binary = true;         // .glb; else .gltf with its buffer (images included) embedded as a data URI
    float cellSize = 0.f;       // metres; 0: max(16 m, terrain size / 16)
    int terrainChunkQuads = 64; // quads along a terrain chunk's side
    std::string generator = "Scree scree-export";
};

struct LevelExportStats {
    size_t instances = 0, instancedNodes = 0, meshes = 0, images = 0, terrainChunks = 0;
    size_t bytes = 0;          // of the file
    size_t instanceBytes = 0;  // of the per-instance attributes
    double seconds = 0.0;
};

// The world as it is now (its time: World::evaluate first for another). Reports progress and stops
// with an error "cancelled" when the thread's core/Progress.h is cancelled.
Result<std::string> exportLevel(const World& world, const LevelExportOptions& options, LevelExportStats* stats = nullptr);

// The plain instance table: one line or object per rock — id (its address), layer ("" for a
// hand-placed rock), asset, position, rotation (quaternion x y z w), scale, preset, coverage,
// direction. format: "csv" or "json".
Result<std::string> instanceTable(const World& world, const std::string& format);

// Our own check of a written glTF (the Khronos validator does not know EXT_mesh_gpu_instancing):
// every instanced node has a mesh; its attributes are accessors of one count, TRANSLATION and
// SCALE float VEC3, ROTATION float VEC4 of unit length, custom ones named `_X`; every value is
// finite; each deposit parameter is either an attribute or in the node's extras, once.
struct InstancingReport {
    size_t nodes = 0, instances = 0;
    std::vector<std::string> attributes;  // every attribute name seen, sorted, once
};
Result<InstancingReport> checkLevelGltf(const std::string& bytes, const std::string& name);

// Reads the rocks back from an export (for tests and the check): per instance its node's index,
// TRS, and every deposit parameter by name (attributes or the node's constants), in file order.
struct ExportedInstance {
    int node = -1;
    float translation[3], rotation[4], scale[3];
    std::vector<std::pair<std::string, std::vector<float>>> params;  // name -> components; "preset" too
};
Result<std::vector<ExportedInstance>> readExportedInstances(const std::string& bytes, const std::string& name);

// The glTF name of a deposit parameter's attribute: "_COVERAGE", "_DEPOSIT_DIRECTION", "_SHADOW_WIDTH".
std::string depositAttributeName(const std::string& param);

}  // namespace scree
