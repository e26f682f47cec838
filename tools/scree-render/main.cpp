// scree-render: renders a scene headlessly (EGL; no X server needed) to PNG (8-bit sRGB) or EXR
// (linear half float), at one time of its timeline or as a sequence of frames (render farms split
// it with --shard; --video encodes it with ffmpeg). Exit codes: 0 success, 2 bad input or usage,
// 1 internal failure, 130 interrupted (Ctrl+C: after the current frame; rerun to resume).
#include "ToolCli.h"
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <vector>

#include "core/FileIO.h"
#include "render/GlContext.h"
#include "render/Output.h"
#include "render/Renderer.h"
#include "scene/Scene.h"
#include "world/World.h"

using namespace scree;

namespace {
std::atomic<bool> gInterrupted{false};
extern "C" void onInterrupt(int) { gInterrupted.store(true); }

struct FrameRange {
    long first = 0, last = 0, step = 1;
};

// "A:B" or "A:B:S", A <= B, S >= 1.
std::optional<FrameRange> parseFrames(const std::string& text) {
    FrameRange r;
    char tail = 0;
    const int n = std::sscanf(text.c_str(), "%ld:%ld:%ld%c", &r.first, &r.last, &r.step, &tail);
    if (n == 2 || n == 3) {
        if (r.first < 0 || r.last < r.first || r.step < 1 || r.last > 100000000) return std::nullopt;
        return r;
    }
    return std::nullopt;
}

// One printf integer conversion (%d, %04d, ...) and no other '%' but "%%".
bool validPattern(const std::string& p) {
    int conversions = 0;
    for (size_t i = 0; i < p.size(); ++i) {
        if (p[i] != '%') continue;
        if (i + 1 < p.size() && p[i + 1] == '%') {
            ++i;
            continue;
        }
        size_t j = i + 1;
        while (j < p.size() && (std::isdigit(static_cast<unsigned char>(p[j])) || p[j] == '0')) ++j;
        if (j >= p.size() || p[j] != 'd' || j - i > 4) return false;
        ++conversions;
        i = j;
    }
    return conversions == 1;
}

std::string framePath(const std::string& pattern, long frame) {
    std::vector<char> buf(pattern.size() + 32);
    std::snprintf(buf.data(), buf.size(), pattern.c_str(), int(frame));
    return buf.data();
}

std::string clock(double seconds) {
    const long s = long(std::lround(std::max(0.0, seconds)));
    char b[32];
    if (s >= 3600) std::snprintf(b, sizeof b, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
    else std::snprintf(b, sizeof b, "%ld:%02ld", s / 60, s % 60);
    return b;
}

bool programOnPath(const std::string& name) {
    const char* path = std::getenv("PATH");
    if (!path) return false;
    std::string all = path;
    size_t start = 0;
    while (start <= all.size()) {
        size_t end = all.find(':', start);
        if (end == std::string::npos) end = all.size();
        std::filesystem::path p = std::filesystem::path(all.substr(start, end - start)) / name;
        if (::access(p.c_str(), X_OK) == 0) return true;
        start = end + 1;
    }
    return false;
}

std::string shellQuote(const std::string& s) {
    std::string out = "'";
    for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}
}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"Renders a Scree scene to an image, headlessly: one time of its timeline, or a sequence of frames.\n"
                 "  scree-render SCENE.json -o OUT.png|OUT.exr [--time T | --frame N] [--size WxH] [--camera NAME]\n"
                 "  scree-render SCENE.json -o 'out/frame_%04d.png' --frames A:B[:S] [--shard I/N] [--video OUT.mp4]"};
    std::string scenePath, outPath, size, cameraName, view = "shaded";
    int samples = 0;
    bool verbose = false;
    app.add_option("scene", scenePath, "Scene file (JSON)")->required();
    app.add_option("-o,--output", outPath, "Output image: .png (8-bit sRGB) or .exr (linear half)")->required();
    app.add_option("--size", size, "Image size WxH (default: the scene's render settings)");
    app.add_option("--camera", cameraName, "Camera name (default: the scene's first camera)");
    app.add_option("--samples", samples, "MSAA samples (default: the scene's)")->check(CLI::Range(1, 16));
    app.add_option("--view", view, "shaded | masks (R Mask, G NormalMask, B ShadowMask) | normals | geometric-normals | triplanar (the projections' weights as R, G, B)")
        ->check(CLI::IsMember({"shaded", "masks", "normals", "geometric-normals", "triplanar"}));
    std::string preset, textures = "merged", mapping = "auto";
    bool noShelter = false;
    app.add_option("--preset", preset, "Deposit preset for the whole scene (replaces the presets that layers, instances and the terrain name)");
    app.add_option("--textures", textures, "merged (the article's four packed textures) | separate (eight)")
        ->check(CLI::IsMember({"merged", "separate"}))->capture_default_str();
    app.add_option("--mapping", mapping, "auto (from the presets) | uv | triplanar")
        ->check(CLI::IsMember({"auto", "uv", "triplanar"}))->capture_default_str();
    app.add_flag("--no-shelter", noShelter, "Render without the shelter maps");
    bool noImpostors = false;
    app.add_flag("--no-impostors", noImpostors, "Draw far rocks as meshes, not impostors");
    app.add_flag("-v,--verbose", verbose, "Print timings and the GL renderer on stderr");
    double timeArg = -1.0;
    long frameArg = -1;
    std::string framesArg, shardArg, videoPath;
    bool overwrite = false;
    app.add_option("--time", timeArg, "Seconds on the timeline (default: the scene's timeline time)");
    app.add_option("--frame", frameArg, "Frame number on the timeline (time = N / fps)");
    app.add_option("--frames", framesArg, "A sequence A:B[:S] (frames A to B inclusive, every S-th); -o is a pattern such as 'out/frame_%04d.png'");
    app.add_option("--shard", shardArg, "I/N: of the sequence, every N-th frame starting at the I-th (I from 0), for render farms");
    app.add_flag("--overwrite", overwrite, "Render frames that are already on disk (default: skip them, so a sequence resumes)");
    app.add_option("--video", videoPath, "Encode the sequence's frames to this video with ffmpeg (.mp4, .mov, .mkv, .webm)");
    if (std::optional<int> rc = parseArgs(app, argc, argv)) return *rc;

    const std::string ext = lowerExtension(outPath);
    if (ext != ".png" && ext != ".exr") return fail(outPath + ": output must end in .png or .exr", 2);
    const bool sequence = !framesArg.empty();
    std::optional<FrameRange> range;
    long shardIndex = 0, shardCount = 1;
    if ((timeArg >= 0.0) + (frameArg >= 0) + sequence > 1) return fail("--time, --frame and --frames: give one of them", 2);
    if (app.count("--time") && !(std::isfinite(timeArg) && timeArg >= 0.0 && timeArg <= 1e6))
        return fail("--time: expected seconds in [0, 1000000]", 2);
    if (app.count("--frame") && frameArg < 0) return fail("--frame: expected a frame number >= 0", 2);
    if (sequence) {
        range = parseFrames(framesArg);
        if (!range) return fail("--frames " + framesArg + ": expected A:B or A:B:S with 0 <= A <= B and S >= 1", 2);
        if (!validPattern(outPath))
            return fail(outPath + ": a sequence needs one frame-number conversion in the output, such as 'out/frame_%04d.png'", 2);
    } else if (outPath.find('%') != std::string::npos && validPattern(outPath)) {
        return fail(outPath + ": a frame pattern needs --frames A:B", 2);
    }
    if (!shardArg.empty()) {
        char tail = 0;
        if (!sequence) return fail("--shard needs --frames", 2);
        if (std::sscanf(shardArg.c_str(), "%ld/%ld%c", &shardIndex, &shardCount, &tail) != 2 || shardCount < 1 || shardIndex < 0 ||
            shardIndex >= shardCount)
            return fail("--shard " + shardArg + ": expected I/N with 0 <= I < N", 2);
    }
    if (!videoPath.empty()) {
        if (!sequence) return fail("--video needs --frames", 2);
        if (shardCount > 1) return fail("--video needs the whole sequence: encode after the shards are done, without --shard", 2);
        const std::string vext = lowerExtension(videoPath);
        if (vext != ".mp4" && vext != ".mov" && vext != ".mkv" && vext != ".webm")
            return fail(videoPath + ": video must end in .mp4, .mov, .mkv or .webm", 2);
        if (ext != ".png") return fail("--video encodes PNG frames: make -o a .png pattern", 2);
        if (!programOnPath("ffmpeg"))
            return fail("--video: the ffmpeg program is not installed (Debian: apt-get install ffmpeg; tools/setup.sh installs it)", 2);
    }
    RenderOptions opts;
    if (!size.empty()) {
        int w = 0, h = 0;
        char tail = 0;
        if (std::sscanf(size.c_str(), "%dx%d%c", &w, &h, &tail) != 2 || w < 1 || h < 1 || w > kMaxRenderDimension ||
            h > kMaxRenderDimension)
            return fail("--size " + size + ": expected WxH with each side in [1, " + std::to_string(kMaxRenderDimension) + "]", 2);
        opts.width = w;
        opts.height = h;
    }
    opts.samples = samples;
    opts.merged = textures == "merged";
    opts.mapping = mapping == "uv" ? 0 : mapping == "triplanar" ? 1 : -1;
    opts.shelter = !noShelter;
    opts.impostors = !noImpostors;
    opts.view = view == "masks" ? DebugView::Masks : view == "normals" ? DebugView::BaseNormal
              : view == "geometric-normals" ? DebugView::GeometricNormal : view == "triplanar" ? DebugView::TriplanarWeights : DebugView::Shaded;

    auto t0 = std::chrono::steady_clock::now();
    auto lap = [&](const char* what) {
        if (!verbose) return;
        double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::fprintf(stderr, "scree-render: %-20s %.3f s\n", what, s);
        t0 = std::chrono::steady_clock::now();
    };

    Result<Scene> scene = loadScene(scenePath);
    if (!scene) return fail(scene.error(), 2);
    if (!preset.empty()) {
        if (!validPresetName(preset)) return fail("--preset " + preset + ": not a preset name (1-64 of a-z, 0-9, _ and -)", 2);
        PresetLibrary lib;  // the presets this scene sees: built-in, then the user's beside it
        if (Status s = lib.addFolder(builtinPresetDirectory(), PresetOrigin::Builtin); !s) return fail(s.error(), 2);
        if (Status s = lib.addFolder(userPresetDirectory(scenePath), PresetOrigin::User); !s) return fail(s.error(), 2);
        if (!lib.find(preset)) return fail("--preset " + preset + ": unknown preset (known: " + lib.names() + ")", 2);
        scene->deposit.preset = preset;
        scene->depositTextures = {};
        scene->terrainDeposit.preset.clear();
        for (Instance& i : scene->instances) i.deposit.preset.clear();
        for (ScatterLayer& L : scene->layers) {
            L.deposit.preset.clear();
            for (InstanceOverride& o : L.overrides) o.deposit.preset.clear();
        }
    }
    if (!scene->findCamera(cameraName)) return fail(scenePath + ": no camera named \"" + cameraName + "\"", 2);
    const float fps = scene->timeline.fps;
    if (timeArg >= 0.0) scene->timeline.time = float(timeArg);
    if (frameArg >= 0) scene->timeline.time = float(double(frameArg) / double(fps));
    Result<std::unique_ptr<World>> world = World::create(*scene);
    if (!world) return fail(world.error(), 2);
    lap("load scene + assets");

    Result<std::unique_ptr<GlContext>> ctx = GlContext::createHeadless();
    if (!ctx) return fail(ctx.error(), 1);
    if (verbose) std::fprintf(stderr, "scree-render: GL %s (%s)\n", (*ctx)->renderer().c_str(), (*ctx)->platform().c_str());
    Result<std::unique_ptr<Renderer>> renderer = Renderer::create();
    if (!renderer) return fail(renderer.error(), 1);
    if (Status s = (*renderer)->sync(**world); !s) return fail(s.error(), 1);
    lap("context + upload");

    // One picture at the world's time: the camera, exposure and tone curve as evaluated then.
    auto renderTo = [&](const std::string& path) -> int {
        const Scene& at = (*world)->evaluated();
        const Camera* cam = at.findCamera(cameraName);
        Result<Image> img = (*renderer)->renderImage(**world, *cam, opts);
        if (!img) return fail(img.error(), 1);
        lap("render");
        if (verbose) {
            const FrameStats& st = (*renderer)->lastStats();
            std::fprintf(stderr, "scree-render: %s; %d draw calls, %zu rocks drawn (%zu as impostors), %d shelter maps\n", st.variant.c_str(),
                         st.drawCalls, st.instances, st.impostorInstances, st.shelterMaps);
        }
        std::error_code ec;
        std::filesystem::path parent = std::filesystem::path(path).parent_path();
        if (!parent.empty()) std::filesystem::create_directories(parent, ec);
        // Debug views are data: written without exposure or tone curve.
        const float exposure = opts.view == DebugView::Shaded ? at.render.exposure : 1.f;
        const Tonemap tm = opts.view == DebugView::Shaded ? at.render.tonemap : Tonemap::None;
        if (Status s = saveRender(path, *img, exposure, tm); !s) return fail(s.error(), 2);
        lap("write");
        return 0;
    };

    if (!sequence) {
        if (int rc = renderTo(outPath); rc != 0) return rc;
        std::printf("%s\n", outPath.c_str());
        return 0;
    }

    // [SECTION] Sequences
    std::vector<long> frames;
    for (long f = range->first, i = 0; f <= range->last; f += range->step, ++i)
        if (i % shardCount == shardIndex) frames.push_back(f);
    std::signal(SIGINT, onInterrupt);
    std::signal(SIGTERM, onInterrupt);
    const bool tty = ::isatty(2) != 0;
    const auto start = std::chrono::steady_clock::now();
    size_t done = 0, rendered = 0, skipped = 0;
    for (long f : frames) {
        if (gInterrupted.load()) break;
        const std::string path = framePath(outPath, f);
        std::error_code ec;
        if (!overwrite && std::filesystem::exists(path, ec)) {
            ++skipped;
        } else {
            (*world)->evaluate(float(double(f) / double(fps)));
            if (int rc = renderTo(path); rc != 0) return rc;
            ++rendered;
        }
        ++done;
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const double rate = rendered > 0 && elapsed > 0 ? double(rendered) / elapsed : 0.0;
        const double left = rate > 0 ? double(frames.size() - done) / rate : 0.0;
        const int width = 24, filled = int(double(width) * double(done) / double(frames.size()));
        std::fprintf(stderr, "%s[%s%s] frame %ld (%zu/%zu)  %.2f fps  %s left%s", tty ? "\r" : "", std::string(size_t(filled), '#').c_str(),
                     std::string(size_t(width - filled), '.').c_str(), f, done, frames.size(), rate, clock(left).c_str(), tty ? "" : "\n");
        std::fflush(stderr);
    }
    if (tty) std::fprintf(stderr, "\n");
    if (gInterrupted.load()) {
        std::fprintf(stderr, "scree-render: interrupted after %zu of %zu frames; run the same command again to resume\n", done, frames.size());
        return 130;
    }
    std::fprintf(stderr, "scree-render: %zu frames rendered, %zu already on disk\n", rendered, skipped);
    std::printf("%s\n", outPath.c_str());

    if (!videoPath.empty()) {
        // ffmpeg reads numbered frames: link the sequence's frames as 000000.png, 000001.png, ...
        // (any step), encode into a temporary file beside the video, then rename it into place.
        namespace fs = std::filesystem;
        std::error_code ec;
        const fs::path links = fs::temp_directory_path(ec) / ("scree-video-" + std::to_string(::getpid()));
        fs::remove_all(links, ec);
        fs::create_directories(links, ec);
        for (size_t i = 0; i < frames.size(); ++i) {
            char name[32];
            std::snprintf(name, sizeof name, "%06zu.png", i);
            fs::create_symlink(fs::absolute(framePath(outPath, frames[i])), links / name, ec);
            if (ec) return fail(videoPath + ": cannot link the frames for ffmpeg (" + ec.message() + ")", 1);
        }
        fs::path video(videoPath);
        if (video.has_parent_path()) fs::create_directories(video.parent_path(), ec);
        const std::string tmp = (video.parent_path() / (".~" + video.filename().string() + "." + std::to_string(::getpid()) + video.extension().string())).string();
        char rate[32];
        std::snprintf(rate, sizeof rate, "%.6g", double(fps) / double(range->step));
        const std::string codec = lowerExtension(videoPath) == ".webm" ? "-c:v libvpx-vp9 -b:v 0 -crf 32" : "-c:v libx264 -crf 18 -pix_fmt yuv420p";
        const std::string cmd = "ffmpeg -hide_banner -loglevel error -y -framerate " + std::string(rate) + " -i " +
                                shellQuote((links / "%06d.png").string()) + " -vf 'pad=ceil(iw/2)*2:ceil(ih/2)*2' " + codec + " " +
                                shellQuote(tmp) + " < /dev/null";
        const int rc = std::system(cmd.c_str());
        fs::remove_all(links, ec);
        if (rc != 0) {
            fs::remove(tmp, ec);
            return fail(videoPath + ": ffmpeg failed (exit " + std::to_string(rc) + ")", 1);
        }
        fs::rename(tmp, video, ec);
        if (ec) {
            fs::remove(tmp, ec);
            return fail(videoPath + ": cannot move the video into place (" + ec.message() + ")", 1);
        }
        std::printf("%s\n", videoPath.c_str());
    }
    return 0;
}
