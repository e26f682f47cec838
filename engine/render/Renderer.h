// The scene renderer: uploads a scene's assets once, then draws frames into an offscreen
// multisampled linear (RGBA16F) framebuffer with depth and reads them back. The terrain and every
// rock instance use the deposit shader.
//
// Per frame: rock instances are frustum-culled on the CPU (bounding spheres) and sorted into
// LODs by projected size (the OpenSubdiv levels L, L-1 and 0); each LOD is one instanced draw
// reading its range of a Visible index buffer. The terrain is chunked (64² quads per chunk at
// LOD 0) over a height texture; chunks are culled and given a LOD by distance, one instanced draw
// per LOD. A sun shadow map (orthographic, fitted to the view, texel-snapped) is drawn first with
// the same scheme. Draw calls per frame are bounded by 2 x (terrain LODs + rock LODs), whatever
// the instance count.
//
//   auto r = Renderer::create();                       // needs a current GL 4.5 context
//   (*r)->upload(scene, assets);
//   Result<Image> img = (*r)->render(scene, *scene.findCamera(""), {.width = 256, .height = 256});
//   saveRender("out.png", *img, scene.render.exposure);
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "asset/Image.h"
#include "core/Result.h"
#include "scene/Scene.h"
#include "scene/SceneAssets.h"

namespace scree {

// Masks: R Mask, G NormalMask, B ShadowMask. InstanceId: which instance covers the pixel, as its
// index in the renderer's instance list (hand-placed instances, then scattered ones; the terrain
// is instanceCount()) + 1 in base 256 over R, G, B; read it with decodeInstanceId(), from a
// one-sample render (MSAA would blend the ids at edges).
enum class DebugView : int { Shaded = 0, Masks = 1, BaseNormal = 2, GeometricNormal = 3, InstanceId = 4 };
enum class ShadingModel { Deposit, BasicPhong };

constexpr int kMaxShelterMaps = 4;
constexpr size_t kInstanceBlockBytes = 304;  // one rock's block in the Instances buffer (transform + deposit parameters)  // distinct deposit directions with their own shelter map

// One compiled form of the surface shaders (deposit.frag's defines; see its header).
struct ShaderVariant {
    ShadingModel model = ShadingModel::Deposit;
    bool terrain = false;     // terrain.vert instead of mesh.vert
    bool dropShadow = true;
    bool merged = true;       // the four packed textures instead of eight
    int mapping = 0;          // 0 UV, 1 triplanar, 2 per instance
    bool shelter = false;
    bool sunShadows = false;
    std::vector<std::string> defines() const;
    std::string name() const;  // "merged, drop shadow, triplanar, ..." for messages and the bench
};
// Every combination of the flags (BasicPhong takes only sunShadows and terrain).
std::vector<ShaderVariant> allShaderVariants();

struct RenderOptions {
    int width = 0, height = 0;  // 0 -> the scene's render settings
    int samples = 0;            // 0 -> the scene's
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
    float lodScale = 1.f;       // >1 keeps finer LODs further away
    bool cull = true;           // frustum culling (off: every instance at LOD 0, for tests)
};

constexpr int kTerrainLodCount = 4;
constexpr int kTerrainChunkQuads = 64;  // per chunk side at LOD 0

struct FrameStats {
    int drawCalls = 0;          // all passes
    int shadowDrawCalls = 0;    // of which in the shadow pass
    size_t instances = 0;       // rock instances drawn in the main pass
    size_t culled = 0;          // rock instances outside the view
    size_t lodInstances[3] = {0, 0, 0};
    size_t terrainChunks = 0;   // drawn in the main pass
    size_t triangles = 0;       // main pass
    int shelterMaps = 0;        // shelter maps in use this frame
    int shelterRefreshed = 0;   // of which re-rendered (direction, view or instances changed)
    std::string variant;        // the rock program's ShaderVariant::name()
};

class Renderer {
public:
    static Result<std::unique_ptr<Renderer>> create(const std::string& shaderDir = "");
    ~Renderer();

    Status upload(const Scene& scene, const SceneAssets& assets);
    // Rewrites the per-instance block (transforms and deposit parameters) from the scene.
    void updateInstances(const Scene& scene, const SceneAssets& assets);
    // Renders and reads back linear RGBA (alpha 1 where geometry or sky).
    Result<Image> render(const Scene& scene, const Camera& camera, const RenderOptions& opts);
    const FrameStats& lastStats() const { return mStats; }
    size_t instanceCount() const;

    // Builds (and caches) the default frame's programs; error names file and line.
    Status compileShaders();
    // Builds (and caches) one variant's program.
    Status compileVariant(const ShaderVariant& v);

    struct Impl;
    Impl& impl() { return *mImpl; }  // for render/ internals (the fill benchmark)

private:
    Renderer();
    std::unique_ptr<Impl> mImpl;
    FrameStats mStats;
};

// Writes a linear render: PNG gets exposure, the tone curve and the sRGB transfer (8 bit);
// EXR keeps linear half floats (exposure applied, no tone curve). Atomic.
Status saveRender(const std::string& path, const Image& linear, float exposure, Tonemap op = Tonemap::Aces);
float tonemap(Tonemap op, float linear);
// A pixel of a DebugView::InstanceId render: the instance index, or -1 where nothing was drawn.
int decodeInstanceId(const float* rgba);

}  // namespace scree
