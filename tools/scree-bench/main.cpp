// scree-bench: performance figures for this machine, as a table (or JSON lines with --json).
// CPU rows use Google Benchmark (repetitions, median of the adjusted real time); the GL fill rows
// interleave the shading variants over several rounds in one run and report the median.
#include <benchmark/benchmark.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "asset/ObjImport.h"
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
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        int rc = app.exit(e);
        return rc == 0 ? 0 : 2;
    }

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

    // [GL rows]
    Result<SceneAssets> assets = loadSceneAssets(*scene);
    if (!assets) {
        std::fprintf(stderr, "error: %s\n", assets.error().c_str());
        return 2;
    }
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
            char note[96];
            std::snprintf(note, sizeof note, "%d textures, 1920x1080, ratio to BasicPhong %.3f", f.textures,
                          phong > 0 ? f.mpixPerSecond / phong : 0.0);
            rows.push_back({"fill " + f.name, f.mpixPerSecond, "MPix/s", note});
        }
    }

    if (json) {
        for (const Row& r : rows)
            std::printf("%s\n", nlohmann::json{{"name", r.name}, {"value", r.value}, {"unit", r.unit}, {"device", device}, {"note", r.note}}.dump().c_str());
    } else {
        std::printf("device: %s\n", device.c_str());
        std::printf("%-36s %12s  %-7s %s\n", "benchmark", "value", "unit", "note");
        std::printf("%-36s %12s  %-7s %s\n", std::string(36, '-').c_str(), "------------", "-------", "----");
        for (const Row& r : rows) std::printf("%-36s %12.2f  %-7s %s\n", r.name.c_str(), r.value, r.unit.c_str(), r.note.c_str());
    }
    return 0;
}
