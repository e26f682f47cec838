// scree-bench: performance figures for this machine, as a table (or JSON lines with --json).
// CPU rows use Google Benchmark (repetitions, median of the adjusted real time); the GL rows
// repeat and take medians; the fill rows interleave the shading variants over several rounds in
// one run (docs/ARCHITECTURE.md, "Measuring on these machines").
#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

#include "ToolCli.h"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <thread>
#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>

#include "FillBench.h"
#include "asset/MeshImport.h"
#include "asset/Subdivision.h"
#include "bake/Bake.h"
#include "core/Noise.h"
#include "render/GlContext.h"
#include "render/Renderer.h"
#include "scatter/Scatter.h"
#include "scene/Scene.h"
#include "world/World.h"
#include "export/LevelExport.h"

using namespace scree;

namespace {

struct Row {
    std::string name;
    double value;
    std::string unit;
    std::string note;
};

// Collects Google Benchmark's aggregate (median) results instead of printing its own report.
class Collector : public benchmark::BenchmarkReporter {
public:
    std::vector<Row>* rows;
    bool ReportContext(const Context&) override { return true; }
    void ReportRuns(const std::vector<Run>& runs) override {
        for (const Run& r : runs) {
            if (r.run_type != Run::RT_Aggregate || r.aggregate_name != "median") continue;
            std::string name = r.run_name.function_name;
            double ms = r.GetAdjustedRealTime() * (r.time_unit == benchmark::kMicrosecond ? 1e-3 : r.time_unit == benchmark::kNanosecond ? 1e-6 : 1.0);
            rows->push_back({name, ms, "ms", "median of " + std::to_string(r.repetitions) + " repetitions"});
        }
    }
};

bool matches(const std::string& name, const std::string& filter) { return filter.empty() || name.find(filter) != std::string::npos; }

double median(std::vector<double> t) {
    std::sort(t.begin(), t.end());
    return t.empty() ? 0.0 : t[t.size() / 2];
}

template <class F>
double medianMs(int reps, F&& f) {
    std::vector<double> t;
    for (int i = 0; i < reps; ++i) {
        auto t0 = std::chrono::steady_clock::now();
        f();
        t.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
    return median(t);
}

double msSince(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// A scatter layer with every rule active: slope and altitude ranges, a density mask, no overlap,
// alignment, random orientation, scale jitter and sink.
ScatterLayer benchLayer() {
    ScatterLayer L;
    L.id = 1;
    L.name = "bench";
    L.seed = 5;
    L.density = 100.f;  // per 100 m²: 1 per m², a dense field of stones
    L.spacing = 0.8f;   // the candidates (~1.3 per m²) are thinned to the density and the mask
    L.slope = {0.f, 35.f};
    L.scale = {0.15f, 0.22f};
    L.scaleJitter = glm::vec3(0.1f);
    L.align = 0.7f;
    L.rotation = RotationMode::Random;
    L.sink = 0.15f;
    return L;
}

Image benchMask() {
    Image m(256, 256, 1);
    for (int y = 0; y < 256; ++y)
        for (int x = 0; x < 256; ++x) {
            float v = fbm2(glm::vec2(float(x), float(y)) / 64.f, {.octaves = 3, .seed = 9});
            m.at(x, y)[0] = std::clamp(0.8f + 2.f * v, 0.f, 1.f);  // mostly full density, with bare patches
        }
    return m;
}

// The default terrain with one layer of n small rocks (the frame rows and the 10^5-row edit).
// The drawn rocks' share of each LOD, "L0 3% L1 20% ..." (LODs no rock used left out).
std::string lodShares(const FrameStats& st) {
    std::string out;
    for (int l = 0; l < kMaxRockLods; ++l) {
        if (!st.lodInstances[l]) continue;
        char b[32];
        std::snprintf(b, sizeof b, "%sL%d %.0f%%", out.empty() ? "" : " ", l, 100.0 * double(st.lodInstances[l]) / double(std::max<size_t>(st.instances, 1)));
        out += b;
    }
    if (st.impostorInstances) {
        char b[40];
        std::snprintf(b, sizeof b, "%simpostors %.0f%%", out.empty() ? "" : " ", 100.0 * double(st.impostorInstances) / double(std::max<size_t>(st.instances, 1)));
        out += b;
    }
    return out.empty() ? "-" : out;
}

// The main pass's pipeline statistics for one more frame of a row (not timed: the query waits).
void addPipelineRows(std::vector<Row>& rows, const std::string& name, Renderer& r, const World& w, const Camera& cam, RenderOptions o) {
    o.pipelineStats = true;
    (void)r.renderImage(w, cam, o);
    const FrameStats& st = r.lastStats();
    if (!st.pipelineCounted) {
        rows.push_back({name + ": pipeline", 0.0, "-", "not measured: no ARB_pipeline_statistics_query"});
        return;
    }
    auto add = [&](const char* part, const PipelineCounts& c) {
        char note[200];
        std::snprintf(note, sizeof note, "%.2f M primitives submitted, %.2f M rasterised, %.2f M fragment invocations", double(c.primitives) * 1e-6,
                      double(c.clipped) * 1e-6, double(c.fragments) * 1e-6);
        rows.push_back({name + ": " + part + " vertices", double(c.vertices) * 1e-6, "M", note});
    };
    add("terrain", st.terrainCounts);
    add("rocks", st.rockCounts);
}

Scene withRocks(const Scene& base, int n) {
    Scene s = base;
    s.timeline = {};  // the default level's tracks name its own layers
    ScatterLayer L;
    L.id = 1;
    L.name = "bench";
    L.seed = 8;
    L.count = n;
    L.spacing = 0.3f;
    L.scale = {0.12f, 0.25f};
    L.rotation = RotationMode::Random;
    L.avoidOverlap = false;
    L.asset = s.assets.front().name;
    s.layers = {L};
    return s;
}

// tools/big-level.py's level in code: the default terrain stretched so that one layer of n small
// boulders fits at the bundled level's density, no other layer, no timeline.
Scene bigLevel(const Scene& base, int n) {
    Scene s = base;
    s.timeline = {};
    s.instances.clear();
    const float spacing = 0.5f, size = std::max(128.f, std::sqrt(1.5f * float(n) / 0.7f) * spacing);
    s.terrain.height *= size / s.terrain.size;
    s.terrain.size = size;
    ScatterLayer L;
    L.id = 1;
    L.name = "rocks";
    L.seed = 8;
    L.count = n;
    L.spacing = spacing;
    L.scale = {0.12f, 0.3f};
    L.rotation = RotationMode::Random;
    L.align = 1.f;
    L.sink = 0.2f;
    L.avoidOverlap = false;
    L.asset = s.assets.front().name;
    s.layers = {L};
    for (Camera& c : s.cameras) {  // as tools/big-level.py: the views grow with the terrain
        c.position *= size / 128.f;
        c.target *= size / 128.f;
        c.farPlane = std::max(c.farPlane, 4.f * size);
    }
    return s;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"Scree benchmarks: prints a table of figures for this machine."};
    bool json = false;
    std::string filter, scenePath = std::string(SCREE_CONTENT_DIR_DEFAULT) + "/scenes/default.json";
    int rounds = 7, threads = 0;
    app.add_flag("--json", json, "One JSON object per line instead of a table");
    app.add_option("--filter", filter, "Only rows whose name contains TEXT");
    app.add_option("--scene", scenePath, "Scene for the load, first-frame, edit and fill rows")->capture_default_str();
    app.add_option("--rounds", rounds, "Interleaved rounds of the fill measurement")->check(CLI::Range(1, 100))->capture_default_str();
    app.add_option("--threads", threads, "Worker threads for the parallel parts (0: all cores)")->check(CLI::Range(0, 256));
    float impostorTexelPixels = RenderOptions{}.impostorTexelPixels;
    app.add_option("--impostor-texel-pixels", impostorTexelPixels,
                   "The frame and viewport rows' impostor switch (RenderOptions::impostorTexelPixels; 0: no impostors)")
        ->capture_default_str();
    if (std::optional<int> rc = parseArgs(app, argc, argv)) return *rc;
    std::unique_ptr<tbb::global_control> limit;
    if (threads > 0) limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, threads);

    std::vector<Row> rows;
    Result<Scene> scene = loadScene(scenePath);
    if (!scene) return fail(scene.error(), 2);
    std::string meshPath = scene->resolve(scene->assets.front().mesh);
    Result<PolyMesh> cage = importMesh(meshPath);
    if (!cage) return fail(cage.error(), 2);

    // [CPU rows] through Google Benchmark.
    int registered = 0;
    for (int level = 1; level <= 3; ++level) {
        std::string name = "subdivide rock, level " + std::to_string(level);
        if (!matches(name, filter)) continue;
        ++registered;
        benchmark::RegisterBenchmark(name.c_str(), [&, level](benchmark::State& st) {
            for (auto _ : st) {
                Result<TriMesh> m = subdivide(*cage, {.level = level}, meshPath);
                benchmark::DoNotOptimize(m);
            }
        })->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
    }
    if (matches("scene load (JSON + world)", filter) && ++registered)
        benchmark::RegisterBenchmark("scene load (JSON + world)", [&](benchmark::State& st) {
            for (auto _ : st) {
                Result<std::unique_ptr<World>> w = World::load(scenePath);
                benchmark::DoNotOptimize(w);
            }
        })->Unit(benchmark::kMillisecond)->Repetitions(3)->Iterations(1)->ReportAggregatesOnly(true);
    // Google Benchmark prints an error when no row matches (a --filter for other rows): run it
    // only with rows.
    if (registered > 0) {
        int bargc = 1;
        char arg0[] = "scree-bench";
        char* bargv[] = {arg0, nullptr};
        benchmark::Initialize(&bargc, bargv);
        Collector c;
        c.rows = &rows;
        benchmark::RunSpecifiedBenchmarks(&c);
        benchmark::Shutdown();
    }

    // [Bake rows] the bundled rock's bakes at 1024^2 (scree-bake's defaults: the level-5 limit
    // surface, 384 voxels, 128 AO rays), on one thread and on every core: each measured once
    // (they take seconds), so single-run figures, not medians.
    const bool anyBake = matches("bake level set", filter) || matches("bake cavity", filter) || matches("bake ao", filter) ||
                         matches("bake normal", filter);
    if (anyBake) {
        Result<TriMesh> low = subdivide(*cage, {.level = 3}, meshPath);
        Result<TriMesh> high = subdivide(*cage, {.level = 5}, meshPath);
        if (!low || !high) return fail(!low ? low.error() : high.error(), 2);
        low->computeBounds();
        const TriangleSoup soup = surfaceOf(*high);
        const int cores = int(std::thread::hardware_concurrency());
        for (int t : {1, cores}) {
            tbb::global_control one(tbb::global_control::max_allowed_parallelism, size_t(t));
            const std::string suffix = t == 1 ? ", 1 thread" : ", " + std::to_string(t) + " threads";
            auto t0 = std::chrono::steady_clock::now();
            Result<SurfaceField> field = buildSurfaceField(soup, {});
            const double levelSet = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            if (!field) return fail(field.error(), 1);
            if (matches("bake level set" + suffix, filter))
                rows.push_back({"bake level set (rock, level 5, 384 voxels)" + suffix, levelSet, "s",
                                std::to_string(soup.triangles.size()) + " triangles, " + std::to_string(field->activeVoxels()) + " voxels"});
            struct Map {
                const char* name;
                int slot;
                BakeDesc d;
            };
            const Map maps[] = {{"bake cavity 1024^2", 0, {.ao = false, .curvature = false, .normal = false}},
                                {"bake ao 1024^2 (128 rays)", 1, {.cavity = false, .curvature = false, .normal = false}},
                                {"bake normal 1024^2", 3, {.cavity = false, .ao = false, .curvature = false}}};
            for (const Map& m : maps) {
                if (!matches(std::string(m.name) + suffix, filter)) continue;
                Result<BakedMaps> b = bakeMaps(*low, *field, m.d);
                if (!b) return fail(b.error(), 1);
                rows.push_back({std::string(m.name) + suffix, b->seconds[m.slot], "s", std::to_string(b->texels) + " texels"});
            }
        }
    }

    Result<std::unique_ptr<World>> world = World::create(*scene);
    if (!world) return fail(world.error(), 2);

    // [Scatter rows] one layer, every rule on (the parallel parts on every core unless --threads).
    // The terrain grows with the count so the density stays that of a real level: 10^6 instances
    // cover about a square kilometre.
    const Image mask = benchMask();
    for (int exp = 4; exp <= 6; ++exp) {
        std::string name = "scatter 10^" + std::to_string(exp) + " instances";
        if (!matches(name, filter)) continue;
        const double target = std::pow(10.0, exp);
        float size = float(std::sqrt(target / 0.6));
        ScatterLayer L = benchLayer();
        ScatterInput in;
        in.assetRadius = (*world)->rock().radius;
        in.supportPoints = (*world)->rock().supportPoints;
        in.masks = {&mask};
        Result<ScatterResult> r = makeError("");
        Heightfield field;
        for (int calibrate = 0; calibrate < 3; ++calibrate) {  // size the terrain for the target count
            field = Heightfield::generate({.size = size, .resolution = 1025, .height = size * 0.15f, .seed = 3, .octaves = 6,
                                           .frequency = 4.f / size, .ridged = 0.3f, .warp = size * 0.02f});
            L.altitude = {field.minHeight() + 0.05f * (field.maxHeight() - field.minHeight()),
                          field.maxHeight() - 0.05f * (field.maxHeight() - field.minHeight())};
            in.terrain = &field;
            r = scatterLayers({L}, in);
            if (!r) return fail(r.error(), 1);
            size *= float(std::sqrt(target / double(std::max<size_t>(r->instances.size(), 1))));
        }
        size_t placed = 0;
        double ms = medianMs(3, [&] {
            r = scatterLayers({L}, in);
            placed = r->instances.size();
        });
        const ScatterLayerStats& st = r->stats[0];
        char note[240];
        std::snprintf(note, sizeof note, "%zu placed, %.2f M/s; %.0f m square, %zu candidates (tiles), rejected: slope %zu, altitude %zu, density+mask %zu, overlap %zu",
                      placed, double(placed) / ms * 1e-3, double(field.size()), st.candidates, st.rejectedSlope, st.rejectedAltitude,
                      st.rejectedDensity, st.rejectedOverlap);
        rows.push_back({name, ms, "ms", note});
        // The same with stones three times the size: footprints wider than half the spacing, so
        // the no-overlap test runs candidate by candidate (it is skipped above, where no two
        // candidates can overlap).
        {
            ScatterLayer big = L;
            big.scale *= 3.f;
            Result<ScatterResult> rb = makeError("");
            double msb = medianMs(3, [&] { rb = scatterLayers({big}, in); });
            char noteb[160];
            std::snprintf(noteb, sizeof noteb, "%zu placed, %zu refused by the overlap test; stones 3x the size", rb->instances.size(),
                          rb->stats[0].rejectedOverlap);
            rows.push_back({name + ", overlap tested", msb, "ms", noteb});
        }
        // After a rule edit (the slope range), the candidates cached: the layer is re-thinned.
        {
            ScatterCache cache;
            in.cache = &cache;
            ScatterResult kept;
            (void)rescatterFrom({L}, in, 0, kept);  // fills the cache
            size_t placed2 = 0;
            // The world re-thins its own result in place: the copies it starts from are made
            // outside the timed part.
            std::vector<ScatterResult> copies(3, kept);
            int round = 0;
            ScatterLayer edited = L;
            edited.slope.y = 34.f;
            const std::vector<ScatterLayer> editedLayers{edited};
            double ms2 = medianMs(3, [&] {
                ScatterResult& e = copies[size_t(round++)];
                (void)rescatterFrom(editedLayers, in, 0, e);
                placed2 = e.instances.size();
            });
            in.cache = nullptr;
            char note2[96];
            std::snprintf(note2, sizeof note2, "%zu placed, %.2f M/s; rules only, after an edit", placed2, double(placed2) / ms2 * 1e-3);
            rows.push_back({name + ", after a rule edit", ms2, "ms", note2});
        }
        if (exp == 6) {
            rows.push_back({"memory per instance, scatter", double(r->instances.capacity() * sizeof(ScatterInstance) + r->footprints.capacity() * sizeof(glm::vec3)) / double(placed),
                            "bytes", "the scatter result (position, rotation, scale, ids) and its footprints"});
            rows.push_back({"memory per instance, world row", double(sizeof(RowId) + sizeof(glm::mat4) + sizeof(DepositParams) + sizeof(int32_t) + sizeof(glm::vec3)),
                            "bytes", "id, matrix, resolved deposit block, preset, shelter direction"});
            rows.push_back({"memory per instance, GPU", double(gpuBytesPerInstance()), "bytes",
                            "packed instance row (64-bit rotation, half-float deposit) + the cull's sphere, asset, code, visible list"});
        }
    }

    // [Export rows] scree-export's glTF (EXT_mesh_gpu_instancing, one node per layer, asset and
    // cell) of a level of n rocks; the level is built first (not timed).
    for (int n : {100000, 1000000}) {
        const std::string name = "export glTF, " + std::string(n == 100000 ? "10^5" : "10^6") + " rocks";
        if (!matches(name, filter)) continue;
        Result<std::unique_ptr<World>> w = World::create(bigLevel(*scene, n));
        if (!w) return fail(w.error(), 1);
        LevelExportStats st;
        double ms = medianMs(3, [&] { (void)exportLevel(**w, {}, &st); });
        char note[200];
        std::snprintf(note, sizeof note, "%zu rocks in %zu nodes, %.1f MB: %.1f bytes per rock (%.1f of attributes)", st.instances,
                      st.instancedNodes, double(st.bytes) * 1e-6, double(st.bytes) / double(st.instances), double(st.instanceBytes) / double(st.instances));
        rows.push_back({name, ms, "ms", note});
        rows.push_back({name + ", bytes per rock", double(st.bytes) / double(st.instances), "bytes", "whole .glb / rocks (terrain, meshes, textures included)"});
    }

    // [Web rows] the exported page opening a 10^5-rock level in headless Chromium (WebGL 2 on
    // SwiftShader, the CPU): tools/big-level.py's level, scree-export --web, tests/web/page_test.mjs.
    // Needs node, chromium and tools/web/node_modules (tools/setup.sh); skipped with a note otherwise.
    if (matches("web page, 10^5 rocks", filter)) {
        const std::string src = SCREE_SOURCE_DIR, dir = (std::filesystem::temp_directory_path() / "scree-bench-web").string();
        const std::string cmd = "python3 '" + src + "/tools/big-level.py' 100000 '" + dir + ".json' >/dev/null && '" + SCREE_EXPORT_TOOL +
                                "' '" + dir + ".json' --web '" + dir + "' -q >/dev/null && node '" + src +
                                "/tests/web/page_test.mjs' --serve '" + dir + "' --camera main --width 960 --height 540 --timeout 600 2>&1";
        std::string out;
        if (FILE* p = popen(cmd.c_str(), "r")) {
            char buf[512];
            while (std::fgets(buf, sizeof buf, p)) out += buf;
            pclose(p);
        }
        double ready = 0, load = 0, frame = 0;
        const size_t at = out.find("view ready in ");
        if (at != std::string::npos &&
            std::sscanf(out.c_str() + at, "view ready in %lf s, load %lf s, first_frame %lf s", &ready, &load, &frame) == 3) {
            rows.push_back({"web page, 10^5 rocks: load level.glb", load * 1000.0, "ms", "fetch, parse, buffers and textures (three.js)"});
            rows.push_back({"web page, 10^5 rocks: first frame 960x540", frame * 1000.0, "ms", "headless Chromium, WebGL 2 on SwiftShader (CPU)"});
        } else {
            std::string last = out.substr(out.rfind('\n', out.size() >= 2 ? out.size() - 2 : 0) + 1);
            while (!last.empty() && last.back() == '\n') last.pop_back();
            rows.push_back({"web page, 10^5 rocks", 0.0, "-", "not measured: " + (last.empty() ? std::string("no output") : last)});
        }
    }

    // [GL rows]
    Result<std::unique_ptr<GlContext>> ctx = GlContext::createHeadless();
    if (!ctx) return fail(ctx.error(), 1);
    const std::string device = (*ctx)->renderer();
    if (matches("first frame", filter)) {
        // From a fresh renderer: shader compilation, upload, one frame at the scene's size, readback.
        auto t0 = std::chrono::steady_clock::now();
        auto r = Renderer::create();
        if (!r) return fail(r.error(), 1);
        Result<Image> img = (*r)->renderImage(**world, *scene->findCamera(""), {});
        if (!img) return fail(img.error(), 1);
        char note[96];
        std::snprintf(note, sizeof note, "%dx%d, %d samples, compile+upload+draw+readback", scene->render.width, scene->render.height,
                      scene->render.samples);
        rows.push_back({"first frame", msSince(t0), "ms", note});
    }
    // Frame time against instance count: the default terrain and one layer of N rocks.
    for (int n : {1000, 10000, 100000}) {
        std::string name = "frame 1280x720, " + std::to_string(n) + " rocks";
        if (!matches(name, filter)) continue;
        Result<std::unique_ptr<World>> w = World::create(withRocks(*scene, n));
        if (!w) return fail(w.error(), 1);
        auto r = Renderer::create();
        if (!r) return fail(r.error(), 1);
        RenderOptions o{.width = 1280, .height = 720};
        o.impostorTexelPixels = impostorTexelPixels;
        (void)(*r)->renderImage(**w, *scene->findCamera(""), o);  // warm-up: programs, buffers, maps
        double ms = medianMs(3, [&] { (void)(*r)->renderImage(**w, *scene->findCamera(""), o); });
        const FrameStats& st = (*r)->lastStats();
        char note[260];
        std::snprintf(note, sizeof note, "%d draw calls (%d shadow), %zu drawn / %zu culled (%zu behind the terrain), by LOD %s, %.2f M triangles, %d samples%s",
                      st.drawCalls, st.shadowDrawCalls, st.instances, st.culled, st.occluded, lodShares(st).c_str(), double(st.triangles) * 1e-6,
                      scene->render.samples, st.gpuCulled ? ", GPU cull" : ", CPU cull");
        rows.push_back({name, ms, "ms", note});
        addPipelineRows(rows, name, **r, **w, *scene->findCamera(""), o);
        if (n == 100000) {  // the same frame culled on the CPU (no depth pyramid), for the comparison
            RenderOptions cpu = o;
            cpu.gpuCull = false;
            (void)(*r)->renderImage(**w, *scene->findCamera(""), cpu);
            const double cms = medianMs(3, [&] { (void)(*r)->renderImage(**w, *scene->findCamera(""), cpu); });
            rows.push_back({name + ", culled on the CPU", cms, "ms", std::to_string((*r)->lastStats().instances) + " drawn"});
        }
    }

    // 10^6 rocks (tools/big-level.py's level) at 640x360, 4 samples; the process's peak memory
    // (the level, its world and the GPU copies) after the frames.
    if (matches("frame 640x360, 10^6 rocks", filter)) {
        rusage before{};
        getrusage(RUSAGE_SELF, &before);
        Result<std::unique_ptr<World>> w = World::create(bigLevel(*scene, 1000000));
        if (!w) return fail(w.error(), 1);
        rusage worldMade{};
        getrusage(RUSAGE_SELF, &worldMade);
        auto r = Renderer::create();
        if (!r) return fail(r.error(), 1);
        RenderOptions o{.width = 640, .height = 360, .samples = 4};
        o.impostorTexelPixels = impostorTexelPixels;
        const Camera cam = *(*w)->scene().findCamera("");
        (void)(*r)->renderImage(**w, cam, o);
        double ms = medianMs(3, [&] { (void)(*r)->renderImage(**w, cam, o); });
        const FrameStats& st = (*r)->lastStats();
        rusage ru{};
        getrusage(RUSAGE_SELF, &ru);
        char note[360];
        std::snprintf(note, sizeof note, "%zu drawn / %zu culled (%zu behind the terrain), by LOD %s, %.2f M triangles; peak memory %.0f MB (%.0f before the level, %.0f with its world)",
                      st.instances, st.culled, st.occluded, lodShares(st).c_str(), double(st.triangles) * 1e-6, double(ru.ru_maxrss) / 1024.0,
                      double(before.ru_maxrss) / 1024.0, double(worldMade.ru_maxrss) / 1024.0);
        rows.push_back({"frame 640x360, 10^6 rocks", ms, "ms", note});
        addPipelineRows(rows, "frame 640x360, 10^6 rocks", **r, **w, cam, o);
        RenderOptions cpu = o;  // the same frame culled on the CPU (no depth pyramid), for the comparison
        cpu.gpuCull = false;
        (void)(*r)->renderImage(**w, cam, cpu);
        const double cms = medianMs(3, [&] { (void)(*r)->renderImage(**w, cam, cpu); });
        rows.push_back({"frame 640x360, 10^6 rocks, culled on the CPU", cms, "ms", std::to_string((*r)->lastStats().instances) + " drawn"});
    }

    // [Edit rows] an edit to new pixels: apply (document + world), upload (sync), and a 960x540
    // one-sample frame, on the default level (still); medians over alternating values.
    if (matches("edit", filter) || matches("timeline", filter) || matches("key drag", filter)) {
        auto r = Renderer::create();
        if (!r) return fail(r.error(), 1);
        Result<std::unique_ptr<RenderTarget>> target = RenderTarget::create(960, 540, 1);
        if (!target) return fail(target.error(), 1);
        // The level still (its timeline cleared): an edit of an animated property would change
        // nothing on screen, the track wins. With tracks an edit also copies the document.
        Scene stillScene = *scene;
        stillScene.timeline = {};
        Result<std::unique_ptr<World>> still = World::create(std::move(stillScene));
        if (!still) return fail(still.error(), 1);
        World& w = **still;
        const Camera cam = *scene->findCamera("");
        const RenderOptions o;
        if (Status s = (*r)->render(w, cam, o, **target); !s) return fail(s.error(), 1);
        (*r)->finish();
        struct EditCase {
            std::string name;
            Address address;
            PropValue a, b;
            World* world;
        };
        // One scattered instance of the first layer (its override record made by a first edit).
        const ScatterLayer& L0 = scene->layers.front();
        const long firstRow = long(w.table().layerBegin[0]);
        const Address one = w.addressOf(size_t(firstRow)).with(Block::Deposit, "coverage");
        (void)w.apply(setProperty(one, 0.3f));
        const Address slope = Address::layer(scene->layers.back().id).with("slope");
        const glm::vec2 s0 = scene->layers.back().slope;
        std::vector<EditCase> cases = {
            {"edit: one instance's coverage", one, 0.7f, 0.3f, &w},
            {"edit: one layer's coverage (" + std::to_string(w.table().layerBegin[1] - w.table().layerBegin[0]) + " rows)",
             Address::layer(L0.id).with(Block::Deposit, "coverage"), 0.62f, 0.38f, &w},
            {"edit: a layer's slope rule", slope, glm::vec2(s0.x, s0.y - 6.f), s0, &w},
            {"edit: the sun direction", Address::of(ObjectKind::Sun).with("direction"), glm::vec3(0.5f, 0.7f, 0.2f), scene->sun.direction, &w},
        };
        for (const EditCase& c : cases) {
            if (!matches(c.name, filter) && !matches("edit", filter)) continue;
            std::vector<double> apply, upload, frame;
            size_t bytes = 0;
            int shadow = 0, shelter = 0;
            for (int k = 0; k < 9; ++k) {
                auto t0 = std::chrono::steady_clock::now();
                Result<Edit> inv = c.world->apply(setProperty(c.address, k % 2 ? c.b : c.a));
                if (!inv) return fail(inv.error(), 1);
                apply.push_back(msSince(t0));
                t0 = std::chrono::steady_clock::now();
                (void)(*r)->sync(*c.world);
                (*r)->finish();
                upload.push_back(msSince(t0));
                bytes = (*r)->lastSync().bytesUploaded;
                t0 = std::chrono::steady_clock::now();
                (void)(*r)->render(*c.world, cam, o, **target);
                (*r)->finish();
                frame.push_back(msSince(t0));
                shadow += (*r)->lastStats().shadowRefreshed;
                shelter += (*r)->lastStats().shelterRefreshed;
            }
            char note[200];
            std::snprintf(note, sizeof note, "apply %.3f ms + upload %.3f ms (%zu bytes) + frame %.1f ms; maps re-rendered: shadow %d/9, shelter %d/9",
                          median(apply), median(upload), bytes, median(frame), shadow, shelter);
            rows.push_back({c.name, median(apply) + median(upload) + median(frame), "ms", note});
            rows.push_back({c.name + ", apply + upload", median(apply) + median(upload), "ms", std::to_string(bytes) + " bytes uploaded"});
        }
        // A 100 000-instance layer's coverage: apply + upload (the target is under 5 ms).
        if (matches("edit", filter)) {
            Result<std::unique_ptr<World>> big = World::create(withRocks(*scene, 100000));
            if (!big) return fail(big.error(), 1);
            (void)(*r)->render(**big, cam, o, **target);
            (*r)->finish();
            std::vector<double> t;
            size_t bytes = 0;
            for (int k = 0; k < 9; ++k) {
                auto t0 = std::chrono::steady_clock::now();
                (void)(*big)->apply(setProperty(Address::layer(1).with(Block::Deposit, "coverage"), k % 2 ? 0.4f : 0.6f));
                (void)(*r)->sync(**big);
                (*r)->finish();
                t.push_back(msSince(t0));
                bytes = (*r)->lastSync().bytesUploaded;
            }
            rows.push_back({"edit: a 100 000-instance layer's coverage, apply + upload", median(t), "ms", std::to_string(bytes) + " bytes uploaded"});
        }
        // The timeline: 100 000 instances playing one coverage track spread over them (random
        // offsets), evaluate + upload per frame of a playback (the target is under 5 ms).
        if (matches("timeline", filter) || matches("edit", filter)) {
            Scene s = withRocks(*scene, 100000);
            Track tr;
            tr.target = "layers/1/deposit/coverage";
            Key k0, k1;
            k0.value = PropValue(0.f);
            k1.time = 4.f;
            k1.value = PropValue(0.8f);
            tr.keys = {k0, k1};
            tr.spread.field = SpreadField::Random;
            tr.spread.duration = 2.f;
            s.timeline.duration = 6.f;
            s.timeline.tracks = {tr};
            Result<std::unique_ptr<World>> big = World::create(std::move(s));
            if (!big) return fail(big.error(), 1);
            (void)(*r)->render(**big, cam, o, **target);
            (*r)->finish();
            std::vector<double> ev, up;
            size_t bytes = 0;
            for (int k = 0; k < 24; ++k) {
                auto t0 = std::chrono::steady_clock::now();
                (*big)->evaluate(1.f + float(k) / 24.f);
                ev.push_back(msSince(t0));
                t0 = std::chrono::steady_clock::now();
                (void)(*r)->sync(**big);
                (*r)->finish();
                up.push_back(msSince(t0));
                bytes = (*r)->lastSync().bytesUploaded;
            }
            char note[160];
            std::snprintf(note, sizeof note, "evaluate %.3f ms + upload %.3f ms (%zu bytes), 24 frames of playback", median(ev), median(up), bytes);
            rows.push_back({"timeline: 100 000 instances, a spread coverage track, evaluate + upload", median(ev) + median(up), "ms", note});
        }
        // A key drag in the timeline panel: one key of a layer's coverage track moved a frame at
        // a time (the frames of a drag), apply + upload, with the playhead where the track plays.
        if (matches("timeline", filter) || matches("key drag", filter)) {
            auto drag = [&](World& w, const std::string& track, size_t keyIndex, float playhead, const std::string& name) -> int {
                w.evaluate(playhead);
                (void)(*r)->render(w, cam, o, **target);
                (*r)->finish();
                std::vector<double> ap, up;
                size_t bytes = 0, resolved = 0;
                for (int k = 0; k < 12; ++k) {
                    const Timeline& tl = w.scene().timeline;
                    size_t ti = 0;
                    while (ti < tl.tracks.size() && tl.tracks[ti].target != track) ++ti;
                    if (ti == tl.tracks.size()) return fail("bench: no track on " + track, 1);
                    const float frame = 1.f / tl.fps;
                    // The key by its id, moved a frame (as the timeline panel's drag does).
                    Key moved = tl.tracks[ti].keys[keyIndex];
                    moved.time += (k % 2 ? -frame : frame);
                    const Edit e{SetKey{track, moved.id, moved}, "Move keys"};
                    auto t0 = std::chrono::steady_clock::now();
                    Result<Edit> inv = w.apply(e);
                    if (!inv) return fail(inv.error(), 1);
                    ap.push_back(msSince(t0));
                    resolved = w.stats().rowsResolved;
                    t0 = std::chrono::steady_clock::now();
                    (void)(*r)->sync(w);
                    (*r)->finish();
                    up.push_back(msSince(t0));
                    bytes = (*r)->lastSync().bytesUploaded;
                }
                char note[200];
                std::snprintf(note, sizeof note, "apply %.3f ms + upload %.3f ms; %zu rows resolved, %zu bytes uploaded", median(ap), median(up), resolved, bytes);
                rows.push_back({name, median(ap) + median(up), "ms", note});
                return 0;
            };
            Result<std::unique_ptr<World>> level = World::create(*scene);
            if (!level) return fail(level.error(), 1);
            const ScatterLayer& stones = scene->layers.back();
            const std::string stonesTrack = "layers/" + std::to_string(stones.id) + "/deposit/coverage";
            if (int rc = drag(**level, stonesTrack, 1, 3.f, "key drag: the default level, a layer track (" + stones.name + "), apply + upload")) return rc;
            Scene s = withRocks(*scene, 100000);
            Track tr;
            tr.target = "layers/1/deposit/coverage";
            Key k0, k1;
            k0.value = PropValue(0.f);
            k1.time = 4.f;
            k1.value = PropValue(0.8f);
            tr.keys = {k0, k1};
            tr.spread.field = SpreadField::Altitude;
            tr.spread.duration = 2.f;
            s.timeline.duration = 6.f;
            s.timeline.tracks = {tr};
            Result<std::unique_ptr<World>> big = World::create(std::move(s));
            if (!big) return fail(big.error(), 1);
            if (int rc = drag(**big, tr.target, 1, 2.f, "key drag: a 100 000-rock layer's spread track, apply + upload")) return rc;
        }
    }
    // [Viewport] the default level and the bundled large one (10^5 rocks) at 960x540, one
    // sample, the camera orbiting its target; with the main pass's pipeline statistics.
    auto viewportRows = [&](const World& w, const Camera& start, const std::string& name) -> int {
        auto r = Renderer::create();
        if (!r) return fail(r.error(), 1);
        Result<std::unique_ptr<RenderTarget>> target = RenderTarget::create(960, 540, 1);
        if (!target) return fail(target.error(), 1);
        auto orbit = [&](float degrees) {
            Camera c = start;
            const glm::vec3 off = c.position - c.target;
            c.position = c.target + glm::vec3(glm::rotate(glm::mat4(1.f), glm::radians(degrees), glm::vec3(0, 1, 0)) * glm::vec4(off, 0.f));
            return c;
        };
        RenderOptions vo;
        vo.impostorTexelPixels = impostorTexelPixels;
        (void)(*r)->render(w, orbit(0.f), vo, **target);
        (*r)->finish();
        std::vector<double> t;
        int refreshed = 0;
        for (int k = 1; k <= 24; ++k) {
            auto t0 = std::chrono::steady_clock::now();
            (void)(*r)->render(w, orbit(float(k) * 5.f), vo, **target);
            (*r)->finish();
            t.push_back(msSince(t0));
            refreshed += (*r)->lastStats().shadowRefreshed + (*r)->lastStats().shelterRefreshed;
        }
        const FrameStats& st = (*r)->lastStats();
        char note[240];
        std::snprintf(note, sizeof note, "median of 24 frames orbiting 120 deg; maps re-rendered: %d; %d draw calls, %zu rocks drawn, by LOD %s", refreshed,
                      st.drawCalls, st.instances, lodShares(st).c_str());
        rows.push_back({name + ", 1 sample, orbiting", median(t), "ms", note});
        RenderOptions po = vo;
        po.width = 960, po.height = 540, po.samples = 1;
        addPipelineRows(rows, name, **r, w, orbit(120.f), po);
        return 0;
    };
    if (matches("viewport 960x540", filter))
        if (int rc = viewportRows(**world, *scene->findCamera(""), "viewport 960x540")) return rc;
    if (matches("viewport large level", filter)) {
        const std::string path = std::string(SCREE_CONTENT_DIR_DEFAULT) + "/scenes/large.json";
        auto t0 = std::chrono::steady_clock::now();
        Result<Scene> big = loadScene(path);
        if (!big) return fail(big.error(), 2);
        Result<std::unique_ptr<World>> w = World::create(std::move(*big));
        if (!w) return fail(w.error(), 2);
        char note[160];
        std::snprintf(note, sizeof note, "content/scenes/large.json: %zu rocks; JSON, terrain (1025^2, eroded), scatter, table", (*w)->table().size());
        rows.push_back({"large level: load", msSince(t0), "ms", note});
        if (int rc = viewportRows(**w, *(*w)->scene().findCamera(""), "viewport large level 960x540")) return rc;
        // A click: the id pass over the one pixel (scissored) at points across the view, the
        // renderer's pick as the editor calls it (culling and LODs for the whole view included).
        auto r = Renderer::create();
        if (!r) return fail(r.error(), 1);
        const Camera cam = *(*w)->scene().findCamera("");
        (void)(*r)->pick(**w, cam, 960, 540, 480, 270);  // upload
        std::vector<double> t;
        size_t hits = 0;
        for (int k = 0; k < 12; ++k) {
            auto t0 = std::chrono::steady_clock::now();
            Result<PickHit> h = (*r)->pick(**w, cam, 960, 540, 80 + 70 * k, 200 + 20 * (k % 5));
            t.push_back(msSince(t0));
            hits += h && h->hit && h->row >= 0 && h->address.kind != ObjectKind::Terrain;
        }
        char pnote[120];
        std::snprintf(pnote, sizeof pnote, "median of 12 clicks across the main view, %zu of them on a rock", hits);
        rows.push_back({"large level: click pick 960x540", median(t), "ms", pnote});
    }
    if (matches("fill", filter)) {
        Result<std::vector<FillResult>> fill = runFillBenchmark(**world, 1920, 1080, rounds, 4);
        if (!fill) return fail(fill.error(), 1);
        double phong = 0.0;
        for (const FillResult& f : *fill)
            if (f.name == "BasicPhong") phong = f.mpixPerSecond;
        for (const FillResult& f : *fill) {
            char note[128];
            std::snprintf(note, sizeof note, "ratio to BasicPhong %.3f; %d textures, %d fetches per pixel, 1920x1080",
                          phong > 0 ? f.mpixPerSecond / phong : 0.0, f.textures, f.fetches);
            rows.push_back({"fill " + f.name, f.mpixPerSecond, "MPix/s", note});
        }
    }

    if (json) {
        for (const Row& r : rows)
            std::printf("%s\n", nlohmann::json{{"name", r.name}, {"value", r.value}, {"unit", r.unit}, {"device", device}, {"note", r.note}}.dump().c_str());
    } else {
        std::printf("device: %s\n", device.c_str());
        size_t width = 36;
        for (const Row& r : rows) width = std::max(width, r.name.size());
        const int wi = int(width);
        std::printf("%-*s %12s  %-7s %s\n", wi, "benchmark", "value", "unit", "note");
        std::printf("%-*s %12s  %-7s %s\n", wi, std::string(width, '-').c_str(), "------------", "-------", "----");
        for (const Row& r : rows) std::printf("%-*s %12.2f  %-7s %s\n", wi, r.name.c_str(), r.value, r.unit.c_str(), r.note.c_str());
    }
    return 0;
}
