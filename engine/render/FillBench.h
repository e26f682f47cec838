// Fill-rate measurement of the shading models, side by side in one run (DESIGN.md §8): each
// variant draws full-screen quads with a flush after every draw; variants are interleaved over
// several rounds and the median MPix/s is reported.
#pragma once
#include <string>
#include <vector>

#include "core/Result.h"
#include "scene/SceneAssets.h"

namespace scree {

struct FillBenchDesc {
    int width = 1920, height = 1080;
    int rounds = 5;
    int drawsPerRound = 4;
    std::string shaderDir;
};

struct FillResult {
    std::string name;
    int textures = 0;
    int fetches = 0;  // texture fetches per pixel
    double mpixPerSecond = 0.0;
};

// Needs a current GL context; uses the rock and deposit maps of `assets`.
Result<std::vector<FillResult>> runFillBenchmark(const SceneAssets& assets, const FillBenchDesc& desc);

}  // namespace scree
