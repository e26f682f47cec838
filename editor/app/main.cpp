// scree-editor: the interactive editor (editor/app/App.h). Usage:
//   scree-editor [SCENE.json] [--script FILE] [--size WxH]
//   scree-editor --commands      every command: id, keys in force, label, what it does (no window)
// Without a scene it opens the bundled default level. --script replays FILE frame by frame and
// exits with its status (0 passed, 1 an expectation failed, 2 bad input). Needs a display (X11,
// or Xvfb: xvfb-run -a scree-editor ...).
#include <cstdio>
#include <cstring>
#include <string>

#include "App.h"
#include "core/Commands.h"
#include "core/Keymap.h"
#include "core/Prefs.h"

namespace {
// The command table as Markdown, with the keys in force: the defaults, the navigation preset and
// the user's overrides from the preferences (their problems on stderr, as the editor shows them).
int printCommands() {
    using namespace scree::editor;
    CommandRegistry r;
    registerCommands(r);
    Prefs prefs;
    const std::string path = prefsPath();
    if (std::FILE* f = std::fopen(path.c_str(), "rb")) {
        std::fclose(f);
        if (scree::Result<Prefs> p = loadPrefs(path)) prefs = *p;
        else std::fprintf(stderr, "warning: %s (defaults used)\n", p.error().c_str());
    }
    Keymap k = Keymap::defaults(r, prefs.navigation);
    for (const std::string& problem : k.applyOverrides(prefs.keys, r, path)) std::fprintf(stderr, "warning: %s\n", problem.c_str());
    auto cell = [](std::string s) {
        std::string out;
        for (char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
        return out;
    };
    std::printf("| command | keys | label | does |\n|---|---|---|---|\n");
    for (const Command& c : r.all()) {
        std::string keys = k.textFor(c.id);
        if (!keys.empty() && c.where == KeyContext::Timeline) keys += " (over the timeline)";
        std::printf("| `%s%s` | %s | %s | %s |\n", c.id.c_str(), c.args.empty() ? "" : (" " + c.args).c_str(), cell(keys).c_str(), cell(c.label).c_str(),
                    cell(c.help).c_str());
    }
    for (const std::string& slot : navSlots()) std::printf("| `%s` | %s | navigation | held and dragged, or held to fly |\n", slot.c_str(), cell(k.textFor(slot)).c_str());
    return 0;
}
}  // namespace

int main(int argc, char** argv) {
    scree::editor::AppOptions o;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--help" || a == "-h") {
            std::printf("usage: scree-editor [SCENE.json] [--script FILE] [--size WxH]\n       scree-editor --commands   (the commands and their keys, as a table)\n");
            return 0;
        } else if (a == "--commands") {
            return printCommands();
        } else if (a == "--script" && i + 1 < argc) {
            o.script = argv[++i];
            o.loadPrefs = false;
        } else if (a == "--probe" && i + 1 < argc) {
            o.probe = argv[++i];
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
