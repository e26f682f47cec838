#include "terrain/HeightmapIO.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <vector>

#include "asset/Image.h"
#include "core/FileIO.h"

namespace scree {
namespace {


std::string num(float v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", double(v));
    return buf;
}

}  // namespace

Result<Heightfield> loadHeightmap(const std::string& path, const HeightmapImport& imp) {
    if (!(imp.metresPerPixel > 0.f) || !std::isfinite(imp.metresPerPixel))
        return makeError(path + ": metres per pixel must be a positive number (got " + num(imp.metresPerPixel) + ")");
    if (!std::isfinite(imp.minHeight) || !std::isfinite(imp.maxHeight) || !(imp.maxHeight > imp.minHeight))
        return makeError(path + ": height range " + num(imp.minHeight) + " to " + num(imp.maxHeight) +
                         " is empty or not finite (max height must be above min height)");

    Result<Image> loaded = loadImage(path);
    if (!loaded) return loaded.takeError();
    const Image& img = *loaded;
    const std::string dims = std::to_string(img.width) + "x" + std::to_string(img.height);
    if (img.width != img.height) return makeError(path + ": heightmap is " + dims + "; it must be square");
    if (img.width < 2) return makeError(path + ": heightmap is " + dims + "; it must be at least 2x2");
    if (img.width > kMaxTerrainResolution)
        return makeError(path + ": heightmap is " + dims + "; the limit is " + std::to_string(kMaxTerrainResolution) +
                         " per side");
    const float size = float(img.width - 1) * imp.metresPerPixel;
    if (!std::isfinite(size))
        return makeError(path + ": metres per pixel " + num(imp.metresPerPixel) + " is too large");

    const int res = img.width;
    const float range = imp.maxHeight - imp.minHeight;
    std::vector<float> heights(size_t(res) * size_t(res));
    for (size_t k = 0; k < heights.size(); ++k) {
        const float v = img.pixels[k * size_t(img.channels)];  // channel 0; row y is post row j
        const float h = imp.minHeight + v * range;
        if (!std::isfinite(h))  // loadImage refuses NaN/Inf; a huge EXR value times the range can overflow
            return makeError(path + ": pixel (" + std::to_string(k % size_t(res)) + ", " +
                             std::to_string(k / size_t(res)) + ") gives a height that is not finite");
        heights[k] = h;
    }
    return Heightfield::fromPosts(res, size, std::move(heights));
}

Status saveHeightmap(const std::string& path, const Heightfield& field, const HeightmapExport& exp,
                     HeightmapImport* usedRange) {
    const std::string ext = lowerExtension(path);
    const bool exr = ext == ".exr";
    if (!exr && ext != ".png" && ext != ".tif" && ext != ".tiff")
        return makeError(path + ": unsupported heightmap extension '" + ext + "' (use .png, .tif or .exr)");
    if (!exr && exp.bits != 16 && exp.bits != 8)
        return makeError(path + ": " + std::to_string(exp.bits) + "-bit heightmaps are not supported (8 or 16)");
    if (field.resolution() < 2) return makeError(path + ": nothing to write (empty heightfield)");

    float lo = std::isnan(exp.minHeight) ? field.minHeight() : exp.minHeight;
    float hi = std::isnan(exp.maxHeight) ? field.maxHeight() : exp.maxHeight;
    if (!std::isfinite(lo) || !std::isfinite(hi))
        return makeError(path + ": height range " + num(lo) + " to " + num(hi) + " is not finite");
    if (std::isnan(exp.minHeight) && std::isnan(exp.maxHeight) && !(hi > lo)) hi = lo + 1.f;  // flat field
    if (!(hi > lo))
        return makeError(path + ": height range " + num(lo) + " to " + num(hi) +
                         " is empty (max height must be above min height)");

    const int res = field.resolution();
    Image img(res, res, 1);
    const std::vector<float>& posts = field.posts();
    const double scale = 1.0 / (double(hi) - double(lo));
    for (size_t k = 0; k < posts.size(); ++k) img.pixels[k] = float((double(posts[k]) - double(lo)) * scale);

    ImageSaveOptions opts{.bits = exr ? 32 : exp.bits};
    if (Status s = saveImage(path, img, opts); !s) return s;
    if (usedRange) *usedRange = HeightmapImport{.metresPerPixel = field.spacing(), .minHeight = lo, .maxHeight = hi};
    return okStatus();
}

}  // namespace scree
