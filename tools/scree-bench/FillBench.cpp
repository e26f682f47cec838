#include "FillBench.h"

#include <algorithm>

#include "render/FillProbe.h"

namespace scree {

Result<std::vector<FillResult>> runFillBenchmark(const World& world, int width, int height, int rounds, int drawsPerRound) {
    Result<std::unique_ptr<FillProbe>> probe = FillProbe::create(world, width, height);
    if (!probe) return probe.takeError();
    struct Variant {
        ShaderVariant v;
        int textures, fetches;
    };
    const ShadingModel D = ShadingModel::Deposit;
    const Variant variants[] = {
        {{.model = ShadingModel::BasicPhong}, 3, 3},
        {{.model = D, .dropShadow = true, .merged = false}, 8, 8},
        {{.model = D, .dropShadow = false, .merged = false}, 8, 8},
        {{.model = D, .dropShadow = true, .merged = true}, 4, 4},
        {{.model = D, .dropShadow = false, .merged = true}, 4, 4},
        {{.model = D, .dropShadow = true, .merged = true, .mapping = 1}, 4, 6},
        {{.model = D, .dropShadow = true, .merged = true, .shelter = true}, 5, 8},
        {{.model = D, .dropShadow = true, .merged = false, .mapping = 1}, 8, 12},
    };
    // Warm-up: compile, JIT and page in every variant once.
    for (const Variant& v : variants)
        if (Result<double> s = (*probe)->run(v.v, 1); !s) return s.takeError();
    std::vector<std::vector<double>> samples(std::size(variants));
    for (int round = 0; round < rounds; ++round)
        for (size_t vi = 0; vi < std::size(variants); ++vi) {
            Result<double> s = (*probe)->run(variants[vi].v, drawsPerRound);
            if (!s) return s.takeError();
            samples[vi].push_back(double(width) * height * drawsPerRound / *s / 1e6);
        }
    std::vector<FillResult> out;
    for (size_t vi = 0; vi < std::size(variants); ++vi) {
        std::vector<double> v = samples[vi];
        std::sort(v.begin(), v.end());
        const double median = v.empty() ? 0.0 : (v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]));
        const ShaderVariant& sv = variants[vi].v;
        out.push_back({sv.model == ShadingModel::BasicPhong ? "BasicPhong" : "Deposit, " + sv.name(), variants[vi].textures,
                       variants[vi].fetches, median});
    }
    return out;
}

}  // namespace scree
