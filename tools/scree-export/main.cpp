// scree-export: the level out of Scree — glTF 2.0 (.glb or .gltf) with every rock through
// EXT_mesh_gpu_instancing and its deposit state as custom attributes, a plain instance table
// (CSV or JSON) for engines' own importers, and the level as a web page with the deposit shader
// live (three.js, WebGL 2). README, "scree-export"; docs/ARCHITECTURE.md, "Export".
//
//   scree-export LEVEL.json -o level.glb [--time 4] [--instances csv]
//   scree-export LEVEL.json --web site/          # index.html, level.glb, three.js, the shader
//   scree-export --check level.glb               # our check of EXT_mesh_gpu_instancing
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <optional>
#include <thread>

#include "ToolCli.h"
#include "core/FileIO.h"
#include "core/Log.h"
#include "core/Progress.h"
#include "export/LevelExport.h"
#include "render/ShaderLibrary.h"
#include "world/World.h"

using namespace scree;
namespace fs = std::filesystem;

namespace {
std::atomic<bool> gInterrupted{false};
extern "C" void onInterrupt(int) { gInterrupted.store(true); }

// The web page's files: ours (tools/web/page), the law (shaders/deposit_law.glsl), and three.js
// from the npm package (tools/web/node_modules/three), laid out as the page's import map expects.
std::string webDirectory() {
    if (const char* e = std::getenv("SCREE_WEB_DIR"); e && *e) return e;
    return SCREE_WEB_DIR_DEFAULT;
}
struct WebFile {
    std::string from, to;
};
std::vector<WebFile> webFiles() {
    const std::string web = webDirectory(), three = web + "/node_modules/three/";
    std::vector<WebFile> f;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(web + "/page", ec))
        if (e.is_regular_file()) f.push_back({e.path().string(), e.path().filename().string()});
    f.push_back({defaultShaderDirectory() + "/deposit_law.glsl", "deposit_law.glsl"});
    for (const char* p : {"LICENSE", "build/three.module.js", "build/three.core.js"})
        f.push_back({three + p, std::string("three/") + fs::path(p).filename().string()});
    for (const char* p : {"loaders/GLTFLoader.js", "utils/BufferGeometryUtils.js", "utils/SkeletonUtils.js", "controls/OrbitControls.js"})
        f.push_back({three + "examples/jsm/" + p, std::string("three/addons/") + p});
    return f;
}

// Writes the page into `dir`: every file first into a hidden folder beside them, then renamed into
// place, so an interrupted export leaves the old page (or none), not half of one.
Status writeWeb(const std::string& dir, const std::string& glb) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) return makeError(dir + ": cannot create the folder (" + ec.message() + ")");
    const fs::path tmp = fs::path(dir) / ".scree-export-partial";
    fs::remove_all(tmp, ec);
    std::vector<std::pair<fs::path, fs::path>> moves;
    auto fail = [&](const std::string& e) {
        fs::remove_all(tmp, ec);
        return makeError(e);
    };
    for (const WebFile& f : webFiles()) {
        if (!fs::is_regular_file(f.from))
            return fail(f.from + ": missing (three.js comes from npm: run tools/setup.sh, which installs tools/web/node_modules)");
        const fs::path to = tmp / f.to;
        fs::create_directories(to.parent_path(), ec);
        if (!fs::copy_file(f.from, to, fs::copy_options::overwrite_existing, ec)) return fail(to.string() + ": cannot write (" + ec.message() + ")");
        moves.push_back({to, fs::path(dir) / f.to});
        if (gInterrupted.load()) return fail("interrupted");
    }
    {
        const fs::path to = tmp / "level.glb";
        if (Status s = writeFileAtomic(to.string(), glb); !s) return fail(s.error());
        moves.push_back({to, fs::path(dir) / "level.glb"});
    }
    if (gInterrupted.load()) return fail("interrupted");
    for (auto& [from, to] : moves) {
        fs::create_directories(to.parent_path(), ec);
        fs::rename(from, to, ec);
        if (ec) return fail(to.string() + ": cannot write (" + ec.message() + ")");
    }
    fs::remove_all(tmp, ec);
    return okStatus();
}

