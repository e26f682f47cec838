// Test helper: prints a scene's layout (every drawn instance's address and world matrix, as exact
// hex floats) so the determinism test can compare runs with different numbers of threads.
//   scree_layout_dump SCENE.json [THREADS]     THREADS: TBB's worker limit (default: all cores)
#include <tbb/global_control.h>

#include <cstdio>
#include <cstdlib>
#include <memory>

#include "world/World.h"

int main(int argc, char** argv) {
    if (argc != 2 && argc != 3) return 2;
    std::unique_ptr<tbb::global_control> threads;
    if (argc == 3) threads = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, std::atoi(argv[2]));
    scree::Result<std::unique_ptr<scree::World>> w = scree::World::load(argv[1]);
    if (!w) {
        std::fprintf(stderr, "error: %s\n", w.error().c_str());
        return 2;
    }
    const scree::InstanceTable& t = (*w)->table();
    for (size_t row = 0; row < t.size(); ++row) {
        std::printf("%s", (*w)->addressOf(row).str().c_str());
        const float* m = &t.model[row][0][0];
        for (int k = 0; k < 16; ++k) std::printf(" %a", double(m[k]));
        // The resolved deposit block too: variation is part of the layout's look.
        const float* d = reinterpret_cast<const float*>(&t.deposit[row]);
        for (size_t k = 0; k < sizeof(scree::DepositParams) / sizeof(float); ++k) std::printf(" %a", double(d[k]));
        std::printf("\n");
    }
    return 0;
}
