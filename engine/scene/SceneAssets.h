// Everything a scene needs on the CPU before it can be drawn: the smoothed rock, the terrain and
// its mesh, the images, and each instance's world matrix. No GL here; render/ uploads it.
//
//   Result<SceneAssets> a = loadSceneAssets(scene);
//   glm::mat4 m = a->instanceMatrices[0];
#pragma once
#include <glm/mat4x4.hpp>
#include <optional>
#include <vector>

#include "asset/Image.h"
#include "asset/Mesh.h"
#include "scene/Scene.h"
#include "terrain/Heightfield.h"

namespace scree {

struct MaterialImages {
    Image diffuse, specular, normal, cavity, detailDiffuse, detailNormal;
};

struct SceneAssets {
    TriMesh rock;
    std::optional<Heightfield> terrain;
    TriMesh terrainMesh;
    MaterialImages rockMaps, terrainMaps;
    Image depositDiffuse, depositNormal, depositSpecular;
    std::vector<glm::mat4> instanceMatrices;  // parallel to scene.instances
};

Result<SceneAssets> loadSceneAssets(const Scene& scene);

// The world matrix of an instance: translate * Rz * Ry * Rx * scale; with Anchor::Terrain the
// position's y is taken above the terrain height at (x, z).
glm::mat4 instanceMatrix(const Instance& inst, const Heightfield* terrain);

}  // namespace scree
