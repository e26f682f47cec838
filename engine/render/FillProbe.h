// A fill-rate probe for the benchmark (tools/scree-bench): full-screen quads shaded with one
// shader variant, a flush after each draw and glFinish at the end (docs/ARCHITECTURE.md, "Measuring on these machines": llvmpipe would
// otherwise skip covered draws; a depth buffer is attached for the same reason). The bench
// interleaves variants over rounds and takes medians; this only draws and times.
//
//   auto probe = FillProbe::create(world, 1920, 1080);
//   Result<double> s = (*probe)->run({.dropShadow = false}, 4);   // seconds for 4 quads
#pragma once
#include <memory>
#include <string>

#include "core/Result.h"
#include "render/ShaderVariant.h"
#include "world/World.h"

namespace scree {

class FillProbe {
public:
    // Uses the world's rock maps and presets (the snow preset's parameters); needs a current GL context.
    static Result<std::unique_ptr<FillProbe>> create(const World& world, int width, int height, const std::string& shaderDir = "");
    ~FillProbe();
    // Draws `draws` full-screen quads with the variant; the seconds it took.
    Result<double> run(const ShaderVariant& variant, int draws);
    int width() const;
    int height() const;

    struct Impl;

private:
    FillProbe();
    std::unique_ptr<Impl> mImpl;
};

}  // namespace scree
