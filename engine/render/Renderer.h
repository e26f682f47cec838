// The scene renderer: uploads a scene's assets once, then draws frames into an offscreen
// multisampled linear (RGBA16F) framebuffer with depth and reads them back. The terrain and every
// rock instance use the deposit shader; all instances of the rock are one instanced draw.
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

enum class DebugView : int { Shaded = 0, Masks = 1, BaseNormal = 2, GeometricNormal = 3 };
enum class ShadingModel { Deposit, BasicPhong };

struct RenderOptions {
    int width = 0, height = 0;  // 0 -> the scene's render settings
    int samples = 0;            // 0 -> the scene's
    DebugView view = DebugView::Shaded;
    ShadingModel shading = ShadingModel::Deposit;
    bool dropShadow = true;
};

struct FrameStats {
    int drawCalls = 0;
    size_t instances = 0;
    size_t triangles = 0;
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

    // Builds (and caches) every shader program the renderer uses; error names file and line.
    Status compileShaders();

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

}  // namespace scree