template <class F>
auto withProgress(const char* stage, bool quiet, F job) {
    return runWithProgress(job, gInterrupted, quiet, [stage] { return std::string(stage); });
}

double secondsSince(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"Exports a level: glTF 2.0 with instancing (engines, viewers), an instance table, or a web page.\n"
                 "  scree-export LEVEL.json -o OUT.glb|OUT.gltf [--time T] [--instances csv|json]\n"
                 "  scree-export LEVEL.json -o OUT.csv|OUT.json --instances csv|json\n"
                 "  scree-export LEVEL.json --web DIR\n"
                 "  scree-export --check FILE.glb|FILE.gltf"};
    std::string levelPath, outPath, webDir, instances, checkPath;
    std::optional<float> time;
    float cellSize = 0.f;
    bool quiet = false;
    app.add_option("level", levelPath, "The level (scene file)");
    app.add_option("-o,--output", outPath, "The glTF (.glb or .gltf), or with --instances a .csv or .json table");
    app.add_option("--web", webDir, "Write the level as a web page into this folder (index.html, level.glb, three.js, the shader)");
    app.add_option("--time", time, "Export the level as it is at this time on its timeline (seconds; default: the timeline's own time)");
    app.add_option("--instances", instances, "Also write the instance table: csv or json (beside OUT.glb as OUT.instances.csv, or as -o OUT.csv)")
        ->check(CLI::IsMember({"csv", "json"}));
    app.add_option("--cell-size", cellSize, "Metres per scatter cell: one instanced node per layer, asset and cell (0: terrain size / 16, at least 16)")
        ->check(CLI::Range(0.f, 1e5f));
    app.add_option("--check", checkPath, "Check an export's EXT_mesh_gpu_instancing nodes (counts, unit quaternions, finite values, meshes)");
    app.add_flag("-q,--quiet", quiet, "No progress bar");
    std::signal(SIGINT, onInterrupt);
    std::signal(SIGTERM, onInterrupt);
    if (std::optional<int> rc = parseArgs(app, argc, argv)) return *rc;
    if (cellSize != 0.f && cellSize < 0.5f) return fail("--cell-size: at least 0.5 m (or 0: a sixteenth of the terrain)", 2);

    if (!checkPath.empty()) {
        Result<std::string> bytes = readTextFile(checkPath, size_t(4) << 30);
        if (!bytes) return fail(bytes.error(), 2);
        Result<InstancingReport> r = checkLevelGltf(*bytes, checkPath);
        if (!r) return fail(r.error(), 2);
        std::string attrs;
        for (const std::string& a : r->attributes) attrs += (attrs.empty() ? "" : " ") + a;
        std::printf("%s: %zu instanced nodes, %zu instances, attributes: %s\n", checkPath.c_str(), r->nodes, r->instances, attrs.c_str());
        return 0;
    }
    if (levelPath.empty()) return fail("a level is needed (see --help)", 2);
    if (outPath.empty() && webDir.empty()) return fail("nothing to write: give -o OUT.glb, or --web DIR (see --help)", 2);
    const std::string ext = lowerExtension(outPath);
    const bool tableOnly = ext == ".csv" || ext == ".json";
    if (!outPath.empty() && !tableOnly && ext != ".glb" && ext != ".gltf")
        return fail(outPath + ": write .glb or .gltf (or .csv / .json with --instances)", 2);
    if (tableOnly && instances.empty()) instances = ext.substr(1);
    if (tableOnly && "." + instances != ext) return fail(outPath + ": --instances " + instances + " writes a ." + instances + " file", 2);

    const auto t0 = std::chrono::steady_clock::now();
    Result<std::unique_ptr<World>> world = withProgress("loading", quiet, [&] { return World::load(levelPath); });
    if (gInterrupted.load()) {
        std::fprintf(stderr, "scree-export: interrupted; nothing written\n");
        return 130;
    }
    if (!world) return fail(world.error(), 2);
    if (time) {
        if (!std::isfinite(*time)) return fail("--time must be a finite number of seconds", 2);
        (*world)->evaluate(*time);
    }
    const double loadSeconds = secondsSince(t0);
    std::vector<std::pair<std::string, std::string>> files;  // path, bytes

    if (!instances.empty()) {
        Result<std::string> table = withProgress("instance table", quiet, [&] { return instanceTable(**world, instances); });
        if (gInterrupted.load()) {
            std::fprintf(stderr, "scree-export: interrupted; nothing written\n");
            return 130;
        }
        if (!table) return fail(table.error(), 1);
        std::string path = outPath;
        if (!tableOnly) {
            const fs::path base = outPath.empty() ? fs::path(webDir) / "level" : fs::path(outPath).replace_extension();
            path = base.string() + ".instances." + instances;
        }
        files.push_back({path, std::move(*table)});
    }
    LevelExportStats stats;
    std::string glb;  // for the page
    if (!tableOnly || !webDir.empty()) {
        // The page wants a .glb; -o OUT.gltf its text form (a second, quick pass over the world).
        const bool text = !outPath.empty() && ext == ".gltf";
        for (const bool binary : {true, false}) {
            if (binary ? webDir.empty() && text : !text) continue;
            LevelExportOptions o;
            o.binary = binary;
            o.cellSize = cellSize;
            Result<std::string> bytes = withProgress("glTF", quiet, [&] { return exportLevel(**world, o, &stats); });
            if (gInterrupted.load()) {
                std::fprintf(stderr, "scree-export: interrupted; nothing written\n");
                return 130;
            }
            if (!bytes) return fail(levelPath + ": " + bytes.error(), 1);
            if (!tableOnly && !outPath.empty() && binary == (ext == ".glb")) files.push_back({outPath, *bytes});
            if (binary) glb = std::move(*bytes);
        }
    }
    // The page first (staged, renamed into place at the end), then the files: an interruption
    // before the end leaves what was there.
    if (!webDir.empty()) {
        if (Status s = writeWeb(webDir, glb); !s) {
            if (gInterrupted.load()) {
                std::fprintf(stderr, "scree-export: interrupted; nothing written\n");
                return 130;
            }
            return fail(s.error(), s.error().find("missing") != std::string::npos ? 2 : 1);
        }
    }
    for (auto& [path, bytes] : files) {
        if (gInterrupted.load()) {
            std::fprintf(stderr, "scree-export: interrupted; %s not written\n", path.c_str());
            return 130;
        }
        if (Status s = writeFileAtomic(path, bytes); !s) return fail(s.error(), 1);
        std::printf("wrote %s (%zu bytes)\n", path.c_str(), bytes.size());
    }
    if (!webDir.empty())
        std::printf("wrote %s/index.html (with level.glb, %zu bytes; serve it: cd %s && python3 -m http.server)\n", webDir.c_str(), glb.size(),
                    webDir.c_str());
    if (!tableOnly)
        std::printf("%zu instances in %zu instanced nodes, %zu meshes (%zu terrain chunks), %zu images; %.1f bytes per instance "
                    "(attributes %.1f); load %.2f s, export %.2f s, at t = %.3g s\n",
                    stats.instances, stats.instancedNodes, stats.meshes, stats.terrainChunks, stats.images,
                    stats.instances ? double(stats.bytes) / double(stats.instances) : 0.0,
                    stats.instances ? double(stats.instanceBytes) / double(stats.instances) : 0.0, loadSeconds, stats.seconds,
                    double((*world)->time()));
    return 0;
}
