// scree-editor: the interactive editor (editor/app/App.h). Usage:
//   scree-editor [SCENE.json] [--script FILE] [--size WxH]
// Without a scene it opens the bundled default level. --script replays FILE frame by frame and
// exits with its status (0 passed, 1 an expectation failed, 2 bad input). Needs a display (X11,
// or Xvfb: xvfb-run -a scree-editor ...).
#include <cstdio>
#include <cstring>
#include <string>

#include "App.h"

int main(int argc, char** argv) {
    scree::editor::AppOptions o;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--help" || a == "-h") {
            std::printf("usage: scree-editor [SCENE.json] [--script FILE] [--size WxH]\n");
            return 0;
        } else if (a == "--script" && i + 1 < argc) {
            o.script = argv[++i];
            o.loadPrefs = false;
        } else if (a == "--size" && i + 1 < argc) {
            if (std::sscanf(argv[++i], "%dx%d", &o.width, &o.height) != 2 || o.width < 320 || o.height < 240 || o.width > 8192 || o.height > 8192) {
                std::fprintf(stderr, "error: --size: expected WIDTHxHEIGHT (at least 320x240), got \"%s\"\n", argv[i]);
                return 2;
            }
        } else if (!a.empty() && a[0] == '-') {
            std::fprintf(stderr, "error: unknown option \"%s\" (usage: scree-editor [SCENE.json] [--script FILE] [--size WxH])\n", a.c_str());
            return 2;
        } else if (o.scene.empty()) {
            o.scene = a;
        } else {
            std::fprintf(stderr, "error: more than one scene given (\"%s\" and \"%s\")\n", o.scene.c_str(), a.c_str());
            return 2;
        }
    }
    scree::editor::App app(std::move(o));
    return app.run();
}
