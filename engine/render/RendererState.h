// Internal to render/: what the renderer keeps on the GPU, shared by its parts (Renderer.cpp
// orchestrates; DepthPasses.cpp, Picking.cpp draw with it).
#pragma once
#include <memory>
#include <vector>

#include "render/Culling.h"
#include "render/GlContext.h"
#include "render/GlObjects.h"
#include "render/GpuLayout.h"
#include "render/GpuCull.h"
#include "render/GpuResources.h"
#include "render/Impostors.h"
#include "render/InstanceBuffer.h"
#include "render/RenderTargetImpl.h"
#include "render/Renderer.h"
#include "render/ShaderLibrary.h"
#include "render/TerrainPatches.h"

namespace scree {

// A storage buffer that grows (and only then is recreated).
struct DynamicBuffer {
    gl::Buffer buffer;
    size_t capacity = 0;
    void upload(const void* data, size_t bytes);
};

// A directional depth map (the sun's shadow, a shelter map) and what it was rendered from.
struct DepthMapCache {
    bool valid = false;
    glm::mat4 viewProj{0.f};
    uint64_t casters = 0, terrain = 0;
    glm::vec3 direction{0.f};
    bool matches(const glm::mat4& vp, uint64_t c, uint64_t t, const glm::vec3& d) const {
        return valid && viewProj == vp && casters == c && terrain == t && direction == d;
    }
    // The same view and direction, whatever the casters (RenderOptions::keepDepthMaps).
    bool sameView(const glm::mat4& vp, uint64_t t, const glm::vec3& d) const {
        return valid && viewProj == vp && terrain == t && direction == d;
    }
    void set(const glm::mat4& vp, uint64_t c, uint64_t t, const glm::vec3& d) {
        valid = true, viewProj = vp, casters = c, terrain = t, direction = d;
    }
    float texel = 0.f;  // the rendered map's texel (its bias)
};

// The four pipeline-statistics counters around a part of the main pass.
struct PipelineQuery {
    gl::Query q[4];
    bool active = false;
    void begin();
    void end();
    void read(PipelineCounts& out);
};

struct Renderer::State {
    explicit State(std::string dir) : shaders(std::move(dir)) {}
    ShaderLibrary shaders;
    gl::Buffer frameUbo;
    // Per scene asset: its rock, all LODs in one vertex/index buffer pair, and its maps.
    struct Asset {
        gpu::Mesh mesh;
        std::vector<GLint> lodBaseVertex;
        std::vector<size_t> lodFirstIndex;
        std::vector<GLsizei> lodIndexCount;
        gpu::Material maps;
        const RockAsset* rock = nullptr;       // what the GPU copy was made from
        const MaterialImages* images = nullptr;
        gpu::Impostor impostor;                // baked on first use (ensureImpostors)
    };
    std::vector<Asset> assets;
    gpu::RockLods rockLods;  // per asset: its LODs' count and errors (selectInstances)
    gpu::Material terrainMaps;
    gl::Texture depositArrays[3];  // per preset: diffuse+specular, normal, packed (units 6, 7, 8)
    gpu::TerrainPatches terrain;
    gpu::InstanceBuffer instances;
    DynamicBuffer visible, chunks, casters, casterChunks;
    // Depth maps.
    gl::Texture shadowMap;
    gl::Framebuffer shadowFbo;
    int shadowSize = 0;
    DepthMapCache shadowCache;
    gl::Texture shelterMaps;
    gl::Framebuffer shelterFbo[kMaxShelterMaps];
    int shelterSize = 0;
    DepthMapCache shelterCache[kMaxShelterMaps];
    // Picking: an integer id target with a depth texture.
    gl::Framebuffer pickFbo;
    gl::Texture pickIds, pickDepth;
    int pickW = 0, pickH = 0;
    std::vector<uint8_t> hiddenRows;  // per rock row: not drawn, not picked (Renderer::setHiddenRows)
    bool hiddenChanged = true;
    gpu::GpuCull cull;
    bool gpuCullThisFrame = false;  // the depth passes cull on the GPU too
    std::vector<gpu::CullAsset> cullAssets() const;
    // The main pass's cull on the GPU, after the terrain is drawn into `target` (its pyramid when
    // the view asks for occlusion): the groups, the impostors they need baked, the Visible list
    // bound at binding 2, and the pass's framebuffer and state as a bake may have left them.
    Status cullOnGpu(const gpu::CullView& view, RenderTarget::Impl& target, gpu::RockGroups& groups, size_t& occluded);
    // Presenting (tone map into a display texture or a window).
    gl::VertexArray emptyVao;
    std::unique_ptr<RenderTarget> scratch;  // renderImage()'s target
    PipelineQuery terrainQuery, rockQuery;
    int pipelineQueries = -1;  // ARB_pipeline_statistics_query: -1 not asked yet, 0 no, 1 yes
    // What the GPU copy was made from.
    const World* world = nullptr;
    uint64_t revision = 0;
    const Heightfield* terrainAsset = nullptr;
    const MaterialImages* terrainMapsAsset = nullptr;
    const std::vector<PresetImages>* presetMapsAsset = nullptr;
    uint64_t castersGeneration = 1, terrainGeneration = 1;

