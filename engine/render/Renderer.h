// The renderer draws a World (world/World.h) into a target the caller gives (render/RenderTarget.h):
// an offscreen multisampled linear (RGBA16F) target with depth for files, a texture the editor
// shows, a window. Reading the pixels back is a separate call. The terrain and every rock
// instance use the deposit shader.
//
// It keeps the world on the GPU and updates only what changed: the instance rows and columns an
// edit touched (sub-range uploads), the shelter maps when a caster moves, appears or disappears
// or a deposit direction changes, the sun's shadow map when the sun or the casters change (it is
// fitted so that a camera orbit keeps it).
//
// Per frame: rock instances are frustum-culled on the CPU (bounding spheres) and sorted into
// LODs by screen-space error (RockAsset::lods: the OpenSubdiv levels L, L-1 and 0, then
// meshoptimizer's simplifications; the coarsest whose geometric error projects within
// rockErrorPixels); each LOD is one instanced draw reading its range of a Visible index buffer.
// Rocks whose impostor texel projects within impostorTexelPixels draw as octahedral impostors
// (Impostors.h, shaders/impostor.glsl): one quad each, the deposit shader on every pixel.
// The terrain is chunked (64² quads per chunk at LOD 0) over a height texture; chunks are culled
// and given a LOD by distance, nearest first, one instanced draw per LOD; skirts as deep as the
// height error a neighbour's LOD can open. Draw calls per frame are bounded
// by 2 x (terrain LODs + (rock LODs + 1) x assets), whatever the count.
//
//   auto r = Renderer::create();                       // needs a current GL 4.5 context
//   auto target = RenderTarget::create(256, 256, 4);
//   (*r)->render(world, *world.scene().findCamera(""), {}, **target);
//   Result<Image> img = (*r)->readPixels(**target);     // linear; saveRender() writes PNG/EXR
#pragma once
#include <glm/vec3.hpp>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "asset/Image.h"
#include "core/Result.h"
#include "render/RenderTarget.h"
#include "render/ShaderVariant.h"
#include "scene/Address.h"
#include "scene/Scene.h"
#include "world/World.h"

