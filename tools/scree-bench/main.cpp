// scree-bench: performance figures for this machine, as a table (or JSON lines with --json).
// CPU rows use Google Benchmark (repetitions, median of the adjusted real time); the GL fill rows
// interleave the shading variants over several rounds in one run and report the median.
#include <benchmark/benchmark.h>

#include "ToolCli.h"
#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>

#include <algorithm>

#include "asset/ObjImport.h"
#include "core/Noise.h"
#include "scatter/Scatter.h"
#include "asset/Subdivision.h"
#include "render/FillBench.h"
#include "render/GlContext.h"
#include "render/Renderer.h"
#include "scene/Scene.h"
#include "scene/SceneAssets.h"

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

bool matches(const std::string& name, const std::string& filter) {
    return filter.empty() || name.find(filter) != std::string::npos;
}

template <class F>
double medianMs(int reps, F&& f) {
    std::vector<double> t;
    for (int i = 0; i < reps; ++i) {
        auto t0 = std::chrono::steady_clock::now();
        f();
        t.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
    std::sort(t.begin(), t.end());
    return t[t.size() / 2];
}

// A scatter layer with every rule active: slope and altitude ranges, a density mask, no overlap,
// alignment, random orientation, scale jitter and sink.
ScatterLayer benchLayer() {
    ScatterLayer L;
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

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"Scree benchmarks: prints a table of figures for this machine."};
    bool json = false;
    std::string filter, scenePath = std::string(SCREE_CONTENT_DIR_DEFAULT) + "/scenes/default.json";
    int rounds = 7;
    app.add_flag("--json", json, "One JSON object per line instead of a table");
    app.add_option("--filter", filter, "Only rows whose name contains TEXT");
    app.add_option("--scene", scenePath, "Scene for the load, first-frame and fill rows")->capture_default_str();
    app.add_option("--rounds", rounds, "Interleaved rounds of the fill measurement")->check(CLI::Range(1, 100))->capture_default_str();
    if (std::optional<int> rc = parseArgs(app, argc, argv)) return *rc;

    std::vector<Row> rows;
    Result<Scene> scene = loadScene(scenePath);
    if (!scene) {
        std::fprintf(stderr, "error: %s\n", scene.error().c_str());
        return 2;
    }
    std::string meshPath = scene->resolve(scene->asset.mesh);
    Result<PolyMesh> cage = importObj(meshPath);
    if (!cage) {
        std::fprintf(stderr, "error: %s\n", cage.error().c_str());
        return 2;
    }

    // [CPU rows] through Google Benchmark.
    for (int level = 1; level <= 3; ++level) {
        std::string name = "subdivide rock, level " + std::to_string(level);
        if (!matches(name, filter)) continue;
        benchmark::RegisterBenchmark(name.c_str(), [&, level](benchmark::State& st) {
            for (auto _ : st) {
                Result<TriMesh> m = subdivide(*cage, {.level = level}, meshPath);
                benchmark::DoNotOptimize(m);
            }
        })->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
    }
    if (matches("scene load (JSON + assets)", filter))
        benchmark::RegisterBenchmark("scene load (JSON + assets)", [&](benchmark::State& st) {
            for (auto _ : st) {
                Result<Scene> s = loadScene(scenePath);
                Result<SceneAssets> a = loadSceneAssets(*s);
                benchmark::DoNotOptimize(a);
            }
        })->Unit(benchmark::kMillisecond)->Repetitions(3)->Iterations(1)->ReportAggregatesOnly(true);
    {
        int bargc = 1;
        char arg0[] = "scree-bench";
        char* bargv[] = {arg0, nullptr};
        benchmark::Initialize(&bargc, bargv);
        Collector c;
        c.rows = &rows;
        benchmark::RunSpecifiedBenchmarks(&c);
        benchmark::Shutdown();
    }

    Result<SceneAssets> assets = loadSceneAssets(*scene);
    if (!assets) {
        std::fprintf(stderr, "error: %s\n", assets.error().c_str());
        return 2;
    }

    // [Scatter rows] one layer, every rule on, on one core (scatter is single-threaded). The
    // terrain grows with the count so the density stays that of a real level: 10^6 instances
    // cover about a square kilometre.
    std::vector<glm::vec3> rockPositions;
    for (const Vertex& v : assets->rock.vertices) rockPositions.push_back(v.position);
    const Image mask = benchMask();
    for (int exp = 4; exp <= 6; ++exp) {
        std::string name = "scatter 10^" + std::to_string(exp) + " instances";
        if (!matches(name, filter)) continue;
        const double target = std::pow(10.0, exp);
        float size = float(std::sqrt(target / 0.6));
        ScatterLayer L = benchLayer();
        ScatterInput in;
        in.assetRadius = assets->rockRadius;
        in.supportPoints = supportPointsOf(rockPositions, 32);  // as loadSceneAssets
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
            if (!r) {
                std::fprintf(stderr, "error: %s\n", r.error().c_str());
                return 1;
            }
            size *= float(std::sqrt(target / double(std::max<size_t>(r->instances.size(), 1))));
        }
        size_t placed = 0;
        const ScatterLayerStats* st = nullptr;
        double ms = medianMs(3, [&] {
            r = scatterLayers({L}, in);
            placed = r->instances.size();
        });
        st = &r->stats[0];
        char note[200];
        std::snprintf(note, sizeof note, "%zu placed, %.2f M/s; %.0f m square, %zu candidates, rejected: slope %zu, altitude %zu, density+mask %zu, overlap %zu",
                      placed, double(placed) / ms * 1e-3, double(field.size()), st->candidates, st->rejectedSlope,
                      st->rejectedAltitude, st->rejectedDensity, st->rejectedOverlap);
        rows.push_back({name, ms, "ms", note});
        // Re-scattering after an edit (here: the slope range) with the candidates cached, as the
        // editor does through SceneAssets::scatterCache.
        {
            ScatterCache cache;
            in.cache = &cache;
            (void)scatterLayers({L}, in);  // fills the cache
            size_t placed2 = 0;
            double ms2 = medianMs(3, [&] {
                ScatterLayer edited = L;
                edited.slope.y = 34.f;
                Result<ScatterResult> e = scatterLayers({edited}, in);
                placed2 = e->instances.size();
            });
            in.cache = nullptr;
            char note2[96];
            std::snprintf(note2, sizeof note2, "%zu placed, %.2f M/s; rules only, after an edit", placed2, double(placed2) / ms2 * 1e-3);
            rows.push_back({name + ", candidates cached", ms2, "ms", note2});
        }
        if (exp == 6) {  // measured on the 10^6 layout, so they come with that row
            rows.push_back({"memory per instance, CPU", double(r->instances.capacity() * sizeof(ScatterInstance)) / double(placed), "bytes",
                            "the scatter result (position, rotation, scale, id, layer, override)"});
            // Transient while scattering: the candidate list, the Poisson grid (8 bytes a cell),
            // the footprint grid (2048² heads) and its entries (16 bytes, ~2 per instance).
            double cell = L.spacing / std::sqrt(2.0);
            double poissonGrid = std::pow(std::ceil(field.size() / cell), 2) * 8.0;
            double footprint = 2048.0 * 2048.0 * 4.0 + double(placed) * 2.0 * 16.0;
            rows.push_back({"memory per instance, scatter working set", (double(st->candidates) * 8.0 + poissonGrid + footprint) / double(placed), "bytes",
                            "transient: candidates, Poisson grid, footprint grid and entries"});
            rows.push_back({"memory per instance, GPU", double(kInstanceBlockBytes + sizeof(uint32_t)), "bytes",
                            "instance block (transform, normal matrix, deposit parameters) + visible index"});
        }
    }

    // [GL rows]
    Result<std::unique_ptr<GlContext>> ctx = GlContext::createHeadless();
    if (!ctx) {
        std::fprintf(stderr, "error: %s\n", ctx.error().c_str());
        return 1;
    }
    const std::string device = (*ctx)->renderer();
    if (matches("first frame", filter)) {
        // From a fresh renderer: shader compilation, upload, one frame at the scene's size, readback.
        auto t0 = std::chrono::steady_clock::now();
        auto r = Renderer::create();
        if (!r) {
            std::fprintf(stderr, "error: %s\n", r.error().c_str());
            return 1;
        }
        (void)(*r)->upload(*scene, *assets);
        Result<Image> img = (*r)->render(*scene, *scene->findCamera(""), {});
        double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        char note[96];
        std::snprintf(note, sizeof note, "%dx%d, %d samples, compile+upload+draw+readback", scene->render.width,
                      scene->render.height, scene->render.samples);
        rows.push_back({"first frame", ms, "ms", note});
    }
    // Frame time against instance count: the default terrain and one layer of N rocks.
    for (int n : {1000, 10000, 100000}) {
        std::string name = "frame 1280x720, " + std::to_string(n) + " rocks";
        if (!matches(name, filter)) continue;
        Scene s = *scene;
        ScatterLayer L;
        L.name = "bench";
        L.seed = 8;
        L.count = n;
        L.spacing = 0.3f;
        L.scale = {0.12f, 0.25f};
        L.rotation = RotationMode::Random;
        L.avoidOverlap = false;
        s.layers = {L};
        SceneAssets a = *assets;
        a.layerMasks.assign(1, Image());
        if (Status st = rescatter(s, a); !st) {
            std::fprintf(stderr, "error: %s\n", st.error().c_str());
            return 1;
        }
        auto r = Renderer::create();
        if (!r) {
            std::fprintf(stderr, "error: %s\n", r.error().c_str());
            return 1;
        }
        (void)(*r)->upload(s, a);
        RenderOptions o{.width = 1280, .height = 720};
        (void)(*r)->render(s, *s.findCamera(""), o);  // warm-up: programs, buffers
        double ms = medianMs(3, [&] { (void)(*r)->render(s, *s.findCamera(""), o); });
        const FrameStats& st = (*r)->lastStats();
        char note[200];
        std::snprintf(note, sizeof note, "%d draw calls (%d shadow), %zu drawn / %zu culled, LOD %zu/%zu/%zu, %.1f M triangles, %d samples",
                      st.drawCalls, st.shadowDrawCalls, st.instances, st.culled, st.lodInstances[0], st.lodInstances[1],
                      st.lodInstances[2], double(st.triangles) * 1e-6, s.render.samples);
        rows.push_back({name, ms, "ms", note});
    }
    if (matches("fill", filter)) {
        Result<std::vector<FillResult>> fill = runFillBenchmark(*assets, {.width = 1920, .height = 1080, .rounds = rounds, .drawsPerRound = 4, .shaderDir = ""});
        if (!fill) {
            std::fprintf(stderr, "error: %s\n", fill.error().c_str());
            return 1;
        }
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
