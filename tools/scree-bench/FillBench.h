// The fill-rate measurement (README "The article's table, beaten"): BasicPhong and the deposit
// shader's variants side by side in one run, interleaved over rounds, medians (docs/ARCHITECTURE.md, "Measuring on these machines").
// The drawing is render/FillProbe's; the rounds, medians and names are here.
#pragma once
#include <string>
#include <vector>

#include "core/Result.h"
#include "world/World.h"

namespace scree {

struct FillResult {
    std::string name;
    int textures = 0;
    int fetches = 0;  // texture fetches per pixel
    double mpixPerSecond = 0.0;
};

Result<std::vector<FillResult>> runFillBenchmark(const World& world, int width, int height, int rounds, int drawsPerRound);

}  // namespace scree