namespace scree {

enum class DebugView : int { Shaded = 0, Masks = 1, BaseNormal = 2, GeometricNormal = 3, InstanceId = 4, TriplanarWeights = 5 };
// TriplanarWeights: the weights of the X, Y and Z projections of triplanar deposit mapping as R, G, B.
// Masks: R Mask, G NormalMask, B ShadowMask. InstanceId: which instance covers the pixel, as its
// row in the world's instance table + 1 in base 256 over R, G, B; read it with
// decodeInstanceId(), from a one-sample render (MSAA would blend the ids at edges).

constexpr int kMaxShelterMaps = 4;  // distinct deposit directions with their own shelter map

struct RenderOptions {
    int width = 0, height = 0;  // renderImage(): 0 -> the scene's render settings (render() uses the target's)
    int samples = 0;            // renderImage(): 0 -> the scene's
    DebugView view = DebugView::Shaded;
    ShadingModel shading = ShadingModel::Deposit;
    bool dropShadow = true;
    bool merged = true;         // the article's four-texture packing (default); false: eight textures
    int mapping = -1;           // -1: from the presets in use (UV, triplanar, or per instance if mixed); 0-2 forces
    bool shelter = true;        // shelter maps along the deposit directions (when a preset asks for shelter)
    int shelterMapSize = 2048;
    float shelterDistance = 0.f;// metres of view the shelter maps cover; 0: as the sun's shadow map
    bool shadows = true;        // sun shadow map
    int shadowMapSize = 2048;
    float shadowDistance = 0.f; // metres of view covered by the shadow map; 0: the camera's far plane, at most 400 m
    float lodScale = 1.f;       // >1 keeps finer LODs further away (divides the error budgets below)
    float rockErrorPixels = kRockErrorPixels;  // a rock takes the coarsest LOD whose geometric error projects to
                                // no more than this many pixels (RockAsset::lodErrors)
    float minPixels = 0.f;      // rocks whose projected radius is under this many pixels are not drawn
                                // (the editor's picture while the view moves); 0: all
    bool keepDepthMaps = false; // keep the shadow and shelter maps when only their casters changed (the
                                // editor while a brush paints: they catch up when the stroke ends)
    float shelterAngleStep = 0.f;  // degrees: a shelter map is kept (with the projection it was rendered with)
                                // while its direction is within this angle of the wanted one (the editor's
                                // playback of an animated direction); 0: re-rendered on any change
    bool cull = true;           // frustum culling (off: every instance at LOD 0, for tests)
    bool gpuCull = true;        // cull and pick LODs in a compute pass that writes indirect draws (GpuCull.h);
                                // false: on the CPU (the same lists; tests compare the two)
    bool occlusion = true;      // the GPU cull also leaves out rocks hidden behind the terrain (a depth pyramid)
    int forceRockLod = -1;      // >= 0: every rock at this LOD (clamped to its asset's; kImpostorLod: impostors), for tests
    bool impostors = true;      // far rocks as octahedral impostors (the deposit shader on every pixel)
    float impostorTexelPixels = 1.f;  // a rock is drawn as an impostor where a texel of its impostor
                                // projects within this many pixels (lodScale divides it)
    float impostorFade = 0.2f;  // the band of distances, relative to the switch, over which mesh and impostor
                                // cross-fade (a dither: both drawn, each on its share of the pixels); 0: a hard switch
    int pixelParamsFromLod = 2; // rocks drawn at this LOD or coarser read their parameters per pixel,
                                // finer ones per vertex (kMaxRockLods: none); the picture is the same either way
    bool pipelineStats = false; // count vertices, primitives and fragments of the main pass
                                // (ARB_pipeline_statistics_query; waits for the GPU: benchmarks only)
};

// What the GPU did for one part of the main pass (RenderOptions::pipelineStats).
struct PipelineCounts {
    uint64_t vertices = 0;      // vertex shader invocations
    uint64_t primitives = 0;    // primitives submitted
    uint64_t clipped = 0;       // primitives out of the clipper (what was rasterised)
    uint64_t fragments = 0;     // fragment shader invocations
};

// RenderOptions::forceRockLod's value for impostors (FrameStats::lodInstances has no slot for them).
constexpr int kImpostorLod = kMaxRockLods;

constexpr int kTerrainLodCount = 4;  // post strides 1, 2, 4, 8
constexpr int kTerrainChunkQuads = 64;  // per chunk side at LOD 0

struct FrameStats {
    int drawCalls = 0;          // all passes
    int shadowDrawCalls = 0;    // of which in the shadow pass
    size_t instances = 0;       // rock instances drawn in the main pass
    size_t culled = 0;          // rock instances outside the view (or hidden: occluded counts those behind the terrain)
    size_t occluded = 0;        // of which left out by the depth pyramid (the GPU cull's occlusion test)
    bool gpuCulled = false;     // the main pass was culled on the GPU
    size_t lodInstances[kMaxRockLods] = {};  // rocks drawn at each LOD (RockAsset::lods)
    size_t impostorInstances = 0;  // rocks drawn as impostors
    size_t terrainChunks = 0;   // drawn in the main pass
    size_t triangles = 0;       // main pass
    int shelterMaps = 0;        // shelter maps in use this frame
    int shelterRefreshed = 0;   // of which re-rendered (direction, placement or casters changed)
    bool shadowRefreshed = false;  // the sun's shadow map was re-rendered this frame
    std::string variant;        // the rock program's ShaderVariant::name()
    bool pipelineCounted = false;  // the counts below were measured (RenderOptions::pipelineStats)
    PipelineCounts terrainCounts, rockCounts;
};

struct SyncStats {
    size_t rowsPacked = 0;      // instance rows packed into the GPU columns
    size_t bytesUploaded = 0;   // instance data sent to the GPU
    bool bufferRecreated = false;
    bool assetsUploaded = false;  // meshes, heights or textures
};

// What is under the cursor.
struct PickHit {
    bool hit = false;
    Address address;       // instances/<id>, layers/<id>/instances/<k> or terrain
    long row = -1;         // in the world's instance table
    glm::vec3 position{0.f};  // the world position of the surface
};

class Renderer {
public:
    static Result<std::unique_ptr<Renderer>> create(const std::string& shaderDir = "");
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    // Uploads what changed in the world since the last sync (everything the first time, or after
    // the world was reset). render() syncs first.
    Status sync(const World& world);
    // Draws into `target` (its size and samples; opts.width/height/samples are ignored). A
    // window target gets the tone-mapped picture (the scene's exposure and tone curve).
    Status render(const World& world, const Camera& camera, const RenderOptions& opts, RenderTarget& target);
    // The target's linear RGBA (alpha 1 where geometry or sky), top row first.
    Result<Image> readPixels(RenderTarget& target);
    // The presented picture (after present(), 8-bit sRGB as floats), top row first.
    Result<Image> readDisplayPixels(RenderTarget& target);
    // Tone-maps a target's linear picture into its display texture (RenderTarget::displayTexture),
    // or into `window` when given: what the editor's viewport shows.
    Status present(RenderTarget& from, float exposure, Tonemap tonemap, RenderTarget* window = nullptr);
    // Tools and tests: render at opts' size and samples (0: the scene's) and read back.
    Result<Image> renderImage(const World& world, const Camera& camera, const RenderOptions& opts);

    // Picking: an id pass over a width x height view (one sample, an integer target). (x, y) in
    // pixels from the top-left.
    Result<PickHit> pick(const World& world, const Camera& camera, int width, int height, int x, int y);
    // Every instance with a pixel in the rectangle [x0, x1) x [y0, y1) (the terrain excluded).
    Result<std::vector<Address>> pickRect(const World& world, const Camera& camera, int width, int height, int x0, int y0, int x1, int y1);

    // Rows (of the world's instance table) the main pass and picking leave out: the editor's
    // hidden layers. Per row, nonzero hides; empty hides nothing. They still cast shadows and
    // shelter (the depth maps do not depend on the editor's view).
    void setHiddenRows(std::vector<uint8_t> hidden);

    // Waits until the GPU has finished every command (for timings).
    void finish();

    // The window's default framebuffer, for the editor's frame: clear it (linear colour, written
    // as is) before the UI draws, and read it back (8-bit as floats, top row first) for
    // screenshots of the whole window.
    static void clearWindow(int width, int height, float r, float g, float b);
    static Result<Image> readWindow(int width, int height);

    const FrameStats& lastStats() const { return mStats; }
    const SyncStats& lastSync() const { return mSync; }
    size_t instanceCount() const;  // rock rows on the GPU

    // Builds (and caches) the default frame's programs; error names file and line.
    Status compileShaders();
    // Builds (and caches) one variant's program.
    Status compileVariant(const ShaderVariant& v);

    struct State;  // GL state: render/*.cpp only

private:
    Renderer();
    std::unique_ptr<State> mState;
    FrameStats mStats;
    SyncStats mSync;
};

// GPU memory per rock row: the instance buffer's packed row (render/InstanceLayout.h) and the GPU
// cull's per-row buffers (sphere, asset, LOD code, the main view's visible list).
size_t gpuBytesPerInstance();

}  // namespace scree
