// scree-terrain: exports a scene's terrain (generated and eroded, or imported) as a heightmap
// image that other tools (World Machine, Gaea, Houdini, Unreal's landscape import) read: 16-bit
// greyscale PNG or TIFF, or 32-bit float EXR. Prints the "terrain.heightmap" block that imports it
// back into a scene. Exit codes: 0 success, 2 bad input or usage, 1 internal failure.
//
//   scree-terrain content/scenes/default.json -o height.png
#include "ToolCli.h"
#include <cstdio>
#include <filesystem>

#include "core/FileIO.h"
#include "core/Json.h"
#include "world/AssetCache.h"
#include "terrain/HeightmapIO.h"

using namespace scree;

int main(int argc, char** argv) {
    CLI::App app{"Exports a Scree scene's terrain as a heightmap image.\n"
                 "  scree-terrain SCENE.json -o OUT.png|OUT.tif|OUT.exr [--bits 8|16]"};
    std::string scenePath, outPath;
    int bits = 16;
    app.add_option("scene", scenePath, "Scene file (JSON)")->required();
    app.add_option("-o,--output", outPath, "Heightmap: .png/.tif (grey, 8 or 16 bit) or .exr (32-bit float)")->required();
    app.add_option("--bits", bits, "Bits per pixel of PNG/TIFF")->check(CLI::IsMember({8, 16}))->capture_default_str();
    if (std::optional<int> rc = parseArgs(app, argc, argv)) return *rc;
    const std::string ext = lowerExtension(outPath);
    if (ext != ".png" && ext != ".tif" && ext != ".tiff" && ext != ".exr")
        return fail(outPath + ": output must end in .png, .tif or .exr", 2);

    Result<Scene> scene = loadScene(scenePath);
    if (!scene) return fail(scene.error(), 2);
    if (!scene->hasTerrain) return fail(scenePath + ": the scene has no terrain", 2);
    Result<Heightfield> field = buildTerrain(*scene);
    if (!field) return fail(field.error(), 2);
    HeightmapImport range;
    if (Status s = saveHeightmap(outPath, *field, {.bits = bits}, &range); !s) return fail(s.error(), 1);
    OrderedJson block = {{"heightmap", {{"path", outPath}, {"metres_per_pixel", range.metresPerPixel},
                                        {"min_height", range.minHeight}, {"max_height", range.maxHeight}}}};
    std::printf("%s\n", block.dump(2).c_str());
    return 0;
}
