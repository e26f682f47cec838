// Internal to render/: the terrain on the GPU. The heights live in one R32F texture (one texel per
// post); the terrain is drawn as chunks of 64x64 quads, every chunk the same grid patch instanced,
// one draw per LOD (post strides 1, 2, 4, 8). Chunk borders carry skirts as deep as the gap a
// neighbour's LOD can open (TerrainChunk::error, measured on upload), so no crack shows.
#pragma once
#include <glm/vec2.hpp>
#include <vector>

#include "render/Culling.h"
#include "render/GlObjects.h"
#include "terrain/Heightfield.h"

namespace scree::gpu {

struct PatchMesh {
    gl::VertexArray vao;
    gl::Buffer vbo, ibo;
    GLsizei indexCount = 0;
};

class TerrainPatches {
public:
    void upload(const Heightfield& field, float textureTiling);
    void clear() { mHas = false; }
    bool has() const { return mHas; }
    const std::vector<TerrainChunk>& chunks() const { return mChunks; }
    int side() const { return mSide; }  // chunks per side
    float size() const { return mSize; }
    float spacing() const { return mSpacing; }
    glm::vec2 heightRange() const { return mRange; }
    void setTextureTiling(float t) { mTiling = t; }
    // Binds the heights (unit 10).
    void bind() const;
    // Draws `counts[l]` chunks of each LOD, reading the chunk list from `base`; returns the draws.
    int draw(GLuint program, int terrainRow, const size_t counts[kTerrainLodCount], size_t base) const;
    size_t trianglesOfLod(int l) const { return size_t(mPatches[l].indexCount / 3); }

private:
    bool mHas = false;
    gl::Texture mHeights;
    PatchMesh mPatches[kTerrainLodCount];
    std::vector<TerrainChunk> mChunks;
    int mRes = 0, mSide = 0;
    float mSize = 0.f, mSpacing = 0.f, mTiling = 1.f;
    glm::vec2 mRange{0.f};
};

}  // namespace scree::gpu
