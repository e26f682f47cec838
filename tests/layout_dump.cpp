// Test helper: prints a scene's layout (every instance's id and world matrix, as exact hex
// floats) so the determinism test can compare runs with different numbers of threads.
//   scree_layout_dump SCENE.json [THREADS]     THREADS: TBB's worker limit (default: all cores)
#include <tbb/global_control.h>

#include <cstdio>
#include <cstdlib>
#include <memory>

#include "scene/SceneAssets.h"

int main(int argc, char** argv) {
    if (argc != 2 && argc != 3) return 2;
    std::unique_ptr<tbb::global_control> threads;
    if (argc == 3) threads = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, std::atoi(argv[2]));
    scree::Result<scree::Scene> s = scree::loadScene(argv[1]);
    if (!s) {
        std::fprintf(stderr, "error: %s\n", s.error().c_str());
        return 2;
    }
    scree::Result<scree::SceneAssets> a = scree::loadSceneAssets(*s);
    if (!a) {
        std::fprintf(stderr, "error: %s\n", a.error().c_str());
        return 2;
    }
    for (const scree::ScatterInstance& si : a->scatter.instances) {
        std::printf("%s:%u", s->layers[si.layer].name.c_str(), si.id);
        glm::mat4 m4 = si.matrix();
        const float* m = &m4[0][0];
        for (int k = 0; k < 16; ++k) std::printf(" %a", double(m[k]));
        std::printf("\n");
    }
    for (size_t i = 0; i < s->instances.size(); ++i) {
        std::printf("%u", s->instances[i].id);
        const float* m = &a->instanceMatrices[i][0][0];
        for (int k = 0; k < 16; ++k) std::printf(" %a", double(m[k]));
        std::printf("\n");
    }
    return 0;
}
