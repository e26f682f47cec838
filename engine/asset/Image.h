// Images on the CPU, read and written with OpenImageIO. Pixel values are kept as stored in the
// file, as floats (8-bit 255 -> 1.0): colour maps stay sRGB-encoded here and are decoded by the
// GPU's sRGB texture formats on sampling; grey and normal maps are linear. Writing is atomic.
//
//   Image img(256, 256, 3);
//   img.at(x, y)[0] = 0.5f;
//   Status s = saveImage("out.png", img);             // 8-bit PNG, values as given
//   Status e = saveImage("out.exr", img);             // half-float EXR
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "core/Result.h"

namespace scree {

constexpr int kMaxImageDimension = 8192;
constexpr size_t kMaxImagePixels = size_t(4097) * 4097;  // 4K textures and 4097² heightmaps; bounds memory to ~270 MB of floats

struct Image {
    int width = 0, height = 0, channels = 0;
    std::vector<float> pixels;  // row-major, top row first, interleaved channels

    Image() = default;
    Image(int w, int h, int c) : width(w), height(h), channels(c), pixels(size_t(w) * size_t(h) * size_t(c), 0.f) {}
    float* at(int x, int y) { return &pixels[(size_t(y) * size_t(width) + size_t(x)) * size_t(channels)]; }
    const float* at(int x, int y) const { return &pixels[(size_t(y) * size_t(width) + size_t(x)) * size_t(channels)]; }
    bool empty() const { return pixels.empty(); }
};

struct ImageSaveOptions {
    int bits = 0;  // 0 -> 8 for PNG, 16 (half) for EXR; 16 for a 16-bit PNG/TIFF; 32 for a float EXR (data)
};

Result<Image> loadImage(const std::string& path);
Status saveImage(const std::string& path, const Image& image, const ImageSaveOptions& opts = {});

// Channel packing and resampling (OpenImageIO's ImageBufAlgo).
// The channels of `a` then those of `b`; the sizes must match.
Result<Image> appendChannels(const Image& a, const Image& b);
// Filtered resample to w x h (a copy when the size matches).
Image resizeImage(const Image& src, int w, int h);
// The first `channels` channels (a grey image's one channel is repeated).
Image firstChannels(const Image& src, int channels);

float linearToSrgb(float v);
float srgbToLinear(float v);

}  // namespace scree
