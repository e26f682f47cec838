// scree-editor: placeholder until the editor issue. It loads the scene (same code as the tools)
// and reports what it found, so the editor target links against the engine from day one.
#include <cstdio>

#include "scene/Scene.h"

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: scree-editor SCENE.json\n(the interactive editor is not built yet; use scree-render)\n");
        return 2;
    }
    scree::Result<scree::Scene> s = scree::loadScene(argv[1]);
    if (!s) {
        std::fprintf(stderr, "error: %s\n", s.error().c_str());
        return 2;
    }
    std::printf("%s: %zu instances, %zu cameras (the interactive editor is not built yet)\n", argv[1], s->instances.size(), s->cameras.size());
    return 0;
}
