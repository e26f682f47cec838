#include "GoldenImage.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>

namespace scree::test {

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
    if (ref->width != img.width || ref->height != img.height || ref->channels != img.channels)
        return golden + ": size or channels differ from the render";

    OIIO::ImageSpec spec(img.width, img.height, img.channels, OIIO::TypeDesc::FLOAT);
    OIIO::ImageBuf a(spec, const_cast<float*>(img.pixels.data()));
    OIIO::ImageBuf b(spec, const_cast<float*>(ref->pixels.data()));
    OIIO::ImageBufAlgo::CompareResults cr = OIIO::ImageBufAlgo::compare(a, b, tol.failThreshold, tol.failThreshold * 0.5f);
    const double pixels = double(img.width) * img.height;
    const double failing = double(cr.nfail) / pixels;
    if (failing <= tol.maxFailingFraction && cr.meanerror <= tol.maxMeanError) return {};

    (void)saveImage(dir + "/" + name + ".actual.png", img);
    OIIO::ImageBuf diff = OIIO::ImageBufAlgo::absdiff(a, b);
    diff = OIIO::ImageBufAlgo::mul(diff, 4.f);
    diff.write(dir + "/" + name + ".diff.png");
    char msg[256];
    std::snprintf(msg, sizeof msg, "%s: %.3f%% pixels over %.3f (allowed %.3f%%), mean error %.5f (allowed %.5f), max %.3f",
                  golden.c_str(), failing * 100.0, tol.failThreshold, tol.maxFailingFraction * 100.0, cr.meanerror,
                  tol.maxMeanError, cr.maxerror);
    return msg;
}

}  // namespace scree::test
