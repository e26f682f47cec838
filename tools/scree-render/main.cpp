// scree-render: renders a scene headlessly (EGL; no X server needed) to PNG (8-bit sRGB) or EXR
// (linear half float). Exit codes: 0 success, 2 bad input or usage, 1 internal failure.
#include "ToolCli.h"
#include <chrono>
#include <cstdio>
#include <filesystem>

#include "core/FileIO.h"
#include "render/GlContext.h"
#include "render/Output.h"
#include "render/Renderer.h"
#include "scene/Scene.h"
#include "world/World.h"

using namespace scree;

int main(int argc, char** argv) {
    CLI::App app{"Renders a Scree scene to an image, headlessly.\n"
                 "  scree-render SCENE.json -o OUT.png|OUT.exr [--size WxH] [--camera NAME] [--preset NAME]"};
    std::string scenePath, outPath, size, cameraName, view = "shaded";
    int samples = 0;
    bool verbose = false;
    app.add_option("scene", scenePath, "Scene file (JSON)")->required();
    app.add_option("-o,--output", outPath, "Output image: .png (8-bit sRGB) or .exr (linear half)")->required();
    app.add_option("--size", size, "Image size WxH (default: the scene's render settings)");
    app.add_option("--camera", cameraName, "Camera name (default: the scene's first camera)");
    app.add_option("--samples", samples, "MSAA samples (default: the scene's)")->check(CLI::Range(1, 16));
    app.add_option("--view", view, "shaded | masks (R Mask, G NormalMask, B ShadowMask) | normals | geometric-normals")
        ->check(CLI::IsMember({"shaded", "masks", "normals", "geometric-normals"}));
    std::string preset, textures = "merged", mapping = "auto";
    bool noShelter = false;
    app.add_option("--preset", preset, "Deposit preset for the whole scene (replaces the presets that layers, instances and the terrain name)");
    app.add_option("--textures", textures, "merged (the article's four packed textures) | separate (eight)")
        ->check(CLI::IsMember({"merged", "separate"}))->capture_default_str();
    app.add_option("--mapping", mapping, "auto (from the presets) | uv | triplanar")
        ->check(CLI::IsMember({"auto", "uv", "triplanar"}))->capture_default_str();
    app.add_flag("--no-shelter", noShelter, "Render without the shelter maps");
    app.add_flag("-v,--verbose", verbose, "Print timings and the GL renderer on stderr");
    if (std::optional<int> rc = parseArgs(app, argc, argv)) return *rc;

    const std::string ext = lowerExtension(outPath);
    if (ext != ".png" && ext != ".exr") return fail(outPath + ": output must end in .png or .exr", 2);
    RenderOptions opts;
    if (!size.empty()) {
        int w = 0, h = 0;
        char tail = 0;
        if (std::sscanf(size.c_str(), "%dx%d%c", &w, &h, &tail) != 2 || w < 1 || h < 1 || w > kMaxRenderDimension ||
            h > kMaxRenderDimension)
            return fail("--size " + size + ": expected WxH with each side in [1, " + std::to_string(kMaxRenderDimension) + "]", 2);
        opts.width = w;
        opts.height = h;
    }
    opts.samples = samples;
    opts.merged = textures == "merged";
    opts.mapping = mapping == "uv" ? 0 : mapping == "triplanar" ? 1 : -1;
    opts.shelter = !noShelter;
    opts.view = view == "masks" ? DebugView::Masks : view == "normals" ? DebugView::BaseNormal
              : view == "geometric-normals" ? DebugView::GeometricNormal : DebugView::Shaded;

    auto t0 = std::chrono::steady_clock::now();
    auto lap = [&](const char* what) {
        if (!verbose) return;
        double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::fprintf(stderr, "scree-render: %-20s %.3f s\n", what, s);
        t0 = std::chrono::steady_clock::now();
    };

    Result<Scene> scene = loadScene(scenePath);
    if (!scene) return fail(scene.error(), 2);
    if (!preset.empty()) {
        if (!validPresetName(preset)) return fail("--preset " + preset + ": not a preset name (1-64 of a-z, 0-9, _ and -)", 2);
        PresetLibrary lib;  // the presets this scene sees: built-in, then the user's beside it
        if (Status s = lib.addFolder(builtinPresetDirectory(), PresetOrigin::Builtin); !s) return fail(s.error(), 2);
        if (Status s = lib.addFolder(userPresetDirectory(scenePath), PresetOrigin::User); !s) return fail(s.error(), 2);
        if (!lib.find(preset)) return fail("--preset " + preset + ": unknown preset (known: " + lib.names() + ")", 2);
        scene->deposit.preset = preset;
        scene->depositTextures = {};
        scene->terrainDeposit.preset.clear();
        for (Instance& i : scene->instances) i.deposit.preset.clear();
        for (ScatterLayer& L : scene->layers) {
            L.deposit.preset.clear();
            for (InstanceOverride& o : L.overrides) o.deposit.preset.clear();
        }
    }
    const Camera* cam = scene->findCamera(cameraName);
    if (!cam) return fail(scenePath + ": no camera named \"" + cameraName + "\"", 2);
    Result<std::unique_ptr<World>> world = World::create(*scene);
    if (!world) return fail(world.error(), 2);
    lap("load scene + assets");

    Result<std::unique_ptr<GlContext>> ctx = GlContext::createHeadless();
    if (!ctx) return fail(ctx.error(), 1);
    if (verbose) std::fprintf(stderr, "scree-render: GL %s (%s)\n", (*ctx)->renderer().c_str(), (*ctx)->platform().c_str());
    Result<std::unique_ptr<Renderer>> renderer = Renderer::create();
    if (!renderer) return fail(renderer.error(), 1);
    if (Status s = (*renderer)->sync(**world); !s) return fail(s.error(), 1);
    lap("context + upload");
    Result<Image> img = (*renderer)->renderImage(**world, *cam, opts);
    if (!img) return fail(img.error(), 1);
    lap("render");
    if (verbose) {
        const FrameStats& st = (*renderer)->lastStats();
        std::fprintf(stderr, "scree-render: %s; %d draw calls, %zu rocks drawn, %d shelter maps\n", st.variant.c_str(), st.drawCalls,
                     st.instances, st.shelterMaps);
    }

    std::error_code ec;
    std::filesystem::path parent = std::filesystem::path(outPath).parent_path();
    if (!parent.empty()) std::filesystem::create_directories(parent, ec);
    float exposure = opts.view == DebugView::Shaded ? scene->render.exposure : 1.f;
    // Debug views are data: written without exposure or tone curve.
    Tonemap tm = opts.view == DebugView::Shaded ? scene->render.tonemap : Tonemap::None;
    if (Status s = saveRender(outPath, *img, exposure, tm); !s) return fail(s.error(), 2);
    lap("write");
    std::printf("%s\n", outPath.c_str());
    return 0;
}
