#include "render/Output.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/FileIO.h"
#include "render/RendererState.h"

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

// [SECTION] Reading back what the renderer presented (Renderer.h)
Result<Image> Renderer::readDisplayPixels(RenderTarget& target) {
    RenderTarget::Impl& T = target.impl();
    if (!T.display) return makeError("render target: nothing presented yet");
    const int w = T.width, h = T.height;
    std::vector<uint8_t> raw(size_t(w) * size_t(h) * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTextureImage(T.display.id(), 0, GL_RGBA, GL_UNSIGNED_BYTE, GLsizei(raw.size()), raw.data());
    Image img(w, h, 4);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < 4; ++c) img.at(x, y)[c] = float(raw[(size_t(h - 1 - y) * size_t(w) + size_t(x)) * 4 + size_t(c)]) / 255.f;
    return img;
}

Result<Image> Renderer::readWindow(int width, int height) {
    if (width < 1 || height < 1) return makeError("read window: the window is empty");
    std::vector<uint8_t> rgba(size_t(width) * size_t(height) * 4);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glReadBuffer(GL_BACK);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    Image img;
    img.width = width;
    img.height = height;
    img.channels = 4;
    img.pixels.resize(rgba.size());
    for (int y = 0; y < height; ++y)
        for (size_t x = 0; x < size_t(width) * 4; ++x)
            img.pixels[size_t(y) * size_t(width) * 4 + x] = float(rgba[size_t(height - 1 - y) * size_t(width) * 4 + x]) / 255.f;
    return img;
}

}  // namespace scree
