#include "render/Output.h"

#include <algorithm>
#include <cmath>

#include "core/FileIO.h"

namespace scree {

float tonemap(Tonemap op, float v) {
    if (op == Tonemap::None) return v;
    // ACES filmic curve, Narkowicz's fit (2015): keeps highlights (sunlit snow) from clipping.
    v = std::max(v, 0.f) * 0.6f;
    return std::clamp((v * (2.51f * v + 0.03f)) / (v * (2.43f * v + 0.59f) + 0.14f), 0.f, 1.f);
}

int decodeInstanceId(const float* p) {
    if (p[3] < 0.5f) return -1;
    const int k = int(std::lround(p[0] * 255.f)) + 256 * int(std::lround(p[1] * 255.f)) + 65536 * int(std::lround(p[2] * 255.f));
    return k - 1;
}

Status saveRender(const std::string& path, const Image& linear, float exposure, Tonemap op) {
    const std::string ext = lowerExtension(path);
    const bool png = ext == ".png";
    // RGB out: every pixel is opaque (sky or geometry), so alpha would carry nothing.
    Image out(linear.width, linear.height, 3);
    for (int y = 0; y < linear.height; ++y)
        for (int x = 0; x < linear.width; ++x)
            for (int c = 0; c < 3; ++c) {
                float v = linear.at(x, y)[c] * exposure;
                out.at(x, y)[c] = png ? linearToSrgb(tonemap(op, v)) : v;
            }
    return saveImage(path, out);
}

}  // namespace scree
