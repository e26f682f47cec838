// Test helper for the command-line tests: looks at the images the tools wrote.
//   scree_image_check golden IMAGE.png NAME          compare with tests/golden/NAME.png (GoldenImage
//                                                    tolerance; SCREE_UPDATE_GOLDEN=1 replaces it)
//   scree_image_check plausible IMAGE                a rendered picture: not flat, not black, finite
//   scree_image_check encodes LINEAR.exr OUT.png     OUT.png is LINEAR.exr through the ACES curve and
//                                                    the sRGB transfer, to within 8-bit rounding
//   scree_image_check same A B TOLERANCE             every channel of A within TOLERANCE of B
//   scree_image_check warmer A B                     A's mean red/blue ratio is above B's
// Exit 0 when the check holds; 1 with one line on stderr saying why.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "GoldenImage.h"
#include "asset/Image.h"
#include "render/Output.h"

using namespace scree;

namespace {
int bad(const std::string& why) {
    std::fprintf(stderr, "%s\n", why.c_str());
    return 1;
}
Result<Image> load(const char* path) { return loadImage(path); }
double mean(const Image& img, int c) {
    double s = 0;
    for (size_t i = size_t(c); i < img.pixels.size(); i += size_t(img.channels)) s += img.pixels[i];
    return s / (double(img.pixels.size()) / img.channels);
}
}  // namespace

int main(int argc, char** argv) {
    const std::string cmd = argc > 1 ? argv[1] : "";
    if (cmd == "golden" && argc == 4) {
        Result<Image> a = load(argv[2]);
        if (!a) return bad(a.error());
        std::string why = test::compareWithGolden(*a, argv[3]);
        return why.empty() ? 0 : bad(why);
    }
    if (cmd == "plausible" && argc == 3) {
        Result<Image> a = load(argv[2]);
        if (!a) return bad(a.error());
        float lo = 1e30f, hi = -1e30f;
        for (float v : a->pixels) {
            if (!std::isfinite(v)) return bad(std::string(argv[2]) + ": NaN or infinite value");
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
        const double m = (mean(*a, 0) + mean(*a, 1) + mean(*a, 2)) / 3.0;
        if (hi - lo < 0.2f) return bad(std::string(argv[2]) + ": nearly flat (values " + std::to_string(lo) + " to " + std::to_string(hi) + ")");
        if (m < 0.05) return bad(std::string(argv[2]) + ": nearly black (mean " + std::to_string(m) + ")");
        std::printf("%s: %dx%d, %d channels, mean %.3f, range %.3f to %.3f\n", argv[2], a->width, a->height, a->channels, m, lo, hi);
        return 0;
    }
    if (cmd == "encodes" && argc == 4) {
        Result<Image> exr = load(argv[2]), png = load(argv[3]);
        if (!exr) return bad(exr.error());
        if (!png) return bad(png.error());
        if (exr->width != png->width || exr->height != png->height) return bad("sizes differ");
        double worst = 0;
        for (int y = 0; y < png->height; ++y)
            for (int x = 0; x < png->width; ++x)
                for (int c = 0; c < 3; ++c) {
                    const double want = linearToSrgb(tonemap(Tonemap::Aces, exr->at(x, y)[c]));
                    worst = std::max(worst, std::fabs(want - png->at(x, y)[c]));
                }
        // Half floats carry 11 bits: after the curve, at most a step of 255 apart (plus rounding).
        if (worst > 1.6 / 255.0) return bad("PNG is not the EXR through ACES + sRGB: worst difference " + std::to_string(worst * 255.0) + "/255");
        return 0;
    }
    if (cmd == "same" && argc == 5) {
        Result<Image> a = load(argv[2]), b = load(argv[3]);
        if (!a) return bad(a.error());
        if (!b) return bad(b.error());
        if (a->width != b->width || a->height != b->height || a->channels != b->channels) return bad("sizes or channels differ");
        const double tol = std::atof(argv[4]);
        double worst = 0;
        for (size_t i = 0; i < a->pixels.size(); ++i) worst = std::max(worst, double(std::fabs(a->pixels[i] - b->pixels[i])));
        if (worst > tol) return bad("values differ by up to " + std::to_string(worst) + " (allowed " + std::to_string(tol) + ")");
        return 0;
    }
    if (cmd == "matches" && argc == 4) {  // two 8-bit pictures within the golden tolerance
        Result<Image> a = load(argv[2]), b = load(argv[3]);
        if (!a) return bad(a.error());
        if (!b) return bad(b.error());
        const test::Comparison c = test::compareImages(*a, *b, {});
        if (!c.passed) return bad(std::string(argv[2]) + " vs " + argv[3] + ": " + c.summary);
        std::printf("%s matches %s: %s\n", argv[2], argv[3], c.summary.c_str());
        return 0;
    }
    if (cmd == "warmer" && argc == 4) {
        Result<Image> a = load(argv[2]), b = load(argv[3]);
        if (!a) return bad(a.error());
        if (!b) return bad(b.error());
        const double ra = mean(*a, 0) / std::max(1e-6, mean(*a, 2)), rb = mean(*b, 0) / std::max(1e-6, mean(*b, 2));
        if (!(ra > rb * 1.02)) return bad("red/blue " + std::to_string(ra) + " is not above " + std::to_string(rb));
        return 0;
    }
    return bad("usage: scree_image_check golden|plausible|encodes|same|matches|warmer ...");
}
