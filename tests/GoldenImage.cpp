#include "GoldenImage.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "render/Output.h"

namespace scree::test {

Comparison compareImages(const Image& a, const Image& b, const GoldenTolerance& tol) {
    Comparison c;
    if (a.width != b.width || a.height != b.height || a.channels != b.channels) {
        c.summary = "size or channels differ (" + std::to_string(a.width) + "x" + std::to_string(a.height) + "x" +
                    std::to_string(a.channels) + " against " + std::to_string(b.width) + "x" + std::to_string(b.height) +
                    "x" + std::to_string(b.channels) + ")";
        return c;
    }
    double sum = 0.0;
    for (size_t p = 0; p < a.pixels.size(); p += size_t(a.channels)) {
        bool fails = false;
        for (int k = 0; k < a.channels; ++k) {
            double d = std::fabs(double(a.pixels[p + size_t(k)]) - double(b.pixels[p + size_t(k)]));
            sum += d;
            c.maxError = std::max(c.maxError, d);
            fails |= d > tol.failThreshold;
        }
        c.failingPixels += fails;
    }
    c.meanError = a.pixels.empty() ? 0.0 : sum / double(a.pixels.size());
    c.passed = c.failingPixels <= tol.maxFailingPixels && c.meanError <= tol.maxMeanError;
    char msg[256];
    std::snprintf(msg, sizeof msg, "%d pixels over %.4f (allowed %d), mean error %.6f (allowed %.6f), max %.4f",
                  c.failingPixels, tol.failThreshold, tol.maxFailingPixels, c.meanError, tol.maxMeanError, c.maxError);
    c.summary = msg;
    return c;
}

std::string compareWithGolden(const Image& img, const std::string& name, const GoldenTolerance& tol) {
    const std::string dir = SCREE_GOLDEN_DIR;
    const std::string golden = dir + "/" + name + ".png";
    const char* update = std::getenv("SCREE_UPDATE_GOLDEN");
    if (update && *update && std::string(update) != "0") {
        Status s = saveImage(golden, img);
        return s ? std::string() : s.error();
    }
    if (!std::filesystem::exists(golden))
        return golden + ": no golden image (run tools/update-goldens.sh, look at it, commit it)";
    Result<Image> ref = loadImage(golden);
    if (!ref) return ref.error();
    Comparison c = compareImages(img, *ref, tol);
    if (c.passed) return {};
    (void)saveImage(dir + "/" + name + ".actual.png", img);
    if (ref->width == img.width && ref->height == img.height && ref->channels == img.channels) {
        Image diff(img.width, img.height, img.channels);
        for (size_t i = 0; i < diff.pixels.size(); ++i) diff.pixels[i] = std::min(1.f, 4.f * std::fabs(img.pixels[i] - ref->pixels[i]));
        (void)saveImage(dir + "/" + name + ".diff.png", diff);
    }
    return golden + ": " + c.summary;
}

Result<Image> encodeAsPng(const Image& linear, float exposure, Tonemap op) {
    namespace fs = std::filesystem;
    static int counter = 0;
    const std::string path =
        (fs::temp_directory_path() / ("scree_golden_" + std::to_string(::getpid()) + "_" + std::to_string(counter++) + ".png")).string();
    if (Status s = saveRender(path, linear, exposure, op); !s) return s.takeError();
    Result<Image> back = loadImage(path);
    std::error_code ec;
    fs::remove(path, ec);
    fs::remove(path + ".bak", ec);
    return back;
}

}  // namespace scree::test
