// scree-bake: bakes an asset's maps from its geometry with OpenVDB (bake/BakeJob.h): cavity,
// ambient occlusion, curvature and a tangent-space normal map from the high-resolution surface
// (the OpenSubdiv limit surface at --high-level, or --high FILE) onto the mesh's UV layout at
// --level. Cached by content: a second run with the same inputs does nothing. Ctrl+C stops it
// and writes nothing. Exit codes: 0 success, 2 bad input or usage, 1 internal failure,
// 130 interrupted.
//
//   scree-bake my_rock.glb -o textures --size 1024
#include "ToolCli.h"

#include <tbb/global_control.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "bake/BakeJob.h"
#include "core/Progress.h"

using namespace scree;

namespace {
std::atomic<bool> gInterrupted{false};
extern "C" void onInterrupt(int) { gInterrupted.store(true); }
}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"Bakes cavity, ambient occlusion, curvature and normal maps for a mesh, from its geometry (OpenVDB).\n"
                 "  scree-bake MESH.obj|.gltf|.glb -o FOLDER [--size 1024] [--maps cavity,ao,curvature,normal]"};
    AssetBakeRequest q;
    std::string maps = "cavity,ao,curvature,normal";
    int size = 1024, threads = 0;
    bool quiet = false, noVdb = false;
    app.add_option("mesh", q.mesh, "The asset's mesh (its cage: the low-resolution mesh the maps are laid out on)")->required();
    app.add_option("-o,--output", q.outDir, "Folder for the maps, the .vdb level set and the cache record")->required();
    app.add_option("--name", q.stem, "File name stem of the maps (default: the mesh's)");
    app.add_option("--object", q.import.object, "Bake one object, group or glTF mesh/node of the file, by name");
    app.add_option("--level", q.level, "Subdivision level the asset renders at (the low mesh)")->check(CLI::Range(0, 6))->capture_default_str();
    app.add_option("--high-level", q.highLevel, "Subdivision level of the high-resolution surface")->check(CLI::Range(0, 6))->capture_default_str();
    app.add_option("--high", q.highMesh, "A high-poly mesh to bake from instead of the limit surface (same placement as MESH)");
    app.add_option("--size", size, "Map width and height in texels")->check(CLI::Range(8, 8192))->capture_default_str();
    app.add_option("--maps", maps, "Which maps, comma-separated: cavity, ao, curvature, normal")->capture_default_str();
    app.add_option("--rays", q.bake.aoRays, "Ambient occlusion rays per texel (cosine-weighted)")->check(CLI::Range(1, 4096))->capture_default_str();
    app.add_option("--ao-distance", q.bake.aoDistance, "Longest occlusion ray, mesh units (0: 0.1 x the bounding-box diagonal)")->check(CLI::Range(0.f, 1e6f))->capture_default_str();
    app.add_option("--cavity-radius", q.bake.cavityRadius, "Radius of the cavity's sphere, mesh units (0: 0.08 x the diagonal)")->check(CLI::Range(0.f, 1e6f))->capture_default_str();
    app.add_option("--cavity-samples", q.bake.cavitySamples, "Points in the cavity's sphere per texel")->check(CLI::Range(1, 4096))->capture_default_str();
    app.add_option("--cage", q.bake.cageDistance, "How far from the low surface the high one is searched, mesh units (0: 0.03 x the diagonal)")->check(CLI::Range(0.f, 1e6f))->capture_default_str();
    app.add_option("--voxels", q.levelSet.voxels, "Level set resolution: voxels along the longest side")->check(CLI::Range(16, 4096))->capture_default_str();
    app.add_option("--padding", q.bake.padding, "Texels of padding across UV seams")->check(CLI::Range(0, 256))->capture_default_str();
    app.add_option("--seed", q.bake.seed, "Seed of the rays and samples")->capture_default_str();
    app.add_option("--threads", threads, "Worker threads (0: all cores); the maps are the same for any count")->check(CLI::Range(0, 256));
    app.add_flag("--force", q.force, "Bake even when the cache says the maps are up to date");
    app.add_flag("--no-vdb", noVdb, "Do not keep the level set (.vdb) for the next bake");
    app.add_flag("-q,--quiet", quiet, "No progress bar");
    if (std::optional<int> rc = parseArgs(app, argc, argv)) return *rc;
    q.keepLevelSet = !noVdb;
    q.bake.width = q.bake.height = size;
    if (q.stem.empty()) q.stem = std::filesystem::path(q.mesh).stem().string();
    q.bake.cavity = q.bake.ao = q.bake.curvature = q.bake.normal = false;
    for (size_t start = 0; start <= maps.size();) {
        size_t comma = maps.find(',', start);
        std::string m = maps.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        if (m == "cavity") q.bake.cavity = true;
        else if (m == "ao") q.bake.ao = true;
        else if (m == "curvature") q.bake.curvature = true;
        else if (m == "normal") q.bake.normal = true;
        else return fail("--maps: unknown map '" + m + "' (cavity, ao, curvature, normal)", 2);
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    std::unique_ptr<tbb::global_control> limit;
    if (threads > 0) limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, threads);

    std::signal(SIGINT, onInterrupt);
    std::signal(SIGTERM, onInterrupt);
    std::string stageName = "start";
    std::mutex stageMutex;
    auto t0 = std::chrono::steady_clock::now();
    std::optional<Result<AssetBakeResult>> result = runWithProgress(
        [&] {
            return std::optional<Result<AssetBakeResult>>(runAssetBake(q, [&](const std::string& s) {
                std::lock_guard<std::mutex> lock(stageMutex);
                stageName = s;
            }));
        },
        gInterrupted, quiet,
        [&] {
            std::lock_guard<std::mutex> lock(stageMutex);
            return stageName;
        });
    if (gInterrupted.load()) {
        std::fprintf(stderr, "scree-bake: interrupted; nothing written\n");
        return 130;
    }
    if (!*result) {
        const std::string& e = result->error();
        return fail(e, e.find("cannot write") != std::string::npos || e.find("cannot create") != std::string::npos ? 1 : 2);
    }
    const AssetBakeResult& r = **result;
    for (const std::string& n : r.notes) std::fprintf(stderr, "note: %s: %s\n", q.mesh.c_str(), n.c_str());
    const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (r.upToDate) {
        std::printf("scree-bake: %s is up to date (%zu files, hashes checked; --force bakes again)\n", q.stem.c_str(), r.written.size());
        return 0;
    }
    std::printf("%-12s %10s\n", "stage", "seconds");
    std::printf("%-12s %10.2f%s\n", "level set", r.levelSetSeconds, r.levelSetReused ? "  (reused .vdb)" : "");
    const char* names[4] = {"cavity", "ao", "curvature", "normal"};
    for (int i = 0; i < 4; ++i)
        if (r.maps.seconds[i] > 0.0) std::printf("%-12s %10.2f\n", names[i], r.maps.seconds[i]);
    std::printf("%-12s %10.2f\n", "total", total);
    std::printf("low %zu triangles, high %zu triangles, %zu active voxels, %zu texels covered, %zu outside the cage\n", r.lowTriangles,
                r.highTriangles, r.activeVoxels, r.maps.texels, r.maps.misses);
    for (const std::string& p : r.written) std::printf("wrote %s\n", p.c_str());
    return 0;
}