    Result<GLuint> program(const ShaderVariant& v);
    Result<GLuint> depthProgram(bool terrain);
    Result<GLuint> pickProgram(bool terrain);
    Result<GLuint> impostorDepthProgram();
    Result<GLuint> impostorPickProgram();
    // Bakes the impostors of the assets `groups` draws as impostors and has not baked yet.
    Status ensureImpostors(const gpu::RockGroups& groups);
    glm::vec4 raySource{0.f};  // the impostors' rays this pass (impostor.glsl's uRaySource)
    float pixelsPerRadian = 0.f;  // this pass's (0: a depth map)
    glm::vec2 impostorFade{0.f};  // this pass's cross-fade (fade.glsl's uImpostorFade; 0: none)
    void ensureShadowMap(int size);
    void ensureShelterMaps(int size);
    void uploadPresetMaps(const std::vector<PresetImages>& maps);
    // Draws the rocks of each asset and LOD group from the visible list bound at binding 2,
    // starting at `base`: one instanced draw per non-empty group (impostors: a strip of 4
    // vertices per instance, with `impostorProgram`, rays from raySource). With `merged` set (not
    // null) each asset's maps are bound first (the shaded pass; depth and picking passes need none).
    int drawRocks(GLuint program, GLuint impostorProgram, const gpu::RockGroups& groups, size_t base, size_t* triangles) const;
    // The same with a program per group slot (the coarse LODs read their parameters per pixel;
    // slot gpu::kImpostorSlot draws the impostors).
    int drawRocks(const GLuint programs[gpu::kRockSlots], const gpu::RockGroups& groups, size_t base, size_t* triangles,
                  const bool* merged = nullptr) const;
    // The same from a GPU cull's commands (GpuCull.cpp): one multi-draw per asset and run of LOD
    // slots sharing a program, one indirect draw per asset for the impostors.
    int drawRocksIndirect(const GLuint programs[gpu::kRockSlots], const gpu::RockGroups& groups, const gpu::CullOutput& from,
                          size_t* triangles, const bool* merged = nullptr) const;
};

namespace gpu {

// Directional depth maps cover a sphere around what the camera sees, up to a distance, or the
// whole terrain when that is smaller; the centre is snapped to whole texels so the map does not
// shimmer. The sphere is centred on the camera's target (the orbit pivot) when it is in view, so
// orbiting keeps the map where it is.
struct DirectionalFit {
    glm::mat4 viewProj;
    float texel;
};
DirectionalFit fitDirectional(const glm::vec3& dir, float distance, int size, const Camera& cam, const glm::mat4& view, float aspect,
                              const TerrainPatches& terrain);

// Renders depth from `viewProj` into `fbo`: rocks (LOD by their size in the map) and, when
// `terrainCasts`, terrain chunks (LOD by the map's texel). Returns the draw calls.
int renderDepthPass(Renderer::State& S, const glm::mat4& viewProj, float texel, GLuint fbo, int size, bool terrainCasts);

}  // namespace gpu
}  // namespace scree
